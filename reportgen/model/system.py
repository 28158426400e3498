"""Study system -> :class:`reportgen.dynamics.LinearSystem`: matrices checked, damping built, modes once.

Problems are raised as :class:`reportgen.errors.CaseError` with the key path inside the system.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reportgen.dynamics import (
    LinearSystem,
    ModalResult,
    commutator_defect,
    modal_analysis,
    modal_damping_matrix,
    rayleigh_coefficients,
    rigid_body_modes,
)
from reportgen.errors import CaseError
from reportgen.study.systems import ChainSystem, MdofSystem, SdofSystem, ShearBuildingSystem

SYMMETRY_TOLERANCE = 1e-9
"""Largest ``|A - A^T|`` accepted for M, K and C, relative to ``max |A|``."""

StudySystem = SdofSystem | MdofSystem | ChainSystem | ShearBuildingSystem


@dataclass(frozen=True)
class SystemModel:
    """A study system as the numerical core sees it, with how its damping was made.

    Attributes
    ----------
    kind : str
        The study's ``system.type`` (``sdof``, ``mdof``, ``chain``, ``shear_building``).
    linear : LinearSystem
        ``M, K, C`` with the undamped modes and modal damping, computed once.
    damping : str
        Description of the damping model.
    rayleigh : tuple of (a0 [1/s], a1 [s]) or None
    commutator : float
        ``||C M^-1 K - K M^-1 C||`` relative (Caughey's test).
    modal_zeta : ndarray (n,)
        Damping ratio of each mode (diagonal of ``Phi^T C Phi`` over ``2 omega``); for a rigid-body
        mode 0 when undamped, infinite when damped.
    """

    kind: str
    linear: LinearSystem
    damping: str
    rayleigh: tuple[float, float] | None
    commutator: float
    modal_zeta: np.ndarray

    @property
    def M(self) -> np.ndarray:
        """Mass matrix (n, n)."""
        return self.linear.M

    @property
    def K(self) -> np.ndarray:
        """Stiffness matrix (n, n)."""
        return self.linear.K

    @property
    def C(self) -> np.ndarray:
        """Damping matrix (n, n)."""
        return self.linear.C

    @property
    def modes(self) -> ModalResult:
        """Undamped modes, mass-normalised."""
        return self.linear.modes

    @property
    def classical(self) -> bool:
        """Whether ``Phi^T C Phi`` is diagonal (modal superposition decouples)."""
        return self.linear.classical

    @property
    def n(self) -> int:
        """Number of degrees of freedom."""
        return self.linear.n

    @property
    def omega_1(self) -> float:
        """First non-zero natural frequency [rad/s] (0 when every mode is rigid)."""
        positive = self.modes.omega[self.modes.omega > 0]
        return float(positive[0]) if positive.size else 0.0

    @property
    def notes(self) -> list[str]:
        """What the report says about the system: which modes were taken as rigid-body modes, and why."""
        rigid = self.modes.rigid
        if rigid.size == 0:
            return []
        names = ", ".join(str(j + 1) for j in rigid)
        if rigid.size == 1:
            what = f"Mode {names} is a rigid-body mode (ω = 0): K φ vanishes"
        else:
            what = f"Modes {names} are rigid-body modes (ω = 0): K φ vanishes"
        return [f"{what} to the rounding of its products (ω² ‖Mφ‖ ≤ 100 n ε ‖|K| |φ|‖)."]


def _square(name: str, rows: list[list[float]], n: int | None = None) -> np.ndarray:
    lengths = {len(r) for r in rows}
    if not rows or len(lengths) != 1 or lengths.pop() != len(rows):
        raise CaseError(
            (name,), f"{name} must be a square matrix, got {len(rows)} rows of lengths {sorted({len(r) for r in rows})}"
        )
    mat = np.array(rows, dtype=float)
    if n is not None and mat.shape != (n, n):
        raise CaseError((name,), f"{name} is {mat.shape[0]}x{mat.shape[1]} but the system has {n} DoF")
    return mat


def _check_symmetric(name: str, mat: np.ndarray, path: tuple[str | int, ...]) -> None:
    scale = max(float(np.max(np.abs(mat))), np.finfo(float).tiny)
    asym = float(np.max(np.abs(mat - mat.T)))
    if asym > SYMMETRY_TOLERANCE * scale:
        i, j = np.unravel_index(int(np.argmax(np.abs(mat - mat.T))), mat.shape)
        raise CaseError(
            path,
            f"{name} must be symmetric: {name}[{i + 1},{j + 1}] = {mat[i, j]:g} but "
            f"{name}[{j + 1},{i + 1}] = {mat[j, i]:g}",
        )


def _base_matrices(system: StudySystem) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    if isinstance(system, SdofSystem):
        k = system.k if system.k is not None else system.m * system.wn**2  # type: ignore[operator]
        wn = np.sqrt(k / system.m)
        c = system.c if system.c is not None else 2.0 * (system.zeta or 0.0) * system.m * wn
        return np.array([[system.m]]), np.array([[k]]), np.array([[c]])
    if isinstance(system, MdofSystem):
        if system.M and not isinstance(system.M[0], list):
            M = np.diag(np.array(system.M, dtype=float))
        else:
            M = _square("M", system.M)  # type: ignore[arg-type]
        K = _square("K", system.K, M.shape[0])
        return M, K, None
    if isinstance(system, ChainSystem):
        n = len(system.masses)
        M = np.diag(system.masses)
        return M, _chain_matrix(system.springs, n), None if system.dampers is None else _chain_matrix(system.dampers, n)
    n = len(system.masses)
    springs = list(system.stiffnesses) + [0.0]  # storey i joins floor i-1 (ground for i = 1) and floor i
    return np.diag(system.masses), _chain_matrix(springs, n), None


def _chain_matrix(links: list[float], n: int) -> np.ndarray:
    """Tridiagonal matrix of n+1 links: link i joins mass i-1 and mass i (0 and n+1 are walls)."""
    k = np.zeros((n, n))
    for i, value in enumerate(links):
        left, right = i - 1, i
        if left >= 0:
            k[left, left] += value
        if right < n:
            k[right, right] += value
        if left >= 0 and right < n:
            k[left, right] -= value
            k[right, left] -= value
    return k


def system_model(system: StudySystem) -> SystemModel:
    """Build and check ``M, K, C``; compute the undamped modes and the modal damping once."""
    M, K, C_base = _base_matrices(system)
    _check_symmetric("M", M, ("M",) if isinstance(system, MdofSystem) else ())
    _check_symmetric("K", K, ("K",) if isinstance(system, MdofSystem) else ())
    mass_eigs = np.linalg.eigvalsh(M)
    if mass_eigs[0] <= 0:
        diag = np.diag(M)
        bad = [i + 1 for i, m in enumerate(diag) if m <= 0]
        where = f" (DoF {', '.join(map(str, bad))} has no mass)" if bad else ""
        raise CaseError(
            ("M",) if isinstance(system, MdofSystem) else (),
            f"M must be positive definite{where}; every DoF needs mass",
        )
    k_eigs, k_vecs = np.linalg.eigh(K)
    negative = (k_eigs < 0) & ~rigid_body_modes(np.eye(K.shape[0]), K, k_eigs, k_vecs)
    if np.any(negative):
        raise CaseError(
            ("K",) if isinstance(system, MdofSystem) else (),
            f"K must be positive semi-definite; it has a negative eigenvalue {k_eigs[np.argmax(negative)]:g}",
        )
    modes = modal_analysis(M, K)
    if C_base is not None:
        C, description, rayleigh = C_base, "viscous damper" + ("" if system.type == "sdof" else "s"), None
    else:
        C, description, rayleigh = _damping(system.damping, M, K, modes)  # type: ignore[union-attr]
    linear = LinearSystem(M, K, C, modes)
    with np.errstate(divide="ignore", invalid="ignore"):
        rigid_zeta = np.where(linear.alpha > 0, np.inf, 0.0)  # any damping is beyond critical at omega = 0
        zeta_modal = np.where(modes.omega > 0, linear.alpha / np.where(modes.omega > 0, modes.omega, 1.0), rigid_zeta)
    return SystemModel(system.type, linear, description, rayleigh, commutator_defect(M, K, C), zeta_modal)


def _damping(spec, M: np.ndarray, K: np.ndarray, modes: ModalResult) -> tuple[np.ndarray, str, tuple | None]:
    """The damping matrix of a many-DoF system's ``damping`` spec, its description and Rayleigh coefficients."""
    n = M.shape[0]
    if spec.type == "none":
        return np.zeros_like(M), "none", None
    if spec.type == "modal":
        zeta = np.atleast_1d(np.asarray(spec.zeta, dtype=float))
        if zeta.size == 1:
            zeta = np.full(n, zeta[0])
        elif zeta.size != n:
            raise CaseError(("damping", "zeta"), f"modal zeta needs 1 or {n} values (one per mode), got {zeta.size}")
        description = "modal, " + ", ".join(f"ζ{j + 1} = {z:g}" for j, z in enumerate(zeta))
        return modal_damping_matrix(M, modes, zeta), description, None
    if spec.type == "rayleigh":
        if spec.modes is not None:
            i, j = spec.modes
            if max(i, j) > n:
                raise CaseError(("damping", "modes"), f"mode {max(i, j)} does not exist: the system has {n} modes")
            wi, wj = modes.omega[i - 1], modes.omega[j - 1]
            if wi == 0 or wj == 0 or wi == wj:
                raise CaseError(("damping", "modes"), "Rayleigh damping needs two distinct non-zero frequencies")
            a0, a1 = rayleigh_coefficients(wi, wj, spec.zeta, spec.zeta)
            if a0 < 0 or a1 < 0:
                raise CaseError(("damping",), f"these modes give a negative coefficient (a0 = {a0:g}, a1 = {a1:g})")
        else:
            a0, a1 = spec.a0 or 0.0, spec.a1 or 0.0
        return a0 * M + a1 * K, f"Rayleigh, C = {a0:.6g} M + {a1:.6g} K", (a0, a1)
    C = _square("C", spec.C, n)
    _check_symmetric("C", C, ("damping", "C"))
    return C, "damping matrix given", None


def case_system(case) -> SystemModel:
    """The system of a case, with errors located under the case's ``system`` key."""
    try:
        return system_model(case.system)
    except CaseError as exc:
        raise CaseError(("system", *exc.path), str(exc)) from None
