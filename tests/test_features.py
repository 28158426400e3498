"""Study features end to end: damping models, ground records from tables, methods, templates, XLSX."""

import json
from pathlib import Path

import numpy as np
import pytest
from openpyxl import load_workbook

from reportgen.cli import main

DATA = Path(__file__).resolve().parent / "data"


def _build(tmp_path, text, *extra):
    study = tmp_path / "s.yaml"
    study.write_text(text)
    out = tmp_path / "out"
    assert main(["build", str(study), "-o", str(out), "--quiet", *extra]) == 0
    return out, json.loads((out / "results.json").read_text())


def test_nonclassical_matrix_damping_goes_through_complex_modes(tmp_path):
    _, doc = _build(
        tmp_path,
        """title: T
time: {end: 2, dt: 0.01}
chapters:
  - title: C
    cases:
      - id: nc
        title: Non-classical
        system: {type: mdof, M: [1, 1], K: [[200, -100], [-100, 100]], damping: {type: matrix, C: [[2, 0], [0, 0]]}}
        initial: {u0: [0.1, 0]}
""",
    )
    assert "complex modes (non-classical damping)" in doc["runs"][0]["method"]


def test_chain_dampers_and_rayleigh_coefficients(tmp_path):
    _, doc = _build(
        tmp_path,
        """title: T
time: {end: 1, dt: 0.01}
chapters:
  - title: C
    cases:
      - id: d
        title: Dampers
        system: {type: chain, masses: [1, 1], springs: [100, 100, 0], dampers: [1, 0, 0]}
        initial: {u0: [0.1, 0]}
      - id: r
        title: Rayleigh
        analysis: modal
        system: {type: chain, masses: [1, 1], springs: [100, 100, 0], damping: {type: rayleigh, a0: 0.5, a1: 0.001}}
""",
    )
    runs = {r["id"]: r for r in doc["runs"]}
    assert "non-classical damping" in runs["d"]["method"]  # a dashpot at one end only is not classical
    omega = np.array(runs["r"]["modal"]["omega"])
    # two masses, springs 100 to the wall and between: omega² = 100 (3 -+ sqrt 5)/2
    assert omega**2 == pytest.approx(100 * (3 - np.array([1, -1]) * np.sqrt(5)) / 2, rel=1e-12)


def test_ground_from_csv_table_is_resampled_and_said_so(tmp_path):
    t = np.arange(0, 2.0001, 0.02)
    rows = "\n".join(f"{a!r},{b!r}" for a, b in zip(t.tolist(), (0.3 * np.sin(2 * np.pi * t)).tolist(), strict=True))
    (tmp_path / "ag.csv").write_text("time,acc\n" + rows + "\n")
    out, doc = _build(
        tmp_path,
        """title: T
time: {end: 3, dt: 0.01}
chapters:
  - title: C
    cases:
      - id: g
        title: Ground
        system: {type: sdof, m: 1, wn: 6.283185307179586, zeta: 0.05}
        loading: {type: ground, file: ag.csv, units: g}
        plots: [displacement, acceleration, load]
""",
    )
    html = (out / "index.html").read_text()
    assert "resampled linearly onto the study&#39;s grid" in html or "resampled linearly onto the study's grid" in html
    assert "the ground is at rest" in html
    header = (out / "data" / "g.csv").read_text().splitlines()[0]
    assert header == "t,u,v,a,p,ag,a_total"
    run = doc["runs"][0]
    # a_total = a + a_g; the record in g is converted with standard gravity
    data = np.loadtxt(out / "data" / "g.csv", delimiter=",", skiprows=1)
    assert np.allclose(data[:, 6], data[:, 3] + data[:, 5], rtol=0, atol=1e-12)
    # sampled every 0.02 s, the largest sample of the sine is sin(2 pi 0.24) = 0.998 of its amplitude
    assert np.max(np.abs(data[:, 5])) == pytest.approx(0.3 * 9.80665, rel=2.5e-3)
    assert run["sources"][0]["file"] == "ag.csv"


def test_custom_newmark_parameters_and_templates_override(tmp_path):
    templates = tmp_path / "tpl" / "markdown"
    templates.mkdir(parents=True)
    (templates / "report.md.j2").write_text("# {{ report.title }} (custom)\n")
    out, doc = _build(
        tmp_path,
        """title: T
time: {end: 1, dt: 0.01}
chapters:
  - title: C
    cases:
      - id: n
        title: Newmark
        system: {type: sdof, m: 1, k: 100, zeta: 0.02}
        initial: {u0: 1}
        method: newmark
        newmark: {gamma: 0.6, beta: 0.3025}
""",
        "--templates",
        str(tmp_path / "tpl"),
    )
    assert "γ = 0.6, β = 0.3025" in doc["runs"][0]["method"]
    assert (out / "report.md").read_text() == "# T (custom)\n"
    assert "<h1" in (out / "index.html").read_text()  # html from the shipped templates


def test_xlsx_has_summary_and_a_sheet_per_run(tmp_path):
    out, _ = _build(
        tmp_path,
        """title: T
time: {end: 1, dt: 0.1}
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 100}
        initial: {u0: 1}
        sweep: {system.zeta: [0, 0.5]}
""",
    )
    book = load_workbook(out / "results.xlsx", read_only=True)
    assert book.sheetnames == ["summary", "a-1", "a-2"]
    rows = list(book["a-2"].iter_rows(values_only=True))
    assert rows[0] == ("t", "u", "v", "a", "p") and len(rows) == 12 and rows[1][1] == 1.0
    summary = list(book["summary"].iter_rows(values_only=True))
    assert summary[0][:3] == ("run", "case", "chapter") and summary[1][0] == "a-1"


def test_tall_building_tables_stay_readable(tmp_path):
    # 80 storeys: the shapes table shows the first 12 modes and long tables end with a pointer to the CSV
    out, doc = _build(
        tmp_path,
        """title: T
chapters:
  - title: C
    cases:
      - id: tall
        title: Tall
        analysis: modal
        system: {{type: shear_building, masses: [{}], stiffnesses: [{}]}}
""".format(", ".join(["1"] * 80), ", ".join(["1000"] * 80)),
    )
    html = (out / "index.html").read_text()
    assert "the first 12 of 80 modes, all in data/tall.csv" in html
    assert "20 more rows in the CSV data" in html
    assert len(doc["runs"][0]["modal"]["omega"]) == 80
