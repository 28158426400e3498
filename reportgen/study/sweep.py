"""Expand each case's ``sweep`` into runs, each validated as a case of its own.

A run is the case's own data with the swept values written in at their dotted paths,
validated again by the case model, so that a bad swept value is reported at its place
in the sweep list (``chapters[0].cases[1].sweep.system.zeta[2]``).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Any

from pydantic import BaseModel, TypeAdapter, ValidationError

from reportgen.errors import Problem, StudyError
from reportgen.study.cases import AnyCase, Case, TimeHistoryCase
from reportgen.study.document import Study
from reportgen.study.source import StudySource, data_path, error_message, format_path

_CASE = TypeAdapter(Case)
_SWEEP_KEYS = ("sweep", "sweep_mode", "labels", "checks")


@dataclass(frozen=True)
class Run:
    """One computation: a case with one set of swept values.

    Attributes
    ----------
    id : str
        ``<case-id>`` without a sweep, ``<case-id>-<k>`` (k from 1) with one.
    chapter : int
        1-based chapter number.
    case_index : int
        0-based position of the case in its chapter.
    index : int
        1-based position in the sweep (1 without a sweep).
    params : dict
        The swept values of this run, by dotted path.
    label : str
        Legend label.
    case : AnyCase
        The case with the swept values applied.
    base : AnyCase
        The case as written (with its ``sweep``).
    """

    id: str
    chapter: int
    case_index: int
    index: int
    params: dict[str, Any]
    label: str
    case: AnyCase
    base: AnyCase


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


def _label(params: dict[str, Any]) -> str:
    """Default legend label: the swept values, e.g. ``ζ = 0.1, F0 = 5``."""
    return ", ".join(
        f"{SYMBOLS.get(path.split('.')[-1], path.split('.')[-1])} = {value}" for path, value in params.items()
    )


def expand_runs(study: Study, src: StudySource) -> list[Run]:
    """Every run of every case, in report order; raise :class:`StudyError` with all problems."""
    runs: list[Run] = []
    problems: list[Problem] = []
    for i, chapter in enumerate(study.chapters):
        for j, case in enumerate(chapter.cases):
            prefix = ("chapters", i, "cases", j)
            raw = src.data["chapters"][i]["cases"][j]
            if not case.sweep:
                runs.append(Run(case.id, i + 1, j, 1, {}, case.title, case, case))
                continue
            bad = [p for p in case.sweep if not _exists(case, p)]
            for p in bad:
                problems.append(src.problem(prefix + ("sweep", p), f"sweep path {p!r} is not a key of this case"))
            if bad:
                continue
            for k, params in enumerate(case.sweep_values(), start=1):
                data = {key: copy.deepcopy(v) for key, v in raw.items() if key not in _SWEEP_KEYS}
                for path, value in params.items():
                    _assign(data, path, copy.deepcopy(value))
                try:
                    run_case = _CASE.validate_python(data, context={"base_dir": src.path.parent})
                    if isinstance(run_case, TimeHistoryCase):
                        study.time_grid(run_case, f"sweep run {k}")
                except ValidationError as exc:
                    problems.extend(_run_problems(exc, src, prefix, data, params, k, case))
                    continue
                except ValueError as exc:
                    problems.append(src.problem(prefix + ("sweep",), str(exc)))
                    continue
                label = case.labels[k - 1] if case.labels else _label(params)
                runs.append(Run(f"{case.id}-{k}", i + 1, j, k, params, label, run_case, case))
    if problems:
        raise StudyError(problems)
    return runs


def _run_problems(
    exc: ValidationError,
    src: StudySource,
    prefix: tuple[Any, ...],
    data: dict[str, Any],
    params: dict[str, Any],
    k: int,
    case: AnyCase,
) -> list[Problem]:
    out = []
    for err in exc.errors(include_url=False):
        path = data_path(err["loc"], data)
        dotted = ".".join(str(p) for p in path)
        hit = next((p for p in params if dotted == p or dotted.startswith(p + ".")), None)
        message = error_message(err, path)
        if hit is not None:
            position = case.sweep_values().index(params) if case.sweep_mode == "zip" else None
            index = position if position is not None else list(case.sweep[hit]).index(params[hit])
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
