"""The shipped example studies: they validate, and the verification study's checks all pass."""

from pathlib import Path

import pytest

from reportgen.cli import main

CONFIGS = Path(__file__).resolve().parent.parent / "configs"


@pytest.mark.parametrize("name", ["seed_report.yaml", "verification.yaml", "tabulated.yaml"])
def test_shipped_studies_validate(name, capsys):
    assert main(["validate", str(CONFIGS / name)]) == 0
    assert "valid" in capsys.readouterr().out


def test_verification_study_passes_every_check(tmp_path, capsys):
    # --strict: a failing comparison with a published value exits 1
    assert main(["build", str(CONFIGS / "verification.yaml"), "-o", str(tmp_path / "v"), "--quiet", "--strict"]) == 0
    assert "check" not in capsys.readouterr().err
    html = (tmp_path / "v" / "index.html").read_text()
    assert "FAIL" not in html and html.count("pass)") >= 8


def test_failing_check_warns_and_strict_exits_1(tmp_path, capsys):
    study = tmp_path / "s.yaml"
    study.write_text(
        """title: T
time: {end: 1, dt: 0.1}
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 1}
        initial: {u0: 1}
        checks:
          - {quantity: u, at: [0.5], expected: [0.5], tolerance: 1.0e-6, source: a wrong value}
"""
    )
    assert main(["build", str(study), "-o", str(tmp_path / "o"), "--quiet"]) == 0
    err = capsys.readouterr().err
    # u(0.5) = cos(0.5) = 0.877583 for u0 = 1, wn = 1
    assert "warning: 1 check(s) failed" in err and "a: u at 0.5 is 0.877583, expected 0.5" in err
    assert main(["build", str(study), "-o", str(tmp_path / "o"), "--quiet", "--strict"]) == 1
    assert (tmp_path / "o" / "index.html").is_file()  # the report is still written


def test_overlay_is_drawn_and_recorded(tmp_path):
    (tmp_path / "ref.csv").write_text("t,u\n0,1\n0.5,0.8\n1,0.5\n")
    study = tmp_path / "s.yaml"
    study.write_text(
        """title: T
time: {end: 1, dt: 0.1}
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 1}
        initial: {u0: 1}
        overlays: [{file: ref.csv, columns: [t, u], label: measured}]
"""
    )
    assert main(["build", str(study), "-o", str(tmp_path / "o"), "--quiet"]) == 0
    import json

    doc = json.loads((tmp_path / "o" / "results.json").read_text())
    assert doc["runs"][0]["sources"][0]["use"] == "overlay 'measured'"


def test_spectrum_and_frequency_response_csv_columns(tmp_path):
    # DESIGN A.3: period, then Sd/Sv/Sa/PSv/PSa per damping (zeta as format(z, 'g')); ratio, amplification, phase
    record = Path(__file__).resolve().parent / "data" / "NIS090.AT2"
    study = tmp_path / "s.yaml"
    study.write_text(
        f"""title: T
chapters:
  - title: C
    cases:
      - id: rs
        title: RS
        analysis: response_spectrum
        loading: {{type: ground, record: {record}}}
        periods: [0.2, 1.0]
        zeta: [0, 0.05]
      - id: fr
        title: FR
        analysis: frequency_response
        system: {{type: sdof, m: 1, k: 1, zeta: 0.1}}
        ratios: {{start: 0, stop: 2, count: 5}}
"""
    )
    out = tmp_path / "o"
    assert main(["build", str(study), "-o", str(out), "--quiet"]) == 0
    header = (out / "data" / "rs.csv").read_text().splitlines()[0].split(",")
    assert header == ["period"] + [f"{q}_{z}" for z in ("0", "0.05") for q in ("Sd", "Sv", "Sa", "PSv", "PSa")]
    lines = (out / "data" / "fr.csv").read_text().splitlines()
    assert lines[0] == "ratio,amplification_0.1,phase_0.1" and lines[1] == "0.0,1.0,0.0"


def test_full_seed_report_builds_byte_identical_twice(tmp_path):
    # the whole original report, twice, into different folders
    a, b = tmp_path / "a", tmp_path / "b"
    for out in (a, b):
        assert main(["build", str(CONFIGS / "seed_report.yaml"), "-o", str(out), "--quiet", "--jobs", "2"]) == 0
    files_a = sorted(p.relative_to(a) for p in a.rglob("*") if p.is_file())
    assert files_a == sorted(p.relative_to(b) for p in b.rglob("*") if p.is_file())
    assert len([f for f in files_a if f.parts[0] == "figures"]) == 48
    assert [f for f in files_a if (a / f).read_bytes() != (b / f).read_bytes()] == []


def test_format_reference_is_generated_from_the_model():
    from reportgen.study.reference import reference_markdown

    path = CONFIGS.parent / "docs" / "study-format.md"
    assert path.read_text(encoding="utf-8") == reference_markdown(), "run `make docs` to regenerate it"
