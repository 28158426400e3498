"""Loadings (``loading.type``) of the study file."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Discriminator, Field, Tag, field_validator, model_validator

from reportgen.inputs.expression import ExpressionError, parse_expression
from reportgen.study.base import DataFile, PositiveFloat, StudyModel

Column = Annotated[str, Field(min_length=1)] | Annotated[int, Field(ge=1)]


class FreeLoading(StudyModel):
    """No load: the motion comes from the initial conditions."""

    type: Literal["free"]
    """``free``."""


class HarmonicLoading(StudyModel):
    """``F = amplitude * sin(omega (t - t0) + phase)`` (or ``cos``), optionally for ``duration`` only."""

    type: Literal["harmonic"]
    """``harmonic``."""
    amplitude: float
    """Force amplitude."""
    omega: PositiveFloat | None = None
    """Forcing circular frequency [rad/s]."""
    frequency: PositiveFloat | None = None
    """Forcing frequency [Hz]."""
    ratio: PositiveFloat | None = None
    """Forcing frequency over the first natural frequency [-]."""
    function: Literal["sin", "cos"] = "sin"
    """``sin`` or ``cos``."""
    phase: float = 0.0
    """Phase [rad]."""
    duration: PositiveFloat | None = None
    """Time after ``t0`` when the force stops (default: never)."""
    t0: float = 0.0
    """Time the force starts [s]."""

    @model_validator(mode="after")
    def _one_frequency(self) -> HarmonicLoading:
        given = [k for k in ("omega", "frequency", "ratio") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(f"give exactly one of omega, frequency or ratio (got {', '.join(given) or 'none'})")
        return self


class StepLoading(StudyModel):
    """``F = amplitude`` from ``t0`` on."""

    type: Literal["step"]
    """``step``."""
    amplitude: float
    """Force level."""
    t0: float = 0.0
    """Time the force is applied [s]."""


class RampLoading(StudyModel):
    """``F = rate (t - t0)`` until ``t0 + rise_time``, then held."""

    type: Literal["ramp"]
    """``ramp``."""
    rate: float | None = None
    """Force per second."""
    amplitude: float | None = None
    """Force held after the rise (``rate * rise_time``), instead of ``rate``."""
    rise_time: PositiveFloat | None = None
    """Length of the rise [s]; without it the ramp rises for ever (needs ``rate``)."""
    t0: float = 0.0
    """Time the ramp starts [s]."""

    @model_validator(mode="after")
    def _rate_or_amplitude(self) -> RampLoading:
        if (self.rate is None) == (self.amplitude is None):
            raise ValueError("give exactly one of rate or amplitude")
        if self.amplitude is not None and self.rise_time is None:
            raise ValueError("amplitude needs rise_time (the rate is amplitude / rise_time)")
        return self

    @property
    def effective_rate(self) -> float:
        """Rate of rise [force/s]."""
        if self.rate is not None:
            return self.rate
        assert self.amplitude is not None and self.rise_time is not None
        return self.amplitude / self.rise_time


class PulseLoading(StudyModel):
    """A single pulse: rectangular, half-sine, symmetric triangular or terminal-peak sawtooth."""

    type: Literal["pulse"]
    """``pulse``."""
    shape: Literal["rectangular", "half_sine", "triangular", "sawtooth"]
    """Pulse shape."""
    amplitude: float
    """Peak force."""
    duration: PositiveFloat
    """Pulse length [s]."""
    t0: float = 0.0
    """Time the pulse starts [s]."""


class TableLoading(StudyModel):
    """A force read from a table (``.xlsx`` or ``.csv``), linear between samples."""

    type: Literal["table"]
    """``table``."""
    file: DataFile
    """Path to the table, relative to the study file."""
    sheet: str | None = None
    """Worksheet name (xlsx; default the first sheet)."""
    columns: Annotated[list[Column], Field(min_length=2)] | None = None
    """Time column then force column(s), by header name or 1-based index (default the first two)."""
    scale: float = 1.0
    """Factor applied to the force."""
    hold: bool = False
    """Hold the last value after the table ends (default: zero after the last sample)."""
    t0: float = 0.0
    """Shift of the table's time column [s]."""


class ExpressionLoading(StudyModel):
    """A force given by a formula in ``t`` (evaluated safely, never by ``eval``)."""

    type: Literal["expression"]
    """``expression``."""
    expr: str
    """Formula in ``t`` with + - * / ** ( ), numbers, pi, e and sin cos tan exp log sqrt abs sinh cosh
    tanh heaviside min max."""
    t0: float = 0.0
    """The formula is evaluated at ``t - t0`` from ``t0`` on; zero before."""

    @field_validator("expr")
    @classmethod
    def _safe(cls, value: str) -> str:
        try:
            parse_expression(value)
        except ExpressionError as exc:
            raise ValueError(str(exc)) from None
        return value


class GroundLoading(StudyModel):
    """A base acceleration from a table or a PEER NGA ``.AT2`` record."""

    type: Literal["ground"]
    """``ground``."""
    record: DataFile | None = None
    """Path to a PEER NGA ``.AT2`` file (or give ``file``)."""
    file: DataFile | None = None
    """Path to an ``.xlsx``/``.csv`` table of time and acceleration."""
    sheet: str | None = None
    """Worksheet name (xlsx)."""
    columns: Annotated[list[Column], Field(min_length=2, max_length=2)] | None = None
    """Time column and acceleration column (default the first two)."""
    scale: float = 1.0
    """Factor applied to the acceleration."""
    units: Literal["g", "m/s2"] = "g"
    """Units of the record: ``g`` (9.80665 m/s²) or ``m/s2``."""
    t0: float = 0.0
    """Time the record starts [s]."""

    @model_validator(mode="after")
    def _one_source(self) -> GroundLoading:
        if (self.record is None) == (self.file is None):
            raise ValueError("give exactly one of record (an .AT2 file) or file (a table)")
        if self.record is not None and (self.sheet is not None or self.columns is not None):
            raise ValueError("sheet and columns belong to file, not to record")
        return self


ForceLoading = Annotated[
    HarmonicLoading | StepLoading | RampLoading | PulseLoading | TableLoading | ExpressionLoading,
    Field(discriminator="type"),
]


class PerDofLoading(StudyModel):
    """Forces on chosen degrees of freedom of a many-DoF system."""

    loads: dict[Annotated[int, Field(ge=1)], ForceLoading]
    """Map from DoF number (1-based) to its force; DoFs not named carry no force."""


def _loading_tag(value: Any) -> str | None:
    if isinstance(value, dict):
        if "type" not in value and "loads" in value:
            return "per_dof"
        return value.get("type")
    if isinstance(value, PerDofLoading):
        return "per_dof"
    return getattr(value, "type", None)


Loading = Annotated[
    Annotated[FreeLoading, Tag("free")]
    | Annotated[HarmonicLoading, Tag("harmonic")]
    | Annotated[StepLoading, Tag("step")]
    | Annotated[RampLoading, Tag("ramp")]
    | Annotated[PulseLoading, Tag("pulse")]
    | Annotated[TableLoading, Tag("table")]
    | Annotated[ExpressionLoading, Tag("expression")]
    | Annotated[GroundLoading, Tag("ground")]
    | Annotated[PerDofLoading, Tag("per_dof")],
    Discriminator(
        _loading_tag,
        custom_error_type="loading_type",
        custom_error_message=(
            "needs a type: free, harmonic, step, ramp, pulse, table, expression or ground "
            "(or loads: {dof: loading} for many DoF)"
        ),
    ),
]
