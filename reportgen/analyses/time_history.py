"""Time-history analysis: responses u, v, a of a system to a loading over the case's time grid."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from reportgen.analyses import time_history_figures as figs
from reportgen.analyses.base import Analysis, ModalSummary, Peak, RunResult, peak_of, system_data
from reportgen.analyses.modal import draw_modes
from reportgen.analyses.time_history_solve import solve_stepped
from reportgen.analyses.time_history_tables import mdof_tables, sdof_tables
from reportgen.dynamics import MethodError, Response, frequency_response
from reportgen.errors import CaseError
from reportgen.inputs import DataFiles
from reportgen.model import (
    LoadSamples,
    OverlaySeries,
    SystemModel,
    analytic_load,
    case_system,
    read_overlays,
    sample_loading,
)
from reportgen.study import Run, Study, TimeGrid, TimeHistoryCase
from reportgen.study.loadings import FreeLoading, GroundLoading, HarmonicLoading, PerDofLoading, RampLoading

DRAWN_POINTS = 1000
"""Time spans of a history kept for its figures (a figure is about 1000 pixels wide)."""
MANY_RUNS = 12
"""Runs of a case beyond which its figures show peaks, envelopes and the extreme runs, not every run."""
MANY_RUNS_POINTS = 300
"""Time spans kept per run of a case with many runs (enough for envelopes and the runs drawn)."""
METHOD_TEXT = {
    "closed_form": "closed form",
    "exact": "exact solution for loads linear between samples (first-order hold)",
    "newmark": "Newmark-β",
    "central_difference": "central difference",
}


@dataclass(frozen=True)
class Energies:
    """Energy balance over time [force·length], each (N,).

    Attributes
    ----------
    kinetic, strain : ndarray
    dissipated : ndarray
        Work of the damping forces.
    input : ndarray
        Work of the effective load plus the initial energy.
    """

    kinetic: np.ndarray
    strain: np.ndarray
    dissipated: np.ndarray
    input: np.ndarray


@dataclass(frozen=True)
class SdofSummary:
    """Oscillator properties and derived values of a one-DoF run (None where they do not apply).

    Attributes
    ----------
    wn : float [rad/s]
    fn : float [Hz]
    Tn : float [s]
    zeta : float
    wD : float [rad/s]
        Damped frequency (0 at and above critical damping).
    u_st : float or None [length]
        Static displacement of the load's amplitude.
    Rd_peak : float or None
        ``max|u| / |u_st|``.
    ratio : float or None
        Forcing over natural frequency of a harmonic load.
    steady_amplitude : float or None [length]
    steady_phase : float or None [deg]
    """

    wn: float
    fn: float
    Tn: float
    zeta: float
    wD: float  # noqa: N815 (ω_D as the report writes it)
    u_st: float | None = None
    Rd_peak: float | None = None
    ratio: float | None = None
    steady_amplitude: float | None = None
    steady_phase: float | None = None


@dataclass(frozen=True)
class TimeHistoryInputs:
    """A time-history run ready to solve."""

    system: SystemModel
    grid: TimeGrid
    samples: LoadSamples
    u0: np.ndarray
    v0: np.ndarray
    method: str
    overlays: list[OverlaySeries] = field(default_factory=list)


@dataclass(frozen=True)
class TimeHistoryDetail:
    """What the figures and tables of a time-history run read.

    Attributes
    ----------
    t : ndarray (N,) [s]
    u, v, a : ndarray (N, n)
        Relative to the ground under ground motion.
    p : ndarray (N, n) [force]
    ground : ndarray (N,) or None [length/s²]
    steady : ndarray (N, n) or None
        Steady-state part of a harmonic response in closed form.
    energy : Energies
    system : SystemModel
    overlays : list of OverlaySeries
    sdof : SdofSummary or None
        For one DoF.
    energy_error : float
        Largest energy-balance residual over the largest energy.
    """

    t: np.ndarray
    u: np.ndarray
    v: np.ndarray
    a: np.ndarray
    p: np.ndarray
    ground: np.ndarray | None
    steady: np.ndarray | None
    energy: Energies
    system: SystemModel
    overlays: list[OverlaySeries]
    sdof: SdofSummary | None
    energy_error: float

    @property
    def n(self) -> int:
        """Number of degrees of freedom."""
        return self.u.shape[1]

    def decimated(self, buckets: int, all_series: bool = True) -> TimeHistoryDetail:
        """The samples a figure needs: in each of ``buckets`` spans of time, where any series drawn peaks.

        Every series keeps its extremes (so envelopes and peaks drawn are exact) and all share the
        same sample times (so a phase portrait pairs u and v of one instant).
        """
        n = self.t.size
        if n <= 2 * buckets:
            return self
        size = -(-n // buckets)
        series = [self.u, self.v, self.a, self.p]
        if all_series:
            series += [self.energy.kinetic[:, None], self.energy.strain[:, None]]
            series += [x[:, None] for x in (self.ground, self.energy.dissipated, self.energy.input) if x is not None]
            series += [self.steady] if self.steady is not None else []
        keep = [np.array([0, n - 1])]
        offsets = size * np.arange(buckets)[:, None]
        for x in series:
            padded = np.concatenate([x, np.repeat(x[-1:], buckets * size - n, axis=0)]).reshape(buckets, size, -1)
            for pick in (np.argmin, np.argmax):
                keep.append((offsets + pick(padded, axis=1)).ravel())
        k = np.unique(np.minimum(np.concatenate(keep), n - 1))
        e = self.energy
        energy = Energies(e.kinetic[k], e.strain[k], e.dissipated[k], e.input[k])
        ground = None if self.ground is None else self.ground[k]
        steady = None if self.steady is None else self.steady[k]
        return dataclasses.replace(
            self, t=self.t[k], u=self.u[k], v=self.v[k], a=self.a[k], p=self.p[k], ground=ground,
            steady=steady, energy=energy,
        )  # fmt: skip


def _initial(value: float | list[float], n: int, key: str) -> np.ndarray:
    arr = np.atleast_1d(np.asarray(value, dtype=float))
    if arr.size == 1:
        return np.full(n, arr[0])
    if arr.size != n:
        raise CaseError(("initial", key), f"{key} has {arr.size} values for a system with {n} DoF")
    return arr


def _choose_method(case: TimeHistoryCase, system: SystemModel, samples: LoadSamples) -> str:
    closed_form = samples.closed_form and samples.ground is None
    if case.method == "closed_form" and not closed_form:
        raise CaseError(
            ("method",),
            "no closed form exists for this loading (tables, formulas and ground "
            "records need method: exact, newmark or central_difference)",
        )
    if case.method != "auto":
        return case.method
    return "closed_form" if closed_form and system.linear.has_closed_form else "exact"


def _cumulative_trapezoid(y: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Running integral of ``y`` over ``t`` by the trapezoidal rule, from 0 at ``t[0]``."""
    return np.concatenate([[0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(t))])


