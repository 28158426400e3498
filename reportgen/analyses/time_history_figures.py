"""Figures of time-history runs: responses, load, phase portrait, energy, harmonic decomposition."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np

from reportgen.present import axis_labels, dof_panels, finish_axes, place_legend
from reportgen.study.document import Units

if TYPE_CHECKING:
    from matplotlib.figure import Figure

QUANTITY = {"displacement": "u", "velocity": "v", "acceleration": "a"}
CAPTIONS = {
    "displacement": "displacement response",
    "velocity": "velocity response",
    "acceleration": "acceleration response",
    "load": "applied load",
    "phase_portrait": "phase portrait (velocity against displacement)",
    "energy": "energy balance",
    "decomposition": "transient and steady-state parts of the displacement",
    "modes": "mode shapes",
}
Results = list[Any]  # RunResult[TimeHistoryDetail]


def _series(detail, key: str) -> np.ndarray:
    """Values drawn for ``u``, ``v`` or ``a``; under ground motion the acceleration drawn is the total one."""
    if key == "a" and detail.ground is not None:
        return detail.a + detail.ground[:, None]
    return getattr(detail, key)


def _legend_label(res, results: Results) -> str | None:
    return res.label if len(results) > 1 else None


def _draw_quantity(fig: Figure, case, results: Results, units: Units, plot: str) -> None:
    key = QUANTITY[plot]
    lab = axis_labels(units)
    first = results[0].detail
    if key == "a" and first.ground is not None:
        lab["a"] = lab["a"].replace("Acceleration a", "Total acceleration a_total")
    if first.n == 1:
        _draw_one_dof(fig, case, results, lab, key, plot)
        return
    dofs = dof_panels(first.n)
    axes = fig.subplots(len(dofs), 1, sharex=True, squeeze=False)[:, 0]
    fig.set_figheight(min(1.5 * len(dofs) + 0.7, 9.5))
    for ax, j in zip(axes, dofs, strict=True):
        for res in results:
            ax.plot(res.detail.t, _series(res.detail, key)[:, j], label=_legend_label(res, results))
        _draw_overlays(ax, first, plot, j)
        name = "a_total" if key == "a" and first.ground is not None else key
        ax.set_ylabel(f"{name}{j + 1} [{lab[key].split('[')[1]}")
        finish_axes(ax, case.xlim, ax is axes[0])
    axes[-1].set_xlabel(lab["t"])


def _draw_one_dof(fig: Figure, case, results: Results, lab: dict[str, str], key: str, plot: str) -> None:
    stack = case.layout == "stack" and len(results) > 1
    axes = fig.subplots(len(results) if stack else 1, 1, sharex=True, squeeze=False)[:, 0]
    if stack:
        fig.set_figheight(min(1.7 * len(results) + 0.6, 9.0))
    for i, res in enumerate(results):
        ax = axes[i if stack else 0]
        ax.plot(res.detail.t, _series(res.detail, key)[:, 0], label=_legend_label(res, results))
        ax.set_ylabel(lab[key])
        if stack:
            ax.set_title(res.label, loc="left")
    for i, res in enumerate(results if stack else results[:1]):
        _draw_overlays(axes[i], res.detail, plot, 0)
        finish_axes(axes[i], case.xlim, True)
    axes[-1].set_xlabel(lab["t"])


def _draw_overlays(ax, detail, plot: str, dof: int) -> None:
    """Series from overlay tables, dashed, over a response axes."""
    drawn = False
    for overlay in detail.overlays:
        if overlay.plot == plot:
            values = overlay.values
            column = values[:, dof] if values.shape[1] > 1 else values[:, 0]
            ax.plot(overlay.t, column, "k--", lw=1.0, label=overlay.label)
            drawn = True
    first = ax.get_lines()[0]
    if drawn and first.get_label().startswith("_"):
        first.set_label("computed (this report)")


def _draw_load(fig: Figure, case, results: Results, units: Units) -> None:
    lab = axis_labels(units)
    ax = fig.subplots()
    if not any(key.startswith(("loading", "time")) for r in results for key in r.params):
        results = results[:1]  # the runs differ in the system only: one load, drawn once, no legend
    for res in results:
        d = res.detail
        if d.ground is not None:
            ax.plot(d.t, d.ground, label=_legend_label(res, results))
            ax.set_ylabel(lab["ag"])
            continue
        p = d.p
        for j in range(p.shape[1]):
            if np.any(p[:, j]):
                name = res.label if p.shape[1] == 1 else f"p{j + 1}" + (f", {res.label}" if len(results) > 1 else "")
                ax.plot(d.t, p[:, j], label=name if (len(results) > 1 or p.shape[1] > 1) else None)
        ax.set_ylabel(lab["p"])
    ax.set_xlabel(lab["t"])
    finish_axes(ax, case.xlim, True)


def _draw_phase(fig: Figure, case, results: Results, units: Units) -> None:
    lab = axis_labels(units)
    n = results[0].detail.n
    dofs = dof_panels(n)[:4]
    axes = fig.subplots(1, len(dofs), squeeze=False)[0]
    for ax, j in zip(axes, dofs, strict=True):
        for res in results:
            ax.plot(res.detail.u[:, j], res.detail.v[:, j], label=_legend_label(res, results))
        ax.set_xlabel(lab["u"] if n == 1 else f"u{j + 1}")
        ax.set_ylabel(lab["v"] if n == 1 else f"v{j + 1}")
        if ax is axes[0] and len(results) > 1:
            place_legend(ax)


def _per_run_panels(fig: Figure, case, results: Results, units: Units, ylabel: str, draw: Callable) -> None:
    """One axes per run (at most six), stacked, titled with the run's label when there are several."""
    lab = axis_labels(units)
    shown = results[:6]
    axes = fig.subplots(len(shown), 1, sharex=True, squeeze=False)[:, 0]
    fig.set_figheight(min(1.8 * len(shown) + 0.8, 9.5))
    for ax, res in zip(axes, shown, strict=True):
        draw(ax, res.detail)
        ax.set_ylabel(lab[ylabel])
        if len(shown) > 1:
            ax.set_title(res.label, loc="left")
        finish_axes(ax, case.xlim, ax is axes[0])
    axes[-1].set_xlabel(lab["t"])


