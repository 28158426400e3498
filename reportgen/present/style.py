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
    """Apply the case's zoom and show a legend when the axes has labelled lines (:func:`place_legend`)."""
    if xlim is not None:
        ax.set_xlim(*xlim)
    if legend:
        place_legend(ax)


LEGEND_PLACES = ("upper right", "upper left", "lower left", "lower right", "center right", "center left",
                 "upper center", "lower center")  # fmt: skip
"""Places inside the axes a legend may take, in order of preference."""


def place_legend(ax) -> None:
    """The axes' legend where it covers no data: the first free place inside, else outside to the right.

    No legend when there is nothing to tell: no labelled line, or a single line whose label is
    already the axes' title. Call after the data are drawn (and the limits set).
    """
    import numpy as np

    handles, labels = ax.get_legend_handles_labels()
    titles = {ax.get_title(loc) for loc in ("left", "center", "right")}
    if not handles or (len(labels) == 1 and labels[0] in titles):
        return
    ax.get_xlim(), ax.get_ylim()  # bring the autoscaled limits up to date: the pixel positions depend on them
    legend = ax.legend(loc="upper right")
    size = legend.get_window_extent()
    legend.remove()
    curves = [_densified(line) for line in ax.get_lines() if line.get_zorder() > 0]  # guide lines aside
    points = np.vstack(curves) if curves else np.zeros((0, 2))
    frame = ax.get_window_extent()
    pad = 0.5 * legend.get_texts()[0].get_fontsize() * ax.figure.dpi / 72.0  # borderaxespad, in pixels
    for place in LEGEND_PLACES:
        x0 = {"left": frame.x0 + pad, "right": frame.x1 - pad - size.width}.get(
            place.split()[-1], (frame.x0 + frame.x1 - size.width) / 2
        )
        y0 = {"upper": frame.y1 - pad - size.height, "lower": frame.y0 + pad}.get(
            place.split()[0], (frame.y0 + frame.y1 - size.height) / 2
        )
        inside = (points[:, 0] > x0) & (points[:, 0] < x0 + size.width)
        inside &= (points[:, 1] > y0) & (points[:, 1] < y0 + size.height)
        if not np.any(inside):
            ax.legend(loc=place)
            return
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)


def _densified(line):
    """A line's points in pixels, with points along each segment (a steep one crosses a box between vertices)."""
    import numpy as np

    xy = line.get_transform().transform(np.column_stack(line.get_data()).astype(float))
    if xy.shape[0] < 2:
        return xy
    return np.vstack([xy[:-1] + f * (xy[1:] - xy[:-1]) for f in np.linspace(0.0, 1.0, 9)])


def dof_panels(n: int) -> list[int]:
    """The 0-based DoFs drawn one panel each: all up to MAX_PANELS, else five spread over the system."""
    return list(range(n)) if n <= MAX_PANELS else sorted({0, n // 4, n // 2, (3 * n) // 4, n - 1})


LABEL_MARGIN = 0.05
"""Fraction of the axes kept free of guide labels along each edge (so none is clipped)."""


def label_guides(ax, guides: list[tuple[object, object, str]]) -> None:
    """Label guide lines ``(x, y, text)`` inside the axes, each where it is farthest from the data.

    Candidate places lie along each guide within the axes, ``LABEL_MARGIN`` from the edges; a place
    is scored by its distance (in axes fractions) to the nearest point of the axes' other lines, and
    places under the legend or an earlier label are excluded. Labels get a white box so the grid
    does not cross them. Call after the data and the legend are drawn.
    """
    import numpy as np

    to_axes = ax.transData + ax.transAxes.inverted()
    data = [to_axes.transform(np.column_stack(line.get_data())) for line in ax.get_lines() if line.get_zorder() > 0]
    points = np.vstack(data) if data else np.zeros((0, 2))
    blocked = []
    legend = ax.get_legend()
    if legend is not None:
        box = legend.get_window_extent().transformed(ax.transAxes.inverted())
        blocked.append((box.x0 - 0.06, box.y0 - 0.03, box.x1 + 0.06, box.y1 + 0.03))
    for x, y, text in guides:
        xs = np.geomspace(np.min(x), np.max(x), 400) if np.min(x) > 0 else np.linspace(np.min(x), np.max(x), 400)
        ys = np.interp(np.log(xs), np.log(np.asarray(x)), np.asarray(y)) if np.min(x) > 0 else np.interp(xs, x, y)
        cand = to_axes.transform(np.column_stack([xs, ys]))
        ok = np.all((cand > LABEL_MARGIN) & (cand < 1 - LABEL_MARGIN), axis=1)
        for x0, y0, x1, y1 in blocked:
            ok &= ~((cand[:, 0] > x0) & (cand[:, 0] < x1) & (cand[:, 1] > y0) & (cand[:, 1] < y1))
        if not np.any(ok):
            continue
        cand = cand[ok]
        if points.size:
            gap = np.min(np.hypot(cand[:, None, 0] - points[None, :, 0], cand[:, None, 1] - points[None, :, 1]), axis=1)
        else:
            gap = -np.abs(cand[:, 0] - 0.5)
        px, py = cand[int(np.argmax(gap))]
        ax.text(px, py, text, transform=ax.transAxes, fontsize=6, color="0.35", ha="center", va="center",
                bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.9}, zorder=1)  # fmt: skip
        blocked.append((px - 0.06, py - 0.025, px + 0.06, py + 0.025))
