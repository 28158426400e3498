"""Tables of time and value columns from workbooks (.xlsx, .xlsm, .xls, .ods) or ``.csv`` files.

A table has an optional header row (the first non-empty row, if any of its cells is not
a number), then one row per sample. Columns are chosen by header name or 1-based index.
Workbooks are read by python-calamine; formula cells through their cached values (what
Excel or LibreOffice computed when the file was saved), and a formula with no cached value
is an error, not a zero. Numbers are plain decimals (``1.5``, ``-2e-3``): ``1_000`` or
``1,5`` are refused, not guessed.
"""

from __future__ import annotations

import csv
import hashlib
import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from io import BytesIO
from pathlib import Path
from typing import Any

import numpy as np

from reportgen.inputs.files import DataFileError, check_inflated, column_letter, read_checked
from reportgen.limits import DEFAULT, Limits

WORKBOOKS = (".xlsx", ".xlsm", ".xls", ".ods")
"""Workbook formats read by python-calamine (``.xls`` is the only one not a zip archive)."""
_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?|[+-]?(inf|infinity|nan)", re.IGNORECASE)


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
    notes : tuple of str
        How the file was read where it could have been read otherwise (CSV encoding, separator).
    """

    time: np.ndarray
    values: np.ndarray
    names: tuple[str, ...]
    source: str
    sha256: str
    notes: tuple[str, ...] = ()


def _is_number(value: Any) -> bool:
    if isinstance(value, bool):
        return False
    if isinstance(value, int | float):
        return True
    return isinstance(value, str) and _NUMBER.fullmatch(value.strip()) is not None


@dataclass(frozen=True)
class _Cells:
    """A sheet's cells as read: rows (None for empty), its name for messages, how to name a cell."""

    rows: list[list[Any]]
    source: str
    cell: Callable[[int, int], str]
    notes: tuple[str, ...] = ()
    formula_at: Callable[[int, int], str | None] = lambda r, c: None


def _workbook_cells(path: Path, data: bytes, sheet: str | None, limits: Limits) -> _Cells:
    from python_calamine import CalamineError, CalamineWorkbook

    if path.suffix.lower() != ".xls":
        check_inflated(data, path.name, limits)
    try:
        book = CalamineWorkbook.from_filelike(BytesIO(data))
        names = book.sheet_names
        if sheet is not None and sheet not in names:
            raise DataFileError(f"{path.name}: no sheet {sheet!r} (sheets: {', '.join(names)})")
        ws = book.get_sheet_by_name(sheet if sheet is not None else names[0])
        if ws.total_height > limits.rows:
            raise DataFileError(f"{path.name} [{ws.name}]: " + limits.exceeded("rows", ws.total_height, "rows"))
        rows = [[None if v == "" else v for v in row] for row in ws.to_python(skip_empty_area=False)]
    except (CalamineError, IndexError) as exc:
        raise DataFileError(f"{path.name}: cannot be read as a workbook ({exc})") from None
    title = ws.name
    formula_at = (lambda r, c: _formula_at(path, title, r, c)) if path.suffix.lower() in (".xlsx", ".xlsm") else None
    return _Cells(rows, f"{path.name} [{title}]", _cell_name, formula_at=formula_at or (lambda r, c: None))


def _cell_name(r: int, c: int) -> str:
    return f"cell {column_letter(c)}{r}"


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


def _csv_cells(path: Path, data: bytes, limits: Limits) -> _Cells:
    notes = []
    if data.startswith(b"\xef\xbb\xbf"):
        notes.append("read as UTF-8 text with a byte-order mark")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        text = data.decode("latin-1")
        notes.append("read as Latin-1 text (it is not UTF-8)")
    lines = text.splitlines()
    if len(lines) > limits.rows + 1:
        raise DataFileError(f"{path.name}: " + limits.exceeded("rows", len(lines), "lines"))
    try:
        dialect = csv.Sniffer().sniff("\n".join(lines[:50]), delimiters=",;\t")
    except csv.Error:
        dialect = csv.excel
    if dialect.delimiter != ",":
        notes.append(
            "read with fields separated by " + ("tabs" if dialect.delimiter == "\t" else f"'{dialect.delimiter}'")
        )
    rows = [[cell.strip() if cell.strip() else None for cell in row] for row in csv.reader(lines, dialect)]
    return _Cells(rows, path.name, lambda r, c: f"line {r}, column {c}", tuple(notes))


