"""The layout of results.json and of the summary sheet of results.xlsx."""

from __future__ import annotations

import hashlib
import platform
from dataclasses import asdict
from importlib import metadata
from pathlib import Path
from typing import Any

from reportgen import __version__
from reportgen.analyses import RunResult
from reportgen.report.figures import FigurePlan
from reportgen.study import LoadedStudy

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
"""The libraries whose versions shape the numbers and pixels of a report."""


def code_digest() -> str:
    """SHA-256 of reportgen's own source files: a cache entry made by other code is never reused."""
    package = Path(__file__).resolve().parents[1]
    digest = hashlib.sha256()
    for path in sorted(package.rglob("*.py")):
        digest.update(path.relative_to(package).as_posix().encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()


def library_versions() -> dict[str, str]:
    """Versions of Python and of the libraries that shape the output."""
    versions = {"reportgen": __version__, "python": platform.python_version()}
    for name in LIBRARIES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


def _run_entry(r: RunResult, figures: list[str]) -> dict[str, Any]:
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
    if r.system_data:
        entry["system"] = r.system_data
    if r.modal is not None:
        entry["modal"] = asdict(r.modal)
    entry["figures"] = figures
    entry["method"] = r.method
    if r.notes:
        entry["notes"] = list(r.notes)
    if r.sources:
        entry["sources"] = [s.to_json() for s in r.sources]
    if r.checks:
        entry["checks"] = [asdict(c) for c in r.checks]
    return entry


def results_document(loaded: LoadedStudy, results: list[RunResult], plans: list[FigurePlan]) -> dict[str, Any]:
    """results.json: title, study digest, library versions and one entry per run."""
    figures_of: dict[str, list[str]] = {}
    for plan in plans:
        for run_id in plan.run_ids:
            figures_of.setdefault(run_id, []).append(plan.file)
    return {
        "title": loaded.study.title,
        "study": {"file": loaded.source.path.name, "sha256": loaded.source.sha256},
        "versions": library_versions(),
        "runs": [_run_entry(r, figures_of.get(r.run_id, [])) for r in results],
    }


def summary_rows(results: list[RunResult]) -> list[list[Any]]:
    """The summary sheet of results.xlsx: one row per run and peak quantity."""
    rows: list[list[Any]] = [["run", "case", "chapter", "analysis", "params", "quantity", "peak", "at"]]
    for r in results:
        params = ", ".join(f"{k} = {v}" for k, v in r.params.items())
        if not r.peaks:
            rows.append([r.run_id, r.case_id, r.chapter, r.analysis, params, None, None, None])
        for key, peak in r.peaks.items():
            rows.append([r.run_id, r.case_id, r.chapter, r.analysis, params, key, peak.value, peak.at])
    return rows
