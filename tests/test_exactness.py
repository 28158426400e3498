"""Exact means exact: curved loads, non-classical damping, soft modes, stiff systems, broadband spectra, shocks.

Each result is checked against a route that shares no code with the one under test: scipy's DOP853
at rtol 1e-12 (integrated piece by piece between the load's breakpoints), ``scipy.signal.lsim`` on
a dense grid, the closed form of a 2-DoF system written out by hand, or, for a stiff system no
explicit integrator can follow, the closed form against the general solver. Tolerances: 1e-8 of
the peak for histories, 0.1 % for spectra.
"""

from __future__ import annotations

import csv
import itertools
import json
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from reportgen.build import build
from reportgen.dynamics import (
    Harmonic,
    LinearSystem,
    Oscillator,
    Pulse,
    Ramp,
    Step,
    modal_analysis,
    modal_damping,
    response_spectrum,
    shock_spectrum,
)
from reportgen.dynamics.closed_form import piece_response

M2 = np.diag([2.0, 1.0])
K2 = np.array([[600.0, -200.0], [-200.0, 200.0]])
C2 = np.array([[3.0, -0.2], [-0.2, 0.1]])  # not proportional: Phi^T C Phi is far from diagonal


def _dop853(M, K, C, force, t, breaks=(), u0=None, v0=None):
    """u, v of ``M u'' + C u' + K u = force(t)`` at ``t``, integrated between ``breaks`` at rtol 1e-12."""
    n = M.shape[0]
    minv = np.linalg.inv(M)
    z = np.concatenate([np.zeros(n) if u0 is None else u0, np.zeros(n) if v0 is None else v0])
    out = np.zeros((t.size, 2 * n))
    edges = sorted({t[0], t[-1], *(b for b in breaks if t[0] < b < t[-1])})
    for a, b in itertools.pairwise(edges):

        def rhs(s, y, a=a, b=b):
            s_in = min(max(s, a + 1e-13 * (b - a)), b - 1e-13 * (b - a))  # the load's side inside (a, b)
            return np.concatenate([y[n:], minv @ (force(s_in) - C @ y[n:] - K @ y[:n])])

        inside = (t >= a) & (t <= b)
        sol = solve_ivp(rhs, (a, b), z, method="DOP853", rtol=1e-12, atol=1e-15, t_eval=t[inside], dense_output=True)
        out[inside] = sol.y.T
        z = sol.sol(b)
    return out[:, :n], out[:, n:]


def _off(x, ref):
    return float(np.max(np.abs(x - ref)) / np.max(np.abs(ref)))


def _build_case(tmp_path: Path, loading: str, dt: float = 0.01, end: float = 10.0) -> tuple[dict, np.ndarray]:
    study = tmp_path / "s.yaml"
    study.write_text(
        "title: T\nchapters:\n  - title: C\n    cases:\n      - id: a\n        title: A\n"
        "        system: {type: mdof, M: [2, 1], K: [[600, -200], [-200, 200]],"
        " damping: {type: matrix, C: [[3.0, -0.2], [-0.2, 0.1]]}}\n"
        f"        loading: {loading}\n        time: {{end: {end}, dt: {dt}}}\n"
    )
    build(study, tmp_path / "out")
    run = json.loads((tmp_path / "out" / "results.json").read_text())["runs"][0]
    with open(tmp_path / "out" / "data" / "a.csv") as fh:
        rows = list(csv.reader(fh))
    return run, np.array([[float(x) for x in row] for row in rows[1:]])


def test_a_formula_force_is_sub_sampled_to_1e_8_of_the_peak(tmp_path):
    run, data = _build_case(tmp_path, '{loads: {2: {type: expression, expr: "3*cos(2*t)"}}}')
    u, v = _dop853(M2, K2, C2, lambda s: np.array([0.0, 3 * np.cos(2 * s)]), data[:, 0])
    assert _off(data[:, 1:3], u) < 1e-8 and _off(data[:, 3:5], v) < 1e-8  # was 3.3e-5 sampled at dt
    assert "sampled" in run["method"] and "estimated error" in run["method"]


def test_a_harmonic_force_under_non_classical_damping_is_solved_in_closed_form(tmp_path):
    run, data = _build_case(tmp_path, "{loads: {2: {type: harmonic, amplitude: 3, omega: 2, function: cos}}}")
    u, v = _dop853(M2, K2, C2, lambda s: np.array([0.0, 3 * np.cos(2 * s)]), data[:, 0])
    assert _off(data[:, 1:3], u) < 1e-8 and _off(data[:, 3:5], v) < 1e-8  # was 1.4e-5 on the state-space route
    assert "closed form; complex modes" in run["method"]


