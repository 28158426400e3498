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


@_compiled
def oscillator_peaks(
    phi: np.ndarray,
    gamma0: np.ndarray,
    gamma1: np.ndarray,
    two_alpha: np.ndarray,
    omega2: np.ndarray,
    f: np.ndarray,
    out: np.ndarray,
) -> None:  # pragma: no cover - compiled; covered through response_spectrum
    """Run ``z[k+1] = phi z[k] + gamma0 f[k] + gamma1 f[k+1]`` from rest for each oscillator.

    Keeps only what a spectrum needs: the peaks of ``|u|``, ``|u'|`` and ``|2 alpha u' + omega² u|``
    (the total acceleration) and the final state. Oscillators run in parallel; each is independent,
    so the result does not depend on the number of threads.

    ``out[i]`` receives ``(max|u|, max|u'|, max|a_total|, u[-1], u'[-1])``.
    """
    n = phi.shape[0]
    steps = f.shape[0]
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
        for k in range(steps - 1):
            fk = f[k]
            fk1 = f[k + 1]
            un = p00 * u + p01 * v + a0u * fk + a1u * fk1
            v = p10 * u + p11 * v + a0v * fk + a1v * fk1
            u = un
            peak_u = max(peak_u, abs(u))
            peak_v = max(peak_v, abs(v))
            peak_a = max(peak_a, abs(c * v + w2 * u))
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
