"""Where runs and figures are computed: in this process, a pool of worker processes, or a Dask cluster.

Light to import (no numerical or report module), so that the command line can start the workers
first and let their start-up overlap its own imports and the reading of the study.
"""

from __future__ import annotations

import multiprocessing
import os
import threading
from collections.abc import Iterator
from concurrent.futures import Executor, ProcessPoolExecutor
from contextlib import contextmanager

from reportgen.errors import Problem, StudyError

Engine = tuple[Executor, int]
"""An executor and how many tasks to keep in flight on it."""

WORKER_PRELOAD = ["reportgen.build", "reportgen.dynamics._kernels", "matplotlib.backends.backend_agg"]
"""Modules the fork server imports once, so that every worker starts with them loaded (and the kernels compiled)."""


@contextmanager
def open_engine(jobs: int, scheduler: str | None = None) -> Iterator[Engine]:
    """The executor runs and figures go to, and how many tasks to keep in flight on it.

    With ``scheduler``, a Dask ``distributed`` cluster: its workers need reportgen installed but not
    the study's data files, which this process reads and sends as the runs' prepared inputs.
    """
    if scheduler is None:
        if jobs == 1:
            from reportgen.runner import SerialExecutor

            yield SerialExecutor(), 2
            return
        with _environment(WORKER_THREADS):
            pool, starting = _pool(jobs)
            try:
                yield pool, 2 * jobs
            except BaseException:  # a refused study fails at once, without waiting for the workers' start-up
                starting.join()
                pool.shutdown(wait=False, cancel_futures=True)
                raise
            starting.join()
            pool.shutdown(wait=True)
        return
    try:
        from distributed import Client
    except ImportError:
        raise StudyError(
            [Problem("--scheduler", None, "", "needs Dask distributed: pip install 'reportgen[distributed]'")]
        ) from None
    try:
        client = Client(scheduler, timeout="5s")
    except OSError as exc:
        raise StudyError([Problem("--scheduler", None, "", f"cannot reach {scheduler}: {exc}")]) from None
    try:
        threads = max(1, sum(client.nthreads().values()))
        with client.get_executor(pure=False) as pool:
            yield pool, 2 * threads
    finally:
        client.close()


WORKER_THREADS = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "NUMBA_NUM_THREADS": "1"}
"""With several workers each is one core's worth of work: single-threaded BLAS and compiled kernels (jobs
workers on jobs cores would otherwise run jobs x cores threads, and lose time to their contention). Set for
the engine's lifetime, so that it holds in this process too when it loads those libraries meanwhile."""


@contextmanager
def _environment(values: dict[str, str]) -> Iterator[None]:
    """``os.environ`` with ``values`` while the engine runs (its processes inherit it), then as it was."""
    saved = {key: os.environ.get(key) for key in values}
    os.environ.update(values)
    try:
        yield
    finally:
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


def _pool(jobs: int) -> tuple[ProcessPoolExecutor, threading.Thread]:
    """A pool of ``jobs`` worker processes, and the thread starting them.

    Forkserver: workers start from a clean process, not from a fork of one that already runs threads
    (BLAS, numba), which fork does not carry safely; the server preloads what every task needs. The
    server's start-up (about a second of imports) blocks whoever starts the first worker, so a thread
    does it, while this process goes on importing and reading the study.
    """
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(WORKER_PRELOAD)
    pool = ProcessPoolExecutor(max_workers=jobs, mp_context=context)

    def start() -> None:
        for _ in range(jobs):  # each worker loads the kernels and the figure machinery before its first task
            pool.submit(_ready)

    starting = threading.Thread(target=start, name="reportgen-workers-start", daemon=True)
    starting.start()
    return pool, starting


def _ready() -> bool:
    """Submitted to start a worker early: load the compiled kernels and the figure machinery once."""
    import numpy as np

    from reportgen.dynamics import linear_response, response_spectrum
    from reportgen.present import figure_bytes

    one = np.eye(1)
    response_spectrum(np.zeros(8), 0.01, np.array([0.5]), np.array([0.05]))
    linear_response(one, one, 0.1 * one, 0.01, 8, force=np.ones((8, 1)))
    figure_bytes(lambda fig: fig.subplots().plot([0, 1], [0, 1], label="x"), "png", 10)
    return True
