"""Shear buildings of N = 10, 100 and 500 storeys under a 4096-step ground record.

Each row times the response (u, v, a of every DoF, modal superposition with 5 % modal damping):
``linear_response`` from the matrices (eigensolution and discretisation included), and
``LinearSystem.response`` of a system whose modes and modal recurrences for this dt are already known
(one more load case: the eigensolution and the matrix exponentials are computed once per system and
step), against (a) the direct state-space route for
the same system (the exact first-order-hold solution of z = [u, u'], decoupled by complex modes)
and (b) the route's own floor:
the three matrix products u = Phi q, v = Phi q', a = Phi q'' timed alone. Target: N = 500 within 2x
of the floor.

The table is printed twice: with the BLAS library's default threads, and again in a child process
with one BLAS thread (OPENBLAS_NUM_THREADS=1), since only the matrix products use several cores.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
from _timing import best_of

from reportgen.dynamics import LinearSystem, linear_response
from reportgen.dynamics.response import _state_space_route
from reportgen.inputs import read_at2
from reportgen.model import system_model
from reportgen.study.systems import ShearBuildingSystem

RECORD = Path(__file__).resolve().parent.parent / "configs" / "data" / "NIS090.AT2"


def building(n: int):
    system = ShearBuildingSystem(
        type="shear_building",
        masses=[1.0e5] * n,
        stiffnesses=list(np.linspace(2.0e9, 1.0e9, n)),
        damping={"type": "modal", "zeta": 0.05},
    )
    return system_model(system)


def main() -> None:
    rec = read_at2(RECORD)
    ag = rec.accel * 9.80665
    threads = os.environ.get("OPENBLAS_NUM_THREADS", "default")
    print(
        f"shear building under {ag.size} steps of NIS090 (dt = {rec.dt} s): u, v, a of every DoF; "
        f"BLAS threads: {threads}"
    )
    print(
        f"  {'N':>4}  {'from M, K, C':>12}  {'modes known':>11}  {'state space':>12}  {'floor':>9}  "
        f"{'ss/ours':>8}  {'ours/floor':>10}  {'known/floor':>11}"
    )
    for n in (10, 100, 500):
        sm = building(n)
        M, K, C = sm.M, sm.K, sm.C
        res = linear_response(M, K, C, rec.dt, ag.size, ground=ag)
        t_ours = best_of(lambda M=M, K=K, C=C: linear_response(M, K, C, rec.dt, ag.size, ground=ag), 5)
        system = LinearSystem(M, K, C)
        t_known = best_of(lambda system=system: system.response(rec.dt, ag.size, ground=ag), 5)
        zeros = np.zeros(n)
        repeat = 3 if n <= 100 else 1
        t_ss = best_of(
            lambda M=M, K=K, C=C: _state_space_route(
                M, K, C, rec.dt, np.zeros((ag.size, n)), ag, zeros, zeros, "exact", (0.5, 0.25)
            ),
            repeat,
        )
        if n <= 100:
            u_ss = _state_space_route(M, K, C, rec.dt, np.zeros((ag.size, n)), ag, zeros, zeros, "exact", (0.5, 0.25))[
                0
            ]
            assert np.allclose(res.u, u_ss, rtol=1e-7, atol=1e-9 * np.max(np.abs(u_ss)))
        phi = sm.modes.shapes
        q = np.random.default_rng(0).standard_normal((ag.size, n))

        def floor(q=q, phi=phi):
            return q @ phi.T, q @ phi.T, q @ phi.T

        t_floor = best_of(floor, 5)
        print(
            f"  {n:>4}  {t_ours * 1e3:9.1f} ms  {t_known * 1e3:8.1f} ms  {t_ss * 1e3:9.1f} ms  "
            f"{t_floor * 1e3:6.1f} ms  {t_ss / t_ours:8.1f}  {t_ours / t_floor:10.2f}  {t_known / t_floor:11.2f}"
        )


if __name__ == "__main__":
    main()
    if "OPENBLAS_NUM_THREADS" not in os.environ:
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
        subprocess.run([sys.executable, __file__], env=env, check=True)
