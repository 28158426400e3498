"""What a result looks like on the page: number formatting, result tables and figure style.

Imports no other layer of reportgen but the study model's units, so that the analyses
(which own their tables and figures) and the report (which numbers and lays them out)
share one look.
"""

from reportgen.present.numbers import fmt
from reportgen.present.style import (
    axis_labels,
    dof_panels,
    figure_bytes,
    finish_axes,
    label_guides,
    place_legend,
)
from reportgen.present.table import ReportTable

__all__ = [
    "ReportTable",
    "axis_labels",
    "dof_panels",
    "figure_bytes",
    "finish_axes",
    "fmt",
    "label_guides",
    "place_legend",
]
