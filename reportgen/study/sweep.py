"""Expand each case's ``sweep`` into runs, each validated as a case of its own.

A run is the case's own data with the swept values written in at their dotted paths,
validated again by the case model, so that a bad swept value is reported at its place
in the sweep list (``chapters[0].cases[1].sweep.system.zeta[2]``).
"""

from __future__ import annotations

import copy
from typing import Any

from pydantic import BaseModel, TypeAdapter, ValidationError

from reportgen.errors import Problem, StudyError
from reportgen.inputs.files import DataFileError
from reportgen.inputs.tables import read_case_table
from reportgen.limits import DEFAULT, Limits
from reportgen.study.cases import AnyCase, Case, TimeHistoryCase
from reportgen.study.document import Study
from reportgen.study.run import Run
from reportgen.study.sizes import size_problems
from reportgen.study.source import StudySource, data_path, error_message, format_path

_CASE = TypeAdapter(Case)
_SWEEP_KEYS = ("sweep", "sweep_mode", "labels", "checks")


def _segments(path: str) -> list[str | int]:
    return [int(s) if s.isdigit() else s for s in path.split(".")]


def _exists(case: BaseModel, path: str) -> bool:
    node: Any = case
    for seg in _segments(path):
        if isinstance(node, BaseModel):
            if not isinstance(seg, str) or seg not in type(node).model_fields:
                return False
            node = getattr(node, seg)
        elif isinstance(node, dict):
            if seg not in node:
                return False
            node = node[seg]
        elif isinstance(node, list) and isinstance(seg, int):
            if not 1 <= seg <= len(node):
                return False
            node = node[seg - 1]
        else:
            return False
    return True


def _assign(data: dict[str, Any], path: str, value: Any) -> None:
    node: Any = data
    segs = _segments(path)
    for seg in segs[:-1]:
        if isinstance(node, list) and isinstance(seg, int):
            node = node[seg - 1]
            continue
        if seg not in node or not isinstance(node[seg], dict | list):
            node[seg] = {}
        node = node[seg]
    last = segs[-1]
    if isinstance(node, list) and isinstance(last, int):
        node[last - 1] = value
    else:
        node[last] = value


SYMBOLS = {
    "zeta": "ζ",
    "wn": "ωn",
    "omega": "ω",
    "amplitude": "F0",
    "rate": "f0",
    "duration": "td",
    "ratio": "ω/ωn",
    "u0": "u0",
    "v0": "v0",
    "t0": "t0",
}


def _shown(value: Any) -> str:
    return ", ".join(map(str, value)) if isinstance(value, list) else str(value)


def _label(params: dict[str, Any]) -> str:
    """Default legend label: the swept values, e.g. ``ζ = 0.1, F0 = 5`` or ``columns = t, P7``."""
    return "; ".join(
        f"{SYMBOLS.get(path.split('.')[-1], path.split('.')[-1])} = {_shown(value)}" for path, value in params.items()
    )


def _run_count_problems(study: Study, src: StudySource, limits: Limits) -> list[Problem]:
    """Refuse a study whose sweeps make more runs than ``limits.runs``, before any run is made."""
    counts = [(i, j, case.run_count) for i, ch in enumerate(study.chapters) for j, case in enumerate(ch.cases)]
    total = sum(n for _, _, n in counts)
    if total <= limits.runs:
        return []
    i, j, n = max(counts, key=lambda c: c[2])
    message = limits.exceeded("runs", total, "the number of runs of the study") + f"; this case makes {n:,}"
    return [src.problem(("chapters", i, "cases", j, "sweep"), message)]


def expand_runs(study: Study, src: StudySource, limits: Limits = DEFAULT) -> list[Run]:
    """Every run of every case, in report order; raise :class:`StudyError` with all problems."""
    runs: list[Run] = []
    problems: list[Problem] = _run_count_problems(study, src, limits)
    if problems:
        raise StudyError(problems)
    for i, chapter in enumerate(study.chapters):
        for j, case in enumerate(chapter.cases):
            case_runs, case_problems = _case_runs(study, src, i, j, case, limits)
            runs.extend(case_runs)
            problems.extend(case_problems)
    if len(runs) > limits.runs:
        problems.append(Problem(str(src.path), None, "", limits.exceeded("runs", len(runs), "the number of runs")))
    problems.extend(_clashes(runs, src))
    problems.extend(size_problems(study, runs, src, limits))
    if problems:
        raise StudyError(problems)
    return runs


def _table_rows(
    case: AnyCase, src: StudySource, prefix: tuple[Any, ...], limits: Limits
) -> tuple[list[dict[str, Any]], list[dict[str, str]], list[Problem]]:
    """The case table's rows as swept values, the cell of each value, and the problems of its header."""
    spec = case.case_rows
    assert spec is not None
    where = format_path((*prefix, "sweep", "rows"))
    try:
        table = read_case_table(spec.file, spec.sheet, limits)
    except DataFileError as exc:
        return [], [], [Problem(str(src.path), src.line_of((*prefix, "sweep", "rows")), where, str(exc))]
    bad = [
        Problem(str(spec.file), None, where, f"{table.source}, {ref}: {key!r} is not a key of this case")
        for key, ref in table.header
        if not _exists(case, key)
    ]
    values = [{k: v for k, (v, _) in row.items()} for row in table.rows]
    refs = [{k: ref for k, (_, ref) in row.items()} for row in table.rows]
    return values, refs, bad


