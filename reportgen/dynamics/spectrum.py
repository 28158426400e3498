"""Response spectra of ground motions, shock spectra of pulses and frequency response.

Response spectrum kernel: the exact solution for a ground acceleration linear between
samples (Nigam & Jennings 1969; Chopra, *Dynamics of Structures*, sec. 5.2), its one-step
coefficients from one batched matrix exponential, run for all oscillators in compiled code
(``reportgen.dynamics._kernels``) with the peaks taken on the fly. The peaks are those of the
continuous response: in every step where a quantity turns, its extremum between the samples is
read from the cubic Hermite interpolant of its values and derivatives at both ends (error
``O((omega h)^4 / 384)``), and where a period is short against the record's step (fewer than
``samples_per_period`` samples per period) the same exact solution is evaluated on sub-steps
of ``dt / m`` of the linearly interpolated record. After the record ends the ground returns
linearly to rest over one step and the oscillator rings down freely; that free vibration is
evaluated in closed form over one natural period, so that a late peak is not missed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reportgen.dynamics.closed_form import piece_response
from reportgen.dynamics.discrete import foh_discretize, oscillator_state_matrices
from reportgen.dynamics.excitation import Pulse
from reportgen.dynamics.oscillator import FloatArray, Oscillator, free_response_many

#: most samples of a sub-stepped record (memory bound of the refinement)
MAX_REFINED = 4_000_000


@dataclass(frozen=True)
class ResponseSpectrum:
    """Elastic response spectrum.

    Attributes
    ----------
    periods : ndarray (nT,) [s]
    damping : ndarray (nz,) [-]
    Sd : ndarray (nz, nT) [length]
        Peak relative displacement ``max |u|``.
    Sv : ndarray (nz, nT) [length/s]
        Peak relative velocity ``max |u'|``.
    Sa : ndarray (nz, nT) [length/s²]
        Peak total acceleration ``max |u'' + a_g|``.
    PSv, PSa : ndarray (nz, nT)
        Pseudo-velocity ``omega Sd`` and pseudo-acceleration ``omega² Sd``.
    substeps : ndarray (nT,) of int
        Sub-steps per record step used for each period.
    """

    periods: FloatArray
    damping: FloatArray
    Sd: FloatArray
    Sv: FloatArray
    Sa: FloatArray
    PSv: FloatArray
    PSa: FloatArray
    substeps: np.ndarray


def response_spectrum(
    accel: FloatArray,
    dt: float,
    periods: FloatArray,
    damping: FloatArray,
    *,
    samples_per_period: int = 16,
    max_substeps: int = 256,
) -> ResponseSpectrum:
    """Response spectrum of the ground acceleration ``accel`` sampled at ``dt``.

    Parameters
    ----------
    accel : ndarray (N,) [length/s²]
        Ground acceleration; the results carry its units.
    dt : float [s]
    periods : ndarray (nT,) [s]
        Oscillator periods, all > 0.
    damping : ndarray (nz,) [-]
        Damping ratios, all >= 0.
    samples_per_period : int
        Minimum samples per period (sub-stepping below it); at 16 the Hermite reading of the peaks
        between samples is within 1e-4 of the continuous peak.
    max_substeps : int
        Upper bound on sub-steps per record step (also bounded by ``MAX_REFINED`` samples in all).
    """
    accel = np.asarray(accel, dtype=float).ravel()
    periods = np.atleast_1d(np.asarray(periods, dtype=float))
    damping = np.atleast_1d(np.asarray(damping, dtype=float))
    if accel.size < 2:
        raise ValueError("the record needs at least two samples")
    if dt <= 0 or np.any(periods <= 0) or np.any(damping < 0):
        raise ValueError("need dt > 0, periods > 0 and damping >= 0")
    omega = 2.0 * np.pi / periods
    # sub-steps per record step, bounded so that a sub-stepped record stays under MAX_REFINED samples
    cap = max(1, min(max_substeps, MAX_REFINED // accel.size))
    substeps = np.clip(np.ceil(samples_per_period * dt / periods), 1, cap).astype(int)
    record = np.append(accel, 0.0)  # the ground returns linearly to rest over one step
    t_coarse = dt * np.arange(record.size)
    shape = (damping.size, periods.size)
    sd, sv, sa = np.empty(shape), np.empty(shape), np.empty(shape)
    for m in np.unique(substeps):
        cols = np.flatnonzero(substeps == m)
        h = dt / m
        ag = record if m == 1 else np.interp(h * np.arange((record.size - 1) * m + 1), t_coarse, record)
        w = np.repeat(omega[cols][None, :], damping.size, axis=0).ravel()
        a = (damping[:, None] * omega[cols][None, :]).ravel()
        peaks = _oscillator_peaks(w, a, h, -ag)
        sd[:, cols], sv[:, cols], sa[:, cols] = (p.reshape(damping.size, cols.size) for p in peaks)
    return ResponseSpectrum(periods, damping, sd, sv, sa, omega * sd, omega**2 * sd, substeps)


def _oscillator_peaks(
    omega: FloatArray, alpha: FloatArray, h: float, f: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Peaks of |u|, |u'| and |u'' + a_g| of oscillators at rest under ``u'' + 2 alpha u' + omega² u = f``.

    ``f`` (= -a_g) is linear between samples ``h`` apart: each oscillator runs the exact one-step
    recurrence of its state in compiled code, with the peaks taken as it goes (no histories are
    stored). After the last sample the oscillators vibrate freely, and that free vibration is
    evaluated in closed form over one period (where its largest peaks lie) from the final state.
    """
    from reportgen.dynamics._kernels import oscillator_peaks

    rec = foh_discretize(*oscillator_state_matrices(omega, alpha), h)
    n = omega.size
    result = np.empty((n, 5))
    oscillator_peaks(
        np.ascontiguousarray(rec.phi),
        np.ascontiguousarray(rec.gamma0[..., 0]),
        np.ascontiguousarray(rec.gamma1[..., 0]),
        2.0 * alpha,
        omega**2,
        np.ascontiguousarray(f, dtype=float),
        float(h),
        result,
    )
    sd, sv, sa, end_u, end_v = (result[:, k].copy() for k in range(5))
    # free vibration after the record, in closed form over one natural period (400 points), where it
    # can matter: an under-damped oscillator released from (u, v) never exceeds the amplitude
    # A = sqrt(u² + ((v + alpha u)/omega_D)²) in u, omega A in v and omega (omega + 2 alpha) A in total
    # acceleration, so oscillators whose bounds stay below their forced peaks are skipped
    wd2 = (omega - alpha) * (omega + alpha)
    under = wd2 > 0
    amp = np.full(n, np.inf)
    wd = np.sqrt(np.where(under, wd2, 1.0))
    amp[under] = np.hypot(end_u[under], (end_v[under] + alpha[under] * end_u[under]) / wd[under])
    need = ~under | (amp > sd) | (omega * amp > sv) | (omega * (omega + 2.0 * alpha) * amp > sa)
    if np.any(need):
        k = np.flatnonzero(need)
        tau = np.linspace(0.0, 1.0, 401)[None, :] * (2.0 * np.pi / omega[k])[:, None]
        fu, fv = free_response_many(omega[k], alpha[k], tau, end_u[k], end_v[k])
        sd[k] = np.maximum(sd[k], np.max(np.abs(fu), axis=1))
        sv[k] = np.maximum(sv[k], np.max(np.abs(fv), axis=1))
        sa[k] = np.maximum(
            sa[k], np.max(np.abs((2.0 * alpha[k])[:, None] * fv + (omega[k] ** 2)[:, None] * fu), axis=1)
        )
    return sd, sv, sa


