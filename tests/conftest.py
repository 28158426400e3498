"""Shared fixtures: a solve_ivp reference solver and small study files."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parent.parent
# builds in the tests use a cache of their own, never the user's
os.environ["REPORTGEN_CACHE"] = tempfile.mkdtemp(prefix="reportgen-test-cache-")
DATA = Path(__file__).resolve().parent / "data"


def ivp_reference(M, K, C, t, force=None, u0=None, v0=None, rtol=1e-11, atol=1e-13):
    """Independent route: M u'' + C u' + K u = force(t) integrated by DOP853 at tight tolerance.

    ``force`` is a callable of a scalar time returning an (n,) array.
    """
    M, K, C = (np.atleast_2d(np.asarray(x, dtype=float)) for x in (M, K, C))
    n = M.shape[0]
    minv = np.linalg.inv(M)
    u0 = np.zeros(n) if u0 is None else np.atleast_1d(np.asarray(u0, dtype=float))
    v0 = np.zeros(n) if v0 is None else np.atleast_1d(np.asarray(v0, dtype=float))

    def rhs(s, y):
        u, v = y[:n], y[n:]
        p = np.zeros(n) if force is None else force(s)
        return np.concatenate([v, minv @ (p - C @ v - K @ u)])

    dt = float(t[1] - t[0])
    sol = solve_ivp(
        rhs, (t[0], t[-1]), np.concatenate([u0, v0]), t_eval=t, method="DOP853", rtol=rtol, atol=atol, max_step=dt
    )
    assert sol.success
    return sol.y[:n].T, sol.y[n:].T


@pytest.fixture
def write_study(tmp_path):
    """Write a study file (YAML text) into a temporary folder and return its path."""

    def write(text: str, name: str = "study.yaml") -> Path:
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        return path

    return write
