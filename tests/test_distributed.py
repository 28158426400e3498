"""A build on a Dask distributed cluster (LocalCluster) writes the same bytes as a serial build."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from reportgen.build import build
from reportgen.cli import main

distributed = pytest.importorskip("distributed", reason="Dask distributed is not installed (reportgen[distributed])")

GOLDEN = Path(__file__).resolve().parent / "golden" / "small.yaml"
DATA = Path(__file__).resolve().parent / "data"


def _files(out: Path) -> dict[str, bytes]:
    return {p.relative_to(out).as_posix(): p.read_bytes() for p in out.rglob("*") if p.is_file()}


def test_a_local_cluster_build_is_byte_identical_to_a_serial_one(tmp_path):
    shutil.copy(DATA / "loads3.csv", tmp_path)
    table_case = (  # a case that reads a data file: the workers are sent its samples, never the file
        "      - id: table\n        title: Table\n        system: {type: sdof, m: 1, k: 100}\n"
        "        loading: {type: table, file: loads3.csv, columns: [t, P2]}\n"
    )
    chapter = "  - title: Two degrees of freedom\n"
    (tmp_path / "s.yaml").write_text(GOLDEN.read_text().replace(chapter, table_case + chapter))
    serial = build(tmp_path / "s.yaml", tmp_path / "serial")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        out = tmp_path / "dask"
        args = ["build", str(tmp_path / "s.yaml"), "-o", str(out), "--no-cache", "--quiet"]
        assert main([*args, "--scheduler", cluster.scheduler_address]) == 0
    assert serial.runs == 7 and _files(tmp_path / "serial") == _files(out)


def test_an_unreachable_scheduler_is_one_clear_error(tmp_path, capsys):
    shutil.copy(GOLDEN, tmp_path / "s.yaml")
    code = main(["build", str(tmp_path / "s.yaml"), "-o", str(tmp_path / "o"), "--scheduler", "tcp://127.0.0.1:9"])
    assert code == 1
    err = capsys.readouterr().err
    assert "--scheduler" in err and "cannot reach tcp://127.0.0.1:9" in err and "Traceback" not in err
