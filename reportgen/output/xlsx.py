"""A streaming writer of results workbooks (.xlsx): numbers and text, one sheet at a time.

results.xlsx holds only plain cells, so it is written directly as SpreadsheetML (ECMA-376
part 1: a zip of a workbook part, one worksheet part per sheet, text as inline strings)
rather than through a general spreadsheet library: each sheet is streamed into the archive
as its run completes, so memory does not grow with the number of runs, and writing costs
about 0.3 µs a cell (openpyxl: 30 µs, XlsxWriter in constant-memory mode: 4.6 µs; measured
in ``benchmarks/bench_tabulated.py``). Archive entries carry a fixed timestamp, so the same
content gives the same bytes. Numbers are written as ``repr(float)``, the shortest text that
reads back to the same double; infinities and NaN (which a cell cannot hold) as text.
"""

from __future__ import annotations

import math
import zipfile
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import IO, Any
from xml.sax.saxutils import escape

from reportgen.inputs.files import column_letter

EXCEL_MAX_ROWS = 1_048_576
"""Rows of a worksheet at most (Excel's limit); longer data is cut there (the CSV holds all)."""
_FIXED_TIME = (1980, 1, 1, 0, 0, 0)
_MAIN = "http://schemas.openxmlformats.org/spreadsheetml/2006/main"
_REL = "http://schemas.openxmlformats.org/officeDocument/2006/relationships"
_PKG_REL = "http://schemas.openxmlformats.org/package/2006/relationships"
_SHEET_TYPE = "application/vnd.openxmlformats-officedocument.spreadsheetml.worksheet+xml"
_XML = '<?xml version="1.0" encoding="UTF-8" standalone="yes"?>\n'
_BAD_XML = dict.fromkeys([*range(0, 9), 11, 12, *range(14, 32)], None)


def sheet_title(name: str, used: set[str]) -> str:
    """A worksheet name Excel accepts (31 characters, no ``[]:*?/\\``), unique in ``used`` (lower case)."""
    base = "".join("-" if ch in "[]:*?/\\" else ch for ch in name)[:31] or "sheet"
    title, k = base, 2
    while title.lower() in used:
        suffix = f"~{k}"
        title = base[: 31 - len(suffix)] + suffix
        k += 1
    used.add(title.lower())
    return title


def _text_cell(ref: str, value: object) -> str:
    text = escape(str(value).translate(_BAD_XML))
    return f'<c r="{ref}" t="inlineStr"><is><t xml:space="preserve">{text}</t></is></c>'


