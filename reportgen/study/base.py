"""Shared pieces of the study model: the strict base class and constrained number types."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, ValidationInfo, WithJsonSchema, model_validator

PositiveFloat = Annotated[float, Field(gt=0)]
NonNegativeFloat = Annotated[float, Field(ge=0)]
Slug = Annotated[str, Field(pattern=r"^[a-z0-9]+(-[a-z0-9]+)*$", min_length=1, max_length=80)]


def _against_study_folder(value: Path, info: ValidationInfo) -> Path:
    if str(value) in ("", "."):
        raise ValueError("a file name is needed")
    base = (info.context or {}).get("base_dir")
    return value if value.is_absolute() or base is None else Path(base) / value


DataFile = Annotated[
    Path,
    Field(strict=False),
    AfterValidator(_against_study_folder),
    WithJsonSchema({"type": "string", "minLength": 1, "description": "path relative to the study file's folder"}),
]
"""A data file named in a study; resolved once, when the study is read, against the study file's folder."""


class StudyModel(BaseModel):
    """Base of every study-file model: unknown keys are errors, values are immutable, types strict.

    Strict: ``true`` is not a mass and ``"1"`` is not a number (a whole number is a valid float).
    """

    model_config = ConfigDict(
        extra="forbid",
        frozen=True,
        allow_inf_nan=False,
        strict=True,
        use_attribute_docstrings=True,
        validate_default=False,
    )


class Span(StudyModel):
    """Base of the ranges of a study: ``stop`` must exceed ``start`` (fields declared by each range)."""

    @model_validator(mode="after")
    def _ordered(self) -> Span:
        start, stop = self.start, self.stop  # type: ignore[attr-defined]
        if stop <= start:
            raise ValueError(f"stop ({stop:g}) must be greater than start ({start:g})")
        return self


class Range(Span):
    """An evenly spaced range, ``count`` values from ``start`` to ``stop`` inclusive."""

    start: NonNegativeFloat
    """First value."""
    stop: PositiveFloat
    """Last value."""
    count: Annotated[int, Field(ge=2, le=100_000)]
    """Number of values (2 to 100000)."""
