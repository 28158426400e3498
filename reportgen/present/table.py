"""A numbered result table of the report: caption, header and rows of text."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from reportgen.present.numbers import fmt_column

_NUMERIC = re.compile(r"[−+-]?(\d[\d ,.]*)?(\.\d+)?([eE×][^ ]*)?( ?%)?|∞|yes|no")

MAX_ROWS = 60
"""Rows a result table shows at most; the rest are in the CSV files."""


def _looks_numeric(cell: str) -> bool:
    """A cell that shows a number (``1.234``, ``−5e-3``, ``12.5 %``, ``∞``)."""
    return bool(cell) and _NUMERIC.fullmatch(cell.strip()) is not None and any(ch.isdigit() or ch == "∞" for ch in cell)


@dataclass
class ReportTable:
    """A numbered table: caption, header and rows of text (long tables end with a pointer to the data).

    Attributes
    ----------
    caption : str
    header : list of str
    rows : list of list of str
        Cells given as floats are formatted here, a column at a time (``fmt_column``: round-off of
        zero is printed as 0).
    number : str
        ``<chapter>.<n>``, set when the report is numbered.
    anchor : str
        HTML id, set with the number.
    """

    caption: str
    header: list[str]
    rows: list[list[str]]
    number: str = ""
    anchor: str = ""
    numeric: list[bool] = field(default_factory=list)
    """Per column: whether it holds numbers (right-aligned in the report)."""

    def __post_init__(self) -> None:
        if any(not isinstance(c, str) for row in self.rows for c in row):
            width = max((len(row) for row in self.rows), default=0)
            columns = [fmt_column([row[j] if j < len(row) else "" for row in self.rows]) for j in range(width)]
            self.rows = [[columns[j][i] for j in range(len(row))] for i, row in enumerate(self.rows)]
        if not self.numeric:
            self.numeric = [
                bool(column) and all(_looks_numeric(c) for c in column if c not in ("", "—"))
                for column in ([row[j] for row in self.rows if j < len(row)] for j in range(len(self.header)))
            ]
        if len(self.rows) > MAX_ROWS:
            hidden = len(self.rows) - MAX_ROWS
            self.rows = self.rows[:MAX_ROWS] + [
                [f"… {hidden} more rows in the CSV data"] + [""] * (len(self.header) - 1)
            ]
