"""How numbers are printed in the report's text and tables.

One policy for every quantity: five significant figures; powers of ten written ``×10ⁿ`` (never
``e+05``) outside 1e-4 .. 1e5; a minus sign as ``−``; infinity as ``∞``; no value (None, NaN) as
``—``; booleans as yes/no. In a table column, a value below ``ROUNDOFF`` times the column's largest
magnitude is round-off of a zero (a participation factor of an antisymmetric mode, a response at
rest) and is printed as 0.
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


ROUNDOFF = 1e-12
"""Relative size, against its column's largest value, below which a table value is printed as 0."""


def fmt_column(values: list[Any]) -> list[str]:
    """The cells of one table column: :func:`fmt` of each, with round-off of zero printed as 0."""
    finite = [abs(float(v)) for v in values if _is_real(v) and math.isfinite(float(v))]
    scale = max(finite, default=0.0)
    return ["0" if _is_real(v) and v != 0 and abs(float(v)) <= ROUNDOFF * scale else fmt(v) for v in values]


def _is_real(value: Any) -> bool:
    return isinstance(value, float | np.floating) and not isinstance(value, bool)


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