def _cell(ref: str, value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return f'<c r="{ref}" t="b"><v>{int(value)}</v></c>'
    if isinstance(value, int | float) and math.isfinite(value):
        return f'<c r="{ref}"><v>{value!r}</v></c>'
    return _text_cell(ref, value)


class WorkbookWriter:
    """Writes an .xlsx into a binary file, sheet by sheet; :meth:`close` writes the workbook part.

    Sheets appear in the workbook in the order given by ``order`` at close (default: as added),
    so a summary computed last can still be the first sheet.
    """

    def __init__(self, fileobj: IO[bytes], reserved: Sequence[str] = (), owned: bool = False):
        self._file = fileobj if owned else None
        self._zip = zipfile.ZipFile(fileobj, "w", zipfile.ZIP_DEFLATED, compresslevel=1)
        self._sheets: list[str] = []
        self._used: set[str] = {r.lower() for r in reserved}
        self._reserved = set(reserved)

    @property
    def titles(self) -> list[str]:
        """Titles of the sheets added so far, in order."""
        return list(self._sheets)

    @classmethod
    def create(cls, path: Path, reserved: Sequence[str] = ()) -> WorkbookWriter:
        """A writer of a new file at ``path``, closed with the workbook."""
        return cls(open(path, "wb"), reserved, owned=True)

    def _release(self) -> None:
        if self._file is not None:
            self._file.close()

    def abandon(self) -> None:
        """Stop writing (the file is incomplete; its folder is discarded)."""
        self._zip.close()
        self._release()

    def _entry(self, name: str) -> zipfile.ZipInfo:
        info = zipfile.ZipInfo(name, _FIXED_TIME)
        info.compress_type = zipfile.ZIP_DEFLATED
        info._compresslevel = 1  # type: ignore[attr-defined]  (fast deflate: the sheets are mostly digits)
        info.external_attr = 0o600 << 16
        return info

    def _title(self, name: str) -> str:
        if name in self._reserved:
            self._reserved.discard(name)
            return name
        return sheet_title(name, self._used)

    def add_rows(self, name: str, rows: Iterable[Sequence[Any]]) -> str:
        """A sheet of rows of mixed cells (numbers, text, None for empty); returns its title."""
        title = self._title(name)
        with self._zip.open(self._entry(f"xl/worksheets/sheet{len(self._sheets) + 1}.xml"), "w") as out:
            out.write(f'{_XML}<worksheet xmlns="{_MAIN}"><sheetData>'.encode())
            letters: list[str] = []
            for r, row in enumerate(rows, start=1):
                if r > EXCEL_MAX_ROWS:
                    break
                while len(letters) < len(row):
                    letters.append(column_letter(len(letters) + 1))
                cells = "".join(_cell(f"{letters[c]}{r}", v) for c, v in enumerate(row))
                out.write(f'<row r="{r}">{cells}</row>'.encode())
            out.write(b"</sheetData></worksheet>")
        self._sheets.append(title)
        return title

    def add_sheet(self, name: str, xml: bytes) -> str:
        """A worksheet part made by :func:`sheet_xml` (for example in a worker process)."""
        title = self._title(name)
        with self._zip.open(self._entry(f"xl/worksheets/sheet{len(self._sheets) + 1}.xml"), "w") as out:
            out.write(xml)
        self._sheets.append(title)
        return title

    def close(self, order: Sequence[str] | None = None) -> None:
        """Write the workbook, relationship and content-type parts, then finish the archive."""
        titles = list(order) if order is not None else self._sheets
        index = {t: i + 1 for i, t in enumerate(self._sheets)}
        sheets = "".join(
            f'<sheet name="{escape(t, {chr(34): "&quot;"})}" sheetId="{index[t]}" r:id="rId{index[t]}"/>'
            for t in titles
        )
        self._zip.writestr(
            self._entry("xl/workbook.xml"),
            f'{_XML}<workbook xmlns="{_MAIN}" xmlns:r="{_REL}"><sheets>{sheets}</sheets></workbook>',
        )
        rels = "".join(
            f'<Relationship Id="rId{i}" Type="{_REL}/worksheet" Target="worksheets/sheet{i}.xml"/>'
            for i in range(1, len(self._sheets) + 1)
        )
        self._zip.writestr(
            self._entry("xl/_rels/workbook.xml.rels"),
            f'{_XML}<Relationships xmlns="{_PKG_REL}">{rels}</Relationships>',
        )
        self._zip.writestr(
            self._entry("_rels/.rels"),
            f'{_XML}<Relationships xmlns="{_PKG_REL}">'
            f'<Relationship Id="rId1" Type="{_REL}/officeDocument" Target="xl/workbook.xml"/></Relationships>',
        )
        overrides = "".join(
            f'<Override PartName="/xl/worksheets/sheet{i}.xml" ContentType="{_SHEET_TYPE}"/>'
            for i in range(1, len(self._sheets) + 1)
        )
        self._zip.writestr(
            self._entry("[Content_Types].xml"),
            f"{_XML}"
            '<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">'
            '<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>'
            '<Default Extension="xml" ContentType="application/xml"/>'
            '<Override PartName="/xl/workbook.xml" '
            'ContentType="application/vnd.openxmlformats-officedocument.spreadsheetml.sheet.main+xml"/>'
            f"{overrides}</Types>",
        )
        self._zip.close()
        self._release()


def sheet_xml(header: Sequence[str], texts: Sequence[Sequence[str]], finite: bool = False) -> bytes:
    """A worksheet of a header row and columns of numbers already written as text (``repr``).

    Infinite and NaN values (written ``inf``, ``nan``) become text cells, since a cell cannot hold
    them; ``finite=True`` says there are none (the fast path).
    """
    letters = [column_letter(j + 1) for j in range(len(texts))]
    number = '<c r="{0}{1}"><v>{2}</v></c>'
    parts = [f'{_XML}<worksheet xmlns="{_MAIN}"><sheetData><row r="1">']
    parts += [_text_cell(f"{c}1", h) for c, h in zip(letters, header, strict=True)]
    parts.append("</row>")
    rows = min(len(texts[0]) if texts else 0, EXCEL_MAX_ROWS - 1)
    if finite:
        template = '<row r="{0}">' + "".join(f'<c r="{c}{{0}}"><v>{{{j + 1}}}</v></c>' for j, c in enumerate(letters))
        template += "</row>"
        rows_of = zip(*(col[:rows] for col in texts), strict=True)
        parts += [template.format(r, *values) for r, values in enumerate(rows_of, start=2)]
    else:
        for i in range(rows):
            r = i + 2
            cells = "".join(
                number.format(c, r, col[i]) if col[i][-1].isdigit() else _text_cell(f"{c}{r}", col[i])
                for c, col in zip(letters, texts, strict=True)
            )
            parts.append(f'<row r="{r}">{cells}</row>')
    parts.append("</sheetData></worksheet>")
    return "".join(parts).encode("utf-8")
