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
    refine : int
        Sub-steps per grid step that put every breakpoint of the load on a solver sample.
    model : ForceModel or None
        The forces as functions of time, sampled on the solver's sub-steps (None: no applied force).
    max_refine : int
        Most sub-steps per grid step the limits allow.
    """

    force: np.ndarray
    ground: np.ndarray | None = None
    analytic: dict[int, AnalyticLoad] = field(default_factory=dict)
    closed_form: bool = True
    notes: list[str] = field(default_factory=list)
    sources: list[DataSource] = field(default_factory=list)
    refine: int = 1
    model: ForceModel | None = None
    max_refine: int = 1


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

    def shown(self, t: np.ndarray) -> np.ndarray:
        """The load at ``t``: zero before the first row, held or zero after the last."""
        ends = self.values[-1] if self.hold else np.zeros(self.values.shape[1])
        cols = [np.interp(t, self.times, self.values[:, j], left=0.0, right=ends[j]) for j in range(ends.size)]
        shown = np.column_stack(cols)
        shown[t < self.times[0]] = 0.0
        return shown

    def on_substeps(self, t_solve: np.ndarray) -> tuple[np.ndarray, list[tuple[int, np.ndarray]]]:
        """The continuous load the solver takes (held beyond both ends) and the steps at its ends."""
        solve = np.column_stack(
            [np.interp(t_solve, self.times, self.values[:, j]) for j in range(self.values.shape[1])]
        )
        h = t_solve[1] - t_solve[0] if t_solve.size > 1 else 1.0
        jumps = []
        first = int(np.searchsorted(t_solve, self.times[0] - 1e-9 * h))
        if first > 0 and np.any(self.values[0]):
            jumps += [(0, -self.values[0]), (first, self.values[0])]
        last = int(np.searchsorted(t_solve, self.times[-1] - 1e-9 * h))
        if not self.hold and last < t_solve.size - 1 and np.any(self.values[-1]):
            jumps.append((last, -self.values[-1]))
        return solve, jumps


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


def _formula(spec: ExpressionLoading, t: np.ndarray, path: KeyPath) -> np.ndarray:
    """A formula force at ``t`` (zero before its ``t0``), refused where it is not finite."""
    expr = parse_expression(spec.expr)
    values = np.where(t >= spec.t0, expr(t - spec.t0), 0.0)
    if not np.all(np.isfinite(values)):
        k = int(np.argmax(~np.isfinite(values)))
        raise CaseError(path + ("expr",), f"the formula is not finite at t = {t[k]:g} s ({values[k]})")
    return values


@dataclass(frozen=True)
class _ForcePart:
    """One force loading of a run: its DoFs (0-based), spec, key path, and its table if it is one."""

    dofs: tuple[int, ...]
    spec: object
    path: KeyPath
    table: _TableLoad | None = None

    def analytic(self, omega_1: float) -> AnalyticLoad | None:
        """The closed-form load, for a harmonic, step, ramp or pulse."""
        if isinstance(self.spec, HarmonicLoading | StepLoading | RampLoading | PulseLoading):
            return analytic_load(self.spec, omega_1)
        return None

    def breakpoints(self, omega_1: float) -> np.ndarray:
        """Times [s] where the load may jump or kink: table rows, piece starts, a formula's start."""
        if self.table is not None:
            return self.table.times
        load = self.analytic(omega_1)
        if load is not None:
            return np.array([pc.start for pc in load.pieces()])
        return np.array([self.spec.t0])  # type: ignore[attr-defined]

    def smooth(self, omega_1: float) -> bool:
        """Whether the load is curved between breakpoints (a formula or a sine), not linear there."""
        load = self.analytic(omega_1)
        if load is None:
            return self.table is None
        return any(pc.kind == "sine" for pc in load.pieces())

    def sampled(self, t: np.ndarray, omega_1: float) -> np.ndarray:
        """The load at ``t`` as it is: right-continuous at its jumps."""
        if self.table is not None:
            return self.table.shown(t)
        load = self.analytic(omega_1)
        return _formula(self.spec, t, self.path)[:, None] if load is None else load.sample(t)[:, None]  # type: ignore[arg-type]

    def on_substeps(self, t_solve: np.ndarray, omega_1: float) -> tuple[np.ndarray, list[tuple[int, np.ndarray]]]:
        """The continuous part of the load at the solver's samples, and its jumps ``(sample, size)``.

        A jump at a solver sample is taken out of the samples (which then hold the value just
        before it) and returned as a step from that sample on, which the solver takes exactly.
        """
        if self.table is not None:
            return self.table.on_substeps(t_solve)
        values = self.sampled(t_solve, omega_1)
        h = t_solve[1] - t_solve[0] if t_solve.size > 1 else 1.0
        load = self.analytic(omega_1)
        if load is None:
            starts = [(self.spec.t0, _formula(self.spec, np.array([self.spec.t0]), self.path))]  # type: ignore[attr-defined]
        else:
            starts = [(pc.start, np.array([pc.p if pc.kind == "step" else pc.q if pc.kind == "sine" else 0.0]))
                      for pc in load.pieces()]  # fmt: skip
        jumps = []
        for when, size in starts:
            k = int(np.searchsorted(t_solve, when - 1e-9 * h))
            if k < t_solve.size and abs(t_solve[k] - when) <= 1e-7 * h and np.any(size) and k > 0:
                values[k:] -= size
                jumps.append((k, size))
        return values, jumps