def _energies(system: SystemModel, res: Response, p_eff: np.ndarray) -> Energies:
    """Kinetic, strain, dissipated and input energy; the input is the work of p_eff on u."""
    u, v, t = res.u, res.v, res.t
    kinetic = 0.5 * np.sum(v * (v @ system.M.T), axis=1)
    strain = 0.5 * np.sum(u * (u @ system.K.T), axis=1)
    dissipated = _cumulative_trapezoid(np.sum(v * (v @ system.C.T), axis=1), t)
    work = _cumulative_trapezoid(np.sum(p_eff * v, axis=1), t) + kinetic[0] + strain[0]
    return Energies(kinetic, strain, dissipated, work)


def _energy_error(e: Energies) -> float:
    balance = e.kinetic + e.strain + e.dissipated - e.input
    scale = max(float(np.max(np.abs(e.input))), float(e.kinetic[0] + e.strain[0]), np.finfo(float).tiny)
    return float(np.max(np.abs(balance)) / scale)


def _sdof_summary(case: TimeHistoryCase, system: SystemModel, peak_u: Peak) -> SdofSummary:
    base: dict[str, float] = system_data(system)
    wn, zeta = base["wn"], base["zeta"]
    k = float(system.K[0, 0])
    loading = case.loading
    amplitude = (
        getattr(loading, "amplitude", None) if getattr(loading, "type", "") in ("step", "pulse", "harmonic") else None
    )
    if isinstance(loading, RampLoading) and loading.rise_time is not None:
        amplitude = loading.effective_rate * loading.rise_time
    if amplitude:
        base.update(u_st=amplitude / k, Rd_peak=peak_u.value / abs(amplitude / k))
    if isinstance(loading, HarmonicLoading):
        r = analytic_load(loading, system.omega_1).omega / wn  # type: ignore[attr-defined]
        fr = frequency_response([r], [zeta])
        base.update(
            ratio=r,
            steady_amplitude=float(abs(loading.amplitude) / k * fr.amplification[0, 0]),
            steady_phase=float(fr.phase[0, 0]),
        )
    return SdofSummary(**base)


