"""Run every case of a study through an executor and collect the results in report order.

The executor is any :class:`concurrent.futures.Executor` (a process pool for
``--jobs N``, or :class:`SerialExecutor` in-process); tasks are plain picklable
functions of picklable arguments, so a distributed engine exposing that interface works
too. Results come back in submission order, whatever the completion order.
"""

from __future__ import annotations

import itertools
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Executor, Future
from dataclasses import dataclass
from typing import Any, TypeVar

import numpy as np

from reportgen.analyses import ANALYSES, RunResult, check_quantities, evaluate_checks
from reportgen.errors import CaseError, Problem, StudyError
from reportgen.inputs import DataFiles
from reportgen.study import LoadedStudy, Run, Study

T = TypeVar("T")


@dataclass(frozen=True)
class Failure:
    """A run that cannot be computed: the key path inside its case, and why."""

    path: tuple[Any, ...]
    message: str


class SerialExecutor(Executor):
    """An executor that runs each task at once in the calling process."""

    def submit(self, fn: Callable[..., T], /, *args: Any, **kwargs: Any) -> Future[T]:  # type: ignore[override]
        future: Future[T] = Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except BaseException as exc:  # handed to the caller through the future
            future.set_exception(exc)
        return future


def prepare_run(run: Run, study: Study, files: DataFiles) -> Any | Failure:
    """Everything short of solving (system, loads, data files, checked quantities): the inputs or the failure."""
    analysis = ANALYSES[run.case.analysis]
    try:
        prepared = analysis.prepare(run, study, files)
        check_quantities(run.base.checks, analysis.column_names(run, prepared), run.index)
    except CaseError as exc:
        return Failure(exc.path, str(exc))
    return prepared


def solve_run(run: Run, prepared: Any) -> RunResult | Failure:
    """Solve one prepared run (in a worker); a run that cannot be solved returns its failure."""
    analysis = ANALYSES[run.case.analysis]
    try:
        with np.errstate(over="ignore", under="ignore", invalid="ignore"):
            result = analysis.solve(run, prepared)
        problem = analysis.non_finite(result)
        if problem is not None:
            return Failure((), problem)
        result.checks = evaluate_checks(run.base.checks, result, run.index)
        return result
    except CaseError as exc:
        return Failure(exc.path, str(exc))


def _problem(loaded: LoadedStudy, run: Run, failure: Failure) -> Problem:
    message = failure.message
    if run.params:
        message = f"{message} (run {run.id}: " + ", ".join(f"{k} = {v!r}" for k, v in run.params.items()) + ")"
    return loaded.source.problem(("chapters", run.chapter - 1, "cases", run.case_index, *failure.path), message)


def prepare_all(loaded: LoadedStudy, files: DataFiles) -> tuple[list[Any], list[Problem]]:
    """Every run's inputs, in report order, and one problem per run that cannot be prepared."""
    outcomes = [prepare_run(run, loaded.study, files) for run in loaded.runs]
    problems = [
        _problem(loaded, run, o) for run, o in zip(loaded.runs, outcomes, strict=True) if isinstance(o, Failure)
    ]
    return outcomes, problems


def compute_all(
    loaded: LoadedStudy,
    executor: Executor,
    files: DataFiles,
    progress: Callable[[int, int], None] | None = None,
    task: Callable[..., Any] = solve_run,
    args: tuple[Any, ...] = (),
    window: int = 1,
) -> Iterator[tuple[Run, Any]]:
    """Each run and what ``task(run, prepared, *args)`` returned for it, in report order.

    Runs are prepared here (each data file read once, for all runs and workers: a first pass
    finds every problem, the second prepares each run just before it is submitted) and ``task``
    (by default :func:`solve_run`) runs on ``executor``, at most ``window`` at a time, so that
    memory holds a few runs' inputs and outcomes, not all of them. Raises :class:`StudyError` naming every
    run that cannot be prepared (before any is solved) or solved (after all are).
    """
    problems = prepare_all(loaded, files)[1] if len(loaded.runs) > 1 else []
    if problems:
        raise StudyError(problems)
    pending: deque[tuple[Run, Future]] = deque()
    todo = iter(loaded.runs)
    for done in range(1, len(loaded.runs) + 1):
        for run in itertools.islice(todo, max(0, window - len(pending))):
            prepared = prepare_run(run, loaded.study, files)
            if isinstance(prepared, Failure):
                raise StudyError([_problem(loaded, run, prepared)])
            pending.append((run, executor.submit(task, run, prepared, *args)))
        run, future = pending.popleft()
        outcome = future.result()
        if isinstance(outcome, Failure):
            problems.append(_problem(loaded, run, outcome))
        else:
            yield run, outcome
        if progress is not None:
            progress(done, len(loaded.runs))
    if problems:
        raise StudyError(problems)


def group_by_case(results: Iterable[RunResult]) -> dict[str, list[RunResult]]:
    """Results of each case id, in sweep order."""
    out: dict[str, list[RunResult]] = {}
    for res in results:
        out.setdefault(res.case_id, []).append(res)
    return out
