"""Tables are solved exactly: breakpoints between grid samples, and the jump to zero after the last row.

The independent route is scipy's DOP853 at rtol 1e-12, integrated piece by piece between the table's
breakpoints (where the load has kinks or jumps), sampled at the output grid.
"""

from __future__ import annotations

import csv
import itertools
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from reportgen.build import build

M, K, ZETA = 1.0, 400.0, 0.02
C = 2 * ZETA * np.sqrt(K * M)


def _reference(times, values, t_out, hold):
    """u, v at t_out of m u'' + c u' + k u = p(t), p linear between (times, values), zero outside (or held)."""
    edges = sorted({*times, t_out[0], t_out[-1]})
    edges = [e for e in edges if t_out[0] <= e <= t_out[-1]]

    def load(s, left):
        if s < times[0] or (s > times[-1] and not hold) or (s == times[-1] and not hold and not left):
            return 0.0
        return float(np.interp(s, times, values))

    state = np.zeros(2)
    u, v = np.zeros(t_out.size), np.zeros(t_out.size)
    for a, b in itertools.pairwise(edges):  # the load on (a, b) is linear: its ends taken from inside
        pa, pb = load(a + 1e-12 * (b - a), False), load(b - 1e-12 * (b - a), True)
        slope = (pb - pa) / (b - a)

        def rhs(s, y, pa=pa, a=a, slope=slope):
            return [y[1], (pa + slope * (s - a) - C * y[1] - K * y[0]) / M]

        inside = (t_out >= a) & (t_out <= b)
        sol = solve_ivp(
            rhs, (a, b), state, method="DOP853", rtol=1e-12, atol=1e-15, t_eval=t_out[inside], dense_output=True
        )
        u[inside], v[inside] = sol.y
        state = sol.sol(b)
    return u, v


def _run(tmp_path: Path, rows: list[tuple[float, float]], end: float, dt: float, hold: bool = False):
    (tmp_path / "p.csv").write_text("t,p\n" + "".join(f"{t!r},{p!r}\n" for t, p in rows))
    study = tmp_path / "s.yaml"
    study.write_text(
        "title: T\nchapters:\n  - title: C\n    cases:\n      - id: a\n        title: A\n"
        f"        system: {{type: sdof, m: {M}, k: {K}, zeta: {ZETA}}}\n"
        f"        loading: {{type: table, file: p.csv, hold: {str(hold).lower()}}}\n"
        f"        method: exact\n        time: {{end: {end}, dt: {dt}}}\n"
    )
    build(study, tmp_path / "out")
    with open(tmp_path / "out" / "data" / "a.csv") as fh:
        data = np.array([[float(x) for x in row] for row in list(csv.reader(fh))[1:]])
    times, values = zip(*rows, strict=True)
    u_ref, v_ref = _reference(np.array(times), np.array(values), data[:, 0], hold)
    return data, u_ref, v_ref


def test_a_spike_between_two_grid_samples_is_felt_exactly(tmp_path):
    # 1000 N over 0.105..0.115 s, the grid at 0.01 s has samples at 0.10 and 0.11 only
    data, u_ref, v_ref = _run(tmp_path, [(0, 0), (0.105, 0), (0.11, 1000), (0.115, 0), (2, 0)], end=1.0, dt=0.01)
    peak = np.max(np.abs(u_ref))
    assert peak > 0.01
    assert np.max(np.abs(data[:, 1] - u_ref)) <= 1e-8 * peak
    assert np.max(np.abs(data[:, 2] - v_ref)) <= 1e-8 * np.max(np.abs(v_ref))
    assert data[:, 4].tolist()[10:13] == [0.0, 1000.0, 0.0]  # p at 0.10, 0.11, 0.12 as the table gives it


@pytest.mark.parametrize("hold", [False, True])
def test_a_table_ending_on_a_grid_sample_drops_to_zero_at_once(tmp_path, hold):
    # the load ends at 1.0 s on 100 N: then zero (a jump, not a ramp over the next step), or held
    data, u_ref, v_ref = _run(tmp_path, [(0, 0), (0.5, 100), (1.0, 100)], end=2.0, dt=0.05, hold=hold)
    peak = np.max(np.abs(u_ref))
    assert np.max(np.abs(data[:, 1] - u_ref)) <= 1e-8 * peak
    assert np.max(np.abs(data[:, 2] - v_ref)) <= 1e-8 * np.max(np.abs(v_ref))


def test_a_table_starting_late_with_a_value_jumps_up_there(tmp_path):
    data, u_ref, _ = _run(tmp_path, [(0.3, 50), (0.6, 80), (0.9, 0)], end=1.5, dt=0.1)
    assert np.max(np.abs(data[:, 1] - u_ref)) <= 1e-8 * np.max(np.abs(u_ref))
