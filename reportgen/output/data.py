"""CSV (full double precision, ``repr``), XLSX (openpyxl) and JSON writers.

Every writer returns bytes and is deterministic: the XLSX archive is rewritten with
fixed entry timestamps and document dates, JSON keys keep their given order.
"""

from __future__ import annotations

import io
import json
import math
import re
import zipfile
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

EXCEL_MAX_ROWS = 1_048_576
FIXED_ZIP_TIME = (1980, 1, 1, 0, 0, 0)
FIXED_DOC_TIME = "2000-01-01T00:00:00Z"


def csv_bytes(columns: Mapping[str, np.ndarray]) -> bytes:
    """Header row, then one row per sample; every number as ``repr(float)``."""
    names = list(columns)
    text_columns = [[repr(float(x)) for x in np.asarray(columns[k], dtype=float).tolist()] for k in names]
    lines = [",".join(names)]
    lines.extend(",".join(row) for row in zip(*text_columns, strict=True))
    return ("\n".join(lines) + "\n").encode("utf-8")


def clean(value: Any) -> Any:
    """JSON-ready copy: numpy types to Python, NaN and infinities to ``None``."""
    if isinstance(value, Mapping):
        return {str(k): clean(v) for k, v in value.items()}
    if isinstance(value, np.ndarray):
        return clean(value.tolist())
    if isinstance(value, Sequence) and not isinstance(value, str):
        return [clean(v) for v in value]
    if isinstance(value, bool | np.bool_):
        return bool(value)
    if isinstance(value, int | np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        x = float(value)
        return x if math.isfinite(x) else None
    return value


def json_bytes(document: Mapping[str, Any]) -> bytes:
    """Indented UTF-8 JSON of ``document`` (no NaN: non-finite numbers become null)."""
    return (json.dumps(clean(document), indent=2, ensure_ascii=False, allow_nan=False) + "\n").encode("utf-8")


def _sheet_title(name: str, used: set[str]) -> str:
    base = re.sub(r"[\[\]:*?/\\]", "-", name)[:31]
    title, k = base, 2
    while title.lower() in used:
        suffix = f"~{k}"
        title = base[: 31 - len(suffix)] + suffix
        k += 1
    used.add(title.lower())
    return title


def _excel_value(x: Any) -> Any:
    if isinstance(x, float | np.floating):
        x = float(x)
        return x if math.isfinite(x) else str(x)
    return x


def xlsx_bytes(summary: Sequence[Sequence[Any]], sheets: Sequence[tuple[str, Mapping[str, np.ndarray]]]) -> bytes:
    """A workbook: a ``summary`` sheet of rows, then one sheet of columns per run."""
    from openpyxl import Workbook

    book = Workbook(write_only=True)
    used = {"summary"}
    ws = book.create_sheet("summary")
    for row in summary:
        ws.append([_excel_value(v) for v in row])
    for name, columns in sheets:
        ws = book.create_sheet(_sheet_title(name, used))
        ws.append(list(columns))
        data = np.column_stack([np.asarray(c, dtype=float) for c in columns.values()])
        for row in data[: EXCEL_MAX_ROWS - 1].tolist():
            ws.append([_excel_value(v) for v in row])
    raw = io.BytesIO()
    book.save(raw)
    return _normalise_zip(raw.getvalue())


def _normalise_zip(data: bytes) -> bytes:
    """Rewrite an OOXML archive with fixed timestamps and fixed document dates."""
    out = io.BytesIO()
    with zipfile.ZipFile(io.BytesIO(data)) as src, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
        for info in src.infolist():
            content = src.read(info.filename)
            if info.filename == "docProps/core.xml":
                content = re.sub(
                    rb"(<dcterms:(created|modified)[^>]*>)[^<]*(</dcterms:)",
                    rb"\g<1>" + FIXED_DOC_TIME.encode() + rb"\g<3>",
                    content,
                )
            fixed = zipfile.ZipInfo(info.filename, FIXED_ZIP_TIME)
            fixed.compress_type = zipfile.ZIP_DEFLATED
            fixed.external_attr = 0o600 << 16
            dst.writestr(fixed, content)
    return out.getvalue()
