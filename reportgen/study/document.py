"""The study file as a whole: front matter, output options, chapters."""

from __future__ import annotations

import datetime
import math
from dataclasses import dataclass
from typing import Annotated, Literal

from pydantic import BeforeValidator, Field, model_validator

from reportgen.study.base import StudyModel
from reportgen.study.cases import Case, TimeHistoryCase, TimeSpec


def _as_text(value: object) -> object:
    if isinstance(value, int | float | datetime.date) and not isinstance(value, bool):
        return str(value)
    return value


Text = Annotated[str, BeforeValidator(_as_text, json_schema_input_type=str | int | float)]


class Units(StudyModel):
    """Unit labels used on axes and in tables (no conversion is made)."""

    mass: str = "kg"
    """Mass unit."""
    length: str = "m"
    """Length unit."""
    time: str = "s"
    """Time unit."""
    force: str = "N"
    """Force unit."""


class Output(StudyModel):
    """What the build writes."""

    formats: Annotated[list[Literal["html", "markdown", "pdf"]], Field(min_length=1)] = ["html", "markdown"]
    """Report formats (``pdf``: printed from the HTML by headless Chromium or Chrome)."""
    figures: Literal["png", "svg"] = "png"
    """Figure file format."""
    data: list[Literal["csv", "xlsx", "json"]] = ["csv", "xlsx", "json"]
    """Data files."""
    self_contained: bool = False
    """Embed the figures in ``index.html`` (one file to share)."""
    dpi: Annotated[int, Field(ge=50, le=600)] = 150
    """Resolution of PNG figures."""


THEORY_TITLES = {
    "sdof_free": "Free vibration of a single degree of freedom",
    "sdof_harmonic": "Response to harmonic force",
    "sdof_step": "Response to a step force",
    "sdof_ramp": "Response to a ramp force",
    "sdof_pulse": "Response to pulses",
    "general_loading": "Arbitrary loads: the exact piecewise-linear solution",
    "ground_motion": "Ground motion",
    "time_stepping": "Time-stepping methods",
    "mdof_equations": "Equations of motion of many degrees of freedom",
    "modal_analysis": "Natural modes",
    "mdof_free": "Free vibration by modal superposition",
    "mdof_forced": "Forced vibration of many degrees of freedom",
    "damping_models": "Damping models",
    "frequency_response": "Frequency response",
    "response_spectrum": "Response spectrum",
    "shock_spectrum": "Shock spectrum",
}
"""Every theory topic (``templates/theory/<topic>.md``) and its section title."""
TheoryTopic = Literal[tuple(THEORY_TITLES)]  # type: ignore[valid-type]
Theory = Literal["auto", "off"] | list[TheoryTopic]


class Chapter(StudyModel):
    """A numbered chapter: an introduction and its cases."""

    title: str
    """Chapter title."""
    intro: str | None = None
    """Markdown (with $...$ / $$...$$ math) printed before the cases."""
    cases: list[Case] = []
    """The chapter's cases."""
    closing: str | None = None
    """Markdown printed after the cases."""
    theory: Theory | None = None
    """Theory of this chapter: ``auto`` (what its cases need, each topic once in the report), ``off``, or a
    list of topics; default the study's ``theory``."""


class Appendix(StudyModel):
    """A lettered appendix of Markdown text."""

    title: str
    """Appendix title."""
    body: str
    """Markdown; may cite figures, sections and equations with @fig:case-id, @fig:case-id:n, @sec:case-id, @eq:name."""


@dataclass(frozen=True)
class TimeGrid:
    """A resolved time grid: ``n`` samples from ``start`` by ``dt``."""

    start: float
    end: float
    dt: float
    n: int


class Study(StudyModel):
    """A reportgen study: one report."""

    title: str
    """Report title."""
    subtitle: Text | None = None
    """Subtitle on the title page."""
    authors: list[str] = []
    """Authors, printed on the title page."""
    institution: Text | None = None
    """Institution on the title page."""
    date: Text | None = None
    """Date printed on the title page (no build timestamp is printed otherwise)."""
    abstract: str | None = None
    """Markdown abstract."""
    units: Units = Units()
    """Unit labels."""
    output: Output = Output()
    """Output options."""
    time: TimeSpec | None = None
    """Default time grid of every time-history case."""
    chapters: Annotated[list[Chapter], Field(min_length=1)]
    """The numbered chapters."""
    conclusions: str | None = None
    """Markdown conclusions."""
    references: list[str] = []
    """Reference list."""
    appendices: list[Appendix] = []
    """Lettered appendices."""
    theory: Theory = "auto"
    """Theory sections: ``auto`` (what the cases need, under each chapter's own Theory section), ``off``, or a
    list of topics for every chapter."""

    @model_validator(mode="after")
    def _check_study(self) -> Study:
        seen: dict[str, str] = {}
        for i, chapter in enumerate(self.chapters):
            for j, case in enumerate(chapter.cases):
                where = f"chapters[{i}].cases[{j}]"
                if case.id in seen:
                    raise ValueError(f"case id {case.id!r} at {where} is already used at {seen[case.id]}")
                seen[case.id] = where
                if isinstance(case, TimeHistoryCase):
                    self.time_grid(case, f"{where}.time")
        return self

    def time_grid(self, case: TimeHistoryCase, where: str = "the case") -> TimeGrid:
        """The case's time grid: its own ``time`` keys over the study's ``time``."""
        merged: dict[str, float] = {"start": 0.0}
        for spec in (self.time, case.time):
            if spec is not None:
                merged.update({k: v for k, v in spec.model_dump().items() if v is not None})
        missing = [k for k in ("end", "dt") if k not in merged]
        if missing:
            raise ValueError(f"{where} needs {missing[0]} (in the case's time or in the study's time)")
        start, end, dt = merged["start"], merged["end"], merged["dt"]
        if end <= start:
            raise ValueError(f"{where}: end ({end:g}) must be greater than start ({start:g})")
        steps = (end - start) / dt
        n = round(steps) + 1
        if abs(steps - round(steps)) > 1e-9 * max(1.0, steps):
            lower, upper = start + math.floor(steps) * dt, start + math.ceil(steps) * dt
            raise ValueError(
                f"{where}: end - start = {end - start:g} is not a whole number of steps dt = {dt:g} "
                f"({steps:.6g} steps); end at {lower:.12g} or {upper:.12g}, or choose a dt that divides the span"
            )
        if n < 2:
            raise ValueError(f"{where}: the time grid needs at least two samples")
        return TimeGrid(start, start + (n - 1) * dt, dt, n)
