"""Theory sections: after a chapter's cases under its own heading, chosen by `theory`, none left empty."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

from reportgen.cli import main

SMALL = Path(__file__).resolve().parent / "golden" / "small.yaml"


def _numbered(tmp_path: Path, text: str, *extra: str) -> list[str]:
    study = tmp_path / "s.yaml"
    study.write_text(text)
    out = tmp_path / "out"
    shutil.rmtree(out, ignore_errors=True)
    assert main(["build", str(study), "-o", str(out), "--quiet", "--no-cache", *extra]) == 0
    return re.findall(r'<h[34]><span class="num">([0-9.]+)</span> ([^<]+)</h[34]>', (out / "index.html").read_text())


def test_cases_come_first_then_the_chapters_theory(tmp_path):
    headings = _numbered(tmp_path, SMALL.read_text())
    assert headings[:5] == [
        ("1.1", "Free vibration"),
        ("1.2", "Step"),
        ("1.3", "Theory"),
        ("1.3.1", "Free vibration of a single degree of freedom"),
        ("1.3.2", "Response to a step force"),
    ]
    assert [title for _, title in headings].count("Natural modes") == 1


def test_theory_off_and_a_chosen_list(tmp_path):
    text = SMALL.read_text().replace("title: Golden study\n", "title: Golden study\ntheory: off\n")
    assert all(title != "Theory" for _, title in _numbered(tmp_path, text))
    chosen = text.replace(
        "  - title: Two degrees of freedom\n", "  - title: Two degrees of freedom\n    theory: [modal_analysis]\n"
    )
    headings = _numbered(tmp_path, chosen)
    assert ("2.4", "Theory") in headings and ("2.4.1", "Natural modes") in headings
    assert not any(number.startswith("1.3") for number, _ in headings)


def test_a_theory_text_emptied_by_the_templates_leaves_no_heading(tmp_path):
    templates = tmp_path / "templates" / "theory"
    templates.mkdir(parents=True)
    (templates / "sdof_step.md").write_text("\n")
    headings = _numbered(tmp_path, SMALL.read_text(), "--templates", str(tmp_path / "templates"))
    assert ("1.3.1", "Free vibration of a single degree of freedom") in headings
    assert all(title != "Response to a step force" for _, title in headings)
