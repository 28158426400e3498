"""The study-format reference (``docs/study-format.md``), generated from the study model.

Every key's type, default and description come from the pydantic models and their field
docstrings, so the reference cannot drift from what the loader accepts; a test compares the
file with :func:`reference_markdown` and ``make docs`` rewrites it.
"""

from __future__ import annotations

import ast
import inspect
import itertools
import types
import typing
from typing import Any, Literal

from pydantic import BaseModel
from pydantic_core import PydanticUndefined

from reportgen.limits import Limits
from reportgen.study import cases, document, loadings, systems
from reportgen.study.base import Range

SECTIONS: list[tuple[str, str, list[type[BaseModel]]]] = [
    ("The study", "The top level of a study file.", [document.Study, document.Units, document.Output]),
    ("Chapters and appendices", "", [document.Chapter, document.Appendix]),
    (
        "Cases",
        "Every case has the common keys of its kind below; `analysis` chooses the kind (default `time_history`).",
        [cases.TimeHistoryCase, cases.ModalCase, cases.FrequencyResponseCase, cases.ResponseSpectrumCase],
    ),
    ("", "", [cases.ShockSpectrumCase]),
    ("Parts of a case", "", [cases.TimeSpec, cases.Initial, cases.NewmarkParams, cases.Check, cases.Overlay]),
    ("Ranges", "", [cases.PeriodRange, Range]),
    (
        "Systems",
        "`system.type` chooses the model.",
        [systems.SdofSystem, systems.MdofSystem, systems.ChainSystem, systems.ShearBuildingSystem],
    ),
    (
        "Damping (many-DoF systems)",
        "`damping: none` is short for `{type: none}`.",
        [systems.NoDamping, systems.ModalDampingSpec, systems.RayleighDampingSpec, systems.MatrixDampingSpec],
    ),
    (
        "Loadings",
        "`loading.type` chooses the load; `t0` (default 0) delays any of them. For many DoF, "
        "`loading: {loads: {1: <loading>, 3: <loading>}}` gives one force loading per DoF (1-based).",
        [
            loadings.FreeLoading,
            loadings.HarmonicLoading,
            loadings.StepLoading,
            loadings.RampLoading,
            loadings.PulseLoading,
            loadings.TableLoading,
            loadings.ExpressionLoading,
            loadings.GroundLoading,
            loadings.PerDofLoading,
        ],
    ),
]

INTRODUCTION = """\
# Study-file format

<!-- Generated from the study model by `make docs` (reportgen/study/reference.py): do not edit. -->

A study is a YAML file (UTF-8; YAML tags that construct objects and duplicate keys are refused).
Unknown keys are errors, with a suggestion when a known key is close. Types are strict: `true` is
not a number, `"1"` is text; `1e-3` is a number. Numbers are SI unless `units` says otherwise
(units label axes and tables; no conversion unless a key says so, such as `units: g` on a ground
record). Errors name the file, the line and the key path, such as
`chapters[1].cases[0].system.zeta`. `reportgen schema` prints the same format as JSON Schema.

**Paths** of data files (tables, records, overlays) are relative to the study file's folder.
Tables are `.xlsx`, `.xlsm`, `.xls`, `.ods` (read by python-calamine, formulas through their
cached values) or `.csv` (`,`, `;` or tab separated; the report says when a file was read with
another separator or encoding). Cells hold plain decimal numbers: `1_000` or `1,5` are errors.

**Time grids** `{start, end, dt}` run from `start` to `end` inclusive: n = (end − start)/dt + 1
samples, and `end − start` must be a whole number of steps.

**Sweeps** map dotted key paths inside a case (`system.zeta`, `loading.amplitude`, `initial.u0`)
to lists of values; lists are taken together (`sweep_mode: zip`, equal lengths) or in every
combination (`sweep_mode: product`). Each value set is one run, with id `<case-id>-<k>`; run ids
must be unique across the study.

**Text** (`abstract`, `intro`, `description`, `closing`, `conclusions`, appendix bodies) is
Markdown with `$...$` and `$$...$$` LaTeX math and cross-references `@fig:case-id`,
`@fig:case-id:n`, `@sec:case-id`, `@tab:case-id`, `@tab:case-id:n`. Display equations are numbered
per chapter; one labelled `$$ ... $$ (name)` is cited as `@eq:name` ("Equation (2.1)", anywhere in the
study). Raw HTML is shown as text; links and images may point only to files beside the report or to
`#` anchors.
"""


