"""One run: a case with one set of swept values applied."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from reportgen.study.cases import AnyCase


@dataclass(frozen=True)
class Run:
    """One computation: a case with one set of swept values.

    Attributes
    ----------
    id : str
        ``<case-id>`` without a sweep, ``<case-id>-<k>`` (k from 1) with one.
    chapter : int
        1-based chapter number.
    case_index : int
        0-based position of the case in its chapter.
    index : int
        1-based position in the sweep (1 without a sweep).
    params : dict
        The swept values of this run, by dotted path.
    label : str
        Legend label.
    case : AnyCase
        The case with the swept values applied.
    base : AnyCase
        The case as written (with its ``sweep``).
    runs_in_case : int
        Runs of the case this run belongs to.
    """

    id: str
    chapter: int
    case_index: int
    index: int
    params: dict[str, Any]
    label: str
    case: AnyCase
    base: AnyCase
    runs_in_case: int = 1
