"""Closed forms of the damped oscillator against independent routes (solve_ivp, the exact solver)."""

import itertools

import numpy as np
import pytest
from conftest import ivp_reference
from scipy.integrate import solve_ivp

from reportgen.dynamics import (
    Harmonic,
    Oscillator,
    Pulse,
    Ramp,
    Step,
    closed_form_response,
    free_response,
    linear_response,
)

M, K = 100.0, 1000.0  # the original report's system: wn = sqrt(10) rad/s
WN = np.sqrt(K / M)
T = np.linspace(0.0, 10.0, 1001)
ZETAS = [0.0, 0.05, 0.1, 1.0, 1.5]


@pytest.mark.parametrize("zeta", ZETAS)
@pytest.mark.parametrize(("u0", "v0"), [(1.0, 0.0), (0.0, 1.0), (1.0, 1.0)])
def test_free_vibration_matches_solve_ivp(zeta, u0, v0):
    # m u'' + c u' + k u = 0, c = 2 zeta m wn: closed form vs DOP853 at rtol 1e-11
    osc = Oscillator.from_zeta(WN, zeta)
    u, v = free_response(osc, T, u0, v0)
    ref_u, ref_v = ivp_reference([[M]], [[K]], [[2 * zeta * M * WN]], T, u0=[u0], v0=[v0])
    peak_u, peak_v = np.max(np.abs(ref_u)), np.max(np.abs(ref_v))
    assert np.max(np.abs(u - ref_u[:, 0])) <= 1e-9 * peak_u
    assert np.max(np.abs(v - ref_v[:, 0])) <= 1e-9 * peak_v
    # a = -(c v + k u)/m from equilibrium, as the report computes it, against the reference's
    from reportgen.dynamics import closed_form_modal_response

    c = 2 * zeta * M * WN
    res = closed_form_modal_response([[M]], [[K]], [[c]], T, {}, u0=[u0], v0=[v0])
    ref_a = -(c * ref_v[:, 0] + K * ref_u[:, 0]) / M
    assert np.max(np.abs(res.a[:, 0] - ref_a)) <= 1e-9 * np.max(np.abs(ref_a))


def test_undamped_free_vibration_formula():
    # u = u0 cos(wn t) + v0/wn sin(wn t) (Chopra eq. 2.1.3)
    u, _ = free_response(Oscillator.from_zeta(WN, 0.0), T, 0.3, -0.7)
    assert np.allclose(u, 0.3 * np.cos(WN * T) - 0.7 / WN * np.sin(WN * T), rtol=0, atol=1e-14)


@pytest.mark.parametrize("delta", [1e-9, 1e-7, 1e-5])
def test_continuous_across_critical_damping(delta):
    # the response is a smooth function of zeta: u(zeta=1 +- d) - u(1) = O(d)
    crit = free_response(Oscillator.from_zeta(WN, 1.0), T, 1.0, 0.5)
    for zeta in (1.0 - delta, 1.0 + delta):
        near = free_response(Oscillator.from_zeta(WN, zeta), T, 1.0, 0.5)
        for a, b in zip(near, crit, strict=True):
            assert np.max(np.abs(a - b)) <= 10 * delta * np.max(np.abs(b))


def test_critical_damping_formula():
    # zeta = 1: u = exp(-wn t) (u0 + (v0 + wn u0) t) (Chopra eq. 2.2.5 limit)
    u, _ = free_response(Oscillator.from_zeta(WN, 1.0), T, 1.0, 0.5)
    assert np.allclose(u, np.exp(-WN * T) * (1.0 + (0.5 + WN) * T), rtol=1e-13, atol=1e-15)


def test_undamped_energy_is_conserved():
    # E = m v²/2 + k u²/2 stays at its initial value without damping
    u, v = free_response(Oscillator.from_zeta(WN, 0.0), T, 1.0, 2.0)
    energy = 0.5 * M * v**2 + 0.5 * K * u**2
    assert np.max(np.abs(energy - energy[0])) <= 1e-12 * energy[0]


def test_large_overdamping_and_long_times_stay_finite():
    # zeta = 50 over 1000 s: no overflow in the over-damped branch; slow root s1 = -wn²/(2 zeta wn) approx
    t = np.linspace(0, 1000, 2001)
    u, _ = free_response(Oscillator.from_zeta(WN, 50.0), t, 1.0, 0.0)
    assert np.all(np.isfinite(u))
    # u = (-s2 e^{s1 t} + s1 e^{s2 t}) / (s1 - s2) for u0 = 1, v0 = 0; the fast root has died out
    beta = WN * np.sqrt(50.0**2 - 1)
    s1, s2 = -(WN**2) / (50 * WN + beta), -50 * WN - beta
    assert u[-1] == pytest.approx(-s2 / (s1 - s2) * np.exp(s1 * 1000), rel=1e-10)


