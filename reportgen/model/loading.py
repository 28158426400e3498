"""Study loading -> the samples and closed-form loads the numerical core takes; data files read here.

Every data file a run needs is read through this module, by ``reportgen build`` and by
``reportgen validate`` alike, so the two cannot disagree about a table. Problems are raised
as :class:`reportgen.errors.CaseError` with the key path inside the case.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from reportgen.dynamics import AnalyticLoad, Harmonic, Pulse, Ramp, Step
from reportgen.errors import CaseError
from reportgen.inputs import DataFileError, DataFiles, DataSource, Table, parse_expression
from reportgen.study.document import TimeGrid
from reportgen.study.loadings import (
    ExpressionLoading,
    FreeLoading,
    GroundLoading,
    HarmonicLoading,
    PerDofLoading,
    PulseLoading,
    RampLoading,
    StepLoading,
    TableLoading,
)

STANDARD_GRAVITY = 9.80665
"""Standard gravity [m/s²], for records in g."""

KeyPath = tuple[str | int, ...]


@dataclass(frozen=True)
class GroundMotion:
    """A ground-acceleration record as read, before any resampling.

    Attributes
    ----------
    accel : ndarray (N,) [length/s²]
        Scaled samples.
    dt : float [s]
        Sample interval.
    notes : list of str
        What the report says about the record.
    source : DataSource
    """

    accel: np.ndarray
    dt: float
    notes: list[str]
    source: DataSource


def _existing(path: Path, where: KeyPath) -> Path:
    if not path.exists():
        raise CaseError(where, f"file not found: {path}")
    return path


def read_case_table(path: Path, sheet: str | None, columns: list | None, where: KeyPath, files: DataFiles) -> Table:
    """A table a case names, with errors located at ``where`` (the key path of its ``file``)."""
    try:
        return files.table(_existing(path, where), sheet, columns)
    except DataFileError as exc:
        raise CaseError(where, str(exc)) from None


def analytic_load(loading: HarmonicLoading | StepLoading | RampLoading | PulseLoading, omega_1: float) -> AnalyticLoad:
    """The closed-form load of a harmonic, step, ramp or pulse loading."""
    if isinstance(loading, HarmonicLoading):
        if loading.omega is not None:
            omega = loading.omega
        elif loading.frequency is not None:
            omega = 2.0 * np.pi * loading.frequency
        else:
            if omega_1 <= 0:
                raise CaseError(("loading", "ratio"), "ratio needs a positive first natural frequency")
            omega = loading.ratio * omega_1  # type: ignore[operator]
        return Harmonic(loading.amplitude, float(omega), loading.function, loading.phase, loading.t0, loading.duration)
    if isinstance(loading, StepLoading):
        return Step(loading.amplitude, loading.t0)
    if isinstance(loading, RampLoading):
        return Ramp(loading.effective_rate, loading.rise_time, loading.t0)
    return Pulse(loading.shape, loading.amplitude, loading.duration, loading.t0)


@dataclass
class LoadSamples:
    """Sampled excitation of a run.

    Attributes
    ----------
    force : ndarray (N, n) [force]
    ground : ndarray (N,) [length/s²] or None
    analytic : dict of {0-based dof: AnalyticLoad}
        The closed-form loads (all loads, when every one of them has a closed form).
    closed_form : bool
        True when every load has a closed-form solution.
    notes : list of str
        Statements for the report (resampling, provenance).
    sources : list of DataSource
        Provenance of data files.
    """

    force: np.ndarray
    ground: np.ndarray | None = None
    analytic: dict[int, AnalyticLoad] = field(default_factory=dict)
    closed_form: bool = True
    notes: list[str] = field(default_factory=list)
    sources: list[DataSource] = field(default_factory=list)


def _resolve(base_dir: Path, name: str, where: tuple[str | int, ...]) -> Path:
    """A study's path resolved against the study file's folder; ``where`` is its key path in the case."""
    path = Path(name)
    path = path if path.is_absolute() else base_dir / path
    if not path.exists():
        raise CaseError(where, f"file not found: {path}")
    return path


def read_ground_record(loading: GroundLoading, files: DataFiles) -> GroundMotion:
    """The record's own samples in m/s² (scaled), its step, notes and provenance."""
    factor = loading.scale * (STANDARD_GRAVITY if loading.units == "g" else 1.0)
    if loading.record is not None:
        where: KeyPath = ("loading", "record")
        try:
            rec = files.record(_existing(loading.record, where))
        except DataFileError as exc:
            raise CaseError(where, str(exc)) from None
        source = DataSource(
            rec.file,
            rec.sha256,
            rec.npts,
            header=tuple(rec.header),
            dt=rec.dt,
            units=loading.units,
            scale=loading.scale,
        )
        note = (
            f"Record {rec.file}: {rec.header[1].strip()}; {rec.npts} samples at dt = {rec.dt:g} s "
            f"in {loading.units}, scaled by {loading.scale:g}."
        )
        return GroundMotion(rec.accel * factor, rec.dt, [note], source)
    where = ("loading", "file")
    table = read_case_table(loading.file, loading.sheet, loading.columns, where, files)  # type: ignore[arg-type]
    steps = np.diff(table.time)
    dt = float(steps[0])
    if np.max(np.abs(steps - dt)) > 1e-6 * dt:
        raise CaseError(where, f"{table.source}: a ground record needs a constant time step")
    if abs(table.time[0]) > 1e-9 * dt:
        raise CaseError(where, f"{table.source}: the record's time column must start at 0")
    rows = int(table.time.size)
    source = DataSource(
        table.source, table.sha256, rows, dt=dt, units=loading.units, scale=loading.scale, read_as=table.notes
    )
    note = (
        f"Record {table.source}: {table.time.size} samples at dt = {dt:g} s in {loading.units}, "
        f"scaled by {loading.scale:g}."
    )
    return GroundMotion(table.values[:, 0] * factor, dt, [note, *source.notes()], source)


