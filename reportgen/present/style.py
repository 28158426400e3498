"""The look of every figure: matplotlib settings, axis labels, legends, panels and file output.

Figures are :class:`matplotlib.figure.Figure` objects on the Agg canvas (no pyplot state),
drawn inside an ``rc_context`` so no setting leaks between figures. PNG and SVG carry no
date or version, and SVG ids come from a fixed salt, so files are byte-identical between builds.
"""

from __future__ import annotations

import io
from collections.abc import Callable
from typing import TYPE_CHECKING

from reportgen.study.document import Units

if TYPE_CHECKING:
    from matplotlib.figure import Figure

STYLE = {
    "font.size": 9,
    "axes.grid": True,
    "grid.alpha": 0.35,
    "axes.titlesize": 9,
    "legend.fontsize": 8,
    "legend.framealpha": 0.85,
    "lines.linewidth": 1.2,
    "svg.hashsalt": "reportgen",
    "svg.fonttype": "path",
    "figure.dpi": 100,
}
MAX_PANELS = 8
"""Degrees of freedom drawn one panel each at most; beyond, five representative ones."""


def figure_bytes(draw: Callable[[Figure], None], fmt: str, dpi: int) -> bytes:
    """Draw into a new figure of the report's size and return the PNG or SVG file."""
    import matplotlib  # imported when a figure is drawn (a cached build draws none)
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    with matplotlib.rc_context(STYLE):
        fig = Figure(figsize=(6.6, 3.6), layout="constrained")
        FigureCanvasAgg(fig)
        draw(fig)
        buf = io.BytesIO()
        if fmt == "svg":
            fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
        else:
            fig.savefig(buf, format="png", dpi=dpi, metadata={"Software": None})
    return buf.getvalue()


def axis_labels(units: Units) -> dict[str, str]:
    """Axis labels of the time-history quantities in the study's units."""
    length, time, force = units.length, units.time, units.force
    return {
        "t": f"Time t [{time}]",
        "u": f"Displacement u [{length}]",
        "v": f"Velocity v [{length}/{time}]",
        "a": f"Acceleration a [{length}/{time}²]",
        "p": f"Force p [{force}]",
        "ag": f"Ground acceleration a_g [{length}/{time}²]",
        "E": f"Energy [{force}·{length}]",
    }


def finish_axes(ax, xlim: tuple[float, float] | list[float] | None, legend: bool) -> None:
    """Apply the case's zoom and show a legend when the axes has labelled lines."""
    if xlim is not None:
        ax.set_xlim(*xlim)
    if legend and ax.get_legend_handles_labels()[0]:
        ax.legend(loc="best")


def dof_panels(n: int) -> list[int]:
    """The 0-based DoFs drawn one panel each: all up to MAX_PANELS, else five spread over the system."""
    return list(range(n)) if n <= MAX_PANELS else sorted({0, n // 4, n // 2, (3 * n) // 4, n - 1})
