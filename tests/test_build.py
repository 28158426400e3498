"""Whole builds: layout of OUT, determinism, all-or-nothing writes, escaping, golden output."""

import csv
import json
import sys
from pathlib import Path

import jsonschema
import pytest

from reportgen.cli import main

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "golden"))
from regenerate import GOLDEN, golden_files  # noqa: E402

SMALL = HERE / "golden" / "small.yaml"


@pytest.fixture(scope="module")
def small_build(tmp_path_factory):
    out = tmp_path_factory.mktemp("build") / "small"
    assert main(["build", str(SMALL), "-o", str(out), "--quiet"]) == 0
    return out


def test_output_layout_follows_the_contract(small_build):
    out = small_build
    for name in ("index.html", "report.md", "results.xlsx", "results.json"):
        assert (out / name).is_file()
    assert sorted(p.name for p in (out / "data").iterdir()) == [
        "free-1.csv",
        "free-2.csv",
        "modes.csv",
        "shock.csv",
        "step.csv",
        "two.csv",
    ]
    assert (out / "figures" / "fig-1-1.png").is_file()
    with open(out / "data" / "free-1.csv") as fh:
        rows = list(csv.reader(fh))
    assert rows[0] == ["t", "u", "v", "a", "p"]
    assert len(rows) == 1 + 41  # round((2 - 0)/0.05) + 1 samples
    assert rows[1][:2] == ["0.0", "1.0"]
    with open(out / "data" / "two.csv") as fh:
        assert next(csv.reader(fh)) == ["t", "u1", "u2", "v1", "v2", "a1", "a2", "p1", "p2"]
    with open(out / "data" / "shock.csv") as fh:
        assert next(csv.reader(fh)) == ["duration_ratio", "peak_ratio"]


def test_results_json(small_build):
    doc = json.loads((small_build / "results.json").read_text())
    assert doc["title"] == "Golden study"
    assert len(doc["study"]["sha256"]) == 64
    assert {"numpy", "scipy", "matplotlib"} <= set(doc["versions"])
    runs = {r["id"]: r for r in doc["runs"]}
    free2 = runs["free-2"]
    assert free2["case"] == "free" and free2["chapter"] == 1 and free2["params"] == {"system.zeta": 1}
    assert free2["csv"] == "data/free-2.csv" and free2["figures"] == ["figures/fig-1-1.png"]
    assert free2["peaks"]["u"] == 1.0 and free2["peak_times"]["u"] == 0.0
    assert free2["modal"]["omega"] == [10.0] and free2["modal"]["period"][0] == pytest.approx(0.2 * 3.141592653589793)
    assert len(runs["two"]["modal"]["shapes"]) == 2


def test_two_builds_are_byte_identical(small_build, tmp_path):
    again = tmp_path / "again"
    assert main(["build", str(SMALL), "-o", str(again), "--quiet"]) == 0
    first = {p.relative_to(small_build): p.read_bytes() for p in small_build.rglob("*") if p.is_file()}
    second = {p.relative_to(again): p.read_bytes() for p in again.rglob("*") if p.is_file()}
    assert first.keys() == second.keys()
    assert [k for k in first if first[k] != second[k]] == []


def test_parallel_build_is_identical_to_serial(small_build, tmp_path):
    par = tmp_path / "par"
    assert main(["build", str(SMALL), "-o", str(par), "--quiet", "--jobs", "2"]) == 0
    for p in small_build.rglob("*"):
        if p.is_file():
            assert (par / p.relative_to(small_build)).read_bytes() == p.read_bytes(), p


def test_golden_output(small_build):
    # regenerate after an intended change with `make golden`
    got = golden_files(small_build)
    want = {p.relative_to(GOLDEN).as_posix(): p.read_bytes() for p in GOLDEN.rglob("*") if p.is_file()}
    assert sorted(got) == sorted(want)
    for rel in want:
        assert got[rel] == want[rel], f"{rel} differs from the golden file; run `make golden` if intended"


def test_failed_build_leaves_earlier_report_untouched(small_build, tmp_path):
    out = tmp_path / "out"
    assert main(["build", str(SMALL), "-o", str(out), "--quiet"]) == 0
    before = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    broken = tmp_path / "broken.yaml"
    broken.write_text(SMALL.read_text().replace("initial: {u0: [1, 1]}", "initial: {u0: [1, 1, 1]}"))
    assert main(["build", str(broken), "-o", str(out), "--quiet"]) == 1
    assert {p: p.read_bytes() for p in out.rglob("*") if p.is_file()} == before
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []  # no temporary left behind