def _cells(path: Path, data: bytes, sheet: str | None, limits: Limits) -> _Cells:
    suffix = path.suffix.lower()
    if suffix in WORKBOOKS:
        return _workbook_cells(path, data, sheet, limits)
    if suffix == ".csv":
        if sheet is not None:
            raise DataFileError(f"{path.name}: a CSV file has no sheets (remove sheet: {sheet!r})")
        return _csv_cells(path, data, limits)
    raise DataFileError(f"{path.name}: unsupported table format {suffix!r} (use .xlsx, .xlsm, .xls, .ods or .csv)")


def _columns(
    cells: _Cells, numbered: list[tuple[int, list[Any]]], columns: list[str | int] | None
) -> tuple[list[str | None] | None, list[int], list[tuple[int, list[Any]]]]:
    """The header (if any), the 1-based indices of the chosen columns, and the data rows."""
    source = cells.source
    first_row, first = numbered[0]
    header = None
    if any(v is not None and not _is_number(v) for v in first):
        header = [None if v is None else str(v).strip() for v in first]
        numbered = numbered[1:]
    width = max(len(r) for _, r in numbered) if numbered else len(first)
    indices: list[int] = []
    for spec in columns if columns is not None else [1, 2]:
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
    return header, indices, numbered


def _plain_numbers(numbered: list[tuple[int, list[Any]]], c: int) -> np.ndarray | None:
    """Column ``c`` (1-based) as floats when every cell is a finite int or float (the common case), else None."""
    try:
        values = [row[c - 1] for _, row in numbered]
    except IndexError:
        return None
    if any(type(v) not in (float, int) for v in values):
        return None
    column = np.array(values, dtype=float)
    return column if np.all(np.isfinite(column)) else None


def _numbers(
    cells: _Cells, numbered: list[tuple[int, list[Any]]], indices: list[int], converted: dict[int, np.ndarray]
) -> np.ndarray:
    for c in indices:  # each column of the sheet converted once, whatever the number of selections
        if c not in converted:
            converted[c] = _plain_numbers(numbered, c)
    plain = [converted[c] for c in indices]
    if all(p is not None for p in plain):
        return np.column_stack(plain)  # type: ignore[arg-type]
    data = np.empty((len(numbered), len(indices)))
    for i, (r, row) in enumerate(numbered):
        for j, c in enumerate(indices):
            value = row[c - 1] if c - 1 < len(row) else None
            where = f"{cells.source}, {cells.cell(r, c)}"
            if value is None:
                formula = cells.formula_at(r, c)
                if formula:
                    raise DataFileError(
                        f"{where}: formula {formula} has no cached value "
                        "(open and save the file in Excel or LibreOffice so that its value is stored)"
                    )
                raise DataFileError(f"{where}: empty cell in the data")
            if not _is_number(value):
                raise DataFileError(f"{where}: {value!r} is not a number")
            number = float(value)
            if not math.isfinite(number):
                raise DataFileError(f"{where}: {value!r} is not a finite number")
            data[i, j] = number
    return data


def _sheet_rows(
    path: Path, data: bytes, digest: str, sheet: str | None, limits: Limits, sheets: dict
) -> tuple[_Cells, list[tuple[int, list[Any]]], dict[int, np.ndarray]]:
    """A sheet's cells, its non-empty rows (1-based numbers kept) and the columns converted so far,
    parsed once per content and sheet."""
    key = (digest, path.name, path.suffix.lower(), sheet)
    if key not in sheets:
        cells = _cells(path, data, sheet, limits)
        numbered = [(i, r) for i, r in enumerate(cells.rows, start=1) if any(v is not None for v in r)]
        sheets[key] = (cells, numbered, {})
    return sheets[key]