@dataclass(frozen=True)
class ForceModel:
    """The applied forces of a run as functions of time, to be sampled on any sub-division of its grid.

    Attributes
    ----------
    grid : TimeGrid
    n : int
        Degrees of freedom.
    omega_1 : float [rad/s]
        First natural frequency (for harmonic loads given as a frequency ratio).
    parts : tuple of _ForcePart
    """

    grid: TimeGrid
    n: int
    omega_1: float
    parts: tuple[_ForcePart, ...]

    @property
    def smooth(self) -> bool:
        """Whether some load is curved between samples, so that sub-sampling it changes the solution."""
        return any(part.smooth(self.omega_1) for part in self.parts)

    def times(self, refine: int) -> np.ndarray:
        """The solver's samples [s] with ``refine`` sub-steps per grid step."""
        grid = self.grid
        return grid.start + grid.dt / refine * np.arange((grid.n - 1) * refine + 1)

    def refinement(self, limit: int) -> int:
        """The fewest sub-steps per grid step putting every breakpoint inside the grid on a sample (0: none)."""
        grid = self.grid
        inside = [b[(b > grid.start) & (b < grid.end)] for part in self.parts for b in [part.breakpoints(self.omega_1)]]
        x = (np.concatenate(inside) - grid.start) / grid.dt if inside else np.zeros(0)
        for m in range(1, min(MAX_REFINE, limit) + 1):
            if np.all(np.abs(x * m - np.round(x * m)) <= 1e-7 * np.maximum(1.0, x * m)):
                return m
        return 0

    def at_grid(self) -> np.ndarray:
        """The force (N, n) at the grid's samples, as shown in the report and the data files."""
        t = self.times(1)
        force = np.zeros((t.size, self.n))
        for part in self.parts:
            force[:, list(part.dofs)] = part.sampled(t, self.omega_1)
        return force

    def on_substeps(self, refine: int) -> tuple[np.ndarray, list[tuple[int, np.ndarray]]]:
        """The continuous force ((N - 1) refine + 1, n) on the solver's samples and the jumps ``(sample, (n,))``."""
        t = self.times(refine)
        force = np.zeros((t.size, self.n))
        jumps = []
        for part in self.parts:
            values, part_jumps = part.on_substeps(t, self.omega_1)
            force[:, list(part.dofs)] = values
            jumps += [(k, _spread(size, list(part.dofs), self.n)) for k, size in part_jumps]
        return force, jumps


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
    """Forces at the grid, with the model that samples them on the solver's sub-steps."""
    parts = []
    for dofs, spec, path in _force_specs(loading, n):
        if dofs[-1] >= n:
            raise CaseError(path, f"DoF {dofs[-1] + 1} does not exist: the system has {n} DoF")
        if spec.t0 < grid.start:
            raise CaseError(
                path + ("t0",), f"t0 = {spec.t0:g} s is before the start of the time grid ({grid.start:g} s)"
            )
        table = _read_table_load(spec, len(dofs), path, files) if isinstance(spec, TableLoading) else None
        parts.append(_ForcePart(tuple(dofs), spec, path, table))
    model = ForceModel(grid, n, omega_1, tuple(parts))
    max_refine = max(1, files.limits.run_values // max(1, grid.n * n))
    m = model.refinement(max_refine)
    analytic = {part.dofs[0]: load for part in parts if (load := part.analytic(omega_1)) is not None}
    closed = len(analytic) == len(parts)
    out = LoadSamples(model.at_grid(), None, analytic if closed else {}, closed, refine=max(m, 1))
    out.model, out.max_refine = model, max_refine
    tables = [part.table for part in parts if part.table is not None]
    out.sources = [table.source for table in tables]
    if tables and m == 0:
        out.notes.append("The table's breakpoints fall between the samples of the time grid: the load is taken "
                         "at the samples, linear between them; choose dt to include the breakpoints for an exact "
                         "solution.")  # fmt: skip
    elif tables and m > 1:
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