def test_study_text_is_escaped_in_html_and_markdown(tmp_path):
    study = tmp_path / "x.yaml"
    study.write_text(
        SMALL.read_text()
        .replace("title: Golden study", 'title: "<script>alert(1)</script> & co"')
        .replace(
            "title: Free vibration\n        system: {type: sdof",
            'title: "<img src=x onerror=alert(2)>"\n        system: {type: sdof',
            1,
        )
        .replace("abstract: Free", "abstract: <b>raw</b> Free")
    )
    out = tmp_path / "o"
    assert main(["build", str(study), "-o", str(out), "--quiet"]) == 0
    html = (out / "index.html").read_text()
    assert "<script>alert" not in html and "&lt;script&gt;alert(1)&lt;/script&gt; &amp; co" in html
    assert "<img src=x" not in html and "<b>raw</b>" not in html
    md = (out / "report.md").read_text()
    import re

    prose = re.sub(r"```yaml\n.*?```", "", md, flags=re.S)  # a fenced listing shows its text verbatim
    assert "<script>" not in prose and "<img src=x" not in prose and "&lt;script&gt;" in prose


def test_self_contained_html_embeds_figures(tmp_path):
    study = tmp_path / "x.yaml"
    study.write_text(
        SMALL.read_text().replace("time: {end: 2", "output: {self_contained: true, formats: [html]}\ntime: {end: 2")
    )
    out = tmp_path / "o"
    assert main(["build", str(study), "-o", str(out), "--quiet"]) == 0
    html = (out / "index.html").read_text()
    assert 'src="data:image/png;base64,' in html and 'src="figures/' not in html
    assert not (out / "figures").exists() and not (out / "report.md").exists()
    assert 'url("data:font/woff2;base64,' in html and not (out / "fonts").exists()  # the math font too


def test_the_math_font_and_its_licence_sit_beside_the_html(small_build):
    html = (small_build / "index.html").read_text()
    assert 'url("fonts/STIXTwoMath-Regular.woff2")' in html
    font = (small_build / "fonts" / "STIXTwoMath-Regular.woff2").read_bytes()
    assert font.startswith(b"wOF2")  # WOFF2; its OpenType MATH table is what stretches radicals and brackets
    assert "SIL Open Font License" in (small_build / "fonts" / "OFL.txt").read_text()


def test_svg_figures_are_deterministic(tmp_path):
    study = tmp_path / "x.yaml"
    study.write_text(SMALL.read_text().replace("time: {end: 2", "output: {figures: svg}\ntime: {end: 2"))
    a, b = tmp_path / "a", tmp_path / "b"
    assert main(["build", str(study), "-o", str(a), "--quiet"]) == 0
    assert main(["build", str(study), "-o", str(b), "--quiet"]) == 0
    svg = (a / "figures" / "fig-1-1.svg").read_bytes()
    assert svg == (b / "figures" / "fig-1-1.svg").read_bytes() and b"<svg" in svg


def test_validate_and_schema_commands(capsys, tmp_path):
    assert main(["validate", str(SMALL)]) == 0
    assert "valid (6 runs in 2 chapters)" in capsys.readouterr().out
    assert main(["schema"]) == 0
    schema = json.loads(capsys.readouterr().out)
    jsonschema.Draft202012Validator.check_schema(schema)
    assert "chapters" in schema["required"] and schema["additionalProperties"] is False
    import yaml

    jsonschema.validate(yaml.safe_load(SMALL.read_text()), schema)

    def json_keys(node):  # YAML allows integer keys (loads: {1: ...}); JSON has text keys
        if isinstance(node, dict):
            return {str(k): json_keys(v) for k, v in node.items()}
        return [json_keys(v) for v in node] if isinstance(node, list) else node

    seed = HERE.parent / "configs" / "seed_report.yaml"
    jsonschema.validate(json_keys(yaml.safe_load(seed.read_text())), schema)
    damping_none = yaml.safe_load(SMALL.read_text().replace("damping: {type: modal, zeta: 0.05}", "damping: none"))
    jsonschema.validate(damping_none, schema)


def test_python_dash_m_entry_point(tmp_path):
    import subprocess

    proc = subprocess.run([sys.executable, "-m", "reportgen", "validate", str(SMALL)], capture_output=True, text=True)
    assert proc.returncode == 0 and "valid" in proc.stdout


def test_validate_and_build_read_a_table_alike(tmp_path, capsys):
    # a 2-DoF chain's table needs a time column and one force column per DoF: validate must say so as build does
    (tmp_path / "f.csv").write_text("t,p\n0,0\n1,1\n2,0\n")
    study = tmp_path / "s.yaml"
    study.write_text(
        "title: T\nchapters:\n  - title: C\n    cases:\n      - id: a\n        title: A\n"
        "        system: {type: chain, masses: [1, 1], springs: [1, 1, 1]}\n"
        "        loading: {type: table, file: f.csv}\n        time: {end: 2, dt: 0.5}\n"
    )
    assert main(["validate", str(study)]) == 1
    from_validate = capsys.readouterr().err
    assert main(["build", str(study), "-o", str(tmp_path / "out"), "--quiet"]) == 1
    from_build = capsys.readouterr().err
    assert from_validate == from_build
    assert "chapters[0].cases[0].loading.file" in from_build and "column 3" in from_build
