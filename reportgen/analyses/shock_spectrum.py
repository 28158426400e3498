"""Shock spectrum: peak response ratio of an SDoF to a pulse against pulse duration over natural period."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from reportgen.analyses.base import Analysis, ModalSummary, RunResult, peak_of, system_data
from reportgen.dynamics import ShockSpectrum, shock_spectrum
from reportgen.inputs import DataFiles
from reportgen.model import SystemModel, case_system
from reportgen.present import ReportTable, finish_axes, fmt
from reportgen.study import Run, ShockSpectrumCase, Study
from reportgen.study.document import Units

if TYPE_CHECKING:
    from matplotlib.figure import Figure


@dataclass(frozen=True)
class ShockSpectrumDetail:
    """What the figures and tables of a shock-spectrum run read.

    Attributes
    ----------
    spectrum : ShockSpectrum
    shape : str
        The pulse shape.
    zeta : float
        Damping ratio of the system.
    """

    spectrum: ShockSpectrum
    shape: str
    zeta: float


def _draw_spectrum(fig: Figure, case, results: list[RunResult[ShockSpectrumDetail]], units: Units) -> None:
    ax = fig.subplots()
    for res in results:
        ss = res.detail.spectrum
        ax.plot(ss.duration_ratios, ss.peak_ratio, label=res.label if len(results) > 1 else None)
    ax.set_xlabel("Pulse duration over natural period t_d/T_n [-]")
    ax.set_ylabel("Peak response ratio u_max/u_st [-]")
    finish_axes(ax, case.xlim, True)


class ShockSpectrumAnalysis(Analysis):
    """Shock spectrum of a pulse."""

    kind = "shock_spectrum"
    table_count = 1
    drawers = {"spectrum": _draw_spectrum}
    captions = {"spectrum": "spectrum"}

    def prepare(self, run: Run, study: Study, files: DataFiles) -> SystemModel:
        return case_system(run.case)

    def solve(self, run: Run, prepared: SystemModel) -> RunResult[ShockSpectrumDetail]:
        case = run.case
        assert isinstance(case, ShockSpectrumCase)
        zeta = float(prepared.modal_zeta[0])
        r = case.duration_ratios
        ratios = np.linspace(r.start, r.stop, r.count)
        if ratios[0] <= 0:
            ratios = ratios[1:]
        ss = shock_spectrum(case.loading.shape, ratios, zeta)
        return RunResult.of_run(
            run,
            {"duration_ratio": ratios, "peak_ratio": ss.peak_ratio},
            ShockSpectrumDetail(ss, case.loading.shape, zeta),
            peaks={"peak_ratio": peak_of(ss.peak_ratio, ratios)},
            modal=ModalSummary.of(prepared),
            system_data=system_data(prepared),
            method="closed form, peak polished by a bounded scalar search",
        )

    def column_names(self, run, prepared):
        return ["duration_ratio", "peak_ratio"]

    def tables(self, case, results, units):
        rows = []
        for r in results:
            ss = r.detail.spectrum
            k = int(np.argmax(ss.peak_ratio))
            phase = "forced" if ss.peak_time_ratio[k] <= 1 + 1e-9 else "free"
            rows.append(
                [r.label, r.detail.shape, fmt(r.detail.zeta), fmt(ss.peak_ratio[k]), fmt(ss.duration_ratios[k]), phase]
            )
        header = ["Run", "pulse", "ζ", "max u_max/u_st", "at t_d/T_n", "phase of the peak"]
        return [ReportTable(f"{case.title}: largest response ratio", header, rows)]

    def theory_topics(self, case):
        return ["sdof_pulse", "shock_spectrum"]