def column_names(n: int, ground: bool) -> list[str]:
    """CSV columns of a time-history run of ``n`` DoF: t, u, v, a, p (ag and a_total under ground motion)."""
    suffixes = [""] if n == 1 else [str(i + 1) for i in range(n)]
    names = ["t"] + [key + s for key in ("u", "v", "a", "p") for s in suffixes]
    return names + (["ag"] + [f"a_total{s}" for s in suffixes] if ground else [])


def _columns(t: np.ndarray, res: Response, samples: LoadSamples) -> dict[str, np.ndarray]:
    ground = samples.ground is not None
    series = [t] + [x[:, i] for x in (res.u, res.v, res.a, samples.force) for i in range(x.shape[1])]
    if ground:
        series += [samples.ground] + [res.a_total[:, i] for i in range(res.u.shape[1])]  # type: ignore[index]
    return dict(zip(column_names(res.u.shape[1], ground), series, strict=True))


def _method_text(case: TimeHistoryCase, method: str, res: Response, n: int, sampling: str = "") -> str:
    gamma, beta = case.newmark_parameters
    return (
        METHOD_TEXT[method]
        + sampling
        + (f" (γ = {gamma:g}, β = {beta:.6g})" if method == "newmark" else "")
        + ("; modal superposition" if res.route == "modal" and n > 1 else "")
        + ("; state-space (non-classical damping)" if res.route == "state_space" else "")
        + ("; complex modes (non-classical damping)" if res.route == "complex_modes" else "")
    )