def _table_force(
    loading: TableLoading, t: np.ndarray, n: int, path: KeyPath, files: DataFiles
) -> tuple[np.ndarray, DataSource]:
    columns = loading.columns if loading.columns is not None else list(range(1, n + 2))
    table = read_case_table(loading.file, loading.sheet, columns, (*path, "file"), files)
    if table.values.shape[1] != n:
        raise CaseError(
            path + ("columns",),
            f"{table.source}: {table.values.shape[1]} force column(s) for a system "
            f"with {n} DoF (give a time column and one force column per DoF)",
        )
    times = table.time + loading.t0
    out = np.empty((t.size, n))
    for j in range(n):
        right = table.values[-1, j] if loading.hold else 0.0
        out[:, j] = np.interp(t, times, table.values[:, j], left=0.0, right=right) * loading.scale
    out[t < times[0]] = 0.0
    return out, DataSource(table.source, table.sha256, int(table.time.size), read_as=table.notes)


def _force(
    loading, t: np.ndarray, omega_1: float, path: KeyPath, files: DataFiles
) -> tuple[np.ndarray, AnalyticLoad | None, DataSource | None]:
    if isinstance(loading, HarmonicLoading | StepLoading | RampLoading | PulseLoading):
        load = analytic_load(loading, omega_1)
        return load.sample(t), load, None
    if isinstance(loading, ExpressionLoading):
        expr = parse_expression(loading.expr)
        values = expr(t - loading.t0)
        values = np.where(t >= loading.t0, values, 0.0)
        if not np.all(np.isfinite(values)):
            k = int(np.argmax(~np.isfinite(values)))
            raise CaseError(path + ("expr",), f"the formula is not finite at t = {t[k]:g} s ({values[k]})")
        return values, None, None
    table, source = _table_force(loading, t, 1, path, files)
    return table[:, 0], None, source


