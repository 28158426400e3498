"""CSV (full double precision, ``repr``), XLSX and JSON writers.

Every writer is deterministic: the same data gives the same bytes (fixed archive timestamps,
JSON keys in their given order).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np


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


def column_texts(columns: Mapping[str, np.ndarray]) -> list[list[str]]:
    """Every value of every column as ``repr(float)``: made once, for the CSV and the workbook alike."""
    return [list(map(repr, np.asarray(c, dtype=float).tolist())) for c in columns.values()]


def csv_from_texts(names: list[str], texts: list[list[str]]) -> bytes:
    """The CSV of columns already written as text."""
    lines = [",".join(names)]
    lines.extend(",".join(row) for row in zip(*texts, strict=True))
    return ("\n".join(lines) + "\n").encode("utf-8")