@pytest.mark.parametrize(
    "load",
    [
        Harmonic(3.0, 9.5, "cos", 0.3),
        Harmonic(2.0, 5.0, "sin", 0.0, 0.5, 2.0),
        Step(2.0, 0.333),
        Ramp(5.0, 0.77, 0.1),
        Pulse("half_sine", 4.0, 0.61, 0.2),
        Pulse("sawtooth", 4.0, 0.61, 0.2),
    ],
    ids=["harmonic", "harmonic-stopping", "step", "ramp", "half-sine", "sawtooth"],
)
def test_complex_mode_closed_form_matches_dop853(load):
    system = LinearSystem(M2, K2, C2)
    assert not system.classical
    t = np.linspace(0.0, 6.0, 601)
    res = system.closed_form_response(t, {0: load, 1: load}, [0.01, 0.0], [0.0, 0.1])
    breaks = [pc.start for pc in load.pieces()]
    u, v = _dop853(M2, K2, C2, lambda s: np.full(2, load.sample(np.array([s]))[0]), t, breaks,
                   np.array([0.01, 0.0]), np.array([0.0, 0.1]))  # fmt: skip
    assert res.route == "complex_modes"
    assert _off(res.u, u) < 1e-9 and _off(res.v, v) < 1e-9


def test_a_very_soft_elastic_mode_is_not_taken_as_rigid():
    """A 2,810 s mode beside a 0.014 s one (lambda_min / lambda_max = 2.5e-11): 400 s of free vibration."""
    k, ks = 1e5, 1e-5
    M, K = np.eye(2), np.array([[ks + k, -k], [-k, k]])
    modes = modal_analysis(M, K)
    assert modes.rigid.size == 0 and 2 * np.pi / modes.omega[0] == pytest.approx(2810, rel=1e-3)
    # by hand: eigenvalues of [[ks + k, -k], [-k, k]], the small one as det / large (no cancellation),
    # with the soft spring the matrix holds (ks + k rounds; the subtraction below is exact)
    ks = K[0, 0] - k
    large = (ks + 2 * k + np.sqrt(ks * ks + 4 * k * k)) / 2
    lam = np.array([ks * k / large, large])
    shapes = np.array([[k, k], [ks + k - lam[0], ks + k - lam[1]]])
    shapes /= np.linalg.norm(shapes, axis=0)
    dt = 0.05
    t = dt * np.arange(8001)
    q0 = shapes.T @ np.ones(2)
    u_ref = (np.cos(np.outer(t, np.sqrt(lam))) * q0) @ shapes.T
    v_ref = (-np.sin(np.outer(t, np.sqrt(lam))) * np.sqrt(lam) * q0) @ shapes.T
    res = LinearSystem(M, K, np.zeros((2, 2))).response(dt, t.size, u0=[1.0, 1.0])
    assert _off(res.u, u_ref) < 1e-8 and _off(res.v, v_ref) < 1e-8  # were 22 % and 55 % off as a rigid mode


def test_a_rigid_body_mode_is_named_in_the_report(tmp_path):
    study = tmp_path / "s.yaml"
    study.write_text(
        "title: T\nchapters:\n  - title: C\n    cases:\n      - id: free\n        title: Free-free\n"
        "        analysis: modal\n        system: {type: chain, masses: [1, 2], springs: [0, 100, 0]}\n"
    )
    build(study, tmp_path / "out")
    run = json.loads((tmp_path / "out" / "results.json").read_text())["runs"][0]
    assert any(note.startswith("Mode 1 is a rigid-body mode") for note in run["notes"])


def _shear(stiffnesses):
    n = len(stiffnesses)
    K = np.zeros((n, n))
    for i, k in enumerate(stiffnesses):
        K[i, i] += k
        if i > 0:
            K[i - 1, i - 1] += k
            K[i - 1, i] -= k
            K[i, i - 1] -= k
    return K


