"""Many degrees of freedom: modes, damping models, modal superposition vs state space vs solve_ivp."""

import numpy as np
import pytest
from conftest import ivp_reference

from reportgen.dynamics import (
    Harmonic,
    Step,
    closed_form_modal_response,
    linear_response,
    modal_analysis,
    modal_damping_matrix,
    rayleigh_coefficients,
    rayleigh_zeta,
)
from reportgen.model import system_model
from reportgen.study.systems import ChainSystem, ShearBuildingSystem


def _random_spd(rng, n):
    a = rng.standard_normal((n, n))
    return a @ a.T + n * np.eye(n)


@pytest.mark.parametrize("n", [2, 5, 12])
def test_mode_shapes_are_mass_orthonormal(n):
    # Phi^T M Phi = I and Phi^T K Phi = diag(omega²), omega ascending, on seeded random SPD systems
    rng = np.random.default_rng(n)
    M, K = _random_spd(rng, n), _random_spd(rng, n)
    modes = modal_analysis(M, K)
    phi = modes.shapes
    assert np.allclose(phi.T @ M @ phi, np.eye(n), atol=1e-10)
    assert np.allclose(phi.T @ K @ phi, np.diag(modes.omega**2), atol=1e-9 * np.max(modes.omega**2))
    assert np.all(np.diff(modes.omega) >= 0)
    # effective masses add up to the total mass (Chopra eq. 13.2.14)
    assert np.sum(modes.effective_mass) == pytest.approx(np.ones(n) @ M @ np.ones(n), rel=1e-10)


def test_two_dof_frequencies_in_closed_form():
    # m1 = m2 = m, k1 = k2 = k3 = k between walls: omega² = k/m and 3k/m (Chopra example 10.x)
    sm = system_model(ChainSystem(type="chain", masses=[2.0, 2.0], springs=[50.0, 50.0, 50.0]))
    assert sm.modes.omega == pytest.approx([np.sqrt(25.0), np.sqrt(75.0)], rel=1e-12)
    # general two-mass chain: omega² roots of m1 m2 w⁴ - (m1(k2+k3) + m2(k1+k2)) w² + k1k2+k2k3+k1k3 = 0
    m1, m2, k1, k2, k3 = 1.0, 2.0, 100.0, 60.0, 30.0
    sm = system_model(ChainSystem(type="chain", masses=[m1, m2], springs=[k1, k2, k3]))
    roots = np.sort(np.roots([m1 * m2, -(m1 * (k2 + k3) + m2 * (k1 + k2)), k1 * k2 + k2 * k3 + k1 * k3]))
    assert sm.modes.omega**2 == pytest.approx(roots, rel=1e-12)


def test_free_free_chain_has_a_rigid_body_mode():
    sm = system_model(ChainSystem(type="chain", masses=[1.0, 1.0], springs=[0.0, 10.0, 0.0]))
    assert sm.modes.omega[0] == 0.0
    assert np.isinf(sm.modes.period[0])
    assert sm.modes.omega[1] == pytest.approx(np.sqrt(20.0))


def test_shear_building_stiffness():
    # storey k_j joins floor j-1 and j: K = [[k1+k2, -k2, 0], [-k2, k2+k3, -k3], [0, -k3, k3]]
    sm = system_model(ShearBuildingSystem(type="shear_building", masses=[1, 1, 1], stiffnesses=[3, 2, 1]))
    assert np.array_equal(sm.K, [[5, -2, 0], [-2, 3, -1], [0, -1, 1]])


def test_rayleigh_coefficients_give_target_ratio_at_both_modes():
    # zeta(w) = a0/(2w) + a1 w/2 equals zeta at w_i and w_j (Chopra eq. 11.4.9)
    a0, a1 = rayleigh_coefficients(3.0, 17.0, 0.05, 0.05)
    assert rayleigh_zeta(np.array([3.0, 17.0]), a0, a1) == pytest.approx([0.05, 0.05], rel=1e-13)
    assert a0 == pytest.approx(2 * 0.05 * 3 * 17 / 20) and a1 == pytest.approx(2 * 0.05 / 20)