LOADS = {
    "step": Step(500.0, t0=1.0),
    "ramp": Ramp(400.0, rise_time=2.0, t0=0.5),
    "ramp_no_hold": Ramp(100.0, None, t0=0.0),
    "harmonic_sin": Harmonic(800.0, 2.0, "sin", 0.0, 0.0),
    "harmonic_cos_phase_delay": Harmonic(800.0, 5.0, "cos", 0.7, 1.0),
    "harmonic_duration": Harmonic(800.0, 2.0, "sin", 0.3, 0.5, 4.0),
    "rectangular": Pulse("rectangular", 1000.0, 0.8, 1.0),
    "half_sine": Pulse("half_sine", 1000.0, 0.8, 1.0),
    "triangular": Pulse("triangular", 1000.0, 0.8, 1.0),
    "sawtooth": Pulse("sawtooth", 1000.0, 0.8, 1.0),
}


@pytest.mark.parametrize("zeta", [0.0, 0.05, 1.0, 1.5])
@pytest.mark.parametrize("name", list(LOADS))
def test_forced_closed_forms_match_solve_ivp(name, zeta):
    # m u'' + c u' + k u = p(t) from u0 = 0.1, v0 = -0.2: closed form vs DOP853 (max_step = dt)
    load = LOADS[name]
    osc = Oscillator.from_zeta(WN, zeta)
    res = closed_form_response(M, osc, load.pieces(), T, 0.1, -0.2)
    breaks = sorted({pc.start for pc in load.pieces()})
    ref_u = _piecewise_ivp(load, zeta, breaks)
    assert np.max(np.abs(res.u - ref_u)) <= 1e-8 * np.max(np.abs(ref_u))


def _piecewise_ivp(load, zeta, breaks):
    # integrate between the load's break points so that the reference sees every jump exactly
    from scipy.integrate import solve_ivp

    c = 2 * zeta * M * WN
    edges = [0.0] + [b for b in breaks if 0 < b < T[-1]] + [T[-1]]
    state = np.array([0.1, -0.2])
    out = np.empty_like(T)
    for a, b in itertools.pairwise(edges):
        mask = (a <= T) & (b >= T)
        mid = 0.5 * (a + b)
        active = [pc for pc in load.pieces() if pc.start <= mid]

        def rhs(s, y, active=active):
            p = sum(float(pc.force(np.array([s]))[0]) for pc in active)
            return [y[1], (p - c * y[1] - K * y[0]) / M]

        sol = solve_ivp(
            rhs,
            (a, b),
            state,
            t_eval=T[mask],
            method="DOP853",
            rtol=1e-12,
            atol=1e-14,
            max_step=0.01,
            dense_output=True,
        )
        out[mask] = sol.y[0]
        state = sol.sol(b)
    return out


def test_undamped_resonance_grows_linearly():
    # w = wn, zeta = 0, from rest: u = p0/(2k) (sin wn t - wn t cos wn t) (Chopra eq. 3.1.13)
    p0 = 1000.0
    res = closed_form_response(M, Oscillator.from_zeta(WN, 0.0), Harmonic(p0, WN).pieces(), T)
    expected = p0 / (2 * K) * (np.sin(WN * T) - WN * T * np.cos(WN * T))
    assert np.max(np.abs(res.u - expected)) <= 1e-12 * np.max(np.abs(expected))


def test_steady_state_amplitude_and_phase():
    # long after the transient: amplitude (p0/k) Rd, Rd = 1/sqrt((1-r²)² + (2 zeta r)²) (Chopra eq. 3.2.11)
    zeta, r, p0 = 0.1, 0.8, 1000.0
    t = np.linspace(0, 200, 40001)
    res = closed_form_response(M, Oscillator.from_zeta(WN, zeta), Harmonic(p0, r * WN).pieces(), t)
    rd = 1 / np.sqrt((1 - r * r) ** 2 + (2 * zeta * r) ** 2)
    late = t > 150
    assert np.max(np.abs(res.u[late])) == pytest.approx(p0 / K * rd, rel=1e-5)
    assert np.max(np.abs(res.steady[late])) == pytest.approx(p0 / K * rd, rel=1e-5)


