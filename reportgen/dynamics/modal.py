"""Modal analysis, damping models and the classical-damping test.

The undamped modes solve the generalised eigenproblem ``K phi = omega² M phi``
(``scipy.linalg.eigh``; for a diagonal M the equivalent standard problem, tridiagonal for
chains and shear buildings), with the shapes scaled so that ``Phi^T M Phi = I``
(Chopra, *Dynamics of Structures*, sec. 10.2-10.8). Sign convention: in each shape
the component of largest magnitude is positive (the first of equal ones).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reportgen.dynamics.oscillator import FloatArray

#: an eigenpair whose ``K phi`` is within this many units ``n eps`` of its rounding is a rigid-body mode
RIGID_BODY_ROUNDING = 100.0


def rigid_body_modes(M: FloatArray, K: FloatArray, lam: FloatArray, vec: FloatArray) -> np.ndarray:
    """Which eigenpairs ``(lam[j], vec[:, j])`` of ``K phi = lam M phi`` are rigid-body modes.

    A mode is rigid when ``K phi`` cannot be told from zero: ``|lam| ||M phi||`` is within
    ``100 n eps || |K| |phi| ||``, the rounding of the product ``K phi`` itself (Higham, *Accuracy
    and Stability of Numerical Algorithms*, sec. 3.5). The bound is set by the entries of ``K``
    that the mode actually strains, so a very soft elastic mode beside a very stiff one (eigenvalue
    ratio 1e-11 and below) stays elastic, while a mechanism's eigenvalue, which a solver returns
    only to about ``eps lambda_max``, is recognised.
    """
    n = M.shape[0]
    tol = RIGID_BODY_ROUNDING * n * np.finfo(float).eps
    # only eigenvalues below the bound's largest possible value, tol ||K||_F / sigma_min(M), can qualify
    diagonal = np.count_nonzero(M - np.diag(np.diag(M))) == 0
    sigma_min = float(np.min(np.abs(np.diag(M)) if diagonal else np.abs(np.linalg.eigvalsh(M))))
    rigid = np.zeros(lam.shape, dtype=bool)
    cand = np.flatnonzero(np.abs(lam) * sigma_min <= tol * np.linalg.norm(K))
    if cand.size:
        v = vec[:, cand]
        residual = np.abs(lam[cand]) * np.linalg.norm(M @ v, axis=0)
        rigid[cand] = residual <= tol * np.linalg.norm(np.abs(K) @ np.abs(v), axis=0)
    return rigid


def _linalg():
    """scipy.linalg, imported when first needed (a build from the cache solves nothing)."""
    import scipy.linalg

    return scipy.linalg


@dataclass(frozen=True)
class ModalResult:
    """Natural modes of ``(M, K)``.

    Attributes
    ----------
    omega : ndarray (n,) [rad/s]
        Natural circular frequencies, ascending; exactly 0 for rigid-body modes.
    shapes : ndarray (n, n)
        Mass-normalised mode shapes, one per column.
    participation : ndarray (n,) [-]
        Participation factors ``Gamma_j = phi_j^T M iota`` for the influence vector of ones.
    effective_mass : ndarray (n,) [mass]
        Effective modal masses ``Gamma_j²``.
    total_mass : float [mass]
        ``iota^T M iota``.
    """

    omega: FloatArray
    shapes: FloatArray
    participation: FloatArray
    effective_mass: FloatArray
    total_mass: float

    @property
    def frequency_hz(self) -> FloatArray:
        """Natural frequencies [Hz]."""
        return self.omega / (2.0 * np.pi)

    @property
    def period(self) -> FloatArray:
        """Natural periods [s]; infinite for rigid-body modes."""
        with np.errstate(divide="ignore"):
            return np.where(self.omega > 0, 2.0 * np.pi / np.where(self.omega > 0, self.omega, 1.0), np.inf)

    @property
    def rigid(self) -> np.ndarray:
        """0-based indices of the rigid-body (zero-frequency) modes."""
        return np.flatnonzero(self.omega == 0.0)

    @property
    def cumulative_mass_share(self) -> FloatArray:
        """Cumulative effective mass over total mass [-]."""
        return np.cumsum(self.effective_mass) / self.total_mass


def modal_analysis(M: FloatArray, K: FloatArray) -> ModalResult:
    """Natural frequencies and mass-normalised mode shapes of ``M u'' + K u = 0``.

    Parameters
    ----------
    M : ndarray (n, n) [mass]
        Symmetric positive-definite mass matrix.
    K : ndarray (n, n) [force/length]
        Symmetric positive semi-definite stiffness matrix.
    """
    M = np.atleast_2d(np.asarray(M, dtype=float))
    K = np.atleast_2d(np.asarray(K, dtype=float))
    lam, vec = _eigenpairs(M, K)
    lam = np.where(rigid_body_modes(M, K, lam, vec), 0.0, lam)
    omega = np.sqrt(np.maximum(lam, 0.0))
    # renormalise to unit modal mass (guards rounding) and fix the sign
    vec = vec / np.sqrt(np.sum(vec * (M @ vec), axis=0))
    lead = np.argmax(np.abs(vec) - 1e-12 * np.arange(vec.shape[0])[:, None], axis=0)
    vec = vec * np.sign(vec[lead, np.arange(vec.shape[1])])
    iota = np.ones(M.shape[0])
    participation = vec.T @ M @ iota
    return ModalResult(
        omega=omega,
        shapes=vec,
        participation=participation,
        effective_mass=participation**2,
        total_mass=float(iota @ M @ iota),
    )


def _eigenpairs(M: FloatArray, K: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Eigenvalues (ascending) and vectors of ``K phi = lambda M phi``.

    A diagonal ``M`` is scaled out, ``A = M^-1/2 K M^-1/2``, leaving a standard symmetric problem;
    when ``A`` is tridiagonal (chains, shear buildings) it is solved by
    ``scipy.linalg.eigh_tridiagonal`` in O(n²). Otherwise ``scipy.linalg.eigh(K, M)``.
    """
    n = M.shape[0]
    diag = np.diag(M)
    if n > 2 and np.count_nonzero(M - np.diag(diag)) == 0 and np.all(diag > 0):
        s = 1.0 / np.sqrt(diag)
        a = K * s[:, None] * s[None, :]
        off = np.diag(a, 1)
        if np.count_nonzero(np.triu(a, 2)) == 0 and np.count_nonzero(np.tril(a, -2)) == 0:
            lam, psi = _linalg().eigh_tridiagonal(np.diag(a).copy(), off.copy())
        else:
            lam, psi = _linalg().eigh(a)
        return lam, psi * s[:, None]
    return _linalg().eigh(K, M)


