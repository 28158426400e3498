"""A numbered result table of the report: caption, header and rows of text."""

from __future__ import annotations

from dataclasses import dataclass

MAX_ROWS = 60
"""Rows a result table shows at most; the rest are in the CSV files."""


@dataclass
class ReportTable:
    """A numbered table: caption, header and rows of text (long tables end with a pointer to the data).

    Attributes
    ----------
    caption : str
    header : list of str
    rows : list of list of str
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

    def __post_init__(self) -> None:
        if len(self.rows) > MAX_ROWS:
            hidden = len(self.rows) - MAX_ROWS
            self.rows = self.rows[:MAX_ROWS] + [
                [f"… {hidden} more rows in the CSV data"] + [""] * (len(self.header) - 1)
            ]
