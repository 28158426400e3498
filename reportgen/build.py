"""``reportgen build`` in two phases: compute and draw everything in memory, then write once."""

from __future__ import annotations

import base64
import multiprocessing
import platform
from collections.abc import Callable
from concurrent.futures import Executor, ProcessPoolExecutor
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import Any

from reportgen import __version__
from reportgen.errors import Problem, StudyError
from reportgen.figures import FigurePlan, plan_figures, render_figure
from reportgen.io import csv_bytes, json_bytes, xlsx_bytes
from reportgen.io.outdir import check_replaceable, write_atomically
from reportgen.markup import MarkupError
from reportgen.render import render_html, render_markdown, template_dirs, theory_dir
from reportgen.report import build_view
from reportgen.results import RunResult
from reportgen.runner import SerialExecutor, compute_all, group_by_case
from reportgen.study import LoadedStudy, load_study

Progress = Callable[[str, int, int], None]
LIBRARIES = (
    "numpy",
    "scipy",
    "matplotlib",
    "jinja2",
    "pydantic",
    "pyyaml",
    "openpyxl",
    "latex2mathml",
    "markdown-it-py",
)


@dataclass(frozen=True)
class BuildOutput:
    """What a build wrote.

    Attributes
    ----------
    out : Path
        The output folder.
    files : tuple of str
        Relative paths written.
    runs : int
    figures : int
    failed_checks : tuple of str
        One line per check that did not pass.
    """

    out: Path
    files: tuple[str, ...]
    runs: int
    figures: int
    failed_checks: tuple[str, ...] = ()


def library_versions() -> dict[str, str]:
    """Versions of Python and of the libraries that shape the output."""
    versions = {"reportgen": __version__, "python": platform.python_version()}
    for name in LIBRARIES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


def _results_document(loaded: LoadedStudy, results: list[RunResult], plans: list[FigurePlan]) -> dict[str, Any]:
    figures_of: dict[str, list[str]] = {}
    for plan in plans:
        for run_id in plan.run_ids:
            figures_of.setdefault(run_id, []).append(plan.file)
    runs = []
    for r in results:
        entry: dict[str, Any] = {
            "id": r.run_id,
            "case": r.case_id,
            "chapter": r.chapter,
            "analysis": r.analysis,
            "params": r.params,
            "csv": f"data/{r.run_id}.csv",
            "peaks": {k: p.value for k, p in r.peaks.items()},
            "peak_times": {k: p.at for k, p in r.peaks.items()},
        }
        if r.modal is not None:
            entry["modal"] = r.modal
        entry["figures"] = figures_of.get(r.run_id, [])
        entry["method"] = r.method
        if r.sources:
            entry["sources"] = r.sources
        if r.checks:
            entry["checks"] = [vars(c) for c in r.checks]
        runs.append(entry)
    return {
        "title": loaded.study.title,
        "study": {"file": loaded.source.path.name, "sha256": loaded.source.sha256},
        "versions": library_versions(),
        "runs": runs,
    }


def _summary_rows(results: list[RunResult]) -> list[list[Any]]:
    rows: list[list[Any]] = [["run", "case", "chapter", "analysis", "params", "quantity", "peak", "at"]]
    for r in results:
        params = ", ".join(f"{k} = {v}" for k, v in r.params.items())
        if not r.peaks:
            rows.append([r.run_id, r.case_id, r.chapter, r.analysis, params, None, None, None])
        for key, peak in r.peaks.items():
            rows.append([r.run_id, r.case_id, r.chapter, r.analysis, params, key, peak.value, peak.at])
    return rows


def _file_names(value: Any) -> list[str]:
    if isinstance(value, dict):
        found = [v for k, v in value.items() if k in ("file", "record") and isinstance(v, str)]
        return found + [name for v in value.values() for name in _file_names(v)]
    if isinstance(value, list):
        return [name for v in value for name in _file_names(v)]
    return []


def data_files(loaded: LoadedStudy) -> set[Path]:
    """Every data file the study's runs name, resolved against the study's folder."""
    names = {name for run in loaded.runs for name in _file_names(run.case.model_dump())}
    return {loaded.base_dir / name for name in names}


