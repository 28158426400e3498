"""Response spectrum of a 4096-sample record: 200 periods x 4 damping ratios.

Routes timed in the same run: reportgen (peaks of the continuous response, the default), reportgen
reading peaks at the record's samples only, a plain numpy recurrence (the same exact coefficients,
a Python loop over time steps vectorised over the oscillators), and, when installed, ``eqsig``
(``eqsig.sdof.true_response_spectra``) and the ``sdof`` package's threaded C driver. Each route's
largest error in Sd and Sa against a dense reference (the exact solution on sub-steps of dt/400) is
printed beside its time. Periods are linearly spaced because the ``sdof`` driver takes (start, stop, n).

The peers read peaks at the samples they integrate; for a comparison at equal accuracy each is also
run on the record linearly resampled m times finer, with the smallest m (of 2, 4, 8, 16, 32) that brings
its largest error under 0.5 %, the accuracy reportgen gives by default.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
from _timing import best_of, report

from reportgen.dynamics import response_spectrum
from reportgen.dynamics.discrete import foh_discretize, oscillator_state_matrices
from reportgen.inputs import read_at2

RECORD = Path(__file__).resolve().parent.parent / "configs" / "data" / "NIS090.AT2"
PERIODS = np.linspace(0.02, 5.0, 200)
DAMPING = np.array([0.0, 0.02, 0.05, 0.1])


def numpy_recurrence(ag, dt):
    w = np.repeat((2 * np.pi / PERIODS)[None, :], DAMPING.size, axis=0).ravel()
    a = (DAMPING[:, None] * 2 * np.pi / PERIODS[None, :]).ravel()
    rec = foh_discretize(*oscillator_state_matrices(w, a), dt)
    p, g0, g1 = rec.phi, rec.gamma0[..., 0], rec.gamma1[..., 0]
    u = np.zeros(w.size)
    v = np.zeros(w.size)
    sd = np.zeros(w.size)
    sa = np.zeros(w.size)
    f = -ag
    for k in range(f.size - 1):
        un = p[:, 0, 0] * u + p[:, 0, 1] * v + g0[:, 0] * f[k] + g1[:, 0] * f[k + 1]
        v = p[:, 1, 0] * u + p[:, 1, 1] * v + g0[:, 1] * f[k] + g1[:, 1] * f[k + 1]
        u = un
        np.maximum(sd, np.abs(u), out=sd)
        np.maximum(sa, np.abs(2 * a * v + w * w * u), out=sa)
    return sd.reshape(DAMPING.size, -1), sa.reshape(DAMPING.size, -1)


def upsampled(ag, dt, m):
    """The record linearly interpolated onto a grid m times finer (what the exact solution assumes)."""
    t = dt * np.arange(ag.size)
    fine = dt / m * np.arange((ag.size - 1) * m + 1)
    return np.interp(fine, t, ag), dt / m


def eqsig_route(ag, dt):
    import eqsig.sdof

    sd, sa = [], []
    for z in DAMPING:
        d, _, acc = eqsig.sdof.true_response_spectra(ag, dt, PERIODS, z)
        sd.append(d)
        sa.append(acc)
    return np.array(sd), np.array(sa)


def sdof_route(ag, dt):
    import sdof

    d, _, acc = sdof.spectrum(np.ascontiguousarray(ag), dt, list(DAMPING), periods=PERIODS, threads=2)
    return d[1:], acc[1:]


def main() -> None:
    rec = read_at2(RECORD)
    ag = rec.accel * 9.80665
    dt = rec.dt
    dense = response_spectrum(ag, dt, PERIODS, DAMPING, samples_per_period=100_000, max_substeps=400)
    routes = {
        "reportgen": lambda: (lambda s: (s.Sd, s.Sa))(response_spectrum(ag, dt, PERIODS, DAMPING)),
        "reportgen, no sub-steps": lambda: (lambda s: (s.Sd, s.Sa))(
            response_spectrum(ag, dt, PERIODS, DAMPING, samples_per_period=1)
        ),
        "numpy recurrence loop": lambda: numpy_recurrence(ag, dt),
    }
    if importlib.util.find_spec("eqsig"):
        routes["eqsig true_response_spectra"] = lambda: eqsig_route(ag, dt)
    if importlib.util.find_spec("sdof"):
        routes["sdof threaded C (2 threads)"] = lambda: sdof_route(ag, dt)
    missing = [name for name in ("eqsig", "sdof") if not importlib.util.find_spec(name)]
    print(f"response spectrum: {PERIODS.size} periods x {DAMPING.size} dampings, {ag.size} samples at dt = {dt} s")
    if missing:
        print(f"  (not installed, not timed: {', '.join(missing)}; pip install {' '.join(missing)})")

    def error(sd, sa):
        return max(np.max(np.abs(sd / dense.Sd - 1)), np.max(np.abs(sa / dense.Sa - 1)))

    peers = {"eqsig true_response_spectra": eqsig_route, "sdof threaded C (2 threads)": sdof_route}
    for name, route in peers.items():
        if name not in routes:
            continue
        for m in (2, 4, 8, 16, 32):
            fine, h = upsampled(ag, dt, m)
            if error(*route(fine, h)) < 5e-3:
                routes[f"{name}, record x{m}"] = lambda route=route, fine=fine, h=h: route(fine, h)
                break
    rows = []
    for name, fn in routes.items():
        sd, sa = fn()
        err_d = np.max(np.abs(sd / dense.Sd - 1))
        err_a = np.max(np.abs(sa / dense.Sa - 1))
        print(f"  {name:<40} largest error vs dense reference: Sd {100 * err_d:6.2f} %, Sa {100 * err_a:6.2f} %")
        rows.append((name, best_of(fn, 3)))
    report(rows, "reportgen")


if __name__ == "__main__":
    main()
