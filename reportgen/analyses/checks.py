"""Checks: computed values of a run against expected (published) ones, with a pass mark."""

from __future__ import annotations

import numpy as np

from reportgen.analyses.base import CheckRow, RunResult
from reportgen.errors import CaseError
from reportgen.present import ReportTable, fmt
from reportgen.present.numbers import times_ten
from reportgen.study.cases import Check


def check_quantities(checks: list[Check], columns: list[str], run_index: int) -> None:
    """Raise :class:`CaseError` for a check (of this run) naming a quantity the run's data does not have."""
    for k, check in enumerate(checks):
        if (check.run is None or check.run == run_index) and check.quantity not in columns:
            raise CaseError(
                ("checks", k, "quantity"),
                f"no quantity {check.quantity!r} in this run's data (columns: {', '.join(columns)})",
            )


def evaluate_checks(checks: list[Check], result: RunResult, run_index: int) -> list[CheckRow]:
    """Compare each check of a case with a run's data; a check naming another run is skipped."""
    rows: list[CheckRow] = []
    axis_name = next(iter(result.columns))
    axis = result.columns[axis_name]
    check_quantities(checks, list(result.columns), run_index)
    for k, check in enumerate(checks):
        if check.run is not None and check.run != run_index:
            continue
        values = result.columns[check.quantity]
        for at, expected in zip(check.at, check.expected, strict=True):
            hits = np.flatnonzero(np.isclose(axis, at, rtol=1e-9, atol=1e-12))
            if hits.size == 0:
                raise CaseError(("checks", k, "at"), f"no sample at {axis_name} = {at:g} in this run")
            computed = float(values[hits[0]])
            diff = computed - expected
            limit = check.tolerance * abs(expected) if check.relative else check.tolerance
            rows.append(CheckRow(check.quantity, at, computed, expected, diff, limit, abs(diff) <= limit, check.source))
    return rows


def check_table(case, results: list[RunResult]) -> list[ReportTable]:
    """The comparison table of a case's checks (none when the case has none)."""
    many = len(results) > 1
    rows = [
        ([r.label] if many else [])
        + [
            c.quantity,
            fmt(c.at),
            times_ten(f"{c.computed:.6g}"),
            times_ten(f"{c.expected:.6g}"),
            times_ten(f"{c.difference:.2e}"),
            times_ten(f"{c.tolerance:.2e}"),
            "pass" if c.passed else "FAIL",
        ]
        for r in results
        for c in r.checks
    ]
    if not rows:
        return []
    sources = "; ".join(dict.fromkeys(c.source for r in results for c in r.checks))
    passed = sum(c.passed for r in results for c in r.checks)
    header = (["Run"] if many else []) + ["quantity", "at", "computed", "expected", "difference", "tolerance", "result"]
    return [ReportTable(f"{case.title}: comparison with {sources} ({passed} of {len(rows)} pass)", header, rows)]
