"""Compiled kernels (numba) for work that is many small recurrences.

Imported lazily by the functions that use them, so that ``import reportgen.dynamics`` stays fast
and the just-in-time compilation (cached on disk after the first run) is paid only when needed.
"""

from __future__ import annotations

import numba
import numpy as np


def _compiled(fn):
    """``fn`` compiled for parallel loops, cached on disk where numba finds a writable folder.

    On a read-only install with no writable cache folder (numba raises at decoration), the kernel
    is compiled in memory for this process instead: the same code, only slower to start.
    """
    try:
        return numba.njit(parallel=True, cache=True)(fn)
    except RuntimeError:
        return numba.njit(parallel=True, cache=False)(fn)


def _helper(fn):
    """``fn`` compiled for calls from the kernels (cached on disk where numba can)."""
    try:
        return numba.njit(cache=True)(fn)
    except RuntimeError:
        return numba.njit(cache=False)(fn)


@_helper
def hermite_peak(y0: float, y1: float, d0: float, d1: float, h: float) -> float:  # pragma: no cover - compiled
    """Largest ``|p|`` at the interior critical points of the cubic Hermite interpolant on one step.

    ``p`` matches ``y`` and ``y' = d`` at both ends of a step of length ``h``; it is called where
    ``d`` changes sign, so ``p'`` has a root inside. Between samples the response to a load linear
    there is smooth, and the cubic's peak is that of the response to ``O((omega h)^4 / 384)``
    (the Hermite remainder), below 1e-4 at >= 16 samples per period.
    """
    big_d0 = h * d0
    big_d1 = h * d1
    delta = y1 - y0
    b = 3.0 * delta - 2.0 * big_d0 - big_d1
    c = -2.0 * delta + big_d0 + big_d1
    best = 0.0
    # p'(s) = D0 + 2 b s + 3 c s² on s in (0, 1)
    if abs(c) <= 1e-12 * (abs(b) + abs(big_d0)):
        roots = (-big_d0 / (2.0 * b) if b != 0.0 else -1.0, -1.0)
    else:
        disc = b * b - 3.0 * c * big_d0
        if disc < 0.0:
            return 0.0
        q = -(b + np.copysign(np.sqrt(disc), b))
        roots = (q / (3.0 * c), big_d0 / q if q != 0.0 else -1.0)
    for s in roots:
        if 0.0 < s < 1.0:
            best = max(best, abs(y0 + s * (big_d0 + s * (b + s * c))))
    return best


