"""The size of a study's work, bounded before any of it starts: DoF, samples, values of all runs."""

from __future__ import annotations

from reportgen.errors import Problem
from reportgen.limits import Limits
from reportgen.study.cases import TimeHistoryCase
from reportgen.study.document import Study
from reportgen.study.run import Run
from reportgen.study.source import StudySource


def _run_problems(study: Study, run: Run, limits: Limits) -> list[tuple[tuple, str]]:
    case = run.case
    found: list[tuple[tuple, str]] = []
    system = getattr(case, "system", None)
    dof = system.dof if system is not None else 1
    if dof > limits.dof:
        found.append((("system",), limits.exceeded("dof", dof, "the number of degrees of freedom")))
    if isinstance(case, TimeHistoryCase):
        n = study.time_grid(case).n
        if n > limits.samples:
            found.append((("time",), limits.exceeded("samples", n, "the number of samples ((end - start)/dt + 1)")))
        elif n * dof > limits.run_values:
            found.append((("time",), limits.exceeded("run_values", n * dof, f"{n:,} samples x {dof} DoF")))
    return found


def size_problems(study: Study, runs: list[Run], src: StudySource, limits: Limits) -> list[Problem]:
    """Runs too large for the limits, each located at its case; then the study's total."""
    problems: list[Problem] = []
    seen: set[tuple[str, str]] = set()
    total = 0
    for run in runs:
        prefix = ("chapters", run.chapter - 1, "cases", run.case_index)
        for path, message in _run_problems(study, run, limits):
            if (run.base.id, message) not in seen:
                seen.add((run.base.id, message))
                problems.append(src.problem(prefix + path, message))
        if isinstance(run.case, TimeHistoryCase):
            total += study.time_grid(run.case).n * run.case.system.dof
    if not problems and total > limits.study_values:
        what = "samples x DoF summed over the study's time-history runs"
        problems.append(Problem(str(src.path), None, "", limits.exceeded("study_values", total, what)))
    return problems
