"""``reportgen build`` and ``reportgen validate``: load -> run -> draw -> render -> write."""

from __future__ import annotations

import base64
import multiprocessing
from collections.abc import Callable
from concurrent.futures import Executor, ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from reportgen import __version__
from reportgen.analyses import RunResult
from reportgen.errors import Problem, StudyError
from reportgen.limits import DEFAULT, Limits
from reportgen.output import (
    check_replaceable,
    csv_bytes,
    json_bytes,
    results_document,
    summary_rows,
    write_atomically,
    xlsx_bytes,
)
from reportgen.report.figures import FigurePlan, plan_figures, render_figure
from reportgen.report.markup import MarkupError
from reportgen.report.numbering import markup_problems, number_report
from reportgen.report.templates import render_html, render_markdown, template_dirs, theory_dir
from reportgen.report.view import build_view
from reportgen.runner import SerialExecutor, compute_all, group_by_case, preparation_problems
from reportgen.study import LoadedStudy, load_study

Progress = Callable[[str, int, int], None]


@dataclass(frozen=True)
class BuildOutput:
    """What a build wrote.

    Attributes
    ----------
    out : Path
        The output folder.
    runs : int
    figures : int
    failed_checks : tuple of str
        One line per check that did not pass.
    """

    out: Path
    runs: int
    figures: int
    failed_checks: tuple[str, ...] = ()


def data_files(loaded: LoadedStudy) -> set[Path]:
    """Every data file the study's runs name (already resolved against the study's folder)."""

    def walk(value: object) -> list[Path]:
        if isinstance(value, Path):
            return [value]
        if isinstance(value, dict):
            return [p for v in value.values() for p in walk(v)]
        if isinstance(value, list | tuple):
            return [p for v in value for p in walk(v)]
        return []

    return {p for run in loaded.runs for p in walk(run.case.model_dump())}


def _executor(jobs: int) -> Executor:
    # forkserver: workers start from a clean process, not from a fork of one that already runs threads
    # (BLAS, numba), which fork does not carry safely
    if jobs == 1:
        return SerialExecutor()
    return ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("forkserver"))


def _draw_all(
    loaded: LoadedStudy, grouped: dict[str, list[RunResult]], executor: Executor, progress: Progress | None
) -> tuple[list[FigurePlan], dict[str, bytes]]:
    study = loaded.study
    cases = {case.id: case for ch in study.chapters for case in ch.cases}
    fmt = study.output.figures
    plans = plan_figures(loaded)
    futures = [
        executor.submit(render_figure, p, cases[p.case_id], grouped[p.case_id], study.units, fmt, study.output.dpi)
        for p in plans
    ]
    images: dict[str, bytes] = {}
    for k, (plan, future) in enumerate(zip(plans, futures, strict=True), start=1):
        images[plan.file] = future.result()
        if progress:
            progress("figures drawn", k, len(plans))
    return plans, images


def _report_files(
    loaded: LoadedStudy,
    grouped: dict[str, list[RunResult]],
    plans: list[FigurePlan],
    images: dict[str, bytes],
    templates: Path | None,
) -> dict[str, bytes]:
    """index.html, report.md and the figures they show, as the study's output formats ask."""
    output = loaded.study.output
    dirs = template_dirs(templates)
    theory = theory_dir(dirs)
    files: dict[str, bytes] = {}
    try:
        linked = build_view(loaded, grouped, plans, {f: f for f in images}, theory)
        if "html" in output.formats:
            view = linked
            if output.self_contained:
                mime = "image/svg+xml" if output.figures == "svg" else "image/png"
                src = {f: f"data:{mime};base64," + base64.b64encode(b).decode("ascii") for f, b in images.items()}
                view = build_view(loaded, grouped, plans, src, theory)
            else:
                files.update(images)
            files["index.html"] = render_html(view, dirs).encode("utf-8")
        if "markdown" in output.formats:
            files["report.md"] = render_markdown(linked, dirs).encode("utf-8")
            files.update(images)
    except MarkupError as exc:
        raise StudyError([Problem(str(loaded.source.path), None, "", str(exc))]) from None
    return files


def _data_files(
    loaded: LoadedStudy, results: list[RunResult], plans: list[FigurePlan], data: list[str]
) -> dict[str, bytes]:
    files: dict[str, bytes] = {}
    if "csv" in data:
        files.update({f"data/{r.run_id}.csv": csv_bytes(r.columns) for r in results})
    if "xlsx" in data:
        files["results.xlsx"] = xlsx_bytes(summary_rows(results), [(r.run_id, r.columns) for r in results])
    if "json" in data:
        files["results.json"] = json_bytes(results_document(loaded, results, plans))
    return files


def _failed_checks(results: list[RunResult]) -> tuple[str, ...]:
    return tuple(
        f"{r.run_id}: {c.quantity} at {c.at:g} is {c.computed:.6g}, expected {c.expected:.6g} "
        f"± {c.tolerance:.2g} ({c.source})"
        for r in results
        for c in r.checks
        if not c.passed
    )


def build(
    study_path: str | Path,
    out: str | Path | None = None,
    *,
    jobs: int = 1,
    templates: Path | None = None,
    progress: Progress | None = None,
    limits: Limits = DEFAULT,
) -> BuildOutput:
    """Build the report of a study into ``out`` (default ``build/<study stem>/``)."""
    loaded = load_study(study_path, limits)
    out_dir = Path(out) if out is not None else Path("build") / Path(study_path).stem
    check_replaceable(out_dir, [loaded.source.path, *data_files(loaded)])
    problems = _text_problems(loaded, templates)
    if problems:
        raise StudyError(problems)
    with _executor(jobs) as executor:
        counter = (lambda d, n: progress("runs computed", d, n)) if progress else None
        results = compute_all(loaded, executor, limits, counter)
        grouped = group_by_case(results)
        plans, images = _draw_all(loaded, grouped, executor, progress)
    files = _report_files(loaded, grouped, plans, images, templates)
    files.update(_data_files(loaded, results, plans, loaded.study.output.data))
    write_atomically(out_dir, files, __version__)
    return BuildOutput(out_dir, len(results), len(plans), _failed_checks(results))


def _text_problems(loaded: LoadedStudy, templates: Path | None) -> list[Problem]:
    return markup_problems(loaded, number_report(loaded, plan_figures(loaded)), theory_dir(template_dirs(templates)))


def validate(study_path: str | Path, limits: Limits = DEFAULT, templates: Path | None = None) -> LoadedStudy:
    """Every check ``build`` makes short of solving: the study, every run's preparation, every text.

    Raises :class:`StudyError` listing all problems found.
    """
    loaded = load_study(study_path, limits)
    problems = preparation_problems(loaded, limits) + _text_problems(loaded, templates)
    if problems:
        raise StudyError(problems)
    return loaded
