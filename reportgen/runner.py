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


def prepare_all(loaded: LoadedStudy, files: DataFiles, skip: set[str] | None = None) -> tuple[int, list[Problem]]:
    """Prepare every run but those in ``skip``, keeping none of the inputs.

    Returns how many runs were prepared and one problem per run that could not be.
    """
    problems = []
    prepared = 0
    for run in loaded.runs:
        if skip and run.id in skip:
            continue
        outcome = prepare_run(run, loaded.study, files)
        if isinstance(outcome, Failure):
            problems.append(_problem(loaded, run, outcome))
        else:
            prepared += 1
    return prepared, problems


def compute_all(
    loaded: LoadedStudy,
    executor: Executor,
    files: DataFiles,
    progress: Callable[[int, int], None] | None = None,
    task: Callable[..., Any] = solve_run,
    args: tuple[Any, ...] = (),
    window: int = 1,
    cached: Callable[[Run], Any | None] | None = None,
    known: Callable[[Run], bool] | None = None,
) -> Iterator[tuple[Run, Any]]:
    """Each run and what ``task(run, prepared, *args)`` returned for it, in report order.

    Runs are prepared here (each data file read once, for all runs and workers: a first pass
    finds every problem, the second prepares each run just before it is submitted) and ``task``
    (by default :func:`solve_run`) runs on ``executor``, at most ``window`` at a time, so that
    memory holds a few runs' inputs and outcomes, not all of them. A run whose outcome ``cached``
    knows is neither prepared nor solved (``known`` says which, for the first pass). Raises
    :class:`StudyError` naming every run that cannot be prepared (before any is solved) or solved
    (after all are).
    """
    cached = cached or (lambda run: None)
    skip = {run.id for run in loaded.runs if known(run)} if known else set()
    problems = prepare_all(loaded, files, skip)[1]
    if problems:
        raise StudyError(problems)
    pending: deque[tuple[Run, Any]] = deque()
    todo = iter(loaded.runs)
    for done in range(1, len(loaded.runs) + 1):
        for run in itertools.islice(todo, max(0, window - len(pending))):
            hit = cached(run)
            if hit is not None:
                pending.append((run, _Ready(hit)))
                continue
            prepared = prepare_run(run, loaded.study, files)
            if isinstance(prepared, Failure):
                raise StudyError([_problem(loaded, run, prepared)])
            pending.append((run, executor.submit(task, run, prepared, *args)))
        run, future = pending.popleft()
        outcome = future.value if isinstance(future, _Ready) else future.result()
        if isinstance(outcome, Failure):
            problems.append(_problem(loaded, run, outcome))
        else:
            yield run, outcome
        if progress is not None:
            progress(done, len(loaded.runs))
    if problems:
        raise StudyError(problems)


@dataclass(frozen=True)
class _Ready:
    """An outcome already known (from a cache): no task needed."""

    value: Any


def group_by_case(results: Iterable[RunResult]) -> dict[str, list[RunResult]]:
    """Results of each case id, in sweep order."""
    out: dict[str, list[RunResult]] = {}
    for res in results:
        out.setdefault(res.case_id, []).append(res)
    return out
