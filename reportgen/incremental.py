"""What a build takes from the cache: the keys of its runs and figures, and the lookups.

A run's key covers its resolved case (after the sweep), the study's default time grid, its id,
label and place in the sweep, the checks of its case, the content hash of every data file it
names, the outputs asked for, and the versions of reportgen, Python and the numerical and drawing
libraries. A figure's key covers its plan (kind, number, caption, runs), the case, the keys of the
runs it draws, the units, format and resolution; every key covers reportgen's own source code too, so a
changed drawing or solver never serves an old entry. Anything else changing changes nothing cached.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from reportgen.cache import Cache, digest
from reportgen.inputs import DataFileError, DataFiles
from reportgen.report.figures import FigurePlan
from reportgen.study import LoadedStudy, Run


def case_files(value: object) -> list[Path]:
    """Every data file named in a (dumped) case model: its Path values."""
    if isinstance(value, Path):
        return [value]
    if isinstance(value, dict):
        return [p for v in value.values() for p in case_files(v)]
    if isinstance(value, list | tuple):
        return [p for v in value for p in case_files(v)]
    return []


@dataclass
class BuildCache:
    """The cache as one build uses it.

    Attributes
    ----------
    cache : Cache
    loaded : LoadedStudy
    files : DataFiles
        Where data-file content hashes come from (each file read once).
    versions : dict
        Versions that shape numbers and pixels.
    outputs : tuple
        The data outputs asked for (a run's cached files depend on them).
    computed_runs, drawn_figures : int
        Work this build did (not taken from the cache).
    """

    cache: Cache
    loaded: LoadedStudy
    files: DataFiles
    versions: dict[str, str]
    outputs: tuple[Any, ...]
    computed_runs: int = 0
    drawn_figures: int = 0
    _run_keys: dict[str, str | None] = field(default_factory=dict)
    _hits: set[str] = field(default_factory=set)

    def run_key(self, run: Run) -> str | None:
        """The run's key; None when a data file cannot be read (the run then reports it)."""
        if run.id not in self._run_keys:
            dumped = run.case.model_dump()
            try:
                contents = sorted((str(p), self.files.content(p)[1]) for p in case_files(dumped))
            except DataFileError:
                self._run_keys[run.id] = None
                return None
            study_time = self.loaded.study.time.model_dump_json() if self.loaded.study.time else ""
            folder = str(self.loaded.base_dir.resolve())  # keys do not depend on where the project lies
            self._run_keys[run.id] = digest(
                "run",
                sorted(self.versions.items()),
                self.outputs,
                run.id,
                run.label,
                run.index,
                run.runs_in_case,
                repr(run.params),
                run.case.model_dump_json().replace(folder, "<study>"),
                [c.model_dump_json() for c in run.base.checks],
                study_time,
                [(name.replace(folder, "<study>"), sha) for name, sha in contents],
            )
        return self._run_keys[run.id]

    def known(self, run: Run) -> bool:
        """Whether the cache holds the run (without loading it)."""
        key = self.run_key(run)
        return key is not None and self.cache.contains("runs", key)

    def lookup(self, run: Run) -> Any | None:
        """The cached outcome of the run, or None."""
        key = self.run_key(run)
        outcome = None if key is None else self.cache.get("runs", key)
        if outcome is not None:
            self._hits.add(run.id)
        return outcome

    def from_cache(self, run: Run) -> bool:
        """Whether the run's outcome came from the cache."""
        return run.id in self._hits

    def store(self, run: Run, outcome: Any) -> None:
        """Remember a computed outcome."""
        self.computed_runs += 1
        key = self.run_key(run)
        if key is not None:
            self.cache.put("runs", key, outcome)

    def figure_key(self, plan: FigurePlan, case_json: str) -> str | None:
        """The figure's key; None when a run it draws has none."""
        runs = [self._run_keys.get(r) for r in plan.run_ids]
        if any(k is None for k in runs):
            return None
        study = self.loaded.study
        return digest(
            "figure",
            sorted(self.versions.items()),
            repr(plan),
            case_json.replace(str(self.loaded.base_dir.resolve()), "<study>"),
            runs,
            study.units.model_dump_json(),
            study.output.figures,
            study.output.dpi,
        )

    def report_key(self, plans: list[FigurePlan], template_dirs: list[Path], printed: bool) -> str | None:
        """The key of the rendered pages: the study file, every run and figure key, the templates, and
        whether a page for print is among them."""
        runs = [self.run_key(run) for run in self.loaded.runs]
        cases = {case.id: case for ch in self.loaded.study.chapters for case in ch.cases}
        figures = [self.figure_key(p, cases[p.case_id].model_dump_json()) for p in plans]
        if any(k is None for k in runs + figures):
            return None
        templates = sorted(
            (str(path.relative_to(folder)), hashlib.sha256(path.read_bytes()).hexdigest())
            for folder in template_dirs
            for path in folder.rglob("*")
            if path.is_file()
        )
        source = self.loaded.source
        versions = sorted(self.versions.items())
        return digest("report", versions, source.sha256, source.path.name, runs, figures, templates, printed)
