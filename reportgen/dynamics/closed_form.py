"""Closed-form response of a damped SDoF oscillator to analytic loads, every ``zeta >= 0``.

For ``m u'' + c u' + k u = F(t)`` with ``F`` a sum of :class:`~reportgen.dynamics.excitation.Piece`
objects, the response is the free vibration from the initial conditions plus, for each
piece, its response from rest. With ``h`` the unit-velocity response and
``h0 = h' + 2 alpha h`` the unit-displacement response (``reportgen.dynamics.oscillator``):

* step ``p`` (Chopra sec. 4.3): ``u = (p/k) (1 - h0)``, ``v = (p/m) h``;
* ramp ``p t`` (Chopra sec. 4.4): ``u = (p/k) (t - 2 alpha/omega² (1 - h0) - h)``,
  ``v = (p/k) (1 - h0)``;
* sine ``p sin W t + q cos W t`` (Chopra sec. 3.2): the steady state
  ``u_p = C sin W t + D cos W t`` with
  ``C = (p (k - m W²) + q c W) / Delta``, ``D = (q (k - m W²) - p c W) / Delta``,
  ``Delta = (k - m W²)² + (c W)²``, plus the free vibration that cancels ``u_p(0)``
  and ``u_p'(0)``. At undamped resonance (``c = 0``, ``k = m W²`` to 1e-9) the steady state is
  ``u_p = t (q sin W t - p cos W t) / (2 m W)``, which grows linearly in time.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from reportgen.dynamics.excitation import Piece
from reportgen.dynamics.oscillator import FloatArray, Oscillator, free_response, unit_velocity_response

#: |k - m W²| below this fraction of k counts as undamped resonance (the secular solution is used)
RESONANCE_TOLERANCE = 1e-9


@dataclass(frozen=True)
class ClosedFormResponse:
    """Displacement and velocity from a closed-form solution.

    Attributes
    ----------
    u : ndarray [length]
    v : ndarray [length/time]
    steady : ndarray [length] or None
        The steady-state (particular) part of ``u`` for harmonic pieces, if any.
    """

    u: FloatArray
    v: FloatArray
    steady: FloatArray | None = None


def harmonic_steady_state(m: float, osc: Oscillator, piece: Piece, tau: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Particular solution ``u_p`` and ``u_p'`` for a ``sine`` piece, ``tau`` since its start."""
    k = m * osc.omega**2
    c = 2.0 * m * osc.alpha
    w = piece.omega
    p, q = piece.p, piece.q
    r = k - m * w * w
    delta = r * r + (c * w) ** 2
    sin, cos = np.sin(w * tau), np.cos(w * tau)
    if c == 0.0 and abs(r) <= RESONANCE_TOLERANCE * k:  # undamped resonance
        g = 1.0 / (2.0 * m * w)
        up = g * tau * (q * sin - p * cos)
        vp = g * ((q * sin - p * cos) + w * tau * (q * cos + p * sin))
        return up, vp
    big_c = (p * r + q * c * w) / delta
    big_d = (q * r - p * c * w) / delta
    return big_c * sin + big_d * cos, w * (big_c * cos - big_d * sin)


