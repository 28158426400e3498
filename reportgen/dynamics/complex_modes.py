"""Closed-form response to analytic loads under any viscous damping, by complex modes.

The state ``z = [u, u']`` obeys ``z' = A z + B p(t)`` with
``A = [[0, I], [-M^-1 K, -M^-1 C]]`` and ``B = [[0], [M^-1]]``. With ``A = V diag(lambda) V^-1``
(Foss 1958; Veletsos & Ventura 1986, "Modal analysis of non-classically damped linear systems")
the complex modal coordinates ``eta = V^-1 z`` decouple into first-order equations
``eta_j' = lambda_j eta_j + b_j . p(t)``, ``b = V^-1 B``. For each piece of the load
(``reportgen.dynamics.excitation``) starting at ``s``, with ``tau = t - s`` and
``phi1(x) = (e^x - 1)/x``, ``phi2(x) = (e^x - 1 - x)/x²``, the response from rest is

* step ``c``:   ``eta = c tau phi1(lambda tau)``,       ``eta' = c e^(lambda tau)``;
* ramp ``c t``: ``eta = c tau² phi2(lambda tau)``,      ``eta' = c tau phi1(lambda tau)``;
* ``c e^(mu tau)`` (a sine piece is two of these, ``mu = +-i W``):
  ``eta = c tau e^(lambda tau) phi1((mu - lambda) tau)``,
  ``eta' = c e^(lambda tau) (1 + mu tau phi1((mu - lambda) tau))``,

each continuous through resonance (``mu -> lambda``). ``u, u'`` are the real part of ``V eta``
and the acceleration that of ``V eta'``, formed mode by mode without the cancellation of
``K u`` against the load. The steady state of a sine piece is ``c e^(mu tau) / (mu - lambda)``
per mode (none when a mode is undamped and in resonance).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from reportgen.dynamics.excitation import AnalyticLoad, Piece
from reportgen.dynamics.oscillator import FloatArray

#: eigenvector matrices of ``A`` worse conditioned than this give no closed form (defective ``A``)
CONDITION_LIMIT = 1e8

ComplexArray = np.ndarray


def _phi1(x: ComplexArray) -> ComplexArray:
    """``(e^x - 1) / x``, 1 at 0."""
    small = np.abs(x) < 1e-300
    safe = np.where(small, 1.0, x)
    return np.where(small, 1.0, np.expm1(safe) / safe)


def _phi2(x: ComplexArray) -> ComplexArray:
    """``(e^x - 1 - x) / x²``, by its Taylor series where ``|x| < 0.5`` (no cancellation), 1/2 at 0."""
    near = np.abs(x) < 0.5
    safe = np.where(near, 1.0, x)
    direct = (np.expm1(safe) - safe) / safe**2
    series = np.zeros_like(x)
    term = np.full_like(x, 0.5)
    for k in range(3, 17):  # 1/2! + x/3! + ... + x^14/16!; the rest is below 1e-20 for |x| < 0.5
        series = series + term
        term = term * x / k
    return np.where(near, series, direct)


@dataclass(frozen=True)
class ComplexModes:
    """Eigen-decomposition of the state matrix of ``M u'' + C u' + K u = p``.

    Attributes
    ----------
    lam : ndarray (2n,) complex [1/s]
        Eigenvalues of ``A`` (in conjugate pairs; ``-zeta omega +- i omega_D`` per mode when classical).
    vectors : ndarray (2n, 2n) complex
        Eigenvectors of ``A``, one per column.
    inverse : ndarray (2n, 2n) complex
        ``vectors^-1``.
    minv : ndarray (n, n)
        ``M^-1``.
    condition : float
        Condition number of ``vectors``.
    """

    lam: ComplexArray
    vectors: ComplexArray
    inverse: ComplexArray
    minv: FloatArray
    condition: float

    @classmethod
    def of(cls, M: FloatArray, K: FloatArray, C: FloatArray) -> ComplexModes:
        """The complex modes of ``(M, C, K)``."""
        n = M.shape[0]
        minv = np.linalg.inv(M)
        a = np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ K, -minv @ C]])
        lam, vec = np.linalg.eig(a)
        condition = float(np.linalg.cond(vec))
        inverse = np.linalg.inv(vec) if np.isfinite(condition) else np.full_like(vec, np.nan)
        return cls(lam, vec, inverse, minv, condition)

    @property
    def usable(self) -> bool:
        """True when the decomposition is well conditioned and no eigenvalue is zero (no rigid mode)."""
        scale = float(np.max(np.abs(self.lam)))
        return self.condition <= CONDITION_LIMIT and bool(np.all(np.abs(self.lam) > 1e-12 * scale))

    def response(
        self, t: FloatArray, loads: Mapping[int, AnalyticLoad], u0: FloatArray, v0: FloatArray
    ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray | None]:
        """``u, v, a`` (each ``(N, n)``) at ``t`` from the state ``(u0, v0)`` at ``t[0]``, and the steady state.

        ``loads`` maps 0-based DoF indices to analytic loads, none starting before ``t[0]``.
        The steady state is None when a sine piece is in resonance with an undamped mode.
        """
        n = self.minv.shape[0]
        t = np.asarray(t, dtype=float)
        tau0 = t - t[0]
        eta0 = self.inverse @ np.concatenate([u0, v0])
        eta = eta0[None, :] * np.exp(np.outer(tau0, self.lam))
        deta = eta * self.lam[None, :]
        steady: ComplexArray | None = np.zeros_like(eta)
        b = self.inverse[:, n:] @ self.minv  # V^-1 B, (2n, n)
        for dof, load in loads.items():
            for piece in load.pieces():
                if piece.start < t[0]:
                    raise ValueError(f"a load piece starts at {piece.start} s, before the initial time {t[0]} s")
                y, dy, ys = self._piece(piece, t, b[:, dof])
                eta, deta = eta + y, deta + dy
                steady = None if steady is None or ys is None else steady + ys
        z, dz = eta @ self.vectors.T, deta @ self.vectors.T
        u_steady = None if steady is None or not np.any(steady) else (steady @ self.vectors.T).real[:, :n]
        return z.real[:, :n], z.real[:, n:], dz.real[:, n:], u_steady

    def _piece(
        self, piece: Piece, t: FloatArray, b: ComplexArray
    ) -> tuple[ComplexArray, ComplexArray, ComplexArray | None]:
        """Modal response from rest to one piece on the input column ``b`` (2n,): ``eta, eta'`` and steady part."""
        tau = t - piece.start
        on = (tau >= 0.0)[:, None]
        tau = np.maximum(tau, 0.0)[:, None]
        x = self.lam[None, :] * tau
        if piece.kind == "step":
            c = piece.p * b
            return np.where(on, c * tau * _phi1(x), 0.0), np.where(on, c * np.exp(x), 0.0), None
        if piece.kind == "ramp":
            c = piece.p * b
            return np.where(on, c * tau**2 * _phi2(x), 0.0), np.where(on, c * tau * _phi1(x), 0.0), None
        # p sin(W tau) + q cos(W tau) = alpha e^(i W tau) + conj(alpha) e^(-i W tau)
        alpha = 0.5 * (piece.q - 1j * piece.p)
        eta = np.zeros((t.size, self.lam.size), dtype=complex)
        deta = np.zeros_like(eta)
        steady: ComplexArray | None = np.zeros_like(eta)
        for mu, coef in ((1j * piece.omega, alpha), (-1j * piece.omega, np.conj(alpha))):
            c = coef * b
            gap = mu - self.lam[None, :]
            y, dy = _exponential_response(mu, self.lam[None, :], gap * tau, tau)
            eta += np.where(on, c * y, 0.0)
            deta += np.where(on, c * dy, 0.0)
            if steady is not None and np.all(np.abs(gap) > 1e-12 * max(abs(mu), 1.0)):
                steady += np.where(on, c * np.exp(mu * tau) / gap, 0.0)
            else:
                steady = None
        return eta, deta, steady


def _exponential_response(
    mu: complex, lam: ComplexArray, x: ComplexArray, tau: FloatArray
) -> tuple[ComplexArray, ComplexArray]:
    """Response from rest of ``y' = lam y + e^(mu tau)`` and its derivative, ``x = (mu - lam) tau``.

    ``y = (e^(mu tau) - e^(lam tau)) / (mu - lam)``, formed as ``tau e^(lam tau) phi1(x)`` where
    ``|x| <= 1`` (the difference would cancel) and directly elsewhere (where ``e^(lam tau)`` may
    underflow while ``phi1(x)`` overflows).
    """
    near = np.abs(x) <= 1.0
    gap = np.where(near, 1.0, x / np.where(tau > 0, tau, 1.0))
    grow, decay = np.exp(mu * tau), np.exp(lam * tau)
    one = _phi1(np.where(near, x, 0.0))
    y = np.where(near, tau * decay * one, (grow - decay) / gap)
    dy = np.where(near, decay * (1.0 + mu * tau * one), (mu * grow - lam * decay) / gap)
    return y, dy
