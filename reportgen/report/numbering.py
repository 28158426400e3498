"""Numbers of the report's sections, figures and tables, decided from the study before any solving.

Because numbering needs no results, ``reportgen validate`` renders every Markdown text of a
study against the same cross-reference targets as ``reportgen build`` does, and so finds a
broken ``@fig:`` reference or bad LaTeX without computing.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from reportgen.analyses import ANALYSES
from reportgen.errors import Problem
from reportgen.report.figures import FigurePlan
from reportgen.report.markup import MarkdownRenderer, MarkupError, Target, cited_equations
from reportgen.study import LoadedStudy
from reportgen.study.document import Chapter
from reportgen.study.source import PathKey


@dataclass
class Numbering:
    """Numbers and cross-reference targets of a report.

    Attributes
    ----------
    targets : dict of (kind, case id, n) -> Target
        What ``@fig:``, ``@sec:`` and ``@tab:`` references resolve to.
    plans_by_case : dict of str -> list of FigurePlan
    tables : dict of (case id, n) -> (number, anchor)
        The n-th table (from 1) of each case.
    theory_by_chapter : list of list of str
        Theory topics each chapter presents (in its Theory section, after its cases).
    """

    targets: dict[tuple[str, str, int], Target] = field(default_factory=dict)
    plans_by_case: dict[str, list[FigurePlan]] = field(default_factory=dict)
    tables: dict[tuple[str, int], tuple[str, str]] = field(default_factory=dict)
    theory_by_chapter: list[list[str]] = field(default_factory=list)


def topic_path(theory_dirs: list[Path], topic: str) -> Path:
    """The text of a theory topic: the first of ``theory_dirs`` (a ``--templates`` folder first) that has it."""
    for folder in theory_dirs:
        if (folder / f"{topic}.md").is_file():
            return folder / f"{topic}.md"
    return theory_dirs[-1] / f"{topic}.md"


def chapter_topics(chapter: Chapter, setting: object, seen: set[str], theory_dirs: list[Path] | None) -> list[str]:
    """Theory topics a chapter presents: by ``setting`` (``auto``: what its cases need, each topic once in
    the report, where first needed; ``off``; or the listed topics), without topics whose text is empty."""
    if setting == "off":
        return []
    if isinstance(setting, list):
        topics = list(dict.fromkeys(setting))
    else:
        topics = []
        for case in chapter.cases:
            for topic in ANALYSES[case.analysis].theory_topics(case):
                if topic not in seen:
                    seen.add(topic)
                    topics.append(topic)
    if theory_dirs is None:
        return topics
    return [t for t in topics if topic_path(theory_dirs, t).read_text(encoding="utf-8").strip()]


def number_report(loaded: LoadedStudy, plans: list[FigurePlan], theory_dirs: list[Path] | None = None) -> Numbering:
    """Number sections, figures and tables chapter by chapter: the cases first, then the Theory section."""
    out = Numbering()
    for plan in plans:
        same_case = out.plans_by_case.setdefault(plan.case_id, [])
        same_case.append(plan)
        out.targets[("fig", plan.case_id, len(same_case))] = Target(f"Figure {plan.number}", plan.anchor)
    seen: set[str] = set()
    for ci, chapter in enumerate(loaded.study.chapters, start=1):
        setting = chapter.theory if chapter.theory is not None else loaded.study.theory
        out.theory_by_chapter.append(chapter_topics(chapter, setting, seen, theory_dirs))
        table_no = 0
        for si, case in enumerate(chapter.cases, start=1):
            out.targets[("sec", case.id, 1)] = Target(f"Section {ci}.{si}", case.id)
            count = ANALYSES[case.analysis].table_count + (1 if case.checks else 0)
            for k in range(1, count + 1):
                table_no += 1
                number, anchor = f"{ci}.{table_no}", f"tab-{ci}-{table_no}"
                out.tables[(case.id, k)] = (number, anchor)
                out.targets[("tab", case.id, k)] = Target(f"Table {number}", anchor)
    return out


def study_texts(loaded: LoadedStudy) -> Iterator[tuple[PathKey, str | None]]:
    """Every Markdown text of a study with its key path, in report order."""
    study = loaded.study
    yield ("abstract",), study.abstract
    for i, chapter in enumerate(study.chapters):
        yield ("chapters", i, "intro"), chapter.intro
        for j, case in enumerate(chapter.cases):
            yield ("chapters", i, "cases", j, "description"), case.description
        yield ("chapters", i, "closing"), chapter.closing
    for k, appendix in enumerate(study.appendices):
        yield ("appendices", k, "body"), appendix.body
    yield ("conclusions",), study.conclusions


def markup_problems(loaded: LoadedStudy, numbering: Numbering, theory_dirs: list[Path]) -> list[Problem]:
    """Every text that does not render (bad LaTeX, a reference to nothing), located at its key or file."""
    renderer = MarkdownRenderer(numbering.targets)
    problems = []
    for where, text in study_texts(loaded):
        try:
            renderer.to_html(text)
        except MarkupError as exc:
            problems.append(loaded.source.problem(where, str(exc)))
    topics = {}
    for topic in sorted({t for topics in numbering.theory_by_chapter for t in topics}):
        path = topic_path(theory_dirs, topic)
        topics[path] = path.read_text(encoding="utf-8")
        try:
            renderer.to_html(topics[path])
        except MarkupError as exc:
            problems.append(Problem(str(path), None, "", str(exc)))
    # equations may be cited before they are numbered: the labels are checked once all are known
    for where, text in study_texts(loaded):
        for label in cited_equations(text):
            if label not in renderer.equations:
                problems.append(loaded.source.problem(where, f"cross-reference @eq:{label} names no labelled equation"))
    for path, text in topics.items():
        for label in cited_equations(text):
            if label not in renderer.equations:
                problems.append(Problem(str(path), None, "", f"cross-reference @eq:{label} names no labelled equation"))
    return problems