@pytest.mark.parametrize("zeta", [0.0, 0.05, 1.0, 1.5])
def test_exact_solver_is_exact_for_piecewise_linear_loads(zeta):
    # a ramp given as a 3-point table (0, 0), (2, 800), (10, 800) is the closed-form ramp: agree to 1e-9
    dt = 0.01
    p = np.interp(T, [0.0, 2.0, 10.0], [0.0, 800.0, 800.0])
    res = linear_response([[M]], [[K]], [[2 * zeta * M * WN]], dt, T.size, force=p[:, None])
    ramp = closed_form_response(M, Oscillator.from_zeta(WN, zeta), Ramp(400.0, 2.0).pieces(), T)
    assert np.max(np.abs(res.u[:, 0] - ramp.u)) <= 1e-9 * np.max(np.abs(ramp.u))
    assert np.max(np.abs(res.v[:, 0] - ramp.v)) <= 1e-9 * np.max(np.abs(ramp.v))


@pytest.mark.parametrize("zeta", [0.0, 0.05, 1.0, 1.5])
def test_exact_solver_with_initial_conditions_and_initial_jump(zeta):
    # p jumps to 500 at t = 0 and is held: u = free(u0, v0) + (p/k)(1 - h0), exact at the samples
    p = np.full(T.size, 500.0)
    res = linear_response([[M]], [[K]], [[2 * zeta * M * WN]], 0.01, T.size, force=p[:, None], u0=[0.2], v0=[0.3])
    cf = closed_form_response(M, Oscillator.from_zeta(WN, zeta), Step(500.0).pieces(), T, 0.2, 0.3)
    assert np.max(np.abs(res.u[:, 0] - cf.u)) <= 1e-10 * np.max(np.abs(cf.u))


@pytest.mark.parametrize("zeta", [0.0, 0.05, 1.0, 1.5])
def test_batched_exponential_gives_the_closed_form_transition_matrix(zeta):
    # Phi = expm(F h) = [[h0, h1], [-w² h1, h1']] with h1 the unit-velocity response (Chopra sec. 5.2),
    # for periods from 0.001 s to 100 s at h = 0.01 s (omega h from 63 down to 6e-4)
    from reportgen.dynamics.discrete import foh_discretize, oscillator_state_matrices
    from reportgen.dynamics.oscillator import unit_velocity_response

    omega = 2 * np.pi / np.geomspace(0.001, 100.0, 25)
    rec = foh_discretize(*oscillator_state_matrices(omega, zeta * omega), 0.01)
    for i, w in enumerate(omega):
        osc = Oscillator.from_zeta(w, zeta)
        h, hdot = unit_velocity_response(osc, np.array([0.01]))
        expected = np.array([[hdot[0] + 2 * osc.alpha * h[0], h[0]], [-(w**2) * h[0], hdot[0]]])
        # entries of order 1 (and omega² h1 up to 4e7): absolute error below 1e-10 of the largest
        assert np.allclose(rec.phi[i], expected, rtol=1e-9, atol=1e-10 * max(1.0, np.max(np.abs(expected))))


@pytest.mark.parametrize("zeta", [1e-14, 1e-12, 1e-9, 1e-6, 1e-3])
def test_harmonic_force_at_resonance_is_continuous_as_damping_vanishes(zeta):
    # m u'' + c u' + k u = F0 sin(wn t): against DOP853 at rtol 1e-12, to 1e-8 of the peak
    from reportgen.dynamics import Harmonic, closed_form_response

    m, wn, f0 = 1.0, 2.0 * np.pi, 10.0
    t = np.linspace(0.0, 10.0, 2001)
    res = closed_form_response(m, Oscillator.from_zeta(wn, zeta), Harmonic(f0, wn, "sin").pieces(), t)
    k, c = m * wn**2, 2 * zeta * m * wn
    ref = solve_ivp(
        lambda s, y: [y[1], (f0 * np.sin(wn * s) - c * y[1] - k * y[0]) / m],
        (0, 10), [0.0, 0.0], method="DOP853", rtol=1e-12, atol=1e-14, t_eval=t,
    )  # fmt: skip
    peak = np.max(np.abs(ref.y[0]))
    assert np.max(np.abs(res.u - ref.y[0])) <= 1e-8 * peak
    assert np.max(np.abs(res.v - ref.y[1])) <= 1e-8 * np.max(np.abs(ref.y[1]))