def test_modal_damping_matrix_has_requested_ratios():
    rng = np.random.default_rng(3)
    M, K = _random_spd(rng, 4), _random_spd(rng, 4)
    modes = modal_analysis(M, K)
    zeta = np.array([0.01, 0.02, 0.05, 0.2])
    C = modal_damping_matrix(M, modes, zeta)
    cm = modes.shapes.T @ C @ modes.shapes
    assert np.allclose(cm, np.diag(2 * zeta * modes.omega), atol=1e-12)


M3 = np.diag([2.0, 1.5, 1.0])
K3 = np.array([[900.0, -400.0, 0.0], [-400.0, 700.0, -300.0], [0.0, -300.0, 300.0]])
C_CLASSICAL = 0.3 * M3 + 0.002 * K3
C_NONCLASSICAL = np.array([[6.0, -1.0, 0.0], [-1.0, 1.0, 0.0], [0.0, 0.0, 0.2]])
T = np.arange(0.0, 4.0 + 1e-9, 0.002)


@pytest.mark.parametrize(
    "C", [C_CLASSICAL, C_NONCLASSICAL, np.zeros((3, 3))], ids=["classical", "nonclassical", "undamped"]
)
def test_free_vibration_against_solve_ivp(C):
    u0, v0 = [0.01, -0.02, 0.03], [0.0, 0.1, -0.1]
    res = linear_response(M3, K3, C, 0.002, T.size, u0=u0, v0=v0)
    ref_u, ref_v = ivp_reference(M3, K3, C, T, u0=u0, v0=v0)
    assert np.max(np.abs(res.u - ref_u)) <= 1e-8 * np.max(np.abs(ref_u))
    assert np.max(np.abs(res.v - ref_v)) <= 1e-8 * np.max(np.abs(ref_v))
    assert res.route == ("state_space" if C is C_NONCLASSICAL else "modal")


def _table_force(s):
    return np.array([np.interp(s, [0, 0.5, 1.5, 4.0], [0, 40, -20, 10]), 0.0, np.interp(s, [0, 2, 4], [0, 30, 0])])


@pytest.mark.parametrize("C", [C_CLASSICAL, C_NONCLASSICAL], ids=["classical", "nonclassical"])
def test_forced_piecewise_linear_against_solve_ivp(C):
    # loads linear between samples: the exact solver must match the ODE integrated at tight tolerance
    force = np.array([_table_force(s) for s in T])
    res = linear_response(M3, K3, C, 0.002, T.size, force=force, u0=[0.01, 0, 0])
    ref_u, _ = ivp_reference(M3, K3, C, T, force=_table_force, u0=[0.01, 0, 0])
    assert np.max(np.abs(res.u - ref_u)) <= 1e-8 * np.max(np.abs(ref_u))


def test_modal_and_state_space_routes_agree_for_classical_damping():
    # the two routes are independent (modal filters vs one matrix exponential of the 6-state system):
    # for classical damping both must give the same u and a
    from reportgen.dynamics.response import _state_space_route

    force = np.array([_table_force(s) for s in T])
    res = linear_response(M3, K3, C_CLASSICAL, 0.002, T.size, force=force)
    u, _v, a = _state_space_route(
        M3, K3, C_CLASSICAL, 0.002, force, None, np.zeros(3), np.zeros(3), "exact", (0.5, 0.25)
    )
    assert np.max(np.abs(res.u - u)) <= 1e-10 * np.max(np.abs(u))
    assert np.max(np.abs(res.a - a)) <= 1e-9 * np.max(np.abs(a))


def test_closed_form_modal_harmonic_and_step_against_solve_ivp():
    loads = {0: Harmonic(30.0, 7.0, "cos", 0.2, 0.3), 2: Step(-15.0, 1.0)}
    res = closed_form_modal_response(M3, K3, C_CLASSICAL, T, loads, u0=[0.01, 0, 0])

    def force(s):
        return np.array([loads[0].sample(np.array([s]))[0], 0.0, loads[2].sample(np.array([s]))[0]])

    # DOP853 with max_step = dt sees the step at t = 1 s within one step, hence the looser tolerance
    ref_u, _ = ivp_reference(M3, K3, C_CLASSICAL, T, force=force, u0=[0.01, 0, 0])
    assert np.max(np.abs(res.u - ref_u)) <= 2e-6 * np.max(np.abs(ref_u))


