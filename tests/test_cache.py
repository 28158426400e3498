"""The cache of runs and figures: hits, misses on any input change, damaged entries, concurrent builds."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import reportgen.build as build_module
from reportgen.build import build
from reportgen.cache import Cache
from reportgen.cli import main

SMALL = Path(__file__).resolve().parent / "golden" / "small.yaml"
DATA = Path(__file__).resolve().parent / "data"


def _files(out: Path) -> dict[str, bytes]:
    return {p.relative_to(out).as_posix(): p.read_bytes() for p in out.rglob("*") if p.is_file()}


@pytest.fixture
def study(tmp_path):
    path = tmp_path / "s.yaml"
    shutil.copy(SMALL, path)
    return path


def test_a_rebuild_takes_everything_from_the_cache_and_writes_the_same_bytes(study, tmp_path):
    cache = tmp_path / "cache"
    cold = build(study, tmp_path / "cold", cache=Cache(cache))
    assert cold.computed_runs == cold.runs == 6 and cold.drawn_figures == cold.figures
    warm = build(study, tmp_path / "warm", cache=Cache(cache))
    assert warm.computed_runs == 0 and warm.drawn_figures == 0
    clean = build(study, tmp_path / "clean")  # no cache at all
    assert clean.computed_runs == 6
    assert _files(tmp_path / "cold") == _files(tmp_path / "warm") == _files(tmp_path / "clean")


def test_a_changed_value_recomputes_only_its_case(study, tmp_path):
    cache = Cache(tmp_path / "cache")
    build(study, tmp_path / "a", cache=cache)
    study.write_text(study.read_text().replace("wn: 10, zeta: 0.05", "wn: 10, zeta: 0.2"))
    again = build(study, tmp_path / "b", cache=Cache(tmp_path / "cache"))
    assert again.computed_runs == 1 and again.drawn_figures == 2  # the step case: its run, its two figures
    build(study, tmp_path / "c")
    assert _files(tmp_path / "b") == _files(tmp_path / "c")


def test_a_changed_data_file_byte_library_version_or_code_misses(tmp_path, monkeypatch):
    shutil.copy(DATA / "loads3.csv", tmp_path)
    study = tmp_path / "s.yaml"
    study.write_text(
        "title: T\nchapters:\n  - title: C\n    cases:\n      - id: a\n        title: A\n"
        "        system: {type: sdof, m: 1, k: 100}\n        loading: {type: table, file: loads3.csv}\n"
        "        time: {end: 2, dt: 0.01}\n"
    )
    cache = tmp_path / "cache"
    assert build(study, tmp_path / "a", cache=Cache(cache)).computed_runs == 1
    assert build(study, tmp_path / "b", cache=Cache(cache)).computed_runs == 0
    table = tmp_path / "loads3.csv"
    table.write_text(table.read_text().replace("0.01,4.997917", "0.01,4.997918", 1))
    assert build(study, tmp_path / "c", cache=Cache(cache)).computed_runs == 1
    versions = build_module.library_versions()
    monkeypatch.setattr(build_module, "library_versions", lambda: {**versions, "numpy": "0.0-other"})
    assert build(study, tmp_path / "d", cache=Cache(cache)).computed_runs == 1
    monkeypatch.setattr(build_module, "code_digest", lambda: "other code")  # reportgen itself changed
    assert build(study, tmp_path / "e", cache=Cache(cache)).computed_runs == 1


def test_a_damaged_entry_is_recomputed_not_trusted(study, tmp_path):
    cache = tmp_path / "cache"
    build(study, tmp_path / "a", cache=Cache(cache))
    entries = sorted((cache / "runs").rglob("*.pickle"))
    entries[0].write_bytes(entries[0].read_bytes()[:-10])  # truncated
    entries[1].write_bytes(b"reportgen-cache-2\n" + b"\0" * 40)  # corrupt
    again = build(study, tmp_path / "b", cache=Cache(cache))
    assert again.computed_runs == 2
    assert _files(tmp_path / "a") == _files(tmp_path / "b")


def test_two_builds_at_once_share_a_cache(study, tmp_path):
    env = {**__import__("os").environ, "REPORTGEN_CACHE": str(tmp_path / "cache")}
    cmd = [sys.executable, "-m", "reportgen", "build", str(study), "--quiet", "-o"]
    procs = [subprocess.Popen([*cmd, str(tmp_path / f"o{k}")], env=env) for k in range(2)]
    assert [p.wait(timeout=120) for p in procs] == [0, 0]
    assert _files(tmp_path / "o0") == _files(tmp_path / "o1")
    assert build(study, tmp_path / "o2", cache=Cache(tmp_path / "cache")).computed_runs == 0


def test_no_cache_reads_and_writes_none(study, tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("REPORTGEN_CACHE", str(tmp_path / "cache"))
    assert main(["build", str(study), "-o", str(tmp_path / "a"), "--no-cache", "--quiet"]) == 0
    assert not (tmp_path / "cache").exists()
    assert main(["build", str(study), "-o", str(tmp_path / "b")]) == 0
    assert main(["build", str(study), "-o", str(tmp_path / "c")]) == 0
    assert "(6 runs, 6 figures; 6 runs and 6 figures from the cache)" in capsys.readouterr().out
    assert main(["cache", "info"]) == 0 and "6 runs, 6 figures" in capsys.readouterr().out
    assert main(["cache", "clear"]) == 0
    assert Cache(tmp_path / "cache").info().runs == 0
