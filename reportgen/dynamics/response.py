"""Time-history response of linear systems ``M u'' + C u' + K u = p(t) - M iota a_g(t)``.

Routes:

* classical damping (``Phi^T C Phi`` diagonal): modal superposition, each mode an
  oscillator solved by the chosen method, all modes stepped together in compiled code;
* non-classical damping: the first-order state-space form ``z = [u, u']`` discretised
  exactly for inputs linear between samples (matrix exponential computed once) and run
  through its complex modes.

Methods: ``exact`` (first-order hold, exact at the samples for loads linear between
them; no stability limit), ``newmark`` (gamma, beta) and ``central_difference``
(stable for ``dt < T_min / pi``). A single degree of freedom is the 1x1 case.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from reportgen.dynamics.closed_form import closed_form_response
from reportgen.dynamics.complex_modes import ComplexModes
from reportgen.dynamics.discrete import (
    Recurrence,
    central_difference_recurrence,
    foh_discretize,
    newmark_recurrence,
    oscillator_state_matrices,
    run_state_derivative,
    run_state_space,
    run_two_state_many,
)
from reportgen.dynamics.excitation import AnalyticLoad
from reportgen.dynamics.modal import ModalResult, modal_analysis, modal_damping
from reportgen.dynamics.oscillator import FloatArray, Oscillator

METHODS = ("exact", "newmark", "central_difference")
#: coupling (``modal_damping``) up to which damping counts as classical: the modal equations then
#: neglect damping forces of at most 1e-9 of each mode's own, changing the response by about as much
CLASSICAL_TOLERANCE = 1e-9


class MethodError(ValueError):
    """The requested method cannot serve this system (e.g. central difference unstable)."""


@dataclass(frozen=True)
class Response:
    """Time history of a linear system.

    Attributes
    ----------
    t : ndarray (N,) [s]
    u : ndarray (N, n) [length]
        Displacements (relative to the ground for base excitation).
    v : ndarray (N, n) [length/s]
    a : ndarray (N, n) [length/s²]
    ground : ndarray (N,) or None [length/s²]
        The base acceleration, if any.
    steady : ndarray (N, n) or None [length]
        Steady-state part of ``u`` (closed-form harmonic loads only).
    route : str
        ``modal`` or ``state_space``.
    """

    t: FloatArray
    u: FloatArray
    v: FloatArray
    a: FloatArray
    ground: FloatArray | None = None
    steady: FloatArray | None = None
    route: str = "modal"

    @property
    def a_total(self) -> FloatArray | None:
        """Total (absolute) acceleration ``a + a_g`` under base excitation [length/s²] (None without)."""
        return None if self.ground is None else self.a + self.ground[:, None]


def _as_matrix(x: FloatArray | float) -> FloatArray:
    return np.atleast_2d(np.asarray(x, dtype=float))


def _vector(x: FloatArray | float | None, n: int, name: str) -> FloatArray:
    if x is None:
        return np.zeros(n)
    arr = np.atleast_1d(np.asarray(x, dtype=float))
    if arr.shape != (n,):
        raise ValueError(f"{name} has shape {arr.shape}; expected ({n},)")
    return arr


def _shaped(x: FloatArray, shape: tuple[int, ...], name: str, meaning: str) -> FloatArray:
    """``x`` as an array of ``shape`` (a 1-D array stands for one DoF); ValueError naming both shapes."""
    arr = np.asarray(x, dtype=float)
    if arr.ndim == 1 and len(shape) == 2 and shape[1] == 1:
        arr = arr[:, None]
    if arr.shape != shape:
        raise ValueError(f"{name} has shape {arr.shape}; expected {shape} ({meaning})")
    return arr


def check_system(M: FloatArray, K: FloatArray, C: FloatArray) -> None:
    """Raise ``ValueError`` naming what is wrong with the shapes of ``M, K, C``."""
    n = M.shape[0]
    for name, mat in (("M", M), ("K", K), ("C", C)):
        if mat.ndim != 2 or mat.shape != (n, n):
            raise ValueError(f"{name} has shape {mat.shape}; expected ({n}, {n})")


def _mode_recurrences(
    omega: FloatArray, alpha: FloatArray, dt: float, method: str, newmark: tuple[float, float]
) -> Recurrence:
    if method == "exact":
        f, g = oscillator_state_matrices(omega, alpha)
        return foh_discretize(f, g, dt)
    recs = []
    for w, a in zip(omega, alpha, strict=True):
        one, c, k = np.eye(1), np.array([[2.0 * a]]), np.array([[w * w]])
        if method == "newmark":
            recs.append(newmark_recurrence(one, c, k, dt, *newmark))
        else:
            recs.append(central_difference_recurrence(one, c, k, dt))
    return Recurrence(*(np.stack([getattr(r, f) for r in recs]) for f in ("phi", "gamma0", "gamma1")))


def _check_central_difference(omega_max: float, dt: float) -> None:
    if omega_max * dt >= 2.0:
        raise MethodError(
            f"central difference is unstable for dt = {dt:g} s: it needs dt < T_min/pi = "
            f"{2.0 / omega_max:.6g} s (shortest period {2 * np.pi / omega_max:.6g} s)"
        )


def _differences(u_ext: FloatArray, dt: float) -> tuple[FloatArray, FloatArray]:
    """Central-difference velocity and acceleration from ``u[-1..N]`` (N + 2 rows)."""
    v = (u_ext[2:] - u_ext[:-2]) / (2.0 * dt)
    a = (u_ext[2:] - 2.0 * u_ext[1:-1] + u_ext[:-2]) / dt**2
    return v, a


class LinearSystem:
    """``M u'' + C u' + K u = p``, with its modes and modal damping computed once.

    Solving several load cases of one system (or building a report of many runs) pays for the
    eigen-solution and the classical-damping test once; :meth:`response` then costs only the
    per-mode filters and the products with the mode shapes.

    Parameters
    ----------
    M, K, C : ndarray (n, n) [mass], [force/length], [force s/length]
    modes : ModalResult, optional
        The undamped modes of ``(M, K)`` when already known.
    """

    def __init__(self, M: FloatArray, K: FloatArray, C: FloatArray, modes: ModalResult | None = None):
        self.M, self.K, self.C = _as_matrix(M), _as_matrix(K), _as_matrix(C)
        check_system(self.M, self.K, self.C)
        self.modes = modal_analysis(self.M, self.K) if modes is None else modes
        self.alpha, self.coupling = modal_damping(self.modes, self.C)
        self._recurrences: dict[tuple[float, str, tuple[float, float]], Recurrence] = {}
        self._complex: ComplexModes | None = None

    @property
    def complex_modes(self) -> ComplexModes:
        """The complex modes of the state matrix (computed when first needed)."""
        if self._complex is None:
            self._complex = ComplexModes.of(self.M, self.K, self.C)
        return self._complex

    @property
    def has_closed_form(self) -> bool:
        """Whether :meth:`closed_form_response` can serve: every mode elastic, and for non-classical
        damping a well-conditioned complex-mode decomposition."""
        if np.any(self.modes.omega == 0.0):
            return False
        return self.classical or self.complex_modes.usable

    def mode_recurrences(self, dt: float, method: str, newmark: tuple[float, float]) -> Recurrence:
        """The one-step recurrence of every mode for this step and method (computed once, then reused)."""
        key = (float(dt), method, tuple(newmark))
        if key not in self._recurrences:
            self._recurrences[key] = _mode_recurrences(self.modes.omega, self.alpha, dt, method, newmark)
        return self._recurrences[key]  # type: ignore[return-value]

    @property
    def n(self) -> int:
        """Number of degrees of freedom."""
        return self.M.shape[0]

    @property
    def classical(self) -> bool:
        """True when modal superposition decouples the damped equations exactly."""
        return self.coupling <= CLASSICAL_TOLERANCE

    def response(
        self,
        dt: float,
        n_steps: int,
        force: FloatArray | None = None,
        ground: FloatArray | None = None,
        u0: FloatArray | None = None,
        v0: FloatArray | None = None,
        *,
        method: str = "exact",
        newmark: tuple[float, float] = (0.5, 0.25),
        t_start: float = 0.0,
    ) -> Response:
        """The response on ``n_steps`` samples; arguments as :func:`linear_response`."""
        if method not in METHODS:
            raise ValueError(f"unknown method {method!r}; expected one of {METHODS}")
        if dt <= 0 or n_steps < 1:
            raise ValueError(f"need dt > 0 and n_steps >= 1, got dt={dt}, n_steps={n_steps}")
        n = self.n
        u0v, v0v = _vector(u0, n, "u0"), _vector(v0, n, "v0")
        p = None if force is None else _shaped(force, (n_steps, n), "force", "one row per step, one column per DoF")
        if p is not None and not np.any(p):
            p = None
        ag = None if ground is None else _shaped(ground, (n_steps,), "ground", "one value per step")
        t = t_start + dt * np.arange(n_steps)
        if method == "central_difference":
            _check_central_difference(float(np.max(self.modes.omega)), dt)
        if self.classical:
            recs = self.mode_recurrences(dt, method, newmark)
            u, v, a = _modal_route(self.modes, self.alpha, dt, n_steps, p, ag, u0v, v0v, method, newmark, self.M, recs)
            route = "modal"
        else:
            p_full = np.zeros((n_steps, n)) if p is None else p
            u, v, a = _state_space_route(self.M, self.K, self.C, dt, p_full, ag, u0v, v0v, method, newmark)
            route = "state_space"
        return Response(t, u, v, a, ag, None, route)

    def closed_form_response(
        self,
        t: FloatArray,
        loads: Mapping[int, AnalyticLoad],
        u0: FloatArray | None = None,
        v0: FloatArray | None = None,
    ) -> Response:
        """Closed-form response to analytic loads ``{dof index (0-based): load}``.

        Classical damping: each mode ``j`` carries the pieces of every load scaled by
        ``phi[dof, j]`` and is solved in closed form (``reportgen.dynamics.closed_form``); ``u = Phi q``.
        Non-classical damping: the complex modes of the state matrix, each solved in closed form
        (``reportgen.dynamics.complex_modes``).
        """
        if not self.has_closed_form:
            raise MethodError(
                "the closed form needs every natural frequency > 0 (this system has a rigid-body mode)"
                if np.any(self.modes.omega == 0.0)
                else "the closed form needs a diagonalisable state matrix (the complex modes are defective)"
            )
        if not self.classical:
            t = np.asarray(t, dtype=float)
            u0v, v0v = _vector(u0, self.n, "u0"), _vector(v0, self.n, "v0")
            u, v, a, steady = self.complex_modes.response(t, loads, u0v, v0v)
            return Response(t, u, v, a, None, steady, "complex_modes")
        modes, alpha, M, C, K = self.modes, self.alpha, self.M, self.C, self.K
        t = np.asarray(t, dtype=float)
        n = self.n
        u0v, v0v = _vector(u0, n, "u0"), _vector(v0, n, "v0")
        phi = modes.shapes
        q0, qd0 = phi.T @ M @ u0v, phi.T @ M @ v0v
        p = np.zeros((t.shape[0], n))
        for dof, load in loads.items():
            p[:, dof] = load.sample(t)
        q = np.empty((t.shape[0], n))
        qd = np.empty_like(q)
        steady = None
        for j in range(n):
            pieces = [pc.scaled(phi[dof, j]) for dof, load in loads.items() for pc in load.pieces()]
            res = closed_form_response(1.0, Oscillator(modes.omega[j], alpha[j]), pieces, t, q0[j], qd0[j])
            q[:, j], qd[:, j] = res.u, res.v
            if res.steady is not None:
                steady = np.zeros_like(q) if steady is None else steady
                steady[:, j] = res.steady
        u, v = q @ phi.T, qd @ phi.T
        a = (p - v @ C.T - u @ K.T) @ np.linalg.inv(M).T
        return Response(t, u, v, a, None, None if steady is None else steady @ phi.T, "modal")


def linear_response(
    M: FloatArray,
    K: FloatArray,
    C: FloatArray,
    dt: float,
    n_steps: int,
    force: FloatArray | None = None,
    ground: FloatArray | None = None,
    u0: FloatArray | None = None,
    v0: FloatArray | None = None,
    *,
    method: str = "exact",
    newmark: tuple[float, float] = (0.5, 0.25),
    t_start: float = 0.0,
) -> Response:
    """Response of ``M u'' + C u' + K u = force - M iota ground`` on ``n_steps`` samples.

    Parameters
    ----------
    M, K, C : ndarray (n, n) [mass], [force/length], [force s/length]
    dt : float [s]
        Sample interval.
    n_steps : int
        Number of samples (``t = t_start + dt * arange(n_steps)``).
    force : ndarray (n_steps, n) [force], optional
        Applied forces, linear between samples.
    ground : ndarray (n_steps,) [length/s²], optional
        Base acceleration; responses are then relative to the ground.
    u0, v0 : ndarray (n,), optional
        Initial displacement and velocity.
    method : {"exact", "newmark", "central_difference"}
    newmark : (gamma, beta)
        Newmark parameters; ``(0.5, 0.25)`` average, ``(0.5, 1/6)`` linear acceleration.
    """
    return LinearSystem(M, K, C).response(
        dt, n_steps, force, ground, u0, v0, method=method, newmark=newmark, t_start=t_start
    )


def _modal_route(
    modes: ModalResult,
    alpha: FloatArray,
    dt: float,
    n_steps: int,
    p: FloatArray | None,
    ag: FloatArray | None,
    u0: FloatArray,
    v0: FloatArray,
    method: str,
    newmark: tuple[float, float],
    M: FloatArray,
    recs: Recurrence,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    phi = modes.shapes
    omega = modes.omega
    n = phi.shape[0]
    # modal forces, one mode per row: Phi^T p, and -Phi^T M iota a_g = -Gamma_j a_g (rank one)
    forces: FloatArray | tuple[FloatArray, FloatArray]
    if p is None and ag is not None:
        forces = (-modes.participation, ag)
    else:
        forces = phi.T @ p.T if p is not None else np.zeros((n, n_steps))
        if ag is not None:
            forces -= np.outer(modes.participation, ag)
    q0 = phi.T @ M @ u0
    qd0 = phi.T @ M @ v0
    if method == "central_difference":
        if isinstance(forces, tuple):
            forces = np.outer(*forces)
        # state [q[k], q[k-1]], started from q[-1] = q0 - dt qd0 + dt²/2 qdd0
        qdd0 = forces[:, 0] - 2 * alpha * qd0 - omega**2 * q0
        q_prev = q0 - dt * qd0 + dt * dt / 2.0 * qdd0
        padded = np.hstack([forces, np.zeros((n, 1))])
        q_ext = np.empty((n, n_steps + 2))
        q_ext[:, 0] = q_prev
        q_ext[:, 1:] = run_two_state_many(recs, padded, np.column_stack([q0, q_prev]))[0]
        qd, qdd = _differences(q_ext.T, dt)
        return q_ext[:, 1:-1].T @ phi.T, qd @ phi.T, qdd @ phi.T
    # modal coordinates stored one mode per row (contiguous), multiplied out as q^T Phi^T
    q, qd, qdd = run_two_state_many(recs, forces, np.column_stack([q0, qd0]), (omega**2, 2.0 * alpha))
    return q.T @ phi.T, qd.T @ phi.T, qdd.T @ phi.T


def _state_space_route(
    M: FloatArray,
    K: FloatArray,
    C: FloatArray,
    dt: float,
    p: FloatArray,
    ag: FloatArray | None,
    u0: FloatArray,
    v0: FloatArray,
    method: str,
    newmark: tuple[float, float],
) -> tuple[FloatArray, FloatArray, FloatArray]:
    n = M.shape[0]
    p_eff = p if ag is None else p - np.outer(ag, M @ np.ones(n))
    minv = np.linalg.inv(M)
    if method == "exact":
        f = np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ K, -minv @ C]])
        g = np.vstack([np.zeros((n, n)), minv])
        rec = foh_discretize(f, g, dt)
        z = run_state_space(rec, p_eff, np.concatenate([u0, v0]))
        dz0 = np.concatenate([v0, minv @ (p_eff[0] - C @ v0 - K @ u0)])
        return z[:, :n], z[:, n:], run_state_derivative(rec, p_eff, dz0, dt)[:, n:]
    elif method == "newmark":
        z = run_state_space(newmark_recurrence(M, C, K, dt, *newmark), p_eff, np.concatenate([u0, v0]))
    else:
        a0 = minv @ (p_eff[0] - C @ v0 - K @ u0)
        u_prev = u0 - dt * v0 + dt * dt / 2.0 * a0
        padded = np.vstack([p_eff, np.zeros((1, n))])
        z = run_state_space(central_difference_recurrence(M, C, K, dt), padded, np.concatenate([u0, u_prev]))
        u_ext = np.vstack([u_prev[None, :], z[:, :n]])
        v, a = _differences(u_ext, dt)
        return u_ext[1:-1], v, a
    u, v = z[:, :n], z[:, n:]
    a = (p_eff - v @ C.T - u @ K.T) @ minv.T
    return u, v, a


def closed_form_modal_response(
    M: FloatArray,
    K: FloatArray,
    C: FloatArray,
    t: FloatArray,
    loads: Mapping[int, AnalyticLoad],
    u0: FloatArray | None = None,
    v0: FloatArray | None = None,
) -> Response:
    """Closed-form response to analytic loads ``{dof index (0-based): load}``, classical damping.

    As :meth:`LinearSystem.closed_form_response` of ``LinearSystem(M, K, C)``.
    """
    return LinearSystem(M, K, C).closed_form_response(t, loads, u0, v0)
