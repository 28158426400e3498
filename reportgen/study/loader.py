"""Read a study file: safe YAML with line numbers, then the pydantic model, then every run.

YAML is composed with PyYAML's safe loader and converted to plain Python here, so that
each key path keeps the line it came from; tags that would construct objects and
duplicate keys are refused. Validation errors are mapped back to ``file:line: key.path``.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from reportgen.errors import Problem, StudyError
from reportgen.limits import DEFAULT, Limits
from reportgen.study.document import Study
from reportgen.study.run import Run
from reportgen.study.source import PathKey, StudySource, format_path, validation_problems
from reportgen.study.sweep import expand_runs

__all__ = ["LoadedStudy", "format_path", "load_study", "read_source"]


@dataclass(frozen=True)
class LoadedStudy:
    """A validated study and its runs."""

    source: StudySource
    study: Study
    runs: list[Run]

    @property
    def base_dir(self) -> Path:
        """Folder against which the study's relative paths are resolved."""
        return self.source.path.parent


_PLAIN_TAGS = {"tag:yaml.org,2002:map", "tag:yaml.org,2002:seq"}


class _StudyLoader(yaml.SafeLoader):
    """PyYAML's safe loader with YAML 1.2 scalars: ``1e-3`` is a number, ``off`` and ``no`` are words."""


_StudyLoader.yaml_implicit_resolvers = {
    k: [(tag, regexp) for tag, regexp in v if tag != "tag:yaml.org,2002:bool"]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_StudyLoader.add_implicit_resolver(  # YAML 1.2 booleans: `off`, `no`, `yes`, `on` are words, not true/false
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF")
)
_StudyLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$"),
    list("-+0123456789."),
)


def _refuse(src: StudySource, node: yaml.Node, path: PathKey, message: str) -> StudyError:
    return StudyError([Problem(str(src.path), node.start_mark.line + 1, format_path(path), message)])


class _Budget:
    """Counts the values converted, so that YAML aliases cannot expand a small file without bound."""

    def __init__(self, limits: Limits):
        self.limits = limits
        self.values = 0

    def spend(self, src: StudySource, node: yaml.Node, path: PathKey) -> None:
        self.values += 1
        if self.values > self.limits.yaml_values:
            what = "values in the study once its YAML aliases are expanded"
            raise _refuse(src, node, path, self.limits.exceeded("yaml_values", self.values, what))
        if len(path) > self.limits.yaml_depth:
            raise _refuse(src, node, path, self.limits.exceeded("yaml_depth", len(path), "the nesting depth"))


def _convert(node: yaml.Node, loader: _StudyLoader, path: PathKey, src: StudySource, budget: _Budget) -> Any:
    budget.spend(src, node, path)
    src.lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode | yaml.SequenceNode) and node.tag not in _PLAIN_TAGS:
        raise _refuse(
            src,
            node,
            path,
            f"YAML error: the tag {node.tag!r} is not allowed (YAML tags that construct objects are refused)",
        )
    if isinstance(node, yaml.MappingNode):
        loader.flatten_mapping(node)
        out: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            key = _convert(key_node, loader, (*path, "<key>"), src, budget)
            if not isinstance(key, str | int) or isinstance(key, bool):
                raise _refuse(src, key_node, path, f"keys must be text or whole numbers, got {key!r}")
            if key in out:
                raise _refuse(src, key_node, (*path, key), "duplicate key (a YAML mapping may name a key once)")
            src.lines[(*path, key)] = key_node.start_mark.line + 1
            out[key] = _convert(value_node, loader, (*path, key), src, budget)
        src.lines.pop((*path, "<key>"), None)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_convert(item, loader, (*path, i), src, budget) for i, item in enumerate(node.value)]
    return loader.construct_object(node, deep=True)


def _read_bytes(path: Path, limits: Limits) -> bytes:
    try:
        size = path.stat().st_size
        if not path.is_file():
            raise StudyError([Problem(str(path), None, "", "not a regular file (a study must be a YAML file)")])
        if size > limits.study_bytes:
            raise StudyError([Problem(str(path), None, "", limits.exceeded("study_bytes", size, "the file's size"))])
        return path.read_bytes()
    except FileNotFoundError:
        raise StudyError([Problem(str(path), None, "", "no such file")]) from None
    except OSError as exc:
        raise StudyError([Problem(str(path), None, "", f"cannot be read: {exc.strerror}")]) from None


def read_source(path: Path, limits: Limits = DEFAULT) -> StudySource:
    """Read and parse the YAML of a study file (no validation of its content)."""
    raw = _read_bytes(path, limits)
    src = StudySource(path, None, sha256=hashlib.sha256(raw).hexdigest())
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise StudyError(
            [Problem(str(path), None, "", f"is not UTF-8 text ({exc.reason} at byte {exc.start})")]
        ) from None
    loader = None
    try:
        loader = _StudyLoader(text)
        node = loader.get_single_node()
        if node is None:
            raise StudyError([Problem(str(path), None, "", "the file is empty")])
        src.data = _convert(node, loader, (), src, _Budget(limits))
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        what = exc.problem or str(exc)
        if isinstance(exc, yaml.constructor.ConstructorError) and "tag" in what:
            what = f"{what} (YAML tags that construct objects are not allowed)"
        raise StudyError([Problem(str(path), line, "", f"YAML error: {what}")]) from None
    except yaml.YAMLError as exc:
        raise StudyError(
            [Problem(str(path), _reader_line(text, exc), "", f"YAML error: {_reader_text(exc)}")]
        ) from None
    except RecursionError:
        message = f"YAML error: nested too deeply to be read (the limit yaml_depth is {limits.yaml_depth})"
        raise StudyError([Problem(str(path), None, "", message)]) from None
    finally:
        if loader is not None:
            loader.dispose()
    if not isinstance(src.data, dict):
        raise StudyError([Problem(str(path), 1, "", "a study file is a mapping of keys (title, chapters, ...)")])
    return src


def _reader_line(text: str, exc: yaml.YAMLError) -> int | None:
    position = getattr(exc, "position", None)
    return None if position is None else text.count("\n", 0, position) + 1


def _reader_text(exc: yaml.YAMLError) -> str:
    """A reader error (control character, NUL byte) said plainly."""
    character = getattr(exc, "character", None)
    if character is not None:
        code = character if isinstance(character, int) else ord(character)
        return f"the character {chr(code)!r} (U+{code:04X}) is not allowed in a YAML file"
    return str(exc)


def load_study(path: str | Path, limits: Limits = DEFAULT) -> LoadedStudy:
    """Read, validate and expand a study file; raise :class:`StudyError` listing every problem."""
    src = read_source(Path(path), limits)
    try:
        study = Study.model_validate(src.data, context={"base_dir": src.path.parent})
    except ValidationError as exc:
        raise StudyError(validation_problems(exc, src)) from None
    runs = expand_runs(study, src, limits)
    return LoadedStudy(src, study, runs)