@dataclass(frozen=True)
class ShockSpectrum:
    """Peak response of an SDoF oscillator to a pulse, against pulse length.

    Attributes
    ----------
    duration_ratios : ndarray (n,) [-]
        Pulse duration over natural period, ``t_d / T_n``.
    peak_ratio : ndarray (n,) [-]
        ``max |u| / u_st`` with ``u_st = amplitude / k``.
    peak_time_ratio : ndarray (n,) [-]
        Time of the peak over ``t_d``; above 1 the peak is in free vibration.
    """

    duration_ratios: FloatArray
    peak_ratio: FloatArray
    peak_time_ratio: FloatArray


def shock_spectrum(shape: str, duration_ratios: FloatArray, zeta: float = 0.0) -> ShockSpectrum:
    """Shock spectrum of a ``rectangular``, ``half_sine``, ``triangular`` or ``sawtooth`` pulse.

    The closed-form response (``reportgen.dynamics.closed_form``) of a unit oscillator
    (``T_n = 1 s``, ``k = 1``) is scanned on a fine grid, with the pulse's breakpoints, over the
    pulse and one and a half periods after it (where the largest free-vibration peak lies). Every
    local maximum of ``|u|`` within 0.1 % of the largest sample is polished with a bounded scalar
    optimiser on the closed form itself, and the largest polished peak is taken (the earliest of
    equal ones: undamped free vibration repeats its peak every period).
    """
    ratios = np.atleast_1d(np.asarray(duration_ratios, dtype=float))
    omega = 2.0 * np.pi
    osc = Oscillator.from_zeta(omega, zeta)
    m = 1.0 / omega**2  # k = m omega² = 1, so u_st = amplitude = 1
    peak = np.empty_like(ratios)
    when = np.empty_like(ratios)
    for i, td in enumerate(ratios):
        pieces = Pulse(shape, 1.0, float(td)).pieces()

        def disp(t: FloatArray, pieces=pieces) -> FloatArray:
            t = np.atleast_1d(t)
            return sum(piece_response(m, osc, pc, t)[0] for pc in pieces)

        end = td + 1.5
        n = int(min(200_000, max(2_000, 400 * end)))
        grid = np.union1d(np.linspace(0.0, end, n), [pc.start for pc in pieces])
        best_t, best = _largest_peak(disp, grid, end)
        peak[i], when[i] = best, best_t / td
    return ShockSpectrum(ratios, peak, when)


