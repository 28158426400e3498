"""Systems (``system.type``) and damping models of the study file."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BeforeValidator, Field, model_validator

from reportgen.study.base import NonNegativeFloat, PositiveFloat, StudyModel


class NoDamping(StudyModel):
    """No damping."""

    type: Literal["none"]
    """``none``."""


class ModalDampingSpec(StudyModel):
    """Classical damping with a damping ratio per mode."""

    type: Literal["modal"]
    """``modal``."""
    zeta: NonNegativeFloat | list[NonNegativeFloat]
    """One damping ratio for every mode, or one per mode in ascending order of frequency."""


class RayleighDampingSpec(StudyModel):
    """Rayleigh damping ``C = a0 M + a1 K``, from coefficients or from a ratio at two modes."""

    type: Literal["rayleigh"]
    """``rayleigh``."""
    a0: NonNegativeFloat | None = None
    """Mass-proportional coefficient [1/s]."""
    a1: NonNegativeFloat | None = None
    """Stiffness-proportional coefficient [s]."""
    zeta: NonNegativeFloat | None = None
    """Damping ratio to reach at both ``modes``."""
    modes: Annotated[tuple[Annotated[int, Field(ge=1)], Annotated[int, Field(ge=1)]], Field(strict=False)] | None = None
    """The two modes (1-based) that get exactly ``zeta``."""

    @model_validator(mode="after")
    def _one_form(self) -> RayleighDampingSpec:
        by_coef = self.a0 is not None or self.a1 is not None
        by_ratio = self.zeta is not None or self.modes is not None
        if by_coef and by_ratio:
            raise ValueError("give either a0/a1 or zeta with modes, not both")
        if not by_coef and not by_ratio:
            raise ValueError("give a0 and/or a1, or zeta with modes: [i, j]")
        if by_ratio and (self.zeta is None or self.modes is None):
            raise ValueError("zeta and modes go together (e.g. zeta: 0.05, modes: [1, 3])")
        if self.modes is not None and self.modes[0] == self.modes[1]:
            raise ValueError(f"modes must be two different modes, got {list(self.modes)}")
        return self


class MatrixDampingSpec(StudyModel):
    """An explicit damping matrix, classical or not."""

    type: Literal["matrix"]
    """``matrix``."""
    C: list[list[float]]
    """Square damping matrix [force·time/length]."""


def _damping_shorthand(value: object) -> object:
    return {"type": "none"} if value == "none" or value is None else value


Damping = Annotated[
    NoDamping | ModalDampingSpec | RayleighDampingSpec | MatrixDampingSpec,
    Field(discriminator="type"),
    BeforeValidator(
        _damping_shorthand,
        json_schema_input_type=Literal["none"] | NoDamping | ModalDampingSpec | RayleighDampingSpec | MatrixDampingSpec,
    ),
]


class SdofSystem(StudyModel):
    """A single degree of freedom ``m u'' + c u' + k u = p(t)``."""

    type: Literal["sdof"]
    """``sdof``."""
    m: PositiveFloat
    """Mass."""
    k: PositiveFloat | None = None
    """Stiffness (or give ``wn``)."""
    wn: PositiveFloat | None = None
    """Natural circular frequency [rad/s], instead of ``k``."""
    c: NonNegativeFloat | None = None
    """Viscous damping coefficient (or give ``zeta``)."""
    zeta: NonNegativeFloat | None = None
    """Damping ratio ``c / (2 m wn)`` (default 0)."""

    @model_validator(mode="after")
    def _consistent(self) -> SdofSystem:
        if (self.k is None) == (self.wn is None):
            raise ValueError("give exactly one of k or wn")
        if self.c is not None and self.zeta is not None:
            raise ValueError("give at most one of c or zeta")
        return self

    @property
    def dof(self) -> int:
        """Number of degrees of freedom (one)."""
        return 1


class MdofSystem(StudyModel):
    """Many degrees of freedom given by their matrices."""

    type: Literal["mdof"]
    """``mdof``."""
    M: list[list[float]] | list[float]
    """Square mass matrix, or a list read as its diagonal."""
    K: list[list[float]]
    """Square, symmetric stiffness matrix."""
    damping: Damping = NoDamping(type="none")
    """Damping model (default none)."""

    @property
    def dof(self) -> int:
        """Number of degrees of freedom."""
        return len(self.M)


class ChainSystem(StudyModel):
    """Masses in a line joined by springs, optionally to a wall at either end."""

    type: Literal["chain"]
    """``chain``."""
    masses: Annotated[list[PositiveFloat], Field(min_length=1)]
    """Masses m1..mn from left to right."""
    springs: list[NonNegativeFloat]
    """n+1 springs: k1 ties m1 to the left wall, kn+1 ties mn to the right wall (0 = no wall)."""
    dampers: list[NonNegativeFloat] | None = None
    """Optional n+1 dashpots placed like the springs."""
    damping: Damping = NoDamping(type="none")
    """Damping model (instead of ``dampers``)."""

    @model_validator(mode="after")
    def _lengths(self) -> ChainSystem:
        n = len(self.masses)
        if len(self.springs) != n + 1:
            raise ValueError(f"springs needs {n + 1} values for {n} masses, got {len(self.springs)}")
        if self.dampers is not None:
            if len(self.dampers) != n + 1:
                raise ValueError(f"dampers needs {n + 1} values for {n} masses, got {len(self.dampers)}")
            if self.damping.type != "none":
                raise ValueError("give either dampers or damping, not both")
        return self

    @property
    def dof(self) -> int:
        """Number of degrees of freedom."""
        return len(self.masses)


class ShearBuildingSystem(StudyModel):
    """A fixed-base shear building, storey 1 at the base."""

    type: Literal["shear_building"]
    """``shear_building``."""
    masses: Annotated[list[PositiveFloat], Field(min_length=1)]
    """Floor masses from storey 1 (lowest) up."""
    stiffnesses: Annotated[list[PositiveFloat], Field(min_length=1)]
    """Storey stiffnesses from storey 1 (to the ground) up."""
    damping: Damping = NoDamping(type="none")
    """Damping model (default none)."""

    @model_validator(mode="after")
    def _lengths(self) -> ShearBuildingSystem:
        if len(self.stiffnesses) != len(self.masses):
            raise ValueError(
                f"stiffnesses needs one value per storey ({len(self.masses)}), got {len(self.stiffnesses)}"
            )
        return self

    @property
    def dof(self) -> int:
        """Number of degrees of freedom."""
        return len(self.masses)


System = Annotated[
    SdofSystem | MdofSystem | ChainSystem | ShearBuildingSystem,
    Field(discriminator="type"),
]
