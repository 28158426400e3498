"""Tables of time and value columns from ``.xlsx`` (openpyxl) or ``.csv`` files.

A table has an optional header row (the first non-empty row, if any of its cells is not
a number), then one row per sample. Columns are chosen by header name or 1-based index.
Formula cells are read through their cached values (what Excel or LibreOffice computed
when the file was saved); a formula with no cached value is an error, not a zero.
"""

from __future__ import annotations

import csv
import hashlib
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from openpyxl.utils import get_column_letter


class DataFileError(ValueError):
    """A data file that cannot be used; the message names file, sheet, row and column."""


@dataclass(frozen=True)
class Table:
    """Columns of a table.

    Attributes
    ----------
    time : ndarray (N,)
        First chosen column, strictly increasing.
    values : ndarray (N, k)
        The other chosen columns.
    names : tuple of str
        Header names (or ``column n``) of the value columns.
    source : str
        ``file`` or ``file [sheet]``, for messages and the report.
    sha256 : str
    """

    time: np.ndarray
    values: np.ndarray
    names: tuple[str, ...]
    source: str
    sha256: str


def _is_number(value: Any) -> bool:
    if isinstance(value, bool):
        return False
    if isinstance(value, int | float):
        return True
    if isinstance(value, str):
        try:
            float(value)
        except ValueError:
            return False
        return True
    return False


def _xlsx_rows(path: Path, sheet: str | None) -> tuple[list[list[Any]], str, Any]:
    from openpyxl import load_workbook

    try:
        book = load_workbook(path, read_only=True, data_only=True)
    except Exception as exc:  # openpyxl raises many types for a damaged file
        raise DataFileError(f"{path.name}: cannot be read as an .xlsx workbook ({exc})") from None
    try:
        if sheet is None:
            ws = book.worksheets[0]
        elif sheet in book.sheetnames:
            ws = book[sheet]
        else:
            raise DataFileError(f"{path.name}: no sheet {sheet!r} (sheets: {', '.join(book.sheetnames)})")
        rows = [list(r) for r in ws.iter_rows(values_only=True)]
        return rows, f"{path.name} [{ws.title}]", ws.title
    finally:
        book.close()


def _formula_at(path: Path, sheet_title: str, row: int, col: int) -> str | None:
    from openpyxl import load_workbook

    book = load_workbook(path, read_only=True, data_only=False)
    try:
        for r, values in enumerate(book[sheet_title].iter_rows(values_only=True), start=1):
            if r == row:
                value = values[col - 1] if col - 1 < len(values) else None
                return value if isinstance(value, str) and value.startswith("=") else None
    finally:
        book.close()
    return None


def _csv_rows(path: Path) -> list[list[Any]]:
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        text = path.read_text(encoding="latin-1")
    except OSError as exc:
        raise DataFileError(f"{path.name}: cannot be read ({exc.strerror})") from None
    try:
        dialect = csv.Sniffer().sniff(text[:4096], delimiters=",;\t")
    except csv.Error:
        dialect = csv.excel
    return [[cell.strip() if cell.strip() else None for cell in row] for row in csv.reader(text.splitlines(), dialect)]


def read_table(path: Path, sheet: str | None = None, columns: list[str | int] | None = None) -> Table:
    """Read a time column and value column(s) from ``path`` (.xlsx or .csv)."""
    if not path.exists():
        raise DataFileError(f"{path}: no such file")
    suffix = path.suffix.lower()
    sheet_title = None
    if suffix in (".xlsx", ".xlsm"):
        rows, source, sheet_title = _xlsx_rows(path, sheet)
        cell = lambda r, c: f"cell {get_column_letter(c)}{r}"  # noqa: E731
    elif suffix == ".csv":
        if sheet is not None:
            raise DataFileError(f"{path.name}: a CSV file has no sheets (remove sheet: {sheet!r})")
        rows, source = _csv_rows(path), path.name
        cell = lambda r, c: f"line {r}, column {c}"  # noqa: E731
    else:
        raise DataFileError(f"{path.name}: unsupported table format {suffix!r} (use .xlsx or .csv)")
    digest = hashlib.sha256(path.read_bytes()).hexdigest()
    # drop leading and trailing empty rows, keep the 1-based row numbers
    numbered = [(i, r) for i, r in enumerate(rows, start=1) if any(v is not None for v in r)]
    if not numbered:
        raise DataFileError(f"{source}: the table is empty")
    first_row, first = numbered[0]
    header = None
    if any(v is not None and not _is_number(v) for v in first):
        header = [None if v is None else str(v).strip() for v in first]
        numbered = numbered[1:]
    width = max(len(r) for _, r in numbered) if numbered else len(first)
    chosen = columns if columns is not None else [1, 2]
    indices: list[int] = []
    for spec in chosen:
        if isinstance(spec, int):
            if spec > width:
                raise DataFileError(f"{source}: column {spec} is past the last column ({width})")
            indices.append(spec)
        else:
            if header is None or spec not in header:
                names = ", ".join(repr(h) for h in (header or []) if h) or "none: the first row holds numbers"
                raise DataFileError(f"{source}: no column named {spec!r} in the header row {first_row} ({names})")
            indices.append(header.index(spec) + 1)
    if len(numbered) < 2:
        raise DataFileError(f"{source}: needs at least two rows of data, found {len(numbered)}")
    data = np.empty((len(numbered), len(indices)))
    for i, (r, row) in enumerate(numbered):
        for j, c in enumerate(indices):
            value = row[c - 1] if c - 1 < len(row) else None
            if value is None:
                formula = _formula_at(path, sheet_title, r, c) if sheet_title is not None else None
                if formula:
                    raise DataFileError(
                        f"{source}, {cell(r, c)}: formula {formula} has no cached value "
                        "(open and save the file in Excel or LibreOffice so that its value is stored)"
                    )
                raise DataFileError(f"{source}, {cell(r, c)}: empty cell in the data")
            if not _is_number(value):
                raise DataFileError(f"{source}, {cell(r, c)}: {value!r} is not a number")
            number = float(value)
            if not math.isfinite(number):
                raise DataFileError(f"{source}, {cell(r, c)}: {value!r} is not a finite number")
            data[i, j] = number
    time = data[:, 0]
    steps = np.diff(time)
    if np.any(steps <= 0):
        k = int(np.argmax(steps <= 0))
        r = numbered[k + 1][0]
        raise DataFileError(
            f"{source}, {cell(r, indices[0])}: time must increase strictly ({time[k + 1]:g} follows {time[k]:g})"
        )
    names = tuple(
        (header[c - 1] if header and c - 1 < len(header) and header[c - 1] else f"column {c}") for c in indices[1:]
    )
    return Table(time, data[:, 1:], names, source, digest)