def _draw_energy(fig: Figure, case, results: Results, units: Units) -> None:
    def draw(ax, d) -> None:
        e = d.energy
        ax.plot(d.t, e.kinetic, label="kinetic")
        ax.plot(d.t, e.strain, label="strain")
        ax.plot(d.t, e.dissipated, label="dissipated")
        ax.plot(d.t, e.input, "k--", label="input + initial")

    _per_run_panels(fig, case, results, units, "E", draw)


def _draw_decomposition(fig: Figure, case, results: Results, units: Units) -> None:
    def draw(ax, d) -> None:
        u, steady = d.u[:, 0], d.steady[:, 0]
        ax.plot(d.t, u, label="total")
        ax.plot(d.t, steady, "--", label="steady state")
        ax.plot(d.t, u - steady, ":", label="transient")

    _per_run_panels(fig, case, results, units, "u", draw)


def _quantity_drawer(plot: str) -> Callable:
    return lambda fig, case, results, units: _draw_quantity(fig, case, results, units, plot)


DRAWERS = {
    **{plot: _quantity_drawer(plot) for plot in QUANTITY},
    "load": _draw_load,
    "phase_portrait": _draw_phase,
    "energy": _draw_energy,
    "decomposition": _draw_decomposition,
}


def many_run_figures(case, ids: tuple[str, ...]) -> list[tuple[str, tuple[str, ...]]]:
    """The figures of a case with many runs: peaks per run, then per listed plot its envelope view."""
    kinds = [("peaks", ids)]
    for plot in case.figure_plots:
        kinds.append((f"envelope_{plot}" if plot in QUANTITY else plot, ids))
    return kinds


