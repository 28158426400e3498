"""``reportgen build`` and ``reportgen validate``: load -> run -> draw -> render -> write."""

from __future__ import annotations

import base64
import dataclasses
import tempfile
from collections.abc import Callable
from concurrent.futures import Executor, ThreadPoolExecutor
from contextlib import nullcontext
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from reportgen import __version__
from reportgen.analyses import ANALYSES, RunResult
from reportgen.cache import Cache, NoCache
from reportgen.engine import Engine, open_engine
from reportgen.errors import Problem, StudyError
from reportgen.incremental import BuildCache, case_files
from reportgen.inputs import DataFiles
from reportgen.limits import DEFAULT, Limits
from reportgen.output import check_replaceable, json_bytes, library_versions, results_document, summary_rows
from reportgen.output.outdir import OutputFolder
from reportgen.output.pdf import print_pdf
from reportgen.output.results import code_digest
from reportgen.output.runs import RunFiles, run_files
from reportgen.output.xlsx import WorkbookWriter
from reportgen.report.figures import FigurePlan, plan_figures, render_figure
from reportgen.report.markup import MarkupError
from reportgen.report.numbering import markup_problems, number_report
from reportgen.report.templates import (
    MATH_FONT,
    math_font_files,
    render_html,
    render_markdown,
    template_dirs,
    theory_dir,
)
from reportgen.report.view import build_view
from reportgen.runner import Failure, compute_all, group_by_case, prepare_all, solve_run
from reportgen.study import LoadedStudy, Run, load_study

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
    computed_runs, drawn_figures : int
        Runs solved and figures drawn by this build (the others came from the cache).
    """

    out: Path
    runs: int
    figures: int
    failed_checks: tuple[str, ...] = ()
    computed_runs: int = 0
    drawn_figures: int = 0


def data_files(loaded: LoadedStudy) -> set[Path]:
    """Every data file the study's runs name (already resolved against the study's folder)."""
    return {p for run in loaded.runs for p in case_files(run.case.model_dump())}


def _draw_all(
    loaded: LoadedStudy,
    grouped: dict[str, list[RunResult]],
    executor: Executor,
    keys: BuildCache,
    progress: Progress | None,
) -> tuple[list[FigurePlan], dict[str, bytes]]:
    study = loaded.study
    cases = {case.id: case for ch in study.chapters for case in ch.cases}
    fmt = study.output.figures
    plans = plan_figures(loaded)
    case_json = {case_id: case.model_dump_json() for case_id, case in cases.items()}
    figure_keys = [keys.figure_key(p, case_json[p.case_id]) for p in plans]
    work: list[Any] = []
    for plan, key in zip(plans, figure_keys, strict=True):
        hit = keys.cache.get("figures", key) if key is not None else None
        work.append(hit if hit is not None else executor.submit(
            render_figure, plan, cases[plan.case_id], grouped[plan.case_id], study.units, fmt, study.output.dpi
        ))  # fmt: skip
    images: dict[str, bytes] = {}
    for k, (plan, key, item) in enumerate(zip(plans, figure_keys, work, strict=True), start=1):
        if isinstance(item, bytes):
            images[plan.file] = item
        else:
            images[plan.file] = item.result()
            keys.drawn_figures += 1
            if key is not None:
                keys.cache.put("figures", key, images[plan.file])
        if progress:
            progress("figures drawn", k, len(plans))
    return plans, images


PRINTED = "print.html"
"""The page printed to report.pdf (index.html with the files beside it shown as names, not links)."""


def _pdf(loaded: LoadedStudy, pages: dict[str, bytes], images: dict[str, bytes]) -> bytes:
    """report.pdf, printed from a scratch copy of the page and its figures."""
    with tempfile.TemporaryDirectory(prefix="reportgen-print-") as tmp:
        scratch = Path(tmp)
        for name, data in images.items():
            (scratch / name).parent.mkdir(parents=True, exist_ok=True)
            (scratch / name).write_bytes(data)
        page = _pages(loaded, {"index.html": pages[PRINTED]}, images)["index.html"]
        (scratch / "index.html").write_bytes(page)
        return print_pdf(scratch / "index.html")


def _figure_src(loaded: LoadedStudy, plans: list[FigurePlan]) -> dict[str, str]:
    """What each figure's ``src`` is in the HTML: its file, or the image itself when self-contained."""
    output = loaded.study.output
    if not output.self_contained:
        return {p.file: p.file for p in plans}
    return {p.file: f"@embed:{p.file}" for p in plans}