def _type_name(annotation: Any) -> str:
    origin = typing.get_origin(annotation)
    args = typing.get_args(annotation)
    if origin is typing.Annotated:
        return _type_name(args[0])
    if origin is Literal:
        return " \\| ".join(f"`{a}`" for a in args)
    if origin in (typing.Union, types.UnionType):
        names = [_type_name(a) for a in args if a is not type(None)]
        return " or ".join(dict.fromkeys(names))
    if origin in (list, tuple):
        inner = ", ".join(_type_name(a) for a in args if a is not Ellipsis)
        return f"list of {inner}" if origin is list else f"[{inner}]"
    if origin is dict:
        return f"mapping of {_type_name(args[0])} to {_type_name(args[1])}"
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return f"[{annotation.__name__}](#{annotation.__name__.lower()})"
    name = getattr(annotation, "__name__", str(annotation))
    return {"float": "number", "int": "whole number", "str": "text", "bool": "true/false", "Path": "file"}.get(
        name, name
    )


def _default(field: Any) -> str:
    if field.is_required():
        return "required"
    value = field.default
    if value is PydanticUndefined or value is None or value == []:
        return ""
    if isinstance(value, BaseModel):
        return f"`{value.model_dump(exclude_defaults=True) or value.model_dump()}`"
    return f"`{value}`"


def _model_table(model: type[BaseModel]) -> str:
    doc = (model.__doc__ or "").strip().splitlines()[0]
    lines = [f"### {model.__name__}", "", doc, "", "| key | type | default | meaning |", "| --- | --- | --- | --- |"]
    for name, field in model.model_fields.items():
        meaning = " ".join((field.description or "").split()).replace("|", "\\|")
        lines.append(f"| `{name}` | {_type_name(field.annotation)} | {_default(field)} | {meaning} |")
    return "\n".join(lines) + "\n"


def _limits_table() -> str:
    lines = [
        "## Limits",
        "",
        "Every input is bounded before the work it would start; a study beyond a bound is refused with a",
        "message naming it. Raise a bound with `reportgen build|validate --limit NAME=VALUE` (repeatable).",
        "",
        "| name | default | bounds |",
        "| --- | --- | --- |",
    ]
    defaults = Limits()
    for name in Limits.names():
        doc = _field_docs(Limits).get(name, "")
        lines.append(f"| `{name}` | {getattr(defaults, name):,} | {doc} |")
    return "\n".join(lines) + "\n"


def _field_docs(cls: type) -> dict[str, str]:
    """Attribute docstrings of a dataclass (the string literal after each field)."""
    body = ast.parse(inspect.getsource(cls)).body[0].body  # type: ignore[attr-defined]
    return {
        node.target.id: " ".join(following.value.value.split())
        for node, following in itertools.pairwise(body)
        if isinstance(node, ast.AnnAssign)
        and isinstance(following, ast.Expr)
        and isinstance(following.value, ast.Constant)
        and isinstance(following.value.value, str)
    }


def reference_markdown() -> str:
    """The whole reference as Markdown."""
    parts = [INTRODUCTION]
    for title, text, models in SECTIONS:
        if title:
            parts.append(f"## {title}\n")
        if text:
            parts.append(text + "\n")
        parts.extend(_model_table(m) for m in models)
    parts.append(_limits_table())
    return "\n".join(parts)