@_compiled
def oscillator_peaks(
    phi: np.ndarray,
    gamma0: np.ndarray,
    gamma1: np.ndarray,
    two_alpha: np.ndarray,
    omega2: np.ndarray,
    f: np.ndarray,
    step: float,
    out: np.ndarray,
) -> None:  # pragma: no cover - compiled; covered through response_spectrum
    """Run ``z[k+1] = phi z[k] + gamma0 f[k] + gamma1 f[k+1]`` from rest for each oscillator.

    Keeps only what a spectrum needs: the peaks of ``|u|``, ``|u'|`` and ``|2 alpha u' + omega² u|``
    (the total acceleration) and the final state. Each peak is that of the continuous response:
    in a step where a quantity's derivative changes sign, its extremum between the samples is read
    from the cubic Hermite interpolant of its values and derivatives there (``hermite_peak``),
    with ``u' = v``, ``v' = a = f - 2 alpha v - omega² u`` and ``a_total' = -(2 alpha a + omega² v)``.
    Oscillators run in parallel; each is independent, so the result does not depend on the number
    of threads.

    ``out[i]`` receives ``(max|u|, max|u'|, max|a_total|, u[-1], u'[-1])``.
    """
    n = phi.shape[0]
    steps = f.shape[0]
    h = step
    for i in numba.prange(n):
        p00 = phi[i, 0, 0]
        p01 = phi[i, 0, 1]
        p10 = phi[i, 1, 0]
        p11 = phi[i, 1, 1]
        a0u = gamma0[i, 0]
        a0v = gamma0[i, 1]
        a1u = gamma1[i, 0]
        a1v = gamma1[i, 1]
        c = two_alpha[i]
        w2 = omega2[i]
        u = 0.0
        v = 0.0
        peak_u = 0.0
        peak_v = 0.0
        peak_a = 0.0
        acc = f[0]  # u'' at rest
        tot = 0.0  # total acceleration -(c u' + w2 u)
        jerk = -c * acc  # its derivative -(c u'' + w2 u')
        for k in range(steps - 1):
            fk = f[k]
            fk1 = f[k + 1]
            un = p00 * u + p01 * v + a0u * fk + a1u * fk1
            vn = p10 * u + p11 * v + a0v * fk + a1v * fk1
            tot_n = -(c * vn + w2 * un)
            acc_n = fk1 + tot_n
            jerk_n = -(c * acc_n + w2 * vn)
            # an interior extremum exceeds the larger end value by less than h (|d0| + |d1|) / 4:
            # only steps where that could raise the peak are interpolated
            if v * vn < 0.0 and max(abs(u), abs(un)) + 0.25 * h * (abs(v) + abs(vn)) > peak_u:
                peak_u = max(peak_u, hermite_peak(u, un, v, vn, h))
            if acc * acc_n < 0.0 and max(abs(v), abs(vn)) + 0.25 * h * (abs(acc) + abs(acc_n)) > peak_v:
                peak_v = max(peak_v, hermite_peak(v, vn, acc, acc_n, h))
            if jerk * jerk_n < 0.0 and max(abs(tot), abs(tot_n)) + 0.25 * h * (abs(jerk) + abs(jerk_n)) > peak_a:
                peak_a = max(peak_a, hermite_peak(tot, tot_n, jerk, jerk_n, h))
            u = un
            v = vn
            acc = acc_n
            tot = tot_n
            jerk = jerk_n
            peak_u = max(peak_u, abs(u))
            peak_v = max(peak_v, abs(v))
            peak_a = max(peak_a, abs(tot))
        out[i, 0] = peak_u
        out[i, 1] = peak_v
        out[i, 2] = peak_a
        out[i, 3] = u
        out[i, 4] = v


@_compiled
def two_state_histories(
    phi: np.ndarray,
    gamma0: np.ndarray,
    gamma1: np.ndarray,
    scale: np.ndarray,
    w: np.ndarray,
    z0: np.ndarray,
    omega2: np.ndarray,
    two_alpha: np.ndarray,
    first: np.ndarray,
    second: np.ndarray,
    third: np.ndarray,
) -> None:  # pragma: no cover - compiled; covered through run_two_state_many
    """Run ``z[k+1] = phi z[k] + gamma0 w[k] + gamma1 w[k+1]`` for each row, storing every sample.

    The input of row ``i`` is ``scale[i] * w[0]`` when ``w`` has one row (a shared, rank-one input such
    as ground motion on modes), else ``scale[i] * w[i]``. When ``third`` has rows, it receives
    ``input - two_alpha z2 - omega2 z1`` (the acceleration of an oscillator state ``[u, u']``).
    Rows run in parallel and are independent, so the result does not depend on the number of threads.
    """
    n = phi.shape[0]
    steps = first.shape[1]
    shared = w.shape[0] == 1
    accel = third.shape[0] > 0
    for i in numba.prange(n):
        row = i - i if shared else i  # (both branches of the index type prange gives)
        s = scale[i]
        p00 = phi[i, 0, 0]
        p01 = phi[i, 0, 1]
        p10 = phi[i, 1, 0]
        p11 = phi[i, 1, 1]
        a0u = gamma0[i, 0]
        a0v = gamma0[i, 1]
        a1u = gamma1[i, 0]
        a1v = gamma1[i, 1]
        u = z0[i, 0]
        v = z0[i, 1]
        first[i, 0] = u
        second[i, 0] = v
        for k in range(steps - 1):
            fk = s * w[row, k]
            fk1 = s * w[row, k + 1]
            un = p00 * u + p01 * v + a0u * fk + a1u * fk1
            v = p10 * u + p11 * v + a0v * fk + a1v * fk1
            u = un
            first[i, k + 1] = u
            second[i, k + 1] = v
        if accel:
            c = two_alpha[i]
            k2 = omega2[i]
            for k in range(steps):
                third[i, k] = s * w[row, k] - c * second[i, k] - k2 * first[i, k]
