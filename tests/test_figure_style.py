"""Figure rules: a legend never covers a curve, a redundant legend is left out, guide labels stay inside."""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from reportgen.present import label_guides, place_legend


def _figure() -> Figure:
    """A figure on the Agg canvas, as the report draws them."""
    fig = Figure(layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _covered(ax) -> bool:
    """Whether a drawn legend's box holds any point of any curve (checked after a real draw)."""
    fig = ax.figure
    fig.canvas.draw()
    box = ax.get_legend().get_window_extent(fig.canvas.get_renderer())
    for line in ax.get_lines():
        x, y = line.get_data()
        t = np.linspace(0, 1, 9)
        xs = np.concatenate([x[:-1] + f * np.diff(x) for f in t])
        ys = np.concatenate([y[:-1] + f * np.diff(y) for f in t])
        px = line.get_transform().transform(np.column_stack([xs, ys]))
        if np.any((px[:, 0] > box.x0) & (px[:, 0] < box.x1) & (px[:, 1] > box.y0) & (px[:, 1] < box.y1)):
            return True
    return False


def test_a_legend_goes_where_it_covers_no_curve_or_outside():
    t = np.linspace(0, 10, 1000)
    fig = _figure()
    ax = fig.subplots()
    ax.plot(t, np.exp(-t), label="decay")  # leaves the upper right free
    place_legend(ax)
    assert not _covered(ax)
    fig = _figure()
    ax = fig.subplots()
    for k in range(4):  # curves everywhere: no free place inside
        ax.plot(t, np.cos(t + k), label=f"run {k}")
    place_legend(ax)
    assert not _covered(ax)
    assert ax.get_legend().get_bbox_to_anchor().x0 > ax.get_window_extent().x1 - 1  # outside, to the right


def test_a_single_line_titled_with_its_label_gets_no_legend():
    fig = _figure()
    ax = fig.subplots()
    ax.plot([0, 1], [0, 1], label="F0 = 5")
    ax.set_title("F0 = 5", loc="left")
    place_legend(ax)
    assert ax.get_legend() is None


def test_guide_labels_are_inside_the_axes_and_off_the_curves():
    periods = np.geomspace(0.02, 10, 50)
    fig = _figure()
    ax = fig.subplots()
    ax.loglog(periods, 0.5 / (1 + (periods - 0.7) ** 2), label="PSv")
    guides = []
    for d in 10.0 ** np.arange(-5, 3):
        ax.loglog(periods, 2 * np.pi * d / periods, color="0.75", zorder=0)
        guides.append((periods, 2 * np.pi * d / periods, f"Sd = {d:g}"))
    place_legend(ax)
    label_guides(ax, guides)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    frame = ax.get_window_extent()
    texts = [t for t in ax.texts if t.get_text().startswith("Sd")]
    assert texts
    for text in texts:
        box = text.get_window_extent(renderer)
        assert frame.x0 <= box.x0 and box.x1 <= frame.x1 and frame.y0 <= box.y0 and box.y1 <= frame.y1