def extreme_runs(results: Results, key: str = "u") -> list:
    """The runs with the largest and the smallest peak of ``key`` (of any DoF), largest first."""

    def peak(res) -> float:
        return max(p.value for name, p in res.peaks.items() if name.rstrip("0123456789") == key)

    ordered = sorted(results, key=peak)
    return [ordered[-1], ordered[0]] if len(ordered) > 1 else ordered


def _draw_peaks(fig: Figure, case, results: Results, units: Units) -> None:
    """Peak of each listed response quantity of each run, against the run (or the single swept value)."""
    lab = axis_labels(units)
    keys = [QUANTITY[p] for p in case.figure_plots if p in QUANTITY] or ["u"]
    axes = fig.subplots(len(keys), 1, sharex=True, squeeze=False)[:, 0]
    fig.set_figheight(min(1.8 * len(keys) + 1.0, 9.0))
    swept = list(results[0].params)
    numeric = len(swept) == 1 and all(isinstance(r.params[swept[0]], int | float) for r in results)
    x = [r.params[swept[0]] for r in results] if numeric else list(range(1, len(results) + 1))
    for ax, key in zip(axes, keys, strict=True):
        peaks = [max(p.value for name, p in r.peaks.items() if name.rstrip("0123456789") == key) for r in results]
        ax.plot(x, peaks, "o", ms=3)
        top = int(np.argmax(peaks))
        ax.plot([x[top]], [peaks[top]], "o", ms=6, mfc="none", color="C3")
        ax.set_title(f"largest: {results[top].label} ({peaks[top]:.4g})", loc="left")
        ax.set_ylabel(f"max |{key}| [{lab[key].split('[')[1]}")
    axes[-1].set_xlabel(swept[0] if numeric else f"Run (1 to {len(results)}, in sweep order)")


def _draw_envelope(fig: Figure, case, results: Results, units: Units, plot: str) -> None:
    """The band every run's response stays within, with the runs of largest and smallest peak drawn in it."""
    key = QUANTITY[plot]
    lab = axis_labels(units)
    n = results[0].detail.n
    dofs = dof_panels(n)
    axes = fig.subplots(len(dofs), 1, sharex=True, squeeze=False)[:, 0]
    if len(dofs) > 1:
        fig.set_figheight(min(1.5 * len(dofs) + 0.7, 9.5))
    grid = results[0].detail.t
    for ax, j in zip(axes, dofs, strict=True):
        lo = np.full(grid.size, np.inf)
        hi = np.full(grid.size, -np.inf)
        for res in results:
            values = np.interp(grid, res.detail.t, _series(res.detail, key)[:, j])
            lo, hi = np.minimum(lo, values), np.maximum(hi, values)
        ax.fill_between(grid, lo, hi, color="#c6d4e1", lw=0, label=f"envelope of {len(results)} runs")
        for res, color in zip(extreme_runs(results, key), ("C3", "k"), strict=False):
            ax.plot(res.detail.t, _series(res.detail, key)[:, j], color=color, lw=0.5, alpha=0.8, label=res.label)
        ax.set_ylabel(lab[key] if n == 1 else f"{key}{j + 1} [{lab[key].split('[')[1]}")
        finish_axes(ax, case.xlim, ax is axes[0])
    axes[-1].set_xlabel(lab["t"])


CAPTIONS.update(
    {
        "peaks": "peak response of each run",
        **{
            f"envelope_{p}": f"{CAPTIONS[p]}: envelope of all runs, the runs of largest and smallest peak"
            for p in QUANTITY
        },
    }
)
DRAWERS.update(
    {
        "peaks": _draw_peaks,
        **{f"envelope_{p}": (lambda plot: lambda f, c, r, u: _draw_envelope(f, c, r, u, plot))(p) for p in QUANTITY},
    }
)