def _underdamped_harmonic(m: float, osc: Oscillator, piece: Piece, tau: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Response from rest to a sine piece of an under-damped oscillator, accurate to rounding for any zeta.

    ``u = C (sin Wt - W h) + D (cos Wt - h0)`` and ``v = W C (cos Wt - h') + D (omega² h - W sin Wt)``
    (steady state plus the free vibration that cancels it at ``t = 0``). Near resonance with light
    damping ``C, D ~ 1/zeta`` while the brackets are ``O(zeta)``: each bracket is formed without
    cancellation, from ``expm1(-alpha t)`` and sum-to-product forms with ``W - omega_D`` computed as
    ``(W² - omega_D²)/(W + omega_D)``, so the response is continuous as ``zeta -> 0``.
    """
    k = m * osc.omega**2
    c = 2.0 * m * osc.alpha
    w, a, om = piece.omega, osc.alpha, osc.omega
    r = k - m * w * w
    delta = r * r + (c * w) ** 2
    big_c = (piece.p * r + piece.q * c * w) / delta
    big_d = (piece.q * r - piece.p * c * w) / delta
    wd = np.sqrt((om - a) * (om + a))
    gap = ((w - om) * (w + om) + a * a) / (w + wd)  # W - omega_D without cancellation
    e = np.expm1(-a * tau)
    sd, cd = np.sin(wd * tau), np.cos(wd * tau)
    half_sum, half_gap = 0.5 * (w + wd) * tau, 0.5 * gap * tau
    cos_diff = -2.0 * np.sin(half_sum) * np.sin(half_gap)  # cos Wt - cos wd t
    sin_diff = 2.0 * np.cos(half_sum) * np.sin(half_gap)  # sin Wt - sin wd t
    ratio = a / wd
    s_bracket = sin_diff - (gap / wd) * sd - e * (w / wd) * sd  # sin Wt - W h
    c_bracket = cos_diff - e * cd - (1.0 + e) * ratio * sd  # cos Wt - h0
    cv_bracket = cos_diff - e * cd + (1.0 + e) * ratio * sd  # cos Wt - h'
    # omega² h - W sin Wt = W [(omega² / (W wd)) (1 + e) sin wd t - sin W t]
    scale_gap = ((om - w) * om + w * a * a / (om + wd)) / (w * wd)  # omega²/(W wd) - 1, as omega - wd = a²/(omega + wd)
    sv_bracket = w * (-sin_diff + scale_gap * sd + e * (om * om / (w * wd)) * sd)
    return big_c * s_bracket + big_d * c_bracket, w * big_c * cv_bracket + big_d * sv_bracket


def piece_response(m: float, osc: Oscillator, piece: Piece, t: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Response from rest to one piece, zero before ``piece.start``; requires ``omega > 0``."""
    if osc.omega <= 0.0:
        raise ValueError("closed-form forced response needs a positive natural frequency")
    t = np.asarray(t, dtype=float)
    tau_all = t - piece.start
    on = tau_all >= 0.0
    tau = np.where(on, tau_all, 0.0)
    k = m * osc.omega**2
    h, hdot = unit_velocity_response(osc, tau)
    h0 = hdot + 2.0 * osc.alpha * h
    if piece.kind == "step":
        u = piece.p / k * (1.0 - h0)
        v = piece.p / m * h
    elif piece.kind == "ramp":
        one_minus_h0 = 1.0 - h0
        u = piece.p / k * (tau - 2.0 * osc.alpha / osc.omega**2 * one_minus_h0 - h)
        v = piece.p / k * one_minus_h0
    elif 0.0 < osc.alpha < osc.omega:
        u, v = _underdamped_harmonic(m, osc, piece, tau)
    else:
        up, vp = harmonic_steady_state(m, osc, piece, tau)
        up0, vp0 = harmonic_steady_state(m, osc, piece, np.zeros(1))
        fu, fv = free_response(osc, tau, -float(up0[0]), -float(vp0[0]))
        u, v = up + fu, vp + fv
    return np.where(on, u, 0.0), np.where(on, v, 0.0)


def closed_form_response(
    m: float,
    osc: Oscillator,
    pieces: Iterable[Piece],
    t: ArrayLike,
    u0: float = 0.0,
    v0: float = 0.0,
    t_start: float | None = None,
) -> ClosedFormResponse:
    """Response of ``m u'' + c u' + k u = sum(pieces)`` on the grid ``t``.

    Parameters
    ----------
    m : float [mass]
    osc : Oscillator
        Natural frequency and decay rate (per unit mass).
    pieces : iterable of Piece
        The force, in force units; each piece must start at or after ``t_start``.
    t : array_like [s]
        Output times.
    u0, v0 : float [length], [length/time]
        State at ``t_start``.
    t_start : float [s], optional
        Time of the initial conditions; default ``t[0]``.
    """
    t = np.asarray(t, dtype=float)
    start = float(t[0]) if t_start is None else float(t_start)
    u, v = free_response(osc, t - start, u0, v0)
    steady = None
    for piece in pieces:
        if piece.start < start:
            raise ValueError(f"a load piece starts at {piece.start} s, before the initial time {start} s")
        pu, pv = piece_response(m, osc, piece, t)
        u = u + pu
        v = v + pv
        if piece.kind == "sine":
            tau = t - piece.start
            sp, _ = harmonic_steady_state(m, osc, piece, np.maximum(tau, 0.0))
            sp = np.where(tau >= 0.0, sp, 0.0)
            steady = sp if steady is None else steady + sp
    return ClosedFormResponse(u, v, steady)
