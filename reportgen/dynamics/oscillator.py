"""Free response of the viscously damped linear oscillator, valid in every regime.

The oscillator is ``u'' + 2 alpha u' + omega**2 u = f(t)`` with ``alpha = zeta * omega``
the decay rate. Everything here is built from one function, the *unit-velocity
response* ``h(t)`` (``h(0) = 0``, ``h'(0) = 1``) and its derivative; the response to
``u(0) = 1`` is ``h' + 2 alpha h`` (Chopra, *Dynamics of Structures*, sec. 2.2).

The three regimes are written so that they join continuously at ``zeta = 1``:

* under-damped, ``omega_D = sqrt(omega**2 - alpha**2)``:
  ``h = exp(-alpha t) sin(omega_D t) / omega_D`` evaluated as ``t sinc(omega_D t)``;
* critically damped: ``h = t exp(-alpha t)``;
* over-damped, ``beta = sqrt(alpha**2 - omega**2)``, roots ``s1 = -omega**2/(alpha+beta)``
  and ``s2 = -alpha - beta``: ``h = exp(s1 t) (1 - exp(-2 beta t)) / (2 beta)`` evaluated
  with ``expm1``, so that neither ``beta -> 0`` nor large ``beta t`` lose precision.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Oscillator:
    """A linear oscillator per unit mass.

    Attributes
    ----------
    omega : float [rad/s]
        Undamped natural circular frequency (0 for a rigid-body mode).
    alpha : float [1/s]
        Decay rate ``c / (2 m) = zeta * omega``.
    """

    omega: float
    alpha: float

    @classmethod
    def from_zeta(cls, omega: float, zeta: float) -> Oscillator:
        """Oscillator of natural frequency ``omega`` [rad/s] and damping ratio ``zeta`` [-]."""
        return cls(float(omega), float(zeta) * float(omega))

    @property
    def zeta(self) -> float:
        """Damping ratio [-] (infinite for a damped rigid-body mode)."""
        if self.omega == 0.0:
            return 0.0 if self.alpha == 0.0 else float("inf")
        return self.alpha / self.omega

    @property
    def discriminant(self) -> float:
        """``alpha**2 - omega**2`` [1/s²]: negative under-damped, zero critical, positive over."""
        return (self.alpha - self.omega) * (self.alpha + self.omega)


def _unit_velocity(omega, alpha, d, regime: int, t) -> tuple[FloatArray, FloatArray]:
    """``h`` and ``h'`` in one regime (``regime`` = sign of the discriminant ``d``); arguments broadcast."""
    if regime < 0:
        wd = np.sqrt(-d)
        env = np.exp(-alpha * t)
        # sin(wd t)/wd = t sinc(wd t / pi): stable as wd -> 0 (zeta -> 1 from below)
        h = env * t * np.sinc(wd * t / np.pi)
        return h, env * np.cos(wd * t) - alpha * h
    if regime == 0:
        env = np.exp(-alpha * t)
        h = t * env
        return h, env - alpha * h
    beta = np.sqrt(d)
    e1 = np.exp(-(omega**2) / (alpha + beta) * t)  # s1 = -alpha + beta, without cancellation
    h = e1 * (-np.expm1(-2.0 * beta * t)) / (2.0 * beta)
    return h, e1 + (-alpha - beta) * h


def unit_velocity_response(osc: Oscillator, t: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Unit-velocity response ``h(t)`` and its derivative ``h'(t)`` for ``t >= 0``.

    Parameters
    ----------
    osc : Oscillator
    t : array_like [s]
        Times since the start of the motion (non-negative).

    Returns
    -------
    h : ndarray [s]
    hdot : ndarray [-]
    """
    d = osc.discriminant
    return _unit_velocity(osc.omega, osc.alpha, d, int(np.sign(d)), np.asarray(t, dtype=float))


def free_response(osc: Oscillator, t: ArrayLike, u0: float, v0: float) -> tuple[FloatArray, FloatArray]:
    """Displacement and velocity of free vibration from ``u(0) = u0``, ``u'(0) = v0``.

    ``u = u0 (h' + 2 alpha h) + v0 h`` and ``v = -u0 omega² h + v0 h'``.
    """
    h, hdot = unit_velocity_response(osc, t)
    u = u0 * (hdot + 2.0 * osc.alpha * h) + v0 * h
    v = -u0 * osc.omega**2 * h + v0 * hdot
    return u, v


def free_response_many(
    omega: FloatArray, alpha: FloatArray, t: FloatArray, u0: FloatArray, v0: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """:func:`free_response` of many oscillators at once.

    Parameters
    ----------
    omega, alpha : ndarray (n,) [rad/s], [1/s]
    t : ndarray (n, m) [s]
        Times for each oscillator (non-negative).
    u0, v0 : ndarray (n,)

    Returns
    -------
    u, v : ndarray (n, m)
    """
    u = np.empty_like(t)
    v = np.empty_like(t)
    d = (alpha - omega) * (alpha + omega)
    for regime, mask in ((-1, d < 0), (0, d == 0), (1, d > 0)):
        if not np.any(mask):
            continue
        w, a = omega[mask][:, None], alpha[mask][:, None]
        h, hdot = _unit_velocity(w, a, d[mask][:, None], regime, t[mask])
        uu, vv = u0[mask][:, None], v0[mask][:, None]
        u[mask] = uu * (hdot + 2.0 * a * h) + vv * h
        v[mask] = -uu * w**2 * h + vv * hdot
    return u, v
