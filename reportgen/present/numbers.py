"""How numbers are printed in the report's text and tables.

Five significant figures; powers of ten written ``×10ⁿ`` (never ``e+05``); a minus sign as ``−``;
infinity as ``∞``; no value (None, NaN) as ``—``; booleans as yes/no.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def times_ten(text: str) -> str:
    """``1.2346e+05`` as ``1.2346×10⁵`` (and ``-2e-07`` as ``−2×10⁻⁷``); other text unchanged."""
    mantissa, e, exponent = text.partition("e")
    if not e:
        return text.replace("-", "−", 1) if text.startswith("-") else text
    power = str(int(exponent)).translate(_SUPERSCRIPT)
    sign = "−" if mantissa.startswith("-") else ""
    return f"{sign}{mantissa.lstrip('-')}×10{power}"


def latex_number(x: float, digits: int = 5) -> str:
    """A number for LaTeX: ``1.2346 \\times 10^{5}`` rather than ``1.2346e+05``."""
    mantissa, e, exponent = f"{x:.{digits}g}".partition("e")
    return f"{mantissa} \\times 10^{{{int(exponent)}}}" if e else mantissa


def fmt(value: Any) -> str:
    """A number or value as printed in the report's tables."""
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int | np.integer):
        return str(int(value))
    if isinstance(value, float | np.floating):
        x = float(value)
        if math.isinf(x):
            return "∞" if x > 0 else "−∞"
        if math.isnan(x):
            return "—"
        return times_ten(f"{x:.5g}")
    if isinstance(value, list | tuple):
        return "[" + ", ".join(fmt(v) for v in value) + "]"
    return str(value)
