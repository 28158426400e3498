"""Modal analysis: natural frequencies, mass-normalised shapes, participation and effective masses."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from reportgen.analyses.base import Analysis, ModalSummary, RunResult, system_data
from reportgen.dynamics import rayleigh_zeta
from reportgen.inputs import DataFiles
from reportgen.model import SystemModel, case_system
from reportgen.present import ReportTable, fmt, place_legend
from reportgen.present.numbers import times_ten
from reportgen.study import ModalCase, Run, Study
from reportgen.study.document import Units

if TYPE_CHECKING:
    from matplotlib.figure import Figure

_MODE_COLUMNS = (
    "mode",
    "omega",
    "frequency_hz",
    "period",
    "zeta",
    "participation",
    "effective_mass",
    "cumulative_mass_share",
)
MAX_SHAPE_COLUMNS = 12
"""Mode shapes tabulated in the report at most (all of them are in the run's CSV)."""


@dataclass(frozen=True)
class ModalDetail:
    """What the figures and tables of a modal run read.

    Attributes
    ----------
    system : SystemModel
    rayleigh_curve : (ndarray, ndarray) or None
        ``omega`` [rad/s] and ``zeta(omega)`` of Rayleigh damping.
    """

    system: SystemModel
    rayleigh_curve: tuple[np.ndarray, np.ndarray] | None


def frequencies_table(title: str, system: SystemModel, units: Units, with_participation: bool) -> ReportTable:
    """Natural frequencies and modal damping (and participation) of a system, one row per mode."""
    modes = system.modes
    header = ["Mode", f"ω [rad/{units.time}]", "f [Hz]", f"T [{units.time}]", "ζ"]
    if with_participation:
        header += ["Γ", f"M_eff [{units.mass}]", "cumulative M_eff / M"]
    rows: list[list[str | float]] = []
    for j in range(system.n):
        row = [
            str(j + 1),
            float(modes.omega[j]),
            float(modes.frequency_hz[j]),
            "rigid body" if modes.omega[j] == 0 else float(modes.period[j]),
            float(system.modal_zeta[j]),
        ]
        if with_participation:
            row += [
                float(modes.participation[j]),
                float(modes.effective_mass[j]),
                f"{100 * modes.cumulative_mass_share[j]:.1f} %",
            ]
        rows.append(row)
    return ReportTable(title, header, rows)


def draw_modes(fig: Figure, system: SystemModel) -> None:
    """The first six mode shapes side by side (storeys upwards for a shear building, whole-numbered)."""
    from matplotlib.ticker import MaxNLocator

    modes = system.modes
    count = min(system.n, 6)
    axes = fig.subplots(1, count, squeeze=False, sharey=True)[0]
    for j, ax in enumerate(axes):
        shape = modes.shapes[:, j]
        if system.kind == "shear_building":
            ax.plot(np.concatenate([[0.0], shape]), np.arange(system.n + 1), "o-")
            ax.axvline(0.0, color="0.5", lw=0.8)
            ax.yaxis.set_major_locator(MaxNLocator(integer=True))
            ax.set_xlabel("φ")
            if j == 0:
                ax.set_ylabel("Storey")
        else:
            x = np.arange(1, system.n + 1)
            xs, ys = x, shape
            if system.kind == "chain":
                xs = np.concatenate([[0], x, [system.n + 1]])
                ys = np.concatenate([[0.0], shape, [0.0]])
            ax.plot(xs, ys, "o-")
            ax.axhline(0.0, color="0.5", lw=0.8)
            ax.set_xlabel("DoF")
            ax.set_xticks(x)
            if j == 0:
                ax.set_ylabel("Mass-normalised shape φ")
        f = modes.frequency_hz[j]
        ax.set_title(f"Mode {j + 1}\nf = {f:.4g} Hz" if f > 0 else f"Mode {j + 1}\nrigid body")


def _draw_rayleigh(fig: Figure, case, results: list[RunResult[ModalDetail]], units: Units) -> None:
    detail = results[0].detail
    w, z = detail.rayleigh_curve  # type: ignore[misc]
    system = detail.system
    ax = fig.subplots()
    ax.plot(w, z, label="ζ(ω) = a0/(2ω) + a1 ω/2")
    ax.plot(system.modes.omega, system.modal_zeta, "o", label="modes")
    for j, (wj, zj) in enumerate(zip(system.modes.omega, system.modal_zeta, strict=True)):
        ax.annotate(f"{j + 1}", (wj, zj), textcoords="offset points", xytext=(3, 4))
    ax.set_xlabel(f"Circular frequency ω [rad/{units.time}]")
    ax.set_ylabel("Damping ratio ζ [-]")
    ax.set_ylim(0, min(1.0, 2.5 * float(np.nanmax(system.modal_zeta)) + 0.01))
    place_legend(ax)


class ModalAnalysis(Analysis):
    """Natural frequencies, shapes, participation and effective masses."""

    kind = "modal"
    table_count = 3
    infinite_allowed = True
    drawers = {
        "modes": lambda fig, case, results, units: draw_modes(fig, results[0].detail.system),
        "rayleigh": _draw_rayleigh,
    }
    captions = {"modes": "mode shapes", "rayleigh": "Rayleigh damping ratio against frequency"}

    def prepare(self, run: Run, study: Study, files: DataFiles) -> SystemModel:
        return case_system(run.case)

    def solve(self, run: Run, prepared: SystemModel) -> RunResult[ModalDetail]:
        system = prepared
        modes = system.modes
        n = system.n
        series = [
            np.arange(1, n + 1, dtype=float),
            modes.omega,
            modes.frequency_hz,
            modes.period,
            system.modal_zeta,
            modes.participation,
            modes.effective_mass,
            modes.cumulative_mass_share,
            *(modes.shapes[i, :] for i in range(n)),
        ]
        columns = dict(zip(self.column_names(run, system), series, strict=True))
        curve = None
        if system.rayleigh is not None:
            w = np.linspace(0.0, 1.2 * float(np.max(modes.omega)), 400)[1:]
            curve = (w, rayleigh_zeta(w, *system.rayleigh))
        return RunResult.of_run(
            run,
            columns,
            ModalDetail(system, curve),
            modal=ModalSummary.of(system),
            system_data=system_data(system),
            method="generalised eigenproblem K φ = ω² M φ, symmetric eigensolver, mass-normalised shapes",
            notes=system.notes,
        )

    def column_names(self, run, prepared):
        return [*_MODE_COLUMNS, *(f"phi_{i + 1}" for i in range(prepared.n))]

    def figures(self, case, runs):
        ids = tuple(r.id for r in runs)
        kinds = [(plot, ids[:1] if plot == "modes" else ids) for plot in case.figure_plots]
        damping = getattr(case.system, "damping", None)
        if damping is not None and damping.type == "rayleigh":
            kinds.append(("rayleigh", ids[:1]))
        return kinds

    def tables(self, case: ModalCase, results, units):
        r = results[0]
        system = r.detail.system
        title = f"{case.title}: natural frequencies, participation and effective masses"
        tables = [frequencies_table(title, system, units, True)]
        shown = min(system.n, MAX_SHAPE_COLUMNS)
        header = ["DoF"] + [f"φ{j + 1}" for j in range(shown)]
        rows = [[str(i + 1)] + [fmt(system.modes.shapes[i, j]) for j in range(shown)] for i in range(system.n)]
        more = f"; the first {shown} of {system.n} modes, all in data/{r.run_id}.csv" if shown < system.n else ""
        caption = f"{case.title}: mass-normalised mode shapes (largest component positive){more}"
        tables.append(ReportTable(caption, header, rows))
        info = [
            ["damping", system.damping],
            ["classical (Φᵀ C Φ diagonal)", fmt(system.classical)],
            ["‖C M⁻¹K − K M⁻¹C‖ (relative)", times_ten(f"{system.commutator:.2e}")],
            [f"total mass [{units.mass}]", fmt(system.modes.total_mass)],
        ]
        if system.rayleigh is not None:
            info += [["Rayleigh a0 [1/s]", fmt(system.rayleigh[0])], ["Rayleigh a1 [s]", fmt(system.rayleigh[1])]]
        tables.append(ReportTable(f"{case.title}: damping", ["Quantity", "Value"], info))
        return tables

    def theory_topics(self, case):
        damping = getattr(case.system, "damping", None)
        return ["mdof_equations", "modal_analysis"] + (["damping_models"] if damping and damping.type != "none" else [])
