"""A parsed study file and errors located in it: file, line and key path.

Pydantic errors are mapped back onto the key path in the study's data, and that path onto
the line it came from.
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from reportgen.errors import Problem
from reportgen.study import cases, document, loadings, systems

Key = str | int
PathKey = tuple[Key, ...]


@dataclass
class StudySource:
    """A parsed study file: the plain data, the line of each key path, the file's digest."""

    path: Path
    data: Any
    lines: dict[PathKey, int] = field(default_factory=dict)
    sha256: str = ""

    def line_of(self, path: PathKey) -> int | None:
        """Line of the longest known prefix of ``path``."""
        for n in range(len(path), -1, -1):
            if path[:n] in self.lines:
                return self.lines[path[:n]]
        return None

    def problem(self, path: PathKey, message: str) -> Problem:
        """A :class:`Problem` located at ``path`` in this file."""
        return Problem(str(self.path), self.line_of(path), format_path(path), message)


def format_path(path: PathKey) -> str:
    """``('chapters', 0, 'cases', 2, 'system', 'zeta')`` -> ``chapters[0].cases[2].system.zeta``."""
    out = ""
    for i, key in enumerate(path):
        if isinstance(key, int) and not (i > 0 and path[i - 1] == "loads"):
            out += f"[{key}]"
        else:
            out += ("." if out else "") + str(key)
    return out


def _vocabulary() -> list[str]:
    names: set[str] = set()
    for module in (systems, loadings, cases, document):
        for obj in vars(module).values():
            if isinstance(obj, type) and issubclass(obj, BaseModel):
                names.update(obj.model_fields)
    return sorted(names)


_VOCABULARY = _vocabulary()
_CASE_IN_MESSAGE = re.compile(r"chapters\[(\d+)\]\.cases\[(\d+)\](?:\.(\w+))?")
_TYPE_LABELS = {"float", "int", "str", "bool", "none"}


def data_path(loc: tuple[Any, ...], data: Any) -> PathKey:
    """Map a pydantic error location onto the key path in the data (dropping union tags)."""
    out: list[Key] = []
    node = data
    for i, key in enumerate(loc):
        last = i == len(loc) - 1
        if isinstance(node, dict):
            if key in node:
                out.append(key)
                node = node[key]
                continue
            if isinstance(key, str) and key.isdigit() and int(key) in node:
                out.append(int(key))
                node = node[int(key)]
                continue
            tags = (node.get("type"), node.get("analysis", "time_history"), "per_dof")
            label = isinstance(key, str) and (key in _TYPE_LABELS or "[" in key or key in tags)
            if last and not label:  # a missing or unknown key
                out.append(key)
            node = node if not last else None
        elif isinstance(node, list) and isinstance(key, int) and 0 <= key < len(node):
            out.append(key)
            node = node[key]
        # anything else is a union member or tag label: not part of the key path
    return tuple(out)


def error_message(err: dict[str, Any], path: PathKey) -> str:
    kind = err["type"]
    if kind == "extra_forbidden":
        key = str(path[-1]) if path else "?"
        if key in _VOCABULARY:
            return f"key {key!r} does not belong here"
        close = difflib.get_close_matches(key, _VOCABULARY, n=1, cutoff=0.75)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        return f"unknown key {key!r}{hint}"
    if kind == "missing":
        return "is required"
    msg = err["msg"]
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    if kind not in ("value_error", "missing", "loading_type", "analysis") and "input" in err:
        value = err["input"]
        if not isinstance(value, dict | list) or len(repr(value)) < 60:
            msg = f"{msg} (got {value!r})"
    return msg[:1].lower() + msg[1:] if msg[:2] != msg[:2].upper() else msg


def validation_problems(
    exc: ValidationError, src: StudySource, prefix: PathKey = (), data: Any = None
) -> list[Problem]:
    """One :class:`Problem` per pydantic error, located in the study file."""
    problems = []
    seen = set()
    for err in exc.errors(include_url=False):
        path = prefix + data_path(err["loc"], src.data if data is None else data)
        named = _CASE_IN_MESSAGE.search(err["msg"]) if not err["loc"] else None
        if named:  # a study-level check that names the case it is about
            path = ("chapters", int(named.group(1)), "cases", int(named.group(2)), named.group(3) or "id")
        message = error_message(err, path)
        if named and message.startswith(named.group(0)):
            message = message[len(named.group(0)) :].lstrip(": ")
        problem = src.problem(path, message)
        if (problem.path, problem.message) not in seen:
            seen.add((problem.path, problem.message))
            problems.append(problem)
    return problems