def _figure_files(loaded: LoadedStudy, images: dict[str, bytes]) -> dict[str, bytes]:
    """The figure files OUT holds: for the Markdown report, and for the HTML unless it embeds them."""
    output = loaded.study.output
    linked = "markdown" in output.formats or ("html" in output.formats and not output.self_contained)
    return dict(images) if linked else {}


EMBEDDED_TYPES = {".png": "image/png", ".svg": "image/svg+xml", ".woff2": "font/woff2", ".txt": "text/plain"}
"""Media types of the files a self-contained index.html embeds."""


def _pages(loaded: LoadedStudy, pages: dict[str, bytes], images: dict[str, bytes]) -> dict[str, bytes]:
    """The report pages with the figures embedded in index.html when the study asks for one file."""
    output = loaded.study.output
    if not output.self_contained or "index.html" not in pages:
        return pages
    html = pages["index.html"]
    for name, data in images.items():
        mime = EMBEDDED_TYPES[Path(name).suffix]
        html = html.replace(f"@embed:{name}".encode(), f"data:{mime};base64,".encode() + base64.b64encode(data))
    return {**pages, "index.html": html}


def _report_files(
    loaded: LoadedStudy,
    grouped: dict[str, list[RunResult]],
    plans: list[FigurePlan],
    templates: Path | None,
    pdf: bool,
) -> dict[str, bytes]:
    """index.html, the page printed to report.pdf when asked, report.md if asked; figures not included."""
    output = loaded.study.output
    dirs = template_dirs(templates)
    theory = theory_dir(dirs)
    files: dict[str, bytes] = {}
    try:
        view = build_view(loaded, grouped, plans, _figure_src(loaded, plans), theory)
        font = MATH_FONT if not output.self_contained else f"@embed:{MATH_FONT}"
        view = dataclasses.replace(view, math_font_src=font if math_font_files(dirs) else "")
        files["index.html"] = render_html(view, dirs).encode("utf-8")
        if pdf:
            printed = dataclasses.replace(view, links_to_files=False)
            files[PRINTED] = render_html(printed, dirs).encode("utf-8")
        if "markdown" in output.formats:
            if output.self_contained:
                view = build_view(loaded, grouped, plans, {p.file: p.file for p in plans}, theory)
            files["report.md"] = render_markdown(view, dirs).encode("utf-8")
    except MarkupError as exc:
        raise StudyError([Problem(str(loaded.source.path), None, "", str(exc))]) from None
    return files


MAX_RUN_SHEETS = 100
"""Runs whose data get a sheet of results.xlsx; beyond, the workbook holds the summary and the CSVs the data."""


def solve_for_report(run: Run, prepared: object, csv: bool, sheet: bool) -> tuple[RunResult, RunFiles] | Failure:
    """Solve a run and make its data files, where it runs (a worker); return its compact result and files."""
    outcome = solve_run(run, prepared)
    if isinstance(outcome, Failure):
        return outcome
    files = run_files(outcome, csv, sheet)
    return ANALYSES[run.case.analysis].compact(outcome, run.runs_in_case), files


def _compute_and_write(
    loaded: LoadedStudy,
    executor: Executor,
    window: int,
    folder: OutputFolder,
    keys: BuildCache,
    progress: Progress | None,
) -> tuple[list[RunResult], WorkbookWriter | None]:
    """Every run solved, its CSV and sheet written into OUT as it completes; the compact results."""
    data = loaded.study.output.data
    csv, sheets = "csv" in data, "xlsx" in data and len(loaded.runs) <= MAX_RUN_SHEETS
    book = WorkbookWriter.create(folder.path("results.xlsx"), ["summary"]) if "xlsx" in data else None
    counter = (lambda d, n: progress("runs computed", d, n)) if progress else None
    results = []
    # one writer thread, in run order: deflating the sheets (zlib frees the GIL) overlaps the runs
    with ThreadPoolExecutor(max_workers=1, thread_name_prefix="reportgen-writer") as writer:
        pending = []
        try:
            for run, outcome in compute_all(
                loaded,
                executor,
                keys.files,
                counter,
                solve_for_report,
                (csv, sheets),
                window,
                keys.lookup,
                keys.known,
            ):
                if not keys.from_cache(run):
                    keys.store(run, outcome)
                result, files = outcome
                if files.csv is not None:
                    pending.append(writer.submit(folder.write, f"data/{run.id}.csv", files.csv))
                if book is not None and files.sheet is not None:
                    pending.append(writer.submit(book.add_sheet, run.id, files.sheet))
                results.append(result)
            for done in pending:
                done.result()
        except BaseException:
            for waiting in pending:
                waiting.cancel()
            writer.shutdown(wait=True)
            if book is not None:
                book.abandon()
            raise
    return results, book


