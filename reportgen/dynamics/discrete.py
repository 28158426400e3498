"""One-step linear recurrences and compiled routes to run them.

Every time-stepping method here (the exact first-order-hold solution, Newmark-beta and
central difference) is, for a linear system, a recurrence on a state ``z``

    z[k+1] = Phi z[k] + Gamma0 w[k] + Gamma1 w[k+1]

with ``w`` the sampled input. The recurrences are run as:

* two states (one oscillator, one mode): stacks of such recurrences are stepped in compiled
  code (numba), rows in parallel (:func:`run_two_state_many`);
* many states (non-classical damping): the eigenvectors of ``Phi`` decouple the
  recurrence into first-order complex filters (complex modes), run as compiled IIR filters
  (``scipy.signal.lfilter``). A defective ``Phi`` (eigenvectors numerically dependent) is
  stepped directly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reportgen.dynamics.oscillator import FloatArray

#: eigenvector matrices worse conditioned than this are treated as defective
DEFECTIVE_CONDITION = 1e8


@dataclass(frozen=True)
class Recurrence:
    """``z[k+1] = phi z[k] + gamma0 w[k] + gamma1 w[k+1]``; arrays may carry leading batch axes.

    Attributes
    ----------
    phi : ndarray (..., s, s)
    gamma0 : ndarray (..., s, r)
    gamma1 : ndarray (..., s, r)
    """

    phi: FloatArray
    gamma0: FloatArray
    gamma1: FloatArray

    def __getitem__(self, index: int) -> Recurrence:
        return Recurrence(self.phi[index], self.gamma0[index], self.gamma1[index])


def foh_discretize(state: FloatArray, inputs: FloatArray, dt: float) -> Recurrence:
    """Exact discretisation of ``z' = F z + G w`` for ``w`` linear between samples.

    Van Loan's block exponential (Van Loan 1978; Chopra sec. 5.2 for the SDoF case):
    with ``A = [[F dt, G dt, 0], [0, 0, I], [0, 0, 0]]`` and ``E = expm(A)``,
    ``Phi = E11``, ``Gamma1 = E13``, ``Gamma0 = E12 - E13``. ``F`` and ``G`` may be
    stacks (leading axes) of matrices; ``scipy.linalg.expm`` handles the stack.
    """
    state = np.asarray(state, dtype=float)
    inputs = np.asarray(inputs, dtype=float)
    s, r = state.shape[-1], inputs.shape[-1]
    batch = state.shape[:-2]
    a = np.zeros(batch + (s + 2 * r, s + 2 * r))
    a[..., :s, :s] = state * dt
    a[..., :s, s : s + r] = inputs * dt
    a[..., s : s + r, s + r :] = np.eye(r)
    e = expm_stack(a)
    e12 = e[..., :s, s : s + r]
    e13 = e[..., :s, s + r :]
    return Recurrence(e[..., :s, :s].copy(), e12 - e13, e13.copy())


#: Taylor degree of :func:`expm_stack` after scaling to norm <= 1 (truncation below 1/19! = 8e-18)
TAYLOR_DEGREE = 18


def expm_stack(a: FloatArray) -> FloatArray:
    """Matrix exponential of a stack of matrices ``a (..., m, m)`` by scaling and squaring.

    Each matrix is scaled by ``2**-s`` to a 1-norm of at most 1, its exponential summed as a Taylor
    series of degree 18 (truncation error below 1/19! relative), and squared back ``s`` times
    (Moler & Van Loan 2003, "Nineteen dubious ways", method 3). All matrices of the stack are
    processed together with batched products; a single matrix goes to ``scipy.linalg.expm``.
    """
    a = np.asarray(a, dtype=float)
    if a.ndim == 2:
        import scipy.linalg  # imported when first needed

        return scipy.linalg.expm(a)
    shape = a.shape
    flat = a.reshape((-1,) + shape[-2:])
    norm = np.max(np.sum(np.abs(flat), axis=-2), axis=-1)
    squarings = np.maximum(0, np.ceil(np.log2(np.maximum(norm, 1e-300)))).astype(int)
    scaled = flat / (2.0**squarings)[:, None, None]
    eye = np.broadcast_to(np.eye(shape[-1]), flat.shape)
    result = eye.copy()
    term = eye.copy()
    for k in range(1, TAYLOR_DEGREE + 1):
        term = term @ scaled / k
        result = result + term
    for level in range(int(np.max(squarings, initial=0))):
        more = squarings > level
        result[more] = result[more] @ result[more]
    return result.reshape(shape)


def oscillator_state_matrices(omega: FloatArray, alpha: FloatArray) -> tuple[FloatArray, FloatArray]:
    """State matrices of ``u'' + 2 alpha u' + omega² u = f`` for state ``[u, u']``, input ``f``.

    Returns stacks ``F (B, 2, 2)`` and ``G (B, 2, 1)`` for the oscillators in ``omega``.
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    alpha = np.broadcast_to(np.asarray(alpha, dtype=float), omega.shape)
    f = np.zeros(omega.shape + (2, 2))
    f[..., 0, 1] = 1.0
    f[..., 1, 0] = -(omega**2)
    f[..., 1, 1] = -2.0 * alpha
    g = np.zeros(omega.shape + (2, 1))
    g[..., 1, 0] = 1.0
    return f, g


