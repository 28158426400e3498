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
    refine : int
        Sub-steps per grid step the solution takes (so that every table breakpoint is a sample).
    solve_force : ndarray ((N - 1) * refine + 1, n) or None
        The load the solver takes, continuous and linear between its samples; None: ``force``.
    jumps : list of (int, ndarray (n,))
        Steps of the load at solver samples: ``J`` added from sample ``k`` on (a table's start and end).
        The load is ``solve_force`` plus these steps; each is solved exactly from its sample on.
    """

    force: np.ndarray
    ground: np.ndarray | None = None
    analytic: dict[int, AnalyticLoad] = field(default_factory=dict)
    closed_form: bool = True
    notes: list[str] = field(default_factory=list)
    sources: list[DataSource] = field(default_factory=list)
    refine: int = 1
    solve_force: np.ndarray | None = None
    jumps: list[tuple[int, np.ndarray]] = field(default_factory=list)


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


MAX_REFINE = 64
"""Sub-steps per grid step at most, to put a table's breakpoints on the solver's samples."""


@dataclass(frozen=True)
class _TableLoad:
    """A table's load: breakpoint times [s] and values (N, k), scaled, with how it ends."""

    times: np.ndarray
    values: np.ndarray
    hold: bool
    source: DataSource


def _read_table_load(loading: TableLoading, n: int, path: KeyPath, files: DataFiles) -> _TableLoad:
    columns = loading.columns if loading.columns is not None else list(range(1, n + 2))
    table = read_case_table(loading.file, loading.sheet, columns, (*path, "file"), files)
    if table.values.shape[1] != n:
        raise CaseError(
            path + ("columns",),
            f"{table.source}: {table.values.shape[1]} force column(s) for a system "
            f"with {n} DoF (give a time column and one force column per DoF)",
        )
    source = DataSource(table.source, table.sha256, int(table.time.size), read_as=table.notes)
    return _TableLoad(table.time + loading.t0, table.values * loading.scale, loading.hold, source)


def _refinement(grid: TimeGrid, tables: list[_TableLoad], limit: int) -> int:
    """The fewest sub-steps per grid step that put every breakpoint inside the grid on a sample (0: none)."""
    inside = [tab.times[(tab.times > grid.start) & (tab.times < grid.end)] for tab in tables]
    x = (np.concatenate(inside) - grid.start) / grid.dt if inside else np.zeros(0)
    for m in range(1, min(MAX_REFINE, limit) + 1):
        if np.all(np.abs(x * m - np.round(x * m)) <= 1e-7 * np.maximum(1.0, x * m)):
            return m
    return 0


def _table_samples(tab: _TableLoad, t: np.ndarray, t_solve: np.ndarray) -> tuple[np.ndarray, np.ndarray, list]:
    """The load at the output samples, the continuous load the solver takes, and the steps at its ends."""
    ends = tab.values[-1] if tab.hold else np.zeros(tab.values.shape[1])
    shown = np.column_stack(
        [np.interp(t, tab.times, tab.values[:, j], left=0.0, right=ends[j]) for j in range(tab.values.shape[1])]
    )
    shown[t < tab.times[0]] = 0.0
    solve = np.column_stack(
        [np.interp(t_solve, tab.times, tab.values[:, j]) for j in range(tab.values.shape[1])]
    )  # held before the first and after the last breakpoint: the steps below make the rest
    jumps = []
    first = int(np.searchsorted(t_solve, tab.times[0] - 1e-9 * (t_solve[1] - t_solve[0])))
    if first > 0 and np.any(tab.values[0]):
        jumps += [(0, -tab.values[0]), (first, tab.values[0])]
    last = int(np.searchsorted(t_solve, tab.times[-1] - 1e-9 * (t_solve[1] - t_solve[0])))
    if not tab.hold and last < t_solve.size - 1 and np.any(tab.values[-1]):
        jumps.append((last, -tab.values[-1]))
    return shown, solve, jumps


def _force(loading, t: np.ndarray, omega_1: float, path: KeyPath) -> tuple[np.ndarray, AnalyticLoad | None]:
    """A force loading other than a table sampled at ``t``, and its closed form if it has one."""
    if isinstance(loading, HarmonicLoading | StepLoading | RampLoading | PulseLoading):
        load = analytic_load(loading, omega_1)
        return load.sample(t), load
    expr = parse_expression(loading.expr)
    values = np.where(t >= loading.t0, expr(t - loading.t0), 0.0)
    if not np.all(np.isfinite(values)):
        k = int(np.argmax(~np.isfinite(values)))
        raise CaseError(path + ("expr",), f"the formula is not finite at t = {t[k]:g} s ({values[k]})")
    return values, None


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
    return _force_samples(loading, grid, n, omega_1, files)


def _force_specs(loading, n: int) -> list[tuple[list[int], object, KeyPath]]:
    """The force loadings of a run: (0-based DoFs, loading, key path)."""
    if isinstance(loading, PerDofLoading):
        return [([dof - 1], spec, ("loading", "loads", dof)) for dof, spec in loading.loads.items()]
    if isinstance(loading, TableLoading):
        return [(list(range(n)), loading, ("loading",))]
    if n > 1:
        raise CaseError(("loading",), f"a many-DoF system needs loading.loads: {{dof: loading}} (it has {n} DoF)")
    return [([0], loading, ("loading",))]


def _force_samples(loading, grid: TimeGrid, n: int, omega_1: float, files: DataFiles) -> LoadSamples:
    """Forces at the grid; where a table's breakpoints fall between samples, on sub-steps for the solver."""
    specs = _force_specs(loading, n)
    for dofs, spec, path in specs:
        if dofs[-1] >= n:
            raise CaseError(path, f"DoF {dofs[-1] + 1} does not exist: the system has {n} DoF")
        if spec.t0 < grid.start:
            raise CaseError(
                path + ("t0",), f"t0 = {spec.t0:g} s is before the start of the time grid ({grid.start:g} s)"
            )
    tables = {i: _read_table_load(spec, len(dofs), path, files) for i, (dofs, spec, path) in enumerate(specs)
              if isinstance(spec, TableLoading)}  # fmt: skip
    m = _refinement(grid, list(tables.values()), max(1, files.limits.run_values // max(1, grid.n * n)))
    out = LoadSamples(np.zeros((grid.n, n)), refine=max(m, 1))
    t = grid.start + grid.dt * np.arange(grid.n)
    t_solve = grid.start + grid.dt / out.refine * np.arange((grid.n - 1) * out.refine + 1)
    solve = np.zeros((t_solve.size, n))
    for i, (dofs, spec, path) in enumerate(specs):
        if i in tables:
            shown, continuous, jumps = _table_samples(tables[i], t, t_solve)
            out.force[:, dofs], solve[:, dofs] = shown, continuous
            out.jumps += [(k, _spread(j, dofs, n)) for k, j in jumps]
            out.sources.append(tables[i].source)
            out.closed_form = False
            continue
        out.force[:, dofs[0]], analytic = _force(spec, t, omega_1, path)
        solve[:, dofs[0]] = _force(spec, t_solve, omega_1, path)[0] if out.refine > 1 else out.force[:, dofs[0]]
        if analytic is None:
            out.closed_form = False
        else:
            out.analytic[dofs[0]] = analytic
    out.solve_force = solve if (out.refine > 1 or out.jumps) else None
    if tables and m == 0:
        out.notes.append("The table's breakpoints fall between the samples of the time grid: the load is taken "
                         "at the samples, linear between them; choose dt to include the breakpoints for an exact "
                         "solution.")  # fmt: skip
    elif m > 1:
        out.notes.append(f"The table's breakpoints fall between the grid samples: the solution takes {m} sub-steps "
                         "per step, so that the load is exact (linear between breakpoints).")  # fmt: skip
    out.notes.extend(note for source in out.sources for note in source.notes())
    return out


def _spread(values: np.ndarray, dofs: list[int], n: int) -> np.ndarray:
    full = np.zeros(n)
    full[dofs] = values
    return full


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