def _finish_data(
    loaded: LoadedStudy,
    results: list[RunResult],
    plans: list[FigurePlan],
    book: WorkbookWriter | None,
    folder: OutputFolder,
) -> None:
    if book is not None:
        rows = summary_rows(results)
        if len(results) > MAX_RUN_SHEETS:
            rows.append([f"{len(results)} runs: each run's data is in data/<run-id>.csv (a sheet per run up to "
                         f"{MAX_RUN_SHEETS} runs)"])  # fmt: skip
        book.add_rows("summary", rows)
        book.close(order=["summary", *book.titles[:-1]])
        folder.record("results.xlsx")
    if "json" in loaded.study.output.data:
        folder.write("results.json", json_bytes(results_document(loaded, results, plans)))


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
    cache: Cache | None = None,
    scheduler: str | None = None,
    pdf: bool = False,
    engine: Engine | None = None,
) -> BuildOutput:
    """Build the report of a study into ``out`` (default ``build/<study stem>/``).

    With a ``cache``, runs and figures whose inputs have not changed are taken from it. With a
    ``scheduler`` (a Dask distributed address), runs and figures are computed on that cluster.
    ``engine``, an :func:`reportgen.engine.open_engine` already started, stands for ``jobs`` and
    ``scheduler`` (the command line starts the workers before it imports this module).
    """
    # the workers start first: their start-up (imports, compiled kernels) overlaps reading the study
    with nullcontext(engine) if engine is not None else open_engine(jobs, scheduler) as (executor, window):
        loaded = load_study(study_path, limits)
        out_dir = Path(out) if out is not None else Path("build") / Path(study_path).stem
        check_replaceable(out_dir, [loaded.source.path, *data_files(loaded)])
        versions = {**library_versions(), "reportgen code": code_digest()}
        keys = BuildCache(cache or NoCache(), loaded, DataFiles(limits), versions, tuple(loaded.study.output.data))
        wants_pdf = pdf or "pdf" in loaded.study.output.formats
        report_key = keys.report_key(plan_figures(loaded), template_dirs(templates), wants_pdf)
        pages = keys.cache.get("reports", report_key) if report_key is not None else None
        problems = _text_problems(loaded, templates) if pages is None else []  # cached pages were checked when made
        if problems:
            raise StudyError(problems)
        with OutputFolder(out_dir, __version__) as folder:
            results, book = _compute_and_write(loaded, executor, window, folder, keys, progress)
            grouped = group_by_case(results)
            plans, images = _draw_all(loaded, grouped, executor, keys, progress)
            if pages is None:
                pages = _report_files(loaded, grouped, plans, templates, wants_pdf)
                if report_key is not None:
                    keys.cache.put("reports", report_key, pages)
            _write_report(loaded, folder, pages, images, template_dirs(templates), wants_pdf)
            _finish_data(loaded, results, plans, book, folder)
    failed = _failed_checks(results)
    return BuildOutput(out_dir, len(results), len(plans), failed, keys.computed_runs, keys.drawn_figures)


def _write_report(
    loaded: LoadedStudy,
    folder: OutputFolder,
    pages: dict[str, bytes],
    images: dict[str, bytes],
    dirs: list[Path],
    pdf: bool,
) -> None:
    """index.html and report.md as asked, the figures and the math font beside them, report.pdf if asked."""
    output = loaded.study.output
    html = "html" in output.formats
    assets = {**images, **math_font_files(dirs)}
    written = {
        k: v for k, v in _pages(loaded, pages, assets).items() if k == "report.md" or (html and k == "index.html")
    }
    fonts = {k: v for k, v in assets.items() if k.startswith("fonts/")}
    beside = {**_figure_files(loaded, images), **(fonts if html and not output.self_contained else {})}
    for rel, content in {**written, **beside}.items():
        folder.write(rel, content)
    if pdf:
        folder.write("report.pdf", _pdf(loaded, pages, assets))


def _text_problems(loaded: LoadedStudy, templates: Path | None) -> list[Problem]:
    theory = theory_dir(template_dirs(templates))
    return markup_problems(loaded, number_report(loaded, plan_figures(loaded), theory), theory)


def validate(study_path: str | Path, limits: Limits = DEFAULT, templates: Path | None = None) -> LoadedStudy:
    """Every check ``build`` makes short of solving: the study, every run's preparation, every text.

    Raises :class:`StudyError` listing all problems found.
    """
    loaded = load_study(study_path, limits)
    problems = prepare_all(loaded, DataFiles(limits))[1] + _text_problems(loaded, templates)
    if problems:
        raise StudyError(problems)
    return loaded
