"""Response spectra, shock spectra and frequency response against independent references."""

from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from reportgen.dynamics import frequency_response, response_spectrum, shock_spectrum
from reportgen.inputs import read_at2

G = 9.80665
RECORD = read_at2(Path(__file__).parent / "data" / "NIS090.AT2")


def _dense_reference(ag, dt, period, zeta):
    """Peaks of u, u' and the total acceleration by DOP853 on the linearly interpolated record, read
    on a grid 100 times finer than the record, continued for one period after the record ends."""
    w = 2 * np.pi / period
    t_rec = dt * np.arange(ag.size)
    end = t_rec[-1] + period

    def rhs(s, y):
        a = np.interp(s, t_rec, ag, right=0.0)
        return [y[1], -a - 2 * zeta * w * y[1] - w * w * y[0]]

    fine = np.linspace(0.0, end, round(end / dt) * 100 + 1)
    sol = solve_ivp(rhs, (0, end), [0.0, 0.0], t_eval=fine, method="DOP853", rtol=1e-10, atol=1e-12, max_step=dt / 4)
    u, v = sol.y
    return np.max(np.abs(u)), np.max(np.abs(v)), np.max(np.abs(2 * zeta * w * v + w * w * u))


@pytest.mark.parametrize("period", [0.03, 0.1, 0.5, 2.0])
@pytest.mark.parametrize("zeta", [0.0, 0.05])
def test_spectrum_matches_dense_reference_within_half_a_percent(period, zeta):
    # the strong part of the Kobe record (5 s to 11 s), in m/s², ending on a zero sample so that
    # both routes see the same end of the record (linear to zero over the last step)
    ag = np.append(RECORD.accel[500:1100] * G, 0.0)
    spec = response_spectrum(ag, RECORD.dt, [period], [zeta])
    ref = _dense_reference(ag, RECORD.dt, period, zeta)
    for got, want in zip((spec.Sd[0, 0], spec.Sv[0, 0], spec.Sa[0, 0]), ref, strict=True):
        assert got == pytest.approx(want, rel=5e-3)


def test_pseudo_spectra_definitions():
    # PSv = w Sd and PSa = w² Sd (Chopra eq. 6.6.1-6.6.2)
    ag = RECORD.accel * G
    periods = np.array([0.2, 1.0])
    spec = response_spectrum(ag, RECORD.dt, periods, [0.05])
    w = 2 * np.pi / periods
    assert spec.PSv[0] == pytest.approx(w * spec.Sd[0], rel=1e-14)
    assert spec.PSa[0] == pytest.approx(w**2 * spec.Sd[0], rel=1e-14)


def test_short_period_limit_is_pga():
    # a very stiff oscillator moves with the ground: Sa -> PGA (Chopra sec. 6.8)
    ag = RECORD.accel * G
    spec = response_spectrum(ag, RECORD.dt, [0.001], [0.05])
    assert spec.Sa[0, 0] == pytest.approx(np.max(np.abs(ag)), rel=2e-3)


def test_long_period_limit_is_peak_ground_displacement():
    # a very flexible oscillator stays still: Sd -> PGD, here for a pulse record that ends at rest
    dt = 0.01
    t = dt * np.arange(400)
    ag = np.where(t < 1.0, np.sin(2 * np.pi * t), 0.0)  # one sine cycle: ground ends displaced, at rest
    vel = np.concatenate([[0], np.cumsum(dt * (ag[1:] + ag[:-1]) / 2)])
    disp = np.concatenate([[0], np.cumsum(dt * vel[:-1] + dt * dt * (2 * ag[:-1] + ag[1:]) / 6)])
    pgd = np.max(np.abs(disp))
    spec = response_spectrum(ag, dt, [200.0], [0.0])
    assert spec.Sd[0, 0] == pytest.approx(pgd, rel=2e-3)


def test_rectangular_pulse_shock_spectrum_closed_form():
    # undamped: 2 sin(pi td/Tn) for td/Tn <= 1/2, else 2 (Chopra eq. 4.7.4-4.7.5)
    r = np.array([0.05, 0.1, 0.25, 0.4, 0.5, 0.8, 1.5, 3.0])
    ss = shock_spectrum("rectangular", r, 0.0)
    expected = np.where(r <= 0.5, 2 * np.sin(np.pi * r), 2.0)
    assert ss.peak_ratio == pytest.approx(expected, rel=1e-9)


