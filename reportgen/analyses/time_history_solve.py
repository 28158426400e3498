"""Solving a time-history run by time stepping: sub-steps, the load's jumps, and error-controlled sub-sampling.

The exact (first-order-hold) recurrence is exact for a load linear between the solver's
samples. The solver's samples divide the grid step so that every breakpoint of a table or an
analytic load is one of them; a jump of the load there is solved as a step from that sample on.
A load that is curved between samples (a formula, or a sine when no closed form serves) is
sub-sampled further: the number of sub-steps is doubled until the change of the solution at
the grid samples shows an error below ``TOLERANCE`` of each quantity's peak (Richardson's
estimate for the observed second-order convergence of the first-order hold).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reportgen.dynamics import Response
from reportgen.model import LoadSamples, SystemModel
from reportgen.study import TimeGrid

TOLERANCE = 1e-8
"""Estimated error of u, v and a, relative to each one's peak, that sub-sampling a curved load aims for."""
MAX_SUBSTEPS = 1024
"""Most sub-steps per grid step for a curved load (also bounded by the limits on samples per run)."""


@dataclass(frozen=True)
class SteppedSolution:
    """A stepped response at the grid samples, with how finely the load was sampled.

    Attributes
    ----------
    response : Response
    substeps : int
        Solver steps per grid step.
    error : float or None
        Estimated error relative to the peaks (for a curved load sub-sampled to a tolerance).
    """

    response: Response
    substeps: int
    error: float | None = None

    def describe(self) -> str:
        """The sub-sampling as the method text states it ('' when the grid's own samples serve)."""
        if self.error is None:
            return ""
        if not np.isfinite(self.error):
            return "; the curved load taken linear between the grid's samples (the limits allow no sub-steps)"
        reached = (
            ""
            if self.error <= TOLERANCE
            else f" (the most sub-steps taken; the target is {TOLERANCE:g}: a load with jumps or kinks at times "
            "off the grid converges slowly, and is exact given as a table or as step and ramp loads)"
        )
        return (
            f"; the curved load sampled {self.substeps}× per step, estimated error {self.error:.1e} of the peak"
            + reached
        )


def _solve(
    system: SystemModel,
    grid: TimeGrid,
    samples: LoadSamples,
    refine: int,
    u0: np.ndarray,
    v0: np.ndarray,
    options: dict,
) -> Response:
    """The response at the grid's samples, stepped on ``refine`` sub-steps, the load's jumps superposed."""
    dt, count = grid.dt / refine, (grid.n - 1) * refine + 1
    if samples.model is None:
        force, jumps = samples.force, []
    else:
        force, jumps = samples.model.on_substeps(refine)
    res = system.linear.response(dt, count, force=force, ground=samples.ground, u0=u0, v0=v0,
                                 t_start=grid.start, **options)  # fmt: skip
    u, v, a = res.u[::refine].copy(), res.v[::refine].copy(), res.a[::refine].copy()
    for k, step in jumps:  # a step from sample k on is a constant load there, solved exactly from rest
        tail = system.linear.response(dt, count - k, force=np.tile(step, (count - k, 1)), **options)
        first = -(-k // refine)  # the first grid sample at or after solver sample k
        offset = first * refine - k
        u[first:] += tail.u[offset::refine]
        v[first:] += tail.v[offset::refine]
        a[first:] += tail.a[offset::refine]
    t = grid.start + grid.dt * np.arange(grid.n)
    return Response(t, u, v, a, samples.ground, None, res.route)


def _change(fine: Response, coarse: Response) -> float:
    """Largest change of u, v or a between two solutions, relative to its peak in the finer one."""
    out = 0.0
    for x, y in ((fine.u, coarse.u), (fine.v, coarse.v), (fine.a, coarse.a)):
        peak = float(np.max(np.abs(x)))
        if peak > 0:
            out = max(out, float(np.max(np.abs(x - y))) / peak)
    return out


def solve_stepped(
    system: SystemModel,
    grid: TimeGrid,
    samples: LoadSamples,
    u0: np.ndarray,
    v0: np.ndarray,
    method: str,
    newmark: tuple[float, float],
) -> SteppedSolution:
    """The response by a time-stepping method; a curved load under ``exact`` sub-sampled to ``TOLERANCE``."""
    options = {"method": method, "newmark": newmark}
    m = samples.refine
    res = _solve(system, grid, samples, m, u0, v0, options)
    if method != "exact" or samples.model is None or not samples.model.smooth:
        return SteppedSolution(res, m)
    cap = min(MAX_SUBSTEPS, samples.max_refine)
    last_change = None
    while 2 * m <= cap:
        finer = _solve(system, grid, samples, 2 * m, u0, v0, options)
        change = _change(finer, res)
        # Richardson: with second-order convergence (successive changes falling 4x) the error of the
        # finer solution is a third of the change; otherwise the change itself bounds it
        ratio = last_change / change if last_change and change > 0 else 0.0
        error = change / 3.0 if ratio >= 3.5 else change
        res, m, last_change = finer, 2 * m, change
        if error <= TOLERANCE:
            return SteppedSolution(res, m, error)
    return SteppedSolution(res, m, last_change if last_change is not None else float("inf"))