def modal_damping_matrix(M: FloatArray, modes: ModalResult, zeta: FloatArray) -> FloatArray:
    """Classical damping matrix with ratio ``zeta[j]`` in mode ``j``.

    ``C = M Phi diag(2 zeta_j omega_j) Phi^T M`` (Chopra sec. 11.5), since ``Phi^T M Phi = I``.
    """
    d = 2.0 * np.asarray(zeta, dtype=float) * modes.omega
    mp = M @ modes.shapes
    return (mp * d) @ mp.T


def rayleigh_coefficients(omega_i: float, omega_j: float, zeta_i: float, zeta_j: float) -> tuple[float, float]:
    """``a0, a1`` of ``C = a0 M + a1 K`` giving ``zeta_i`` at ``omega_i`` and ``zeta_j`` at ``omega_j``.

    From ``zeta(omega) = a0 / (2 omega) + a1 omega / 2`` at both frequencies (Chopra eq. 11.4.9).
    """
    a = np.array([[1.0 / (2.0 * omega_i), omega_i / 2.0], [1.0 / (2.0 * omega_j), omega_j / 2.0]])
    a0, a1 = np.linalg.solve(a, np.array([zeta_i, zeta_j]))
    return float(a0), float(a1)


def rayleigh_zeta(omega: FloatArray, a0: float, a1: float) -> FloatArray:
    """Damping ratio ``a0 / (2 omega) + a1 omega / 2`` of Rayleigh damping at ``omega`` [rad/s]."""
    omega = np.asarray(omega, dtype=float)
    with np.errstate(divide="ignore"):
        return a0 / (2.0 * omega) + a1 * omega / 2.0


def commutator_defect(M: FloatArray, K: FloatArray, C: FloatArray) -> float:
    """Relative size of ``C M^-1 K - K M^-1 C`` (zero iff damping is classical; Caughey 1965)."""
    minv = np.linalg.inv(M)
    a = C @ minv @ K
    b = K @ minv @ C
    scale = np.linalg.norm(C) * np.linalg.norm(minv) * np.linalg.norm(K)
    return 0.0 if scale == 0 else float(np.linalg.norm(a - b) / scale)


def modal_damping(modes: ModalResult, C: FloatArray) -> tuple[FloatArray, float]:
    """Modal decay rates ``alpha_j = (Phi^T C Phi)_jj / 2`` and the coupling the modal equations neglect.

    The coupling is ``max |c_ij| / min(c_ii, c_jj)`` over ``i != j`` of ``c = Phi^T C Phi``: the
    largest damping force one mode exerts on another, relative to the smaller of their own
    damping forces at equal velocity. Neglecting it changes a modal response by at most about
    that fraction of the peak (the worst case is forcing at the resonance of the less damped mode).
    Off-diagonal terms within the rounding of the projection, ``100 n eps max |c|``, are zero;
    an off-diagonal term on an undamped mode gives an infinite coupling.
    """
    cm = modes.shapes.T @ C @ modes.shapes
    n = cm.shape[0]
    diag = np.diag(cm).copy()
    off = np.abs(cm - np.diag(diag))
    off[off <= 100.0 * n * np.finfo(float).eps * float(np.max(np.abs(cm), initial=0.0))] = 0.0
    if n == 1 or not np.any(off):
        return diag / 2.0, 0.0
    smaller = np.minimum.outer(np.abs(diag), np.abs(diag))
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where(off > 0, off / smaller, 0.0)
    return diag / 2.0, float(np.max(rel))