def build(
    study_path: str | Path,
    out: str | Path | None = None,
    *,
    jobs: int = 1,
    templates: Path | None = None,
    progress: Progress | None = None,
) -> BuildOutput:
    """Build the report of a study into ``out`` (default ``build/<study stem>/``)."""
    loaded = load_study(study_path)
    study = loaded.study
    out_dir = Path(out) if out is not None else Path("build") / Path(study_path).stem
    check_replaceable(out_dir, [loaded.source.path, *data_files(loaded)])
    # forkserver: workers start from a clean process, not from a fork of one that already runs threads
    # (BLAS, numba), which fork does not carry safely
    executor: Executor = (
        ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("forkserver"))
        if jobs > 1
        else SerialExecutor()
    )
    with executor:
        results = compute_all(loaded, executor, (lambda d, n: progress("runs computed", d, n)) if progress else None)
        grouped = group_by_case(results)
        cases = {case.id: case for ch in study.chapters for case in ch.cases}
        chapters = [(ci, [(case, grouped[case.id]) for case in ch.cases]) for ci, ch in enumerate(study.chapters, 1)]
        fmt = study.output.figures
        plans = plan_figures(chapters, fmt)
        futures = [
            executor.submit(
                render_figure, plan, cases[plan.case_id], grouped[plan.case_id], study.units, fmt, study.output.dpi
            )
            for plan in plans
        ]
        images: dict[str, bytes] = {}
        for k, (plan, future) in enumerate(zip(plans, futures, strict=True), start=1):
            images[plan.file] = future.result()
            if progress:
                progress("figures drawn", k, len(plans))
    dirs = template_dirs(templates)
    if study.output.self_contained:
        mime = "image/svg+xml" if fmt == "svg" else "image/png"
        figure_src = {f: f"data:{mime};base64," + base64.b64encode(b).decode("ascii") for f, b in images.items()}
    else:
        figure_src = {f: f for f in images}
    try:
        view = build_view(loaded, grouped, plans, figure_src, theory_dir(dirs))
    except MarkupError as exc:
        raise StudyError([Problem(str(loaded.source.path), None, "", str(exc))]) from None
    files: dict[str, bytes] = {}
    formats = study.output.formats
    if "html" in formats:
        files["index.html"] = render_html(view, dirs).encode("utf-8")
        if not study.output.self_contained:
            files.update(images)
    if "markdown" in formats:
        md_view = (
            view
            if not study.output.self_contained
            else build_view(loaded, grouped, plans, {f: f for f in images}, theory_dir(dirs))
        )
        files["report.md"] = render_markdown(md_view, dirs).encode("utf-8")
        files.update(images)
    data = study.output.data
    if "csv" in data:
        for r in results:
            files[f"data/{r.run_id}.csv"] = csv_bytes(r.columns)
    if "xlsx" in data:
        files["results.xlsx"] = xlsx_bytes(_summary_rows(results), [(r.run_id, r.columns) for r in results])
    if "json" in data:
        files["results.json"] = json_bytes(_results_document(loaded, results, plans))
    write_atomically(out_dir, files, __version__)
    failed = tuple(
        f"{r.run_id}: {c.quantity} at {c.at:g} is {c.computed:.6g}, expected {c.expected:.6g} "
        f"± {c.tolerance:.2g} ({c.source})"
        for r in results
        for c in r.checks
        if not c.passed
    )
    return BuildOutput(out_dir, tuple(sorted(files)), len(results), len(plans), failed)


def validate(study_path: str | Path) -> LoadedStudy:
    """Load and check a study, and read every data file it names, without computing (``reportgen validate``)."""
    from reportgen.assembly import data_file_problems

    loaded = load_study(study_path)
    problems: list[Problem] = []
    for ci, chapter in enumerate(loaded.study.chapters):
        for j, case in enumerate(chapter.cases):
            for path, message in data_file_problems(case, loaded.base_dir):
                problems.append(loaded.source.problem(("chapters", ci, "cases", j, *path), message))
    if problems:
        raise StudyError(problems)
    return loaded