def run_two_state(rec: Recurrence, w: FloatArray, z0: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Run one two-state, single-input recurrence; see :func:`run_two_state_many`.

    Parameters
    ----------
    rec : Recurrence
        ``phi (2, 2)``, ``gamma0 (2, 1)``, ``gamma1 (2, 1)``.
    w : ndarray (N,)
        Input samples.
    z0 : ndarray (2,)
        Initial state.

    Returns
    -------
    first, second : ndarray (N,)
        The two state components at every sample.
    """
    stack = Recurrence(rec.phi[None], rec.gamma0[None], rec.gamma1[None])
    first, second = run_two_state_many(stack, np.asarray(w, dtype=float)[None, :], np.asarray(z0, dtype=float)[None])
    return first[0], second[0]


def run_two_state_many(
    rec: Recurrence, w: FloatArray, z0: FloatArray, oscillators: tuple[FloatArray, FloatArray] | None = None
) -> tuple[FloatArray, ...]:
    """Run a stack of two-state, single-input recurrences, one input row each, in compiled code.

    ``z[k+1] = phi z[k] + gamma0 w[k] + gamma1 w[k+1]`` is stepped as it stands (the state-space
    form, whose rounding stays at the level of one step) by a numba kernel that runs the rows in
    parallel (``reportgen.dynamics._kernels``).

    Parameters
    ----------
    rec : Recurrence
        Stacks ``phi (n, 2, 2)``, ``gamma0 (n, 2, 1)``, ``gamma1 (n, 2, 1)``.
    w : ndarray (n, N), or a pair (scale (n,), shared (N,))
        Input of each recurrence; the pair stands for the rank-one input ``scale[i] * shared``
        (ground motion on modes), which is then never formed as a whole.
    z0 : ndarray (n, 2)
        Initial states.
    oscillators : (omega², 2 alpha), optional
        For oscillator states ``[u, u']`` under ``u'' + 2 alpha u' + omega² u = w``: also return
        ``u'' = w - 2 alpha u' - omega² u``.

    Returns
    -------
    first, second : ndarray (n, N)
    third : ndarray (n, N)
        Only with ``oscillators``.
    """
    from reportgen.dynamics._kernels import two_state_histories

    if isinstance(w, tuple):
        scale = np.ascontiguousarray(w[0], dtype=float)
        inputs = np.ascontiguousarray(w[1], dtype=float)[None, :]
    else:
        inputs = np.ascontiguousarray(w, dtype=float)
        scale = np.ones(inputs.shape[0])
    n, steps = scale.size, inputs.shape[1]
    first = np.empty((n, steps))
    second = np.empty((n, steps))
    if oscillators is not None:
        omega2 = np.ascontiguousarray(oscillators[0], dtype=float)
        two_alpha = np.ascontiguousarray(oscillators[1], dtype=float)
        third = np.empty((n, steps))
    else:
        omega2 = two_alpha = np.zeros(n)
        third = np.empty((0, steps))
    two_state_histories(
        np.ascontiguousarray(rec.phi, dtype=float),
        np.ascontiguousarray(rec.gamma0[..., 0], dtype=float),
        np.ascontiguousarray(rec.gamma1[..., 0], dtype=float),
        scale,
        inputs,
        np.ascontiguousarray(z0, dtype=float),
        omega2,
        two_alpha,
        first,
        second,
        third,
    )
    return (first, second) if oscillators is None else (first, second, third)


def run_state_space(rec: Recurrence, w: FloatArray, z0: FloatArray) -> FloatArray:
    """Run a many-state recurrence through its complex modes (first-order IIR filters).

    Parameters
    ----------
    rec : Recurrence
        ``phi (s, s)``, ``gamma0 (s, r)``, ``gamma1 (s, r)``.
    w : ndarray (N, r)
    z0 : ndarray (s,)

    Returns
    -------
    ndarray (N, s)
    """
    from scipy.signal import lfilter  # imported when first needed: it is slow to import

    w = np.asarray(w, dtype=float)
    n = w.shape[0]
    lam, vec = np.linalg.eig(rec.phi)
    if np.linalg.cond(vec) > DEFECTIVE_CONDITION:
        return _step_directly(rec, w, z0)
    vinv = np.linalg.inv(vec)
    # x[k] = (V^-1 Gamma1 w)[k] + (V^-1 Gamma0 w)[k-1]: input of the decoupled filters
    x = w @ (vinv @ rec.gamma1).T
    x[1:] += w[:-1] @ (vinv @ rec.gamma0).T
    eta0 = vinv @ np.asarray(z0, dtype=float)
    eta = np.empty((n, lam.shape[0]), dtype=complex)
    for j, lj in enumerate(lam):
        eta[:, j] = lfilter([1.0], [1.0, -lj], x[:, j], zi=[eta0[j] - x[0, j]])[0]
    return (eta @ vec.T).real


def run_state_derivative(rec: Recurrence, w: FloatArray, dz0: FloatArray, dt: float) -> FloatArray:
    """The state derivative ``z'`` at every sample, for a first-order-hold recurrence of ``rec``.

    ``z'`` obeys ``z'' = F z' + G w'`` with ``w'`` constant over each step, so its exact recurrence
    is ``z'[k+1] = Phi z'[k] + (Gamma0 + Gamma1) (w[k+1] - w[k]) / dt`` (the zero-order hold of the
    same system). Stepping ``z'`` itself keeps its error relative to ``z'``; forming it from the
    state, ``F z + G w``, loses the digits that cancel in ``K u`` against the load in stiff systems.

    Parameters
    ----------
    rec : Recurrence
        The first-order-hold recurrence (:func:`foh_discretize`) of ``z' = F z + G w``.
    w : ndarray (N, r)
    dz0 : ndarray (s,)
        ``z'`` at the first sample, ``F z0 + G w[0]``.
    dt : float [s]
    """
    w = np.asarray(w, dtype=float)
    slopes = np.zeros_like(w)
    slopes[:-1] = np.diff(w, axis=0) / dt
    zoh = Recurrence(rec.phi, rec.gamma0 + rec.gamma1, np.zeros_like(rec.gamma1))
    return run_state_space(zoh, slopes, dz0)


def _step_directly(rec: Recurrence, w: FloatArray, z0: FloatArray) -> FloatArray:
    """Direct stepping, for a defective ``phi`` only (no decoupling exists)."""
    n = w.shape[0]
    forcing = w @ rec.gamma0.T
    forcing[:-1] += w[1:] @ rec.gamma1.T
    z = np.empty((n, rec.phi.shape[0]))
    z[0] = z0
    phi = rec.phi
    for k in range(n - 1):
        z[k + 1] = phi @ z[k] + forcing[k]
    return z


def newmark_recurrence(M: FloatArray, C: FloatArray, K: FloatArray, dt: float, gamma: float, beta: float) -> Recurrence:
    """Newmark-beta (Chopra sec. 5.4, table 5.4.2) as a recurrence on ``z = [u, v]``, ``w = p``.

    The acceleration at each step follows from equilibrium, ``a = M^-1 (p - C v - K u)``;
    the one-step map is linear in ``(u, v, p[k], p[k+1])`` and is assembled column by column.
    """
    n = M.shape[0]
    minv = np.linalg.inv(M)
    khat = K + gamma / (beta * dt) * C + M / (beta * dt * dt)
    khat_inv = np.linalg.inv(khat)
    a_coef = M / (beta * dt) + gamma / beta * C
    b_coef = M / (2.0 * beta) + dt * (gamma / (2.0 * beta) - 1.0) * C

    def step(u: FloatArray, v: FloatArray, p0: FloatArray, p1: FloatArray) -> tuple[FloatArray, FloatArray]:
        acc = minv @ (p0 - C @ v - K @ u)
        du = khat_inv @ ((p1 - p0) + a_coef @ v + b_coef @ acc)
        dv = gamma / (beta * dt) * du - gamma / beta * v + dt * (1.0 - gamma / (2.0 * beta)) * acc
        return u + du, v + dv

    eye, zero = np.eye(n), np.zeros((n, n))
    uu, vu = step(eye, zero, zero, zero)
    uv, vv = step(zero, eye, zero, zero)
    phi = np.block([[uu, uv], [vu, vv]])
    u0p, v0p = step(zero, zero, eye, zero)
    u1p, v1p = step(zero, zero, zero, eye)
    return Recurrence(phi, np.vstack([u0p, v0p]), np.vstack([u1p, v1p]))


def central_difference_recurrence(M: FloatArray, C: FloatArray, K: FloatArray, dt: float) -> Recurrence:
    """Central difference (Chopra sec. 5.3, table 5.3.1) on ``z = [u[k], u[k-1]]``, ``w = p``.

    ``u[k+1] = Khat^-1 (p[k] - (K - 2M/dt²) u[k] - (M/dt² - C/(2dt)) u[k-1])``,
    ``Khat = M/dt² + C/(2 dt)``.
    """
    n = M.shape[0]
    khat_inv = np.linalg.inv(M / dt**2 + C / (2.0 * dt))
    a_mat = K - 2.0 * M / dt**2
    b_mat = M / dt**2 - C / (2.0 * dt)
    eye, zero = np.eye(n), np.zeros((n, n))
    phi = np.block([[-khat_inv @ a_mat, -khat_inv @ b_mat], [eye, zero]])
    return Recurrence(phi, np.vstack([khat_inv, zero]), np.zeros((2 * n, n)))