def test_ground_motion_equals_equivalent_force():
    # -M iota a_g as a force gives the same relative response; a_total = a + a_g
    ag = np.sin(3.0 * T) * np.exp(-0.3 * T)
    g = linear_response(M3, K3, C_NONCLASSICAL, 0.002, T.size, ground=ag)
    f = linear_response(M3, K3, C_NONCLASSICAL, 0.002, T.size, force=-np.outer(ag, M3 @ np.ones(3)))
    assert np.allclose(g.u, f.u, rtol=0, atol=1e-14)
    assert np.allclose(g.a_total, f.a + ag[:, None], rtol=0, atol=1e-12)
    gm = linear_response(M3, K3, C_CLASSICAL, 0.002, T.size, ground=ag)
    fm = linear_response(M3, K3, C_CLASSICAL, 0.002, T.size, force=-np.outer(ag, M3 @ np.ones(3)))
    assert np.allclose(gm.u, fm.u, rtol=0, atol=1e-14)


def test_single_dof_through_mdof_path_equals_sdof_path():
    from reportgen.dynamics import Oscillator, Ramp, closed_form_response

    m, k, zeta = 100.0, 1000.0, 0.05
    wn = np.sqrt(k / m)
    load = Ramp(400.0, 2.0)
    one = closed_form_modal_response([[m]], [[k]], [[2 * zeta * m * wn]], T, {0: load}, u0=[0.1])
    sdof = closed_form_response(m, Oscillator.from_zeta(wn, zeta), load.pieces(), T, 0.1)
    assert np.allclose(one.u[:, 0], sdof.u, rtol=0, atol=1e-13)


def test_free_free_chain_moves_as_a_rigid_body_under_a_step():
    # no springs to a wall: a force F on one mass drives the centre of mass as u_cm = F t² / (2 m_total)
    # (Newton), whatever the internal vibration; the rigid-body mode is solved exactly (omega = 0)
    M2, K2 = np.diag([1.0, 3.0]), np.array([[50.0, -50.0], [-50.0, 50.0]])
    force = np.zeros((T.size, 2))
    force[:, 0] = 8.0
    res = linear_response(M2, K2, np.zeros((2, 2)), 0.002, T.size, force=force)
    centre = (1.0 * res.u[:, 0] + 3.0 * res.u[:, 1]) / 4.0
    assert np.allclose(centre, 8.0 * T**2 / 8.0, rtol=1e-10, atol=1e-12)


def test_newmark_modal_and_state_space_routes_agree():
    # Newmark on the coupled equations equals Newmark mode by mode when damping is classical
    from reportgen.dynamics.discrete import newmark_recurrence, run_state_space

    force = np.array([_table_force(s) for s in T])
    modal = linear_response(M3, K3, C_CLASSICAL, 0.002, T.size, force=force, method="newmark", newmark=(0.5, 1 / 6))
    rec = newmark_recurrence(M3, C_CLASSICAL, K3, 0.002, 0.5, 1 / 6)
    coupled = run_state_space(rec, force, np.zeros(6))
    assert np.allclose(modal.u, coupled[:, :3], rtol=0, atol=1e-10 * np.max(np.abs(coupled[:, :3])))


def test_a_force_array_of_the_wrong_shape_is_refused_not_scrambled():
    M, K, C = np.eye(2), np.array([[2.0, -1.0], [-1.0, 2.0]]), np.zeros((2, 2))
    with pytest.raises(ValueError, match=r"force has shape \(2, 50\); expected \(50, 2\)"):
        linear_response(M, K, C, 0.01, 50, force=np.ones((2, 50)))
    with pytest.raises(ValueError, match=r"ground has shape \(49,\); expected \(50,\)"):
        linear_response(M, K, C, 0.01, 50, ground=np.ones(49))
    one = linear_response(np.eye(1), np.eye(1), np.zeros((1, 1)), 0.01, 50, force=np.ones(50))
    assert one.u.shape == (50, 1)