def sample_loading(loading, grid: TimeGrid, n: int, omega_1: float, files: DataFiles) -> LoadSamples:
    """Sample a run's loading on its time grid."""
    t = grid.start + grid.dt * np.arange(grid.n)
    if isinstance(loading, FreeLoading):
        return LoadSamples(np.zeros((grid.n, n)))
    if isinstance(loading, GroundLoading):
        motion = read_ground_record(loading, files)
        accel, dt, notes = motion.accel, motion.dt, list(motion.notes)
        rec_t = loading.t0 + dt * np.arange(accel.size)
        ground = np.interp(t, rec_t, accel, left=0.0, right=0.0)
        aligned = (
            abs(grid.dt - dt) <= 1e-9 * dt
            and abs(((grid.start - loading.t0) / dt) - round((grid.start - loading.t0) / dt)) < 1e-6
        )
        if not aligned:
            notes.append(
                f"The record (dt = {dt:g} s) is resampled linearly onto the study's grid (dt = {grid.dt:g} s)."
            )
        if grid.end > rec_t[-1] + 1e-12:
            notes.append(f"After the record ends (t = {rec_t[-1]:g} s) the ground is at rest.")
        elif grid.end < rec_t[-1] - 1e-12:
            notes.append(f"The time grid ends at t = {grid.end:g} s, before the record does (t = {rec_t[-1]:g} s).")
        return LoadSamples(np.zeros((grid.n, n)), ground, {}, False, notes, [motion.source])
    loads = loading.loads if isinstance(loading, PerDofLoading) else None
    if loads is None and isinstance(loading, TableLoading) and n > 1:
        force, source = _table_force(loading, t, n, ("loading",), files)
        return LoadSamples(force, None, {}, False, source.notes(), [source])
    if loads is None:
        if n > 1:
            raise CaseError(("loading",), f"a many-DoF system needs loading.loads: {{dof: loading}} (it has {n} DoF)")
        loads = {1: loading}
    force = np.zeros((grid.n, n))
    out = LoadSamples(force)
    for dof, spec in loads.items():
        path = ("loading", "loads", dof) if isinstance(loading, PerDofLoading) else ("loading",)
        if dof > n:
            raise CaseError(path, f"DoF {dof} does not exist: the system has {n} DoF")
        if spec.t0 < grid.start:
            raise CaseError(
                path + ("t0",), f"t0 = {spec.t0:g} s is before the start of the time grid ({grid.start:g} s)"
            )
        values, analytic, source = _force(spec, t, omega_1, path, files)
        force[:, dof - 1] = values
        if analytic is None:
            out.closed_form = False
        else:
            out.analytic[dof - 1] = analytic
        if source is not None:
            out.sources.append(source)
    out.notes.extend(note for source in out.sources for note in source.notes())
    return out


@dataclass(frozen=True)
class OverlaySeries:
    """A tabulated series drawn over a response figure (e.g. measurements).

    Attributes
    ----------
    label : str
    plot : str
        The figure it is drawn on (``displacement``, ``velocity`` ...).
    t : ndarray (N,) [s]
    values : ndarray (N, 1 or n)
        One column, or one per DoF.
    """

    label: str
    plot: str
    t: np.ndarray
    values: np.ndarray


def read_overlays(case, n: int, files: DataFiles) -> tuple[list[OverlaySeries], list[DataSource]]:
    """Read each overlay table of a time-history case, for a system of ``n`` DoF."""
    series, sources = [], []
    for k, overlay in enumerate(case.overlays):
        table = read_case_table(overlay.file, overlay.sheet, overlay.columns, ("overlays", k, "file"), files)
        if table.values.shape[1] not in (1, n):
            raise CaseError(
                ("overlays", k, "columns"),
                f"{table.source}: {table.values.shape[1]} value columns for a system with {n} DoF (give one per DoF)",
            )
        series.append(OverlaySeries(overlay.label, overlay.plot, table.time, table.values))
        use = f"overlay '{overlay.label}'"
        sources.append(DataSource(table.source, table.sha256, int(table.time.size), use=use, read_as=table.notes))
    return series, sources