def test_half_sine_pulse_shock_spectrum_closed_form():
    # undamped, free-vibration phase (td/Tn < 1/2): 4 (td/Tn) cos(pi td/Tn) / (1 - 4 (td/Tn)²)
    # (Chopra eq. 4.8.6); at td/Tn = 1/2: pi/2; forced phase, td/Tn > 1/2 (Chopra eq. 4.8.4):
    # |1/(1 - Tn/(2 td)) sin(2 pi l / (1 + Tn/(2 td)))| with l = 1, the first peak
    r = np.array([0.1, 0.2, 0.3, 0.45])
    ss = shock_spectrum("half_sine", r, 0.0)
    assert ss.peak_ratio == pytest.approx(4 * r * np.cos(np.pi * r) / (1 - 4 * r * r), rel=1e-9)
    assert shock_spectrum("half_sine", [0.5], 0.0).peak_ratio[0] == pytest.approx(np.pi / 2, rel=1e-9)
    r = np.array([0.8, 1.0])
    beta = 1 / (2 * r)  # Tn / (2 td)
    forced = np.abs(1 / (1 - beta) * np.sin(2 * np.pi / (1 + beta)))
    assert shock_spectrum("half_sine", r, 0.0).peak_ratio == pytest.approx(forced, rel=1e-9)


def test_frequency_response_formulas():
    # Rd = 1/sqrt((1-r²)² + (2 zeta r)²); phase 90 deg at r = 1; peak 1/(2 zeta sqrt(1 - zeta²))
    fr = frequency_response(np.array([0.0, 1.0, np.sqrt(1 - 2 * 0.1**2), 3.0]), [0.1])
    assert fr.amplification[0, 0] == 1.0
    assert fr.phase[0, 1] == pytest.approx(90.0)
    assert fr.amplification[0, 2] == pytest.approx(1 / (2 * 0.1 * np.sqrt(1 - 0.01)), rel=1e-12)
    assert fr.amplification[0, 3] == pytest.approx(1 / np.hypot(8.0, 0.6), rel=1e-12)
    undamped = frequency_response(np.array([0.5, 1.0, 2.0]), [0.0])
    assert np.isinf(undamped.amplification[0, 1])
    assert list(undamped.phase[0]) == [0.0, 90.0, 180.0]


def test_oscillator_at_half_the_sampling_frequency():
    # T = 2 dt, undamped: Phi = -I and phi12 = sin(pi)/omega ~ 0, so the velocity cannot be derived from
    # the displacement; both must still equal a plain state-by-state stepping of the same recurrence
    from reportgen.dynamics.discrete import foh_discretize, oscillator_state_matrices, run_two_state

    ag = RECORD.accel[:1500] * G
    w = np.array([2 * np.pi / 0.02])
    rec = foh_discretize(*oscillator_state_matrices(w, 0 * w), 0.01)[0]
    z, us, vs = np.zeros(2), [0.0], [0.0]
    for k in range(ag.size - 1):
        z = rec.phi @ z - rec.gamma0[:, 0] * ag[k] - rec.gamma1[:, 0] * ag[k + 1]
        us.append(z[0])
        vs.append(z[1])
    u, v = run_two_state(rec, -ag, np.zeros(2))
    # (a double pole at -1: the scalar filter carries rounding at the 1e-12 level, not garbage)
    assert np.allclose(u, us, rtol=0, atol=1e-10 * np.max(np.abs(us)))
    assert np.allclose(v, vs, rtol=0, atol=1e-10 * np.max(np.abs(vs)))
    spec = response_spectrum(ag, 0.01, [0.02], [0.0], samples_per_period=1)
    # the peaks between samples are read too, so the spectrum is at least the sampled peaks
    assert spec.Sd[0, 0] >= np.max(np.abs(us)) * (1 - 1e-9)
    assert spec.Sv[0, 0] >= np.max(np.abs(vs)) * (1 - 1e-9)
