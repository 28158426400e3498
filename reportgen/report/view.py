"""The report's content, computed in Python and handed to the templates to present.

Numbering (chapters, sections, figures, tables, equations), cross-reference targets,
settings tables, result tables and theory sections are all decided here; the Jinja2
templates only lay them out.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from reportgen.analyses import ANALYSES, RunResult, check_table
from reportgen.present import ReportTable, fmt
from reportgen.present.numbers import latex_number
from reportgen.report.figures import FigurePlan
from reportgen.report.markup import MarkdownRenderer
from reportgen.report.numbering import Numbering, number_report, topic_path
from reportgen.study import AnyCase, LoadedStudy
from reportgen.study.document import THEORY_TITLES, Chapter

SKIP_SETTINGS = {"id", "title", "description", "caption", "plots", "layout", "xlim", "labels"}


@dataclass
class FigureEntry:
    """A figure as the templates show it."""

    number: str
    anchor: str
    caption: str
    src: str


@dataclass
class TheorySection:
    """A theory section (from ``templates/theory/<topic>.md``)."""

    number: str
    anchor: str
    title: str
    html: str
    markdown: str


@dataclass
class CaseSection:
    """One case: its settings, listing, figures and tables."""

    number: str
    anchor: str
    title: str
    description_html: str
    description_md: str
    settings: list[tuple[str, str]]
    listing: str
    method: str
    notes: list[str]
    matrices_html: str
    matrices_md: str
    figures: list[FigureEntry]
    tables: list[ReportTable]
    data_files: list[tuple[str, str]]


@dataclass
class ChapterView:
    """A numbered chapter."""

    number: int
    anchor: str
    title: str
    intro_html: str
    intro_md: str
    theory: list[TheorySection]
    sections: list[CaseSection]
    closing_html: str
    closing_md: str
    theory_number: str = ""
    """Number of the chapter's Theory section (after its cases), whose subsections are ``theory``."""
    theory_anchor: str = ""


@dataclass
class AppendixView:
    """A lettered appendix."""

    letter: str
    anchor: str
    title: str
    html: str
    markdown: str


@dataclass
class ReportView:
    """Everything the report templates present."""

    title: str
    subtitle: str | None
    authors: list[str]
    institution: str | None
    date: str | None
    abstract_html: str
    abstract_md: str
    chapters: list[ChapterView]
    figures: list[FigureEntry]
    tables: list[ReportTable]
    conclusions_html: str
    conclusions_md: str
    references: list[str]
    appendices: list[AppendixView]
    print_title_css: str = '""'
    """The title as a CSS string, for the running header of printed pages."""
    links_to_files: bool = True
    """Whether files beside the report (the CSV data) are links (not in print: a PDF has no folder)."""
    math_font_src: str = ""
    """Where the HTML finds its math font (a file beside it, or the font embedded); '' for none."""
    equations: dict[str, str] = field(default_factory=dict)
    """Number of each labelled display equation (``label -> 2.1``), for the ``@eq:`` citations."""


def _flatten(prefix: str, value: Any, rows: list[tuple[str, str]]) -> None:
    if isinstance(value, dict):
        for k, v in value.items():
            _flatten(f"{prefix}.{k}" if prefix else str(k), v, rows)
    elif isinstance(value, list) and value and isinstance(value[0], dict):
        for i, v in enumerate(value):
            _flatten(f"{prefix}[{i}]", v, rows)
    else:
        rows.append((prefix, fmt(value)))


def case_settings(case: AnyCase, raw: dict[str, Any]) -> list[tuple[str, str]]:
    """Key path and value of every setting given in the study for a case."""
    rows: list[tuple[str, str]] = [("analysis", case.analysis)]
    for key, value in raw.items():
        if key not in SKIP_SETTINGS and key != "analysis":
            _flatten(str(key), value, rows)
    return rows


class _ListingDumper(yaml.SafeDumper):
    """YAML for the report's listings: multi-line text as literal blocks, as a person writes it."""


def _text_representer(dumper: yaml.SafeDumper, value: str) -> yaml.Node:
    style = "|" if "\n" in value else None
    return dumper.represent_scalar("tag:yaml.org,2002:str", value, style=style)


_ListingDumper.add_representer(str, _text_representer)


def listing_yaml(data: Any) -> str:
    """A case's study data as YAML: keys in their order, short lists inline, text blocks literal."""
    return yaml.dump(
        data, Dumper=_ListingDumper, sort_keys=False, allow_unicode=True, default_flow_style=None, width=100
    )


def _matrix_latex(name: str, mat: np.ndarray) -> str:
    rows = r" \\ ".join(" & ".join(latex_number(x) for x in row) for row in mat)
    return rf"\mathbf{{{name}}} = \begin{{bmatrix}} {rows} \end{{bmatrix}}"


def css_string(text: str) -> str:
    """``text`` as a quoted CSS string, every character but letters, digits and spaces escaped."""
    return '"' + "".join(c if (c.isalnum() and c.isascii()) or c == " " else f"\\{ord(c):06x}" for c in text) + '"'


