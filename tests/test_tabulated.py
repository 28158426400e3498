"""Tabulated-load studies: case tables from .xlsx, .csv and .ods, read once, identical for any --jobs."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

import reportgen.inputs.store as store
from reportgen.build import build
from reportgen.cli import main

DATA = Path(__file__).resolve().parent / "data"

STUDY = """\
title: Case table
chapters:
  - title: Loads
    cases:
      - id: tab
        title: Load cases from a table
        system: {{type: sdof, m: 1, k: 100, zeta: 0.02}}
        loading: {{type: table, file: loads3.csv}}
        method: exact
        time: {{end: 2, dt: 0.01}}
        sweep: {{rows: {rows}}}
"""


def _study(folder: Path, rows: str, name: str = "s.yaml") -> Path:
    for f in ("loads3.csv", "cases.csv", "cases.ods", "cases.xlsx"):
        shutil.copy(DATA / f, folder)
    path = folder / name
    path.write_text(STUDY.format(rows=rows))
    return path


@pytest.mark.parametrize("rows", ["{file: cases.csv}", "{file: cases.ods, sheet: cases}", "{file: cases.xlsx}"])
def test_a_case_table_gives_one_run_per_row(tmp_path, rows):
    build(_study(tmp_path, rows), tmp_path / "out")
    doc = json.loads((tmp_path / "out" / "results.json").read_text())
    params = [r["params"] for r in doc["runs"]]
    # an empty cell keeps the case's value (zeta 0.02, k 100)
    assert params == [
        {"loading.columns": ["t", "P1"], "system.zeta": 0.05, "system.k": 400},
        {"loading.columns": ["t", "P2"], "system.k": 900},
        {"loading.columns": ["t", "P3"], "system.zeta": 0.1},
    ]
    assert [r["system"]["zeta"] for r in doc["runs"]] == pytest.approx([0.05, 0.02, 0.1])
    assert [r["system"]["wn"] for r in doc["runs"]] == pytest.approx([20.0, 30.0, 10.0])


def test_every_format_of_a_case_table_gives_the_same_data(tmp_path):
    outs = []
    for k, rows in enumerate(["{file: cases.csv}", "{file: cases.ods}", "{file: cases.xlsx}"]):
        folder = tmp_path / str(k)
        folder.mkdir()
        build(_study(folder, rows), folder / "out")
        outs.append({p.name: p.read_bytes() for p in (folder / "out" / "data").iterdir()})
    assert outs[0] == outs[1] == outs[2]


@pytest.mark.parametrize(
    ("table", "message"),
    [
        ('loading.columns,system.wheels\n"t, P1",3\n', "cases.csv, line 1, column 2: 'system.wheels' is not a key"),
        ('loading.columns,system.zeta\n"t, P1",0.05\n"t, P2",-1\n', "cases.csv, line 3, column 2: system.zeta"),
        ('loading.columns\n"t, P9"\n', "no column named 'P9'"),
    ],
)
def test_case_table_errors_are_located_at_their_cell(tmp_path, capsys, table, message):
    path = _study(tmp_path, "{file: cases.csv}")
    (tmp_path / "cases.csv").write_text(table)
    assert main(["validate", str(path)]) == 1
    err = capsys.readouterr().err
    assert message in err and "chapters[0].cases[0]" in err and "Traceback" not in err


def test_a_missing_sheet_is_named(tmp_path, capsys):
    path = _study(tmp_path, "{file: cases.xlsx, sheet: Runs}")
    assert main(["validate", str(path)]) == 1
    assert "cases.xlsx: no sheet 'Runs' (sheets: cases)" in capsys.readouterr().err


def test_a_200_run_study_reads_its_table_once_and_builds_alike_on_two_workers(tmp_path, monkeypatch):
    (tmp_path / "big.csv").write_text(
        "loading.columns,system.zeta\n" + "".join(f'"t, P{1 + k % 3}",{0.01 + 0.001 * k:.3f}\n' for k in range(200))
    )
    path = _study(tmp_path, "{file: big.csv}")
    reads = []
    original = store.read_checked
    monkeypatch.setattr(store, "read_checked", lambda p, limits: reads.append(p.name) or original(p, limits))
    build(path, tmp_path / "one", jobs=1)
    assert sorted(reads) == ["loads3.csv"]  # the case table is read by the loader, the load table once
    build(path, tmp_path / "two", jobs=2)
    one = {p.relative_to(tmp_path / "one"): p.read_bytes() for p in (tmp_path / "one").rglob("*") if p.is_file()}
    two = {p.relative_to(tmp_path / "two"): p.read_bytes() for p in (tmp_path / "two").rglob("*") if p.is_file()}
    assert len(one) > 200 and one == two
    figures = json.loads((tmp_path / "one" / "results.json").read_text())["runs"][0]["figures"]
    assert len(figures) == 2  # peaks of every run, and the envelope with the extreme runs: not 200 curves


def test_a_bad_cell_of_a_case_table_in_a_product_sweep_is_located_once(tmp_path, capsys):
    path = _study(tmp_path, "{file: cases.csv}, system.m: [1, 2]")
    path.write_text(path.read_text().replace("        sweep:", "        sweep_mode: product\n        sweep:"))
    (tmp_path / "cases.csv").write_text('loading.columns,system.zeta\n"t, P1",0.05\n"t, P2",-1\n')
    assert main(["validate", str(path)]) == 1
    err = capsys.readouterr().err
    assert err.count("cases.csv, line 3, column 2: system.zeta") == 1 and "internal error" not in err
