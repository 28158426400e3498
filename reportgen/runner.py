"""Run every case of a study through an executor and collect the results in report order.

The executor is any :class:`concurrent.futures.Executor` (a process pool for
``--jobs N``, or :class:`SerialExecutor` in-process); tasks are plain picklable
functions of picklable arguments, so a distributed engine exposing that interface works
too. Results come back in submission order, whatever the completion order.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from concurrent.futures import Executor, Future
from typing import Any, TypeVar

import numpy as np

from reportgen.analyses import ANALYSES, RunResult, check_quantities, evaluate_checks
from reportgen.errors import CaseError, Problem, StudyError
from reportgen.limits import Limits
from reportgen.study import LoadedStudy, Run, Study

T = TypeVar("T")
Failure = tuple[tuple[Any, ...], str]


class SerialExecutor(Executor):
    """An executor that runs each task at once in the calling process."""

    def submit(self, fn: Callable[..., T], /, *args: Any, **kwargs: Any) -> Future[T]:  # type: ignore[override]
        future: Future[T] = Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except BaseException as exc:  # handed to the caller through the future
            future.set_exception(exc)
        return future


def compute_run(run: Run, study: Study, limits: Limits) -> RunResult | Failure:
    """Compute one run; a case that cannot be computed returns ``(path in case, message)``."""
    analysis = ANALYSES[run.case.analysis]
    try:
        with np.errstate(over="ignore", under="ignore", invalid="ignore"):
            result = analysis.solve(run, analysis.prepare(run, study, limits))
        problem = analysis.non_finite(result)
        if problem is not None:
            return (), problem
        result.checks = evaluate_checks(run.base.checks, result, run.index)
        return result
    except CaseError as exc:
        return exc.path, str(exc)


def prepare_run(run: Run, study: Study, limits: Limits) -> Failure | None:
    """Everything short of solving (system, loads, data files, checked quantities); the failure, if any."""
    analysis = ANALYSES[run.case.analysis]
    try:
        prepared = analysis.prepare(run, study, limits)
        check_quantities(run.base.checks, analysis.column_names(run, prepared), run.index)
    except CaseError as exc:
        return exc.path, str(exc)
    return None


def _problem(loaded: LoadedStudy, run: Run, failure: Failure) -> Problem:
    path, message = failure
    where = ("chapters", run.chapter - 1, "cases", run.case_index, *path)
    if run.params:
        message = f"{message} (run {run.id}: " + ", ".join(f"{k} = {v!r}" for k, v in run.params.items()) + ")"
    return loaded.source.problem(where, message)


def compute_all(
    loaded: LoadedStudy,
    executor: Executor,
    limits: Limits,
    progress: Callable[[int, int], None] | None = None,
) -> list[RunResult]:
    """Every run's result, in report order; raise :class:`StudyError` naming each failed run."""
    futures = [executor.submit(compute_run, run, loaded.study, limits) for run in loaded.runs]
    results: list[RunResult] = []
    problems: list[Problem] = []
    for done, (run, future) in enumerate(zip(loaded.runs, futures, strict=True), start=1):
        outcome = future.result()
        if isinstance(outcome, RunResult):
            results.append(outcome)
        else:
            problems.append(_problem(loaded, run, outcome))
        if progress is not None:
            progress(done, len(futures))
    if problems:
        raise StudyError(problems)
    return results


def preparation_problems(loaded: LoadedStudy, limits: Limits) -> list[Problem]:
    """Prepare every run without solving (``reportgen validate``): one problem per run that fails."""
    failures = [(run, prepare_run(run, loaded.study, limits)) for run in loaded.runs]
    return [_problem(loaded, run, failure) for run, failure in failures if failure is not None]


def group_by_case(results: Iterable[RunResult]) -> dict[str, list[RunResult]]:
    """Results of each case id, in sweep order."""
    out: dict[str, list[RunResult]] = {}
    for res in results:
        out.setdefault(res.case_id, []).append(res)
    return out
