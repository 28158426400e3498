"""``reportgen build --watch``: rebuild whenever the study or a file it reads changes.

The files are polled (size and modification time, every ``interval`` seconds): no extra
dependency, and it works the same on every file system, network mounts included. Each rebuild
goes through the cache, so only what changed is computed and drawn again.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

from reportgen.errors import StudyError
from reportgen.limits import Limits

Snapshot = dict[Path, tuple[int, int] | None]


def watched_files(study: Path, limits: Limits) -> list[Path]:
    """The study file and every data file it names (only the study while it cannot be read)."""
    from reportgen.build import data_files
    from reportgen.study import load_study

    try:
        return [study, *sorted(data_files(load_study(study, limits)))]
    except StudyError:
        return [study]


def snapshot(paths: list[Path]) -> Snapshot:
    """Size and modification time of each file (None where it is missing)."""
    out: Snapshot = {}
    for path in paths:
        try:
            st = path.stat()
            out[path] = (st.st_size, st.st_mtime_ns)
        except OSError:
            out[path] = None
    return out


def watch(
    rebuild: Callable[[], object],
    files: Callable[[], list[Path]],
    interval: float = 0.5,
    stop: Callable[[], bool] = lambda: False,
) -> None:
    """Build once, then again each time a snapshot of ``files()`` changes, until ``stop()`` (or Ctrl-C).

    The snapshot is taken before each build, so a change saved while a build runs starts the next
    one. ``files`` is asked again before every build: a study that starts reading another file is
    then watched for it too.
    """
    before = snapshot(files())
    rebuild()
    while not stop():
        time.sleep(interval)
        if snapshot(list(before)) != before:
            time.sleep(interval)  # let an editor finish writing
            before = snapshot(files())
            rebuild()