def _largest_peak(disp, grid: FloatArray, end: float) -> tuple[float, float]:
    """Time and value of the largest ``|disp|``: each candidate local maximum on ``grid`` polished."""
    import scipy.optimize  # imported when first needed

    values = np.abs(disp(grid))
    top = float(np.max(values))
    inner = (values[1:-1] >= values[:-2]) & (values[1:-1] >= values[2:])
    candidates = [k + 1 for k in np.flatnonzero(inner) if values[k + 1] >= (1.0 - 1e-3) * top]
    if values[-1] >= (1.0 - 1e-3) * top:
        candidates.append(grid.size - 1)
    best_t, best = float(grid[int(np.argmax(values))]), top
    for k in candidates:
        lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
        opt = scipy.optimize.minimize_scalar(
            lambda s: -abs(float(disp(s)[0])),
            bounds=(lo, hi),
            method="bounded",
            options={"xatol": 1e-12 * max(1.0, end)},
        )
        value, at = -float(opt.fun), float(opt.x)
        if value > best * (1.0 + 1e-12) or (value >= best * (1.0 - 1e-12) and at < best_t):
            best_t, best = at, max(value, best)
    return best_t, best


@dataclass(frozen=True)
class FrequencyResponse:
    """Steady-state response of an SDoF oscillator to harmonic force.

    Attributes
    ----------
    ratios : ndarray (n,) [-]
        Forcing over natural frequency, ``omega / omega_n``.
    damping : ndarray (nz,) [-]
    amplification : ndarray (nz, n) [-]
        ``R_d = 1 / sqrt((1 - r²)² + (2 zeta r)²)`` (Chopra eq. 3.2.11); infinite at
        undamped resonance.
    phase : ndarray (nz, n) [deg]
        ``atan2(2 zeta r, 1 - r²)`` in degrees, 0 to 180 (Chopra eq. 3.2.12).
    """

    ratios: FloatArray
    damping: FloatArray
    amplification: FloatArray
    phase: FloatArray


def frequency_response(ratios: FloatArray, damping: FloatArray) -> FrequencyResponse:
    """Dynamic amplification and phase lag against frequency ratio for each damping ratio."""
    r = np.atleast_1d(np.asarray(ratios, dtype=float))[None, :]
    z = np.atleast_1d(np.asarray(damping, dtype=float))[:, None]
    denom = np.hypot(1.0 - r**2, 2.0 * z * r)
    with np.errstate(divide="ignore"):
        rd = np.where(denom > 0, 1.0 / np.where(denom > 0, denom, 1.0), np.inf)
    phase = np.degrees(np.arctan2(2.0 * z * r, 1.0 - r**2))
    phase = np.where((z == 0) & (r == 1.0), 90.0, phase)
    return FrequencyResponse(r[0], z[:, 0], rd, phase)
