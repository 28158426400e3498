"""Frequency response: steady-state dynamic amplification and phase against frequency ratio."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from reportgen.analyses.base import Analysis, ModalSummary, RunResult, system_data
from reportgen.dynamics import FrequencyResponse, frequency_response
from reportgen.inputs import DataFiles
from reportgen.model import SystemModel, case_system
from reportgen.present import ReportTable, fmt, place_legend
from reportgen.study import FrequencyResponseCase, Run, Study
from reportgen.study.document import Units

if TYPE_CHECKING:
    from matplotlib.figure import Figure


def zeta_label(zeta: float) -> str:
    """A damping ratio as it appears in column names (``format(zeta, 'g')``)."""
    return format(float(zeta), "g")


@dataclass(frozen=True)
class AmplificationPeak:
    """The largest amplification on the ratio grid for one damping ratio.

    Attributes
    ----------
    zeta : float
    peak : float
        Largest finite amplification on the grid.
    at : float
        Its frequency ratio.
    resonant : float or None
        The exact resonant peak ``1/(2 zeta sqrt(1 - zeta^2))`` where it exists (0 < zeta < 1/sqrt 2).
    unbounded : bool
        The grid meets undamped resonance.
    """

    zeta: float
    peak: float
    at: float
    resonant: float | None
    unbounded: bool


@dataclass(frozen=True)
class FrequencyResponseDetail:
    """What the figures and tables of a frequency-response run read."""

    response: FrequencyResponse
    peaks: list[AmplificationPeak]


def _zetas(case: FrequencyResponseCase, system: SystemModel) -> list[float]:
    """The damping ratios drawn: the case's, else the system's own."""
    return list(case.zeta) if case.zeta is not None else [float(system.modal_zeta[0])]


def _peak(z: float, ratios: np.ndarray, amplification: np.ndarray) -> AmplificationPeak:
    finite = np.isfinite(amplification)
    k = int(np.argmax(np.where(finite, amplification, -1)))
    resonant = 1 / (2 * z * np.sqrt(1 - z * z)) if 0 < z < 1 / np.sqrt(2) else None
    return AmplificationPeak(z, float(amplification[k]), float(ratios[k]), resonant, not bool(np.all(finite)))


def _draw_amplification(fig: Figure, case, results: list[RunResult[FrequencyResponseDetail]], units: Units) -> None:
    fr = results[0].detail.response
    ax1, ax2 = fig.subplots(2, 1, sharex=True)
    fig.set_figheight(5.0)
    for i, z in enumerate(fr.damping):
        rd = np.where(np.isfinite(fr.amplification[i]), fr.amplification[i], np.nan)
        ax1.plot(fr.ratios, rd, label=f"ζ = {z:g}")
        ax2.plot(fr.ratios, fr.phase[i])
    top = np.nanmax(np.where(np.isfinite(fr.amplification), fr.amplification, np.nan))
    ax1.set_ylim(0, min(float(top) * 1.05, 10.0))
    ax1.set_ylabel("Amplification R_d [-]")
    ax2.set_ylabel("Phase φ [deg]")
    ax2.set_ylim(0, 180)
    ax2.set_yticks([0, 45, 90, 135, 180])
    ax2.set_xlabel("Frequency ratio ω/ω_n [-]")
    place_legend(ax1)


class FrequencyResponseAnalysis(Analysis):
    """Dynamic amplification and phase against frequency ratio, per damping ratio."""

    kind = "frequency_response"
    table_count = 1
    infinite_allowed = True
    drawers = {"amplification": _draw_amplification}
    captions = {"amplification": "dynamic amplification factor and phase angle"}

    def prepare(self, run: Run, study: Study, files: DataFiles) -> SystemModel:
        return case_system(run.case)

    def solve(self, run: Run, prepared: SystemModel) -> RunResult[FrequencyResponseDetail]:
        case = run.case
        assert isinstance(case, FrequencyResponseCase)
        zetas = _zetas(case, prepared)
        ratios = np.linspace(case.ratios.start, case.ratios.stop, case.ratios.count)
        fr = frequency_response(ratios, zetas)
        series = [ratios] + [x[i] for i in range(len(zetas)) for x in (fr.amplification, fr.phase)]
        columns = dict(zip(self.column_names(run, prepared), series, strict=True))
        peaks = [_peak(z, ratios, fr.amplification[i]) for i, z in enumerate(zetas)]
        return RunResult.of_run(
            run,
            columns,
            FrequencyResponseDetail(fr, peaks),
            modal=ModalSummary.of(prepared),
            system_data=system_data(prepared),
            method="steady-state closed form",
        )

    def column_names(self, run, prepared):
        return ["ratio"] + [
            f"{k}_{zeta_label(z)}" for z in _zetas(run.case, prepared) for k in ("amplification", "phase")
        ]

    def tables(self, case, results, units):
        rows = [
            [
                fmt(p.zeta),
                "∞ (undamped resonance)" if p.unbounded else fmt(p.peak),
                fmt(p.at),
                fmt(p.resonant),
            ]
            for p in results[0].detail.peaks
        ]
        caption = (
            f"{case.title}: peak amplification on the grid, and the exact resonant peak 1/(2ζ√(1−ζ²)) at r = √(1−2ζ²)"
        )
        return [ReportTable(caption, ["ζ", "max R_d on grid", "at ω/ωn", "exact peak"], rows)]

    def theory_topics(self, case):
        return ["sdof_harmonic", "frequency_response"]
