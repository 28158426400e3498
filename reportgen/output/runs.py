"""What a run contributes to OUT, made where the run is solved: its CSV and its workbook sheet."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reportgen.analyses import RunResult
from reportgen.output.data import column_texts, csv_from_texts
from reportgen.output.xlsx import sheet_xml


@dataclass(frozen=True)
class RunFiles:
    """The data of one run as written into OUT.

    Attributes
    ----------
    csv : bytes or None
        ``data/<run-id>.csv``.
    sheet : bytes or None
        The run's worksheet of results.xlsx.
    """

    csv: bytes | None
    sheet: bytes | None


def run_files(result: RunResult, csv: bool, sheet: bool) -> RunFiles:
    """The CSV and the worksheet of a run, from one text form of its numbers."""
    if not (csv or sheet):
        return RunFiles(None, None)
    names, texts = list(result.columns), column_texts(result.columns)
    finite = all(np.all(np.isfinite(c)) for c in result.columns.values())
    return RunFiles(csv_from_texts(names, texts) if csv else None, sheet_xml(names, texts, finite) if sheet else None)