def _matrices(results: list[RunResult]) -> tuple[str, str]:
    """M, K (and C) of a small many-DoF system as MathML and as Markdown math."""
    system = getattr(results[0].detail, "system", None)
    if system is None or not 1 < system.n <= 8:
        return "", ""
    parts = [_matrix_latex("M", system.M), _matrix_latex("K", system.K)]
    if np.any(system.C):
        parts.append(_matrix_latex("C", system.C))
    return "".join(MarkdownRenderer.latex_html(p) for p in parts), "\n".join(f"$$\n{p}\n$$\n" for p in parts)


@dataclass(frozen=True)
class _Context:
    loaded: LoadedStudy
    grouped: dict[str, list[RunResult]]
    numbering: Numbering
    figure_src: dict[str, str]
    markup: MarkdownRenderer


def _tables(ctx: _Context, case: AnyCase, results: list[RunResult]) -> list[ReportTable]:
    tables = ANALYSES[case.analysis].tables(case, results, ctx.loaded.study.units) + check_table(case, results)
    for k, table in enumerate(tables, start=1):
        table.number, table.anchor = ctx.numbering.tables[(case.id, k)]
    return tables


def _case_section(ctx: _Context, ci: int, si: int, case: AnyCase, raw: dict[str, Any]) -> CaseSection:
    results = ctx.grouped[case.id]
    matrices_html, matrices_md = _matrices(results)
    csv = "csv" in ctx.loaded.study.output.data
    return CaseSection(
        number=f"{ci}.{si}",
        anchor=case.id,
        title=case.title,
        description_html=ctx.markup.to_html(case.description),
        description_md=ctx.markup.to_markdown(case.description),
        settings=case_settings(case, raw),
        listing=listing_yaml(raw),
        method=results[0].method,
        notes=list(dict.fromkeys(note for r in results for note in r.notes)),
        matrices_html=matrices_html,
        matrices_md=matrices_md,
        figures=[
            FigureEntry(p.number, p.anchor, p.caption, ctx.figure_src[p.file])
            for p in ctx.numbering.plans_by_case.get(case.id, [])
        ],
        tables=_tables(ctx, case, results),
        data_files=[(r.run_id, f"data/{r.run_id}.csv") for r in results] if csv else [],
    )


def _theory_section(ctx: _Context, theory_dirs: list[Path], number: str, topic: str) -> TheorySection:
    text = topic_path(theory_dirs, topic).read_text(encoding="utf-8")
    anchor = "theory-" + topic.replace("_", "-")
    return TheorySection(number, anchor, THEORY_TITLES[topic], ctx.markup.to_html(text), ctx.markup.to_markdown(text))


def _chapter_view(ctx: _Context, ci: int, chapter: Chapter, theory_dir: list[Path]) -> ChapterView:
    markup = ctx.markup
    markup.chapter = str(ci)
    intro_html, intro_md = markup.to_html(chapter.intro), markup.to_markdown(chapter.intro)
    raw_cases = ctx.loaded.source.data["chapters"][ci - 1].get("cases", [])
    sections = [_case_section(ctx, ci, 1 + j, case, raw_cases[j]) for j, case in enumerate(chapter.cases)]
    theory_number = f"{ci}.{len(sections) + 1}"
    topics = ctx.numbering.theory_by_chapter[ci - 1]
    theory = [_theory_section(ctx, theory_dir, f"{theory_number}.{k}", t) for k, t in enumerate(topics, start=1)]
    closing_html, closing_md = markup.to_html(chapter.closing), markup.to_markdown(chapter.closing)
    return ChapterView(
        ci, f"chapter-{ci}", chapter.title, intro_html, intro_md, theory, sections, closing_html, closing_md,
        theory_number, f"chapter-{ci}-theory",
    )  # fmt: skip


def _appendices(ctx: _Context) -> list[AppendixView]:
    out = []
    for k, app in enumerate(ctx.loaded.study.appendices):
        letter = chr(ord("A") + k)
        ctx.markup.chapter = letter
        html = ctx.markup.to_html(app.body)
        out.append(
            AppendixView(letter, f"appendix-{letter.lower()}", app.title, html, ctx.markup.to_markdown(app.body))
        )
    ctx.markup.chapter = ""
    return out


def build_view(
    loaded: LoadedStudy,
    grouped: dict[str, list[RunResult]],
    plans: list[FigurePlan],
    figure_src: dict[str, str],
    theory_dir: list[Path],
) -> ReportView:
    """Number everything, resolve cross-references and render all Markdown."""
    study = loaded.study
    numbering = number_report(loaded, plans, theory_dir)
    ctx = _Context(loaded, grouped, numbering, figure_src, MarkdownRenderer(numbering.targets))
    chapters = [_chapter_view(ctx, ci, ch, theory_dir) for ci, ch in enumerate(study.chapters, start=1)]
    ctx.markup.chapter = ""
    appendices = _appendices(ctx)
    markup = ctx.markup
    return ReportView(
        title=study.title,
        subtitle=study.subtitle,
        authors=list(study.authors),
        institution=study.institution,
        date=study.date,
        abstract_html=markup.to_html(study.abstract),
        abstract_md=markup.to_markdown(study.abstract),
        chapters=chapters,
        figures=[f for ch in chapters for s in ch.sections for f in s.figures],
        tables=[t for ch in chapters for s in ch.sections for t in s.tables],
        conclusions_html=markup.to_html(study.conclusions),
        conclusions_md=markup.to_markdown(study.conclusions),
        references=list(study.references),
        appendices=appendices,
        print_title_css=css_string(study.title),
        equations=dict(markup.equations),
    )
