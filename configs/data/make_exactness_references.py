"""Inputs and independent reference solutions for the 'general solver' chapter of configs/verification.yaml.

Writes, next to this script:

* ``offgrid_spike.csv``: a 1000 kip spike whose breakpoints (0.105, 0.11, 0.115 s) fall between the
  0.01 s grid samples; ``table_end.csv``: a ramp to 10 kips ending at 0.5 s, on a grid sample;
  ``white_noise.csv``: 2,000 samples of white noise at 0.005 s (seed 7), a ground record in in/s²;
* ``reference_*.csv``: the responses by scipy's DOP853 at rtol 1e-12, integrated piece by piece
  between the load's breakpoints, drawn over the report's figures;

and prints the ``checks`` entries of the chapter (DOP853 values; response spectrum ordinates by
``scipy.signal.lsim`` on at least 4,000 samples per period). Run it from the repository root:

    python configs/data/make_exactness_references.py
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp
from scipy.signal import lsim

HERE = Path(__file__).resolve().parent
SDOF = (1.0, 400.0, 0.02)  # m [kip s²/in], k [kip/in], zeta
M2 = np.diag([2.0, 1.0])
K2 = np.array([[600.0, -200.0], [-200.0, 200.0]])
C2 = np.array([[3.0, -0.2], [-0.2, 0.1]])
CHECK_TIMES = [0.2, 0.4, 0.6, 0.8, 1.0]
PERIODS = [0.1, 0.2, 0.5, 1.0]


def dop853(M, K, C, force, t, breaks=()):
    """u, v (N, n) of M u'' + C u' + K u = force(t) from rest, between breakpoints at rtol 1e-12."""
    n = M.shape[0]
    minv = np.linalg.inv(M)
    z = np.zeros(2 * n)
    out = np.zeros((t.size, 2 * n))
    edges = sorted({t[0], t[-1], *(b for b in breaks if t[0] < b < t[-1])})
    for a, b in itertools.pairwise(edges):

        def rhs(s, y, a=a, b=b):
            s_in = min(max(s, a + 1e-13 * (b - a)), b - 1e-13 * (b - a))
            return np.concatenate([y[n:], minv @ (force(s_in) - C @ y[n:] - K @ y[:n])])

        inside = (t >= a) & (t <= b)
        sol = solve_ivp(rhs, (a, b), z, method="DOP853", rtol=1e-12, atol=1e-15, t_eval=t[inside], dense_output=True)
        out[inside] = sol.y.T
        z = sol.sol(b)
    return out[:, :n], out[:, n:]


def table_force(times, values):
    def force(s):
        inside = times[0] <= s <= times[-1]
        return np.array([np.interp(s, times, values) if inside else 0.0])

    return force


def write_csv(name, header, columns):
    rows = "".join(",".join(repr(float(x)) for x in row) + "\n" for row in zip(*columns, strict=True))
    (HERE / name).write_text(",".join(header) + "\n" + rows)


def check(quantity, t, values, source, run=None):
    idx = [int(np.rint(x / (t[1] - t[0]))) for x in CHECK_TIMES]
    peak = float(np.max(np.abs(values)))
    lines = [
        f"          - quantity: {quantity}",
        f"            at: {CHECK_TIMES}",
        f"            expected: [{', '.join(f'{values[i]:.12g}' for i in idx)}]",
        f"            tolerance: {1e-8 * peak:.2g}",
        f'            source: "{source}"',
    ]
    return "\n".join(lines + ([f"            run: {run}"] if run else []))


def sdof_table_case(name, times, values):
    m, k, zeta = SDOF
    M, K, C = np.array([[m]]), np.array([[k]]), np.array([[2 * zeta * np.sqrt(k * m)]])
    write_csv(f"{name}.csv", ["t", "p"], [times, values])
    t = 0.01 * np.arange(101)
    u, _ = dop853(M, K, C, table_force(times, values), t, times)
    t_dense = np.linspace(0.0, 1.0, 2001)
    u_dense, _ = dop853(M, K, C, table_force(times, values), t_dense, times)
    write_csv(f"reference_{name}.csv", ["t", "u"], [t_dense, u_dense[:, 0]])
    print(f"# {name}\n" + check("u", t, u[:, 0], "scipy DOP853, rtol 1e-12, between the table's breakpoints"))


def main() -> None:
    sdof_table_case("offgrid_spike", np.array([0.0, 0.105, 0.11, 0.115, 1.0]), np.array([0.0, 0.0, 1000.0, 0.0, 0.0]))
    sdof_table_case("table_end", np.array([0.0, 0.5]), np.array([0.0, 10.0]))

    t = 0.01 * np.arange(101)
    u, _ = dop853(M2, K2, C2, lambda s: np.array([0.0, 3 * np.cos(2 * s)]), t)
    t_dense = np.linspace(0.0, 1.0, 2001)
    u_dense, _ = dop853(M2, K2, C2, lambda s: np.array([0.0, 3 * np.cos(2 * s)]), t_dense)
    write_csv("reference_smooth.csv", ["t", "u1", "u2"], [t_dense, u_dense[:, 0], u_dense[:, 1]])
    source = "scipy DOP853, rtol 1e-12"
    print("# smooth loads (both runs)\n" + check("u1", t, u[:, 0], source) + "\n" + check("u2", t, u[:, 1], source))

    accel = np.random.default_rng(7).normal(size=2000)
    write_csv("white_noise.csv", ["t", "ag"], [0.005 * np.arange(accel.size), accel])
    print("# white-noise spectrum, zeta 0.05")
    for key, col in (("Sd", 0), ("Sv", 1), ("Sa", 2)):
        values = [lsim_peaks(accel, 0.005, p, 0.05)[col] for p in PERIODS]
        print(
            f"          - quantity: {key}_0.05\n            at: {PERIODS}\n"
            f"            expected: [{', '.join(f'{v:.9g}' for v in values)}]\n"
            f"            tolerance: 1.0e-3\n            relative: true\n"
            f'            source: "scipy.signal.lsim, >= 4000 samples per period"'
        )


def lsim_peaks(accel, dt, period, zeta):
    """Peaks of |u|, |u'|, |u'' + a_g| on >= 4000 samples per period and two periods after the record."""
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


if __name__ == "__main__":
    main()