def _case_runs(
    study: Study, src: StudySource, i: int, j: int, case: AnyCase, limits: Limits
) -> tuple[list[Run], list[Problem]]:
    """The runs of one case (one without a sweep) and the problems of its sweep."""
    prefix = ("chapters", i, "cases", j)
    if not case.sweep:
        return [Run(case.id, i + 1, j, 1, {}, case.title, case, case)], []
    bad = [p for p in case.swept_lists if not _exists(case, p)]
    problems = [src.problem((*prefix, "sweep", p), f"sweep path {p!r} is not a key of this case") for p in bad]
    rows, cells = None, None
    if case.case_rows is not None:
        rows, cells, table_problems = _table_rows(case, src, prefix, limits)
        problems.extend(table_problems)
        if len(rows) > limits.runs:
            problems.append(src.problem((*prefix, "sweep", "rows"), limits.exceeded("runs", len(rows), "rows")))
    if problems:
        return [], problems
    combos = case.sweep_values(rows)
    raw = src.data["chapters"][i]["cases"][j]
    runs = []
    for k, params in enumerate(combos, start=1):
        data = {key: copy.deepcopy(v) for key, v in raw.items() if key not in _SWEEP_KEYS}
        for path, value in params.items():
            _assign(data, path, copy.deepcopy(value))
        try:
            run_case = _CASE.validate_python(data, context={"base_dir": src.path.parent})
            if isinstance(run_case, TimeHistoryCase):
                study.time_grid(run_case, f"sweep run {k}")
        except ValidationError as exc:
            row_cells = cells[_row_of(case, k)] if cells else {}
            problems.extend(_run_problems(exc, src, prefix, data, params, k, case, row_cells))
            continue
        except ValueError as exc:
            problems.append(src.problem((*prefix, "sweep"), str(exc)))
            continue
        label = case.labels[k - 1] if case.labels and k <= len(case.labels) else _label(params)
        runs.append(Run(f"{case.id}-{k}", i + 1, j, k, params, label, run_case, case, len(combos)))
    return runs, list(dict.fromkeys(problems))  # a bad cell of a product is met once per combination


def _row_of(case: AnyCase, k: int) -> int:
    """The case-table row of sweep run ``k`` (1-based): zipped runs take one row each; in a product the
    table is the first, slowest-varying factor."""
    return k - 1 if case.sweep_mode == "zip" else (k - 1) // case.run_count


def _clashes(runs: list[Run], src: StudySource) -> list[Problem]:
    """Runs whose ids collide (a case ``a-1`` beside the first run of a swept case ``a``)."""
    first: dict[str, Run] = {}
    problems = []
    for run in runs:
        other = first.setdefault(run.id, run)
        if other is not run:
            where = ("chapters", run.chapter - 1, "cases", run.case_index, "id")
            earlier = f"chapters[{other.chapter - 1}].cases[{other.case_index}]"
            what = f"run {other.index} of the swept case {other.base.id!r}" if other.params else f"the case {earlier}"
            problems.append(src.problem(where, f"run id {run.id!r} is already the id of {what}; rename one"))
    return problems


def _run_problems(
    exc: ValidationError,
    src: StudySource,
    prefix: tuple[Any, ...],
    data: dict[str, Any],
    params: dict[str, Any],
    k: int,
    case: AnyCase,
    row_cells: dict[str, str],
) -> list[Problem]:
    out = []
    for err in exc.errors(include_url=False):
        path = data_path(err["loc"], data)
        dotted = ".".join(str(p) for p in path)
        hit = next((p for p in params if dotted == p or dotted.startswith(p + ".")), None)
        message = error_message(err, path)
        if hit is not None and hit in row_cells:
            spec = case.case_rows
            where = format_path((*prefix, "sweep", "rows"))
            out.append(Problem(str(spec.file), None, where, f"{spec.file.name}, {row_cells[hit]}: {hit}: {message}"))
        elif hit is not None:
            position = (k - 1) if case.sweep_mode == "zip" else None
            index = position if position is not None else list(case.swept_lists[hit]).index(params[hit])
            where = prefix + ("sweep", hit, index)
            out.append(
                Problem(
                    str(src.path), src.line_of(where), format_path(prefix + ("sweep",)) + f".{hit}[{index}]", message
                )
            )
        else:
            detail = ", ".join(f"{p} = {v!r}" for p, v in params.items())
            out.append(src.problem(prefix + path, f"{message} (in sweep run {k}: {detail})"))
    return out
