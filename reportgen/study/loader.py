"""Read a study file: safe YAML with line numbers, then the pydantic model, then every run.

YAML is composed with PyYAML's safe loader and converted to plain Python here, so that
each key path keeps the line it came from; tags that would construct objects and
duplicate keys are refused. Validation errors are mapped back to ``file:line: key.path``.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from reportgen.errors import Problem, StudyError
from reportgen.study.document import Study
from reportgen.study.source import PathKey, StudySource, format_path, validation_problems
from reportgen.study.sweep import Run, expand_runs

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


def _refuse(src: StudySource, node: yaml.Node, path: PathKey, message: str) -> StudyError:
    return StudyError([Problem(str(src.path), node.start_mark.line + 1, format_path(path), message)])


def _convert(node: yaml.Node, loader: yaml.SafeLoader, path: PathKey, src: StudySource) -> Any:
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
            key = _convert(key_node, loader, (*path, "<key>"), src)
            if not isinstance(key, str | int) or isinstance(key, bool):
                raise _refuse(src, key_node, path, f"keys must be text or whole numbers, got {key!r}")
            if key in out:
                raise _refuse(src, key_node, (*path, key), "duplicate key (a YAML mapping may name a key once)")
            src.lines[(*path, key)] = key_node.start_mark.line + 1
            out[key] = _convert(value_node, loader, (*path, key), src)
        src.lines.pop((*path, "<key>"), None)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_convert(item, loader, (*path, i), src) for i, item in enumerate(node.value)]
    return loader.construct_object(node, deep=True)


def read_source(path: Path) -> StudySource:
    """Read and parse the YAML of a study file (no validation of its content)."""
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise StudyError([Problem(str(path), None, "", "no such file")]) from None
    except OSError as exc:
        raise StudyError([Problem(str(path), None, "", f"cannot be read: {exc.strerror}")]) from None
    src = StudySource(path, None, sha256=hashlib.sha256(raw).hexdigest())
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise StudyError(
            [Problem(str(path), None, "", f"is not UTF-8 text ({exc.reason} at byte {exc.start})")]
        ) from None
    loader = yaml.SafeLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise StudyError([Problem(str(path), None, "", "the file is empty")])
        src.data = _convert(node, loader, (), src)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        what = exc.problem or str(exc)
        if isinstance(exc, yaml.constructor.ConstructorError) and "tag" in what:
            what = f"{what} (YAML tags that construct objects are not allowed)"
        raise StudyError([Problem(str(path), line, "", f"YAML error: {what}")]) from None
    except yaml.YAMLError as exc:
        raise StudyError([Problem(str(path), None, "", f"YAML error: {exc}")]) from None
    finally:
        loader.dispose()
    if not isinstance(src.data, dict):
        raise StudyError([Problem(str(path), 1, "", "a study file is a mapping of keys (title, chapters, ...)")])
    return src


def load_study(path: str | Path) -> LoadedStudy:
    """Read, validate and expand a study file; raise :class:`StudyError` listing every problem."""
    src = read_source(Path(path))
    try:
        study = Study.model_validate(src.data, context={"base_dir": src.path.parent})
    except ValidationError as exc:
        raise StudyError(validation_problems(exc, src)) from None
    runs = expand_runs(study, src)
    return LoadedStudy(src, study, runs)
