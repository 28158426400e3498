"""Labelled display equations: ``$$ ... $$ (name)`` is numbered, and ``@eq:name`` cites it as "Equation (n.m)"."""

from __future__ import annotations

from pathlib import Path

from reportgen.cli import main

STUDY = """title: T
chapters:
  - title: C
    intro: |
      The equation of motion, cited before it is written: @eq:motion.

      $$ m\\ddot u + c\\dot u + k u = p(t) $$ (motion)

      Its natural frequency follows from @eq:omega.

      $$ \\omega_n = \\sqrt{k/m} $$ (omega)
    cases:
      - id: a
        title: A
        description: As in @eq:motion, with no load.
        system: {type: sdof, m: 1, k: 100}
        initial: {u0: 1}
        time: {end: 1, dt: 0.01}
"""


def _study(tmp_path: Path, text: str) -> Path:
    study = tmp_path / "s.yaml"
    study.write_text(text)
    return study


def test_a_labelled_equation_is_cited_by_its_number_in_html_and_markdown(tmp_path):
    out = tmp_path / "out"
    assert main(["build", str(_study(tmp_path, STUDY)), "-o", str(out), "--quiet"]) == 0
    html = (out / "index.html").read_text()
    assert html.count('<a href="#eq-motion">Equation (1.1)</a>') == 2
    assert '<a href="#eq-omega">Equation (1.2)</a>' in html
    assert 'id="eq-motion"' in html and 'id="eq-omega"' in html
    md = (out / "report.md").read_text()
    assert "Equation (1.1)" in md and "(motion)" not in md and "\u2063" not in md + html


def test_a_citation_of_no_equation_is_an_error_at_its_key(tmp_path, capsys):
    study = _study(tmp_path, STUDY.replace("As in @eq:motion", "As in @eq:nothing"))
    assert main(["validate", str(study)]) == 1
    err = capsys.readouterr().err
    assert "chapters[0].cases[0].description" in err and "@eq:nothing names no labelled equation" in err


def test_a_label_used_twice_is_an_error(tmp_path, capsys):
    study = _study(tmp_path, STUDY.replace("(omega)", "(motion)"))
    assert main(["validate", str(study)]) == 1
    assert "equation label (motion) is used twice" in capsys.readouterr().err
