"""``build --watch``: a change of the study or of a file it reads rebuilds the report."""

from __future__ import annotations

import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

from reportgen.watch import snapshot, watch

SMALL = Path(__file__).resolve().parent / "golden" / "small.yaml"


def test_watch_rebuilds_after_each_change_and_asks_again_what_to_watch(tmp_path):
    first, second = tmp_path / "a.txt", tmp_path / "b.txt"
    first.write_text("1")
    second.write_text("1")
    builds: list[float] = []
    watched = [[first]]

    def change() -> None:
        time.sleep(0.3)
        first.write_text("22")  # a change of size: seen whatever the file system's clock resolution
        time.sleep(0.5)
        second.write_text("22")  # a file the study started reading after the first build

    def files() -> list[Path]:
        return watched[0]

    def rebuild() -> None:
        builds.append(time.monotonic())
        if len(builds) == 1:
            watched[0] = [first, second]  # asked for again before the next build

    thread = threading.Thread(target=change)
    began = time.monotonic()
    thread.start()
    watch(rebuild, files, interval=0.05, stop=lambda: len(builds) >= 3 or time.monotonic() - began > 20)
    thread.join()
    assert len(builds) == 3


def test_snapshot_notes_missing_files(tmp_path):
    assert snapshot([tmp_path / "none"]) == {tmp_path / "none": None}


def test_build_watch_rebuilds_when_the_study_changes_and_stops_on_ctrl_c(tmp_path):
    study = tmp_path / "s.yaml"
    study.write_text(SMALL.read_text())
    out = tmp_path / "out"
    proc = subprocess.Popen(
        [sys.executable, "-m", "reportgen", "build", str(study), "-o", str(out), "--watch", "--no-cache"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        assert "watching" in proc.stderr.readline()
        study.write_text(SMALL.read_text().replace("title: Golden study", "title: Changed study"))
        assert "watching" in proc.stderr.readline()
        assert "Changed study" in (out / "index.html").read_text()
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=30) == 130
        assert "stopped watching" in proc.stderr.read()
    finally:
        proc.kill()