def parse_table(
    path: Path,
    data: bytes,
    digest: str,
    sheet: str | None,
    columns: list[str | int] | None,
    limits: Limits = DEFAULT,
    sheets: dict | None = None,
) -> Table:
    """The chosen columns of a table whose file holds ``data`` (SHA-256 ``digest``).

    ``sheets`` keeps parsed sheets between calls, so that many column choices cost one parse.
    """
    cells, numbered, converted = _sheet_rows(path, data, digest, sheet, limits, {} if sheets is None else sheets)
    if not numbered:
        raise DataFileError(f"{cells.source}: the table is empty")
    header, indices, numbered = _columns(cells, numbered, columns)
    values = _numbers(cells, numbered, indices, converted)
    time = values[:, 0]
    steps = np.diff(time)
    if np.any(steps <= 0):
        k = int(np.argmax(steps <= 0))
        where = f"{cells.source}, {cells.cell(numbered[k + 1][0], indices[0])}"
        raise DataFileError(f"{where}: time must increase strictly ({time[k + 1]:g} follows {time[k]:g})")
    names = tuple(
        (header[c - 1] if header and c - 1 < len(header) and header[c - 1] else f"column {c}") for c in indices[1:]
    )
    return Table(time, values[:, 1:], names, cells.source, digest, cells.notes)


def read_table(
    path: Path, sheet: str | None = None, columns: list[str | int] | None = None, limits: Limits = DEFAULT
) -> Table:
    """Read a time column and value column(s) from ``path`` (a workbook or .csv)."""
    raw = read_checked(path, limits)
    return parse_table(path, raw, hashlib.sha256(raw).hexdigest(), sheet, columns, limits)


@dataclass(frozen=True)
class CaseTable:
    """The rows of a case table: under a header of key paths, one run per row.

    Attributes
    ----------
    source : str
        ``file`` or ``file [sheet]``.
    header : list of (str, str)
        Each column's key path and the cell that names it.
    rows : list of dict
        Per row, the values given (an empty cell gives none), by key path, with the cell each came from.
    sha256 : str
    """

    source: str
    header: list[tuple[str, str]]
    rows: list[dict[str, tuple[Any, str]]]
    sha256: str


def _cell_value(value: Any) -> Any:
    """A case-table cell as a study value: numbers as numbers, ``a, b`` as a list, other text as text."""
    if isinstance(value, float) and value.is_integer() and abs(value) < 2**53:
        return int(value)
    if not isinstance(value, str):
        return value
    if "," in value:
        return [_cell_value(part.strip()) for part in value.split(",")]
    text = value.strip()
    if re.fullmatch(r"[+-]?\d+", text):
        return int(text)
    return float(text) if _is_number(text) else text


def read_case_table(path: Path, sheet: str | None, limits: Limits = DEFAULT) -> CaseTable:
    """Read a case table; errors name the file, sheet and cell."""
    raw = read_checked(path, limits)
    cells = _cells(path, raw, sheet, limits)
    numbered = [(i, r) for i, r in enumerate(cells.rows, start=1) if any(v is not None for v in r)]
    if len(numbered) < 2:
        raise DataFileError(f"{cells.source}: a case table needs a header row of key paths and at least one row")
    head_row, head = numbered[0]
    header = []
    for c, name in enumerate(head, start=1):
        if name is None:
            continue
        if not isinstance(name, str) or not name.strip():
            raise DataFileError(f"{cells.source}, {cells.cell(head_row, c)}: a header names a key path, got {name!r}")
        header.append((c, name.strip()))
    rows = []
    for r, row in numbered[1:]:
        given = {}
        for c, key in header:
            value = row[c - 1] if c - 1 < len(row) else None
            if value is not None:
                given[key] = (_cell_value(value), cells.cell(r, c))
        rows.append(given)
    refs = [(key, cells.cell(head_row, c)) for c, key in header]
    return CaseTable(cells.source, refs, rows, hashlib.sha256(raw).hexdigest())