def test_a_stiff_non_classical_system_keeps_its_accelerations():
    """Storey stiffnesses 1e15, 1e2, 1e2: the general solver's a against the complex-mode closed form."""
    M, K = np.eye(3), _shear([1e15, 1e2, 1e2])
    C = np.array([[5.0, -1.0, 0.0], [-1.0, 2.0, -0.5], [0.0, -0.5, 0.4]])
    system = LinearSystem(M, K, C)
    dt, n = 0.001, 2001
    stepped = system.response(dt, n, force=np.tile([0.0, 0.0, 1.0], (n, 1)))
    closed = system.closed_form_response(dt * np.arange(n), {2: Step(1.0)})
    assert stepped.route == "state_space" and closed.route == "complex_modes"
    assert _off(stepped.u, closed.u) < 1e-8
    assert _off(stepped.a, closed.a) < 1e-8  # was 2.7e-5: a formed as M^-1 (p - C v - K u)


def test_damping_classical_but_for_rounding_takes_the_modal_route():
    M, K = np.eye(3), _shear([1e8, 1e4, 1e4])
    modes = modal_analysis(M, K)
    C = 0.3 * M + 2e-4 * K
    assert modal_damping(modes, C)[1] == 0.0
    coupled = C.copy()
    coupled[1, 2] += 1e-7 * C[1, 1]
    coupled[2, 1] = coupled[1, 2]
    # a real coupling of 1e-7 of a damping term is kept: neglecting it would cost about that much
    assert modal_damping(modes, coupled)[1] > 1e-9
    assert not LinearSystem(M, K, coupled).classical and LinearSystem(M, K, C).classical


def _lsim_peaks(accel, dt, period, zeta):
    """Peaks of |u|, |u'|, |u'' + a_g| from scipy.signal.lsim on >= 4000 samples per period (and 2 periods after)."""
    from scipy.signal import lsim

    w = 2 * np.pi / period
    m = int(np.ceil(4000 * dt / period))
    record = np.append(accel, 0.0)
    h = dt / m
    t = h * np.arange((record.size - 1) * m + 1 + int(2 * period / h))
    f = np.interp(t, dt * np.arange(record.size), record, right=0.0)
    a = [[0.0, 1.0], [-w * w, -2 * zeta * w]]
    out = [[1.0, 0.0], [0.0, 1.0], [-w * w, -2 * zeta * w]]
    _, y, _ = lsim((a, [[0.0], [-1.0]], out, [[0.0], [0.0], [0.0]]), f, t)
    return np.max(np.abs(y), axis=0)


def test_white_noise_spectrum_peaks_between_samples():
    """2,000 samples of white noise at 0.005 s: Sv and Sa were up to 2.1 % and 3.0 % low read at samples."""
    accel = np.random.default_rng(7).normal(size=2000)
    periods = np.geomspace(0.06, 1.0, 12)
    zetas = np.array([0.0, 0.05, 0.2])
    spec = response_spectrum(accel, 0.005, periods, zetas)
    for j, period in enumerate(periods):
        for i, zeta in enumerate(zetas):
            ref = _lsim_peaks(accel, 0.005, period, zeta)
            got = np.array([spec.Sd[i, j], spec.Sv[i, j], spec.Sa[i, j]])
            assert got == pytest.approx(ref, rel=1e-3), (period, zeta)


def test_sawtooth_shock_spectrum_takes_the_first_and_largest_lobe():
    td = 4.923580478966886
    spec = shock_spectrum("sawtooth", [td], 0.0)
    t = np.linspace(0.0, td + 1.5, 400_001)
    osc = Oscillator.from_zeta(2 * np.pi, 0.0)  # T = 1 s, k = 1: u_st = 1
    u = sum(piece_response(1 / (2 * np.pi) ** 2, osc, pc, t)[0] for pc in Pulse("sawtooth", 1.0, td).pieces())
    top = float(np.max(np.abs(u)))
    first = int(np.argmax(np.abs(u) >= (1 - 1e-7) * top))  # undamped: the free vibration repeats its peak
    assert spec.peak_ratio[0] == pytest.approx(top, rel=1e-9)
    assert spec.peak_time_ratio[0] == pytest.approx(t[first] / td, abs=1e-3)  # was 1.30, a later lobe


def test_a_formula_with_a_jump_off_the_grid_says_it_stopped_short_of_the_target(tmp_path):
    run, data = _build_case(tmp_path, '{loads: {2: {type: expression, expr: "heaviside(t - 0.503)"}}}', end=2.0)
    u, _ = _dop853(M2, K2, C2, lambda s: np.array([0.0, float(s >= 0.503)]), data[:, 0], [0.503])
    assert "the most sub-steps taken" in run["method"]
    estimate = float(run["method"].split("estimated error ")[1].split(" ")[0])
    assert _off(data[:, 1:3], u) <= 2 * estimate  # the stated estimate is honest