class TimeHistoryAnalysis(Analysis):
    """Responses u, v, a (and the load) over the case's time grid."""

    kind = "time_history"
    table_count = 2
    drawers = figs.DRAWERS
    captions = figs.CAPTIONS

    def prepare(self, run: Run, study: Study, files: DataFiles) -> TimeHistoryInputs:
        case = run.case
        assert isinstance(case, TimeHistoryCase)
        system = case_system(case)
        n = system.n
        grid = study.time_grid(case)
        u0, v0 = _initial(case.initial.u0, n, "u0"), _initial(case.initial.v0, n, "v0")
        samples = sample_loading(case.loading, grid, n, system.omega_1, files)
        method = _choose_method(case, system, samples)
        if "decomposition" in case.figure_plots and not (method == "closed_form" and _harmonic(case)):
            raise CaseError(
                ("plots",),
                "plot 'decomposition' needs a harmonic load solved in closed form (method auto or closed_form)",
            )
        overlays, sources = read_overlays(case, n, files)
        samples.sources.extend(sources)
        samples.notes.extend(note for source in sources for note in source.notes())
        return TimeHistoryInputs(system, grid, samples, u0, v0, method, overlays)

    def solve(self, run: Run, prepared: TimeHistoryInputs) -> RunResult[TimeHistoryDetail]:
        case = run.case
        assert isinstance(case, TimeHistoryCase)
        system, grid, samples, method = prepared.system, prepared.grid, prepared.samples, prepared.method
        t = grid.start + grid.dt * np.arange(grid.n)
        try:
            sampling = ""
            if method == "closed_form":
                res = system.linear.closed_form_response(t, samples.analytic, prepared.u0, prepared.v0)
            else:
                solution = solve_stepped(
                    system, grid, samples, prepared.u0, prepared.v0, method, case.newmark_parameters
                )
                res, sampling = solution.response, solution.describe()
        except MethodError as exc:
            raise CaseError(("method",), str(exc)) from None
        columns = _columns(t, res, samples)
        peaks = {k: peak_of(x, t) for k, x in columns.items() if k != "t" and not k.startswith("p") and k != "ag"}
        n = system.n
        ground = samples.ground
        p_eff = samples.force if ground is None else samples.force - np.outer(ground, system.M @ np.ones(n))
        energy = _energies(system, res, p_eff)
        sdof = _sdof_summary(case, system, peaks["u"]) if n == 1 else None
        detail = TimeHistoryDetail(
            t, res.u, res.v, res.a, samples.force, ground, res.steady, energy, system, prepared.overlays, sdof,
            _energy_error(energy),
        )  # fmt: skip
        return RunResult.of_run(
            run,
            columns,
            detail,
            peaks=peaks,
            modal=ModalSummary.of(system),
            system_data=system_data(system),
            method=_method_text(case, method, res, n, sampling),
            notes=[*system.notes, *samples.notes],
            sources=samples.sources,
        )

    def column_names(self, run, prepared):
        return column_names(prepared.system.n, prepared.samples.ground is not None)

    def compact(self, result, runs_in_case=1):
        detail = result.detail
        if runs_in_case > MANY_RUNS:
            detail = detail.decimated(MANY_RUNS_POINTS, all_series=False)
        else:
            detail = detail.decimated(DRAWN_POINTS)
        return dataclasses.replace(result, columns={}, detail=detail)

    def non_finite(self, result):
        found = super().non_finite(result)
        e = result.detail.energy
        if found is None and not all(np.all(np.isfinite(x)) for x in (e.kinetic, e.strain, e.dissipated, e.input)):
            return (
                "the energy of the response overflows double precision (the response is finite, its square is not): "
                "check the magnitudes of the system, the load and the initial conditions"
            )
        return found

    def figures(self, case, runs):
        ids = tuple(r.id for r in runs)
        if len(runs) > MANY_RUNS:
            return figs.many_run_figures(case, ids)
        kinds = []
        for plot in case.figure_plots:
            if plot in figs.QUANTITY and case.system.dof > 1 and case.layout == "stack":
                kinds.extend((plot, (rid,)) for rid in ids)
            elif plot == "modes":
                kinds.append(("modes", ids[:1]))
            else:
                kinds.append((plot, ids))
        return kinds

    def caption(self, case, kind, runs=1):
        text = super().caption(case, kind, runs)
        if kind.endswith("acceleration") and isinstance(case.loading, GroundLoading):
            text = text.replace("acceleration response", "total acceleration response")
        if runs > MANY_RUNS and kind in ("load", "phase_portrait", "energy", "decomposition"):
            text += " of the runs of largest and smallest peak displacement"
        return text

    def draw(self, kind, fig, case, results, units):
        if kind == "modes":
            draw_modes(fig, results[0].detail.system)
            return
        if len(results) > MANY_RUNS and kind in ("load", "phase_portrait", "energy", "decomposition"):
            results = figs.extreme_runs(results)
        super().draw(kind, fig, case, results, units)

    def tables(self, case, results, units):
        if results[0].detail.n == 1:
            return sdof_tables(case, results, units)
        return mdof_tables(case, results, units)

    def theory_topics(self, case):
        return _theory_topics(case)


def _harmonic(case: TimeHistoryCase) -> bool:
    """Whether a harmonic force acts (whose steady state the closed form separates)."""
    loads = case.loading.loads.values() if isinstance(case.loading, PerDofLoading) else [case.loading]
    return any(isinstance(ld, HarmonicLoading) for ld in loads)


def _theory_topics(case: TimeHistoryCase) -> list[str]:
    loading = case.loading
    topics: list[str] = []
    if case.system.type == "sdof":
        kind = loading.type  # type: ignore[union-attr]
        simple = {"free": "sdof_free", "harmonic": "sdof_harmonic", "step": "sdof_step", "ramp": "sdof_ramp"}
        topics.append(simple.get(kind, "sdof_pulse" if kind == "pulse" else "general_loading"))
        if kind == "ground":
            topics.insert(0, "ground_motion")
    else:
        topics += ["mdof_equations", "modal_analysis"]
        topics.append("mdof_free" if isinstance(loading, FreeLoading) else "mdof_forced")
        damping = getattr(case.system, "damping", None)
        if (damping is not None and damping.type != "none") or getattr(case.system, "dampers", None):
            topics.append("damping_models")
        if isinstance(loading, GroundLoading):
            topics.append("ground_motion")
        if isinstance(loading, PerDofLoading) and any(
            ld.type in ("table", "expression") for ld in loading.loads.values()
        ):
            topics.append("general_loading")
    if case.method in ("newmark", "central_difference"):
        topics.append("time_stepping")
    return topics
