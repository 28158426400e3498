"""Response spectra of a ground record: Sd, Sv, Sa, PSv, PSa against period, per damping ratio."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from reportgen.analyses.base import Analysis, Peak, RunResult, peak_of
from reportgen.analyses.frequency_response import zeta_label
from reportgen.dynamics import ResponseSpectrum, response_spectrum
from reportgen.inputs import DataFiles
from reportgen.model import GroundMotion, read_ground_record
from reportgen.present import ReportTable, axis_labels, finish_axes, fmt, label_guides, place_legend
from reportgen.study import ResponseSpectrumCase, Run, Study
from reportgen.study.document import Units

if TYPE_CHECKING:
    from matplotlib.figure import Figure

ORDINATES = ("Sd", "Sv", "Sa", "PSv", "PSa")


@dataclass(frozen=True)
class GroundHistory:
    """A record integrated: acceleration, velocity and displacement of the ground (no baseline correction).

    Attributes
    ----------
    t : ndarray (N,) [s]
    accel : ndarray (N,) [length/s²]
    vel : ndarray (N,) [length/s]
    disp : ndarray (N,) [length]
    pga, pgv, pgd : Peak
    """

    t: np.ndarray
    accel: np.ndarray
    vel: np.ndarray
    disp: np.ndarray
    pga: Peak
    pgv: Peak
    pgd: Peak

    @classmethod
    def integrate(cls, accel: np.ndarray, dt: float) -> GroundHistory:
        """Velocity and displacement, exact for an acceleration linear between samples."""
        t = dt * np.arange(accel.size)
        vel = np.concatenate([[0.0], np.cumsum(dt * (accel[1:] + accel[:-1]) / 2.0)])
        disp = np.concatenate([[0.0], np.cumsum(dt * vel[:-1] + dt * dt * (2 * accel[:-1] + accel[1:]) / 6.0)])
        return cls(t, accel, vel, disp, peak_of(accel, t), peak_of(vel, t), peak_of(disp, t))


@dataclass(frozen=True)
class ResponseSpectrumDetail:
    """What the figures and tables of a response-spectrum run read.

    Attributes
    ----------
    spectrum : ResponseSpectrum
    ground : GroundHistory
    at_periods : ResponseSpectrum
        Ordinates at the case's ``report_periods``.
    """

    spectrum: ResponseSpectrum
    ground: GroundHistory
    at_periods: ResponseSpectrum


def _periods(case: ResponseSpectrumCase) -> np.ndarray:
    if isinstance(case.periods, list):
        return np.array(case.periods, dtype=float)
    if case.periods.spacing == "log":
        return np.geomspace(case.periods.start, case.periods.stop, case.periods.count)
    return np.linspace(case.periods.start, case.periods.stop, case.periods.count)


def _draw_spectrum(fig: Figure, case, results: list[RunResult[ResponseSpectrumDetail]], units: Units) -> None:
    length, time = units.length, units.time
    axes = fig.subplots(3, 2, sharex="col")
    fig.set_figheight(6.8)
    for res in results:
        spec = res.detail.spectrum
        for i, z in enumerate(spec.damping):
            name = f"ζ = {z:g}" + (f", {res.label}" if len(results) > 1 else "")
            for col, scale in enumerate(("linear", "log")):
                axes[0, col].plot(spec.periods, spec.Sd[i], label=name)
                axes[1, col].plot(spec.periods, spec.PSv[i], label=name)
                axes[2, col].plot(spec.periods, spec.PSa[i], label=name)
                for row in range(3):
                    axes[row, col].set_xscale(scale)
                    if scale == "log":
                        axes[row, col].set_yscale("log")
    axes[0, 0].set_ylabel(f"Sd [{length}]")
    axes[1, 0].set_ylabel(f"PSv [{length}/{time}]")
    axes[2, 0].set_ylabel(f"PSa [{length}/{time}²]")
    for col in range(2):
        axes[2, col].set_xlabel(f"Period T [{time}]")
    axes[0, 1].set_title("logarithmic axes")
    axes[0, 0].set_title("linear axes")
    place_legend(axes[0, 0])


def _draw_tripartite(fig: Figure, case, results: list[RunResult[ResponseSpectrumDetail]], units: Units) -> None:
    ax = fig.subplots()
    fig.set_figheight(5.4)
    spec0 = results[0].detail.spectrum
    for res in results:
        spec = res.detail.spectrum
        for i, z in enumerate(spec.damping):
            ax.loglog(spec.periods, spec.PSv[i], label=f"ζ = {z:g}" + (f", {res.label}" if len(results) > 1 else ""))
    ax.set_xlim(spec0.periods[0], spec0.periods[-1])
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi)
    t = np.geomspace(spec0.periods[0], spec0.periods[-1], 50)
    # guide lines: constant Sd (PSv = 2 pi Sd / T) and constant PSa (PSv = PSa T / (2 pi))
    guides = []
    for d in 10.0 ** np.arange(-5, 3):
        ax.loglog(t, 2 * np.pi * d / t, color="0.75", lw=0.6, zorder=0)
        guides.append((t, 2 * np.pi * d / t, f"Sd = {d:g}"))
    for acc in 10.0 ** np.arange(-3, 4):
        ax.loglog(t, acc * t / (2 * np.pi), color="0.75", lw=0.6, ls="--", zorder=0)
        guides.append((t, acc * t / (2 * np.pi), f"PSa = {acc:g}"))
    ax.set_xlabel(f"Period T [{units.time}]")
    ax.set_ylabel(f"Pseudo-velocity PSv [{units.length}/{units.time}]")
    ax.set_title(f"Guides: Sd [{units.length}] solid, PSa [{units.length}/{units.time}²] dashed", loc="left")
    place_legend(ax)
    label_guides(ax, guides)


def _draw_record(fig: Figure, case, results: list[RunResult[ResponseSpectrumDetail]], units: Units) -> None:
    g = results[0].detail.ground
    axes = fig.subplots(3, 1, sharex=True)
    fig.set_figheight(5.4)
    axes[0].plot(g.t, g.accel)
    axes[0].set_ylabel(f"a_g [{units.length}/{units.time}²]")
    axes[1].plot(g.t, g.vel)
    axes[1].set_ylabel(f"v_g [{units.length}/{units.time}]")
    axes[2].plot(g.t, g.disp)
    axes[2].set_ylabel(f"d_g [{units.length}]")
    axes[2].set_xlabel(axis_labels(units)["t"])
    finish_axes(axes[2], case.xlim, False)


def _record_table(case: ResponseSpectrumCase, r: RunResult[ResponseSpectrumDetail], units: Units) -> ReportTable:
    g, src = r.detail.ground, r.sources[0]
    L, T = units.length, units.time
    rows = [["file", src.file], ["sha256", src.sha256]]
    rows += [[f"header line {i + 1}", h.strip()] for i, h in enumerate(src.header)]
    rows += [
        ["NPTS", str(src.rows)],
        [f"dt [{T}]", fmt(src.dt)],
        ["units in file", str(src.units)],
        ["scale", fmt(src.scale)],
        [f"PGA [{L}/{T}²]", f"{fmt(g.pga.value)} at t = {fmt(g.pga.at)} {T}"],
        [f"PGV [{L}/{T}]", f"{fmt(g.pgv.value)} at t = {fmt(g.pgv.at)} {T}"],
        [f"PGD [{L}] (no baseline correction)", f"{fmt(g.pgd.value)} at t = {fmt(g.pgd.at)} {T}"],
    ]
    return ReportTable(f"{case.title}: the record", ["Quantity", "Value"], rows)


def _ordinates_table(case: ResponseSpectrumCase, r: RunResult[ResponseSpectrumDetail], units: Units) -> ReportTable:
    spec, pga = r.detail.at_periods, r.detail.ground.pga.value
    L, T = units.length, units.time
    header = [f"T [{T}]", "ζ", f"Sd [{L}]", f"Sv [{L}/{T}]", f"Sa [{L}/{T}²]", f"PSv [{L}/{T}]", f"PSa [{L}/{T}²]"]
    rows = [
        [fmt(period), fmt(z)] + [fmt(getattr(spec, key)[i, j]) for key in ORDINATES] + [fmt(spec.PSa[i, j] / pga)]
        for i, z in enumerate(spec.damping)
        for j, period in enumerate(spec.periods)
    ]
    return ReportTable(f"{case.title}: spectral ordinates at chosen periods", [*header, "PSa / PGA"], rows)


class ResponseSpectrumAnalysis(Analysis):
    """Response spectra of a ground record."""

    kind = "response_spectrum"
    table_count = 2
    drawers = {"spectrum": _draw_spectrum, "tripartite": _draw_tripartite, "record": _draw_record}
    captions = {
        "spectrum": "spectrum",
        "tripartite": "tripartite (four-way logarithmic) pseudo-velocity spectrum",
        "record": "ground acceleration record",
    }

    def prepare(self, run: Run, study: Study, files: DataFiles) -> GroundMotion:
        return read_ground_record(run.case.loading, files)

    def solve(self, run: Run, prepared: GroundMotion) -> RunResult[ResponseSpectrumDetail]:
        case = run.case
        assert isinstance(case, ResponseSpectrumCase)
        accel, dt = prepared.accel, prepared.dt
        periods = _periods(case)
        spec = response_spectrum(accel, dt, periods, case.zeta)
        series = [periods] + [getattr(spec, key)[i] for i in range(len(case.zeta)) for key in ORDINATES]
        columns = dict(zip(self.column_names(run, prepared), series, strict=True))
        at_periods = response_spectrum(accel, dt, np.array(case.report_periods, dtype=float), case.zeta)
        detail = ResponseSpectrumDetail(spec, GroundHistory.integrate(accel, dt), at_periods)
        m = int(np.max(spec.substeps))
        return RunResult.of_run(
            run,
            columns,
            detail,
            peaks={name: peak_of(x, periods) for name, x in columns.items() if name != "period"},
            method=(
                "exact solution for a ground acceleration linear between samples; peaks of the continuous "
                f"response, read between samples from its values and rates (cubic Hermite, within 1e-4) on "
                f"sub-steps of dt/m (m ≤ {m}, at least 16 samples per period); after the record the "
                "ground is at rest and the oscillator's free vibration is included until it can no longer exceed "
                "the peaks"
            ),
            notes=list(prepared.notes),
            sources=[prepared.source],
        )

    def column_names(self, run, prepared):
        return ["period"] + [f"{key}_{zeta_label(z)}" for z in run.case.zeta for key in ORDINATES]

    def figures(self, case, runs):
        ids = tuple(r.id for r in runs)
        return [("record", ids[:1]) if plot == "acceleration" else (plot, ids) for plot in case.figure_plots]

    def tables(self, case, results, units):
        return [_record_table(case, results[0], units), _ordinates_table(case, results[0], units)]

    def theory_topics(self, case):
        return ["ground_motion", "general_loading", "response_spectrum"]
