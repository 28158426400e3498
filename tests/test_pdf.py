"""report.pdf: printed by headless Chromium, page numbers "n / N" and the title on every page, byte-identical."""

from __future__ import annotations

import hashlib
import shutil
from pathlib import Path

import pytest

from reportgen.cli import main
from reportgen.output.pdf import BROWSERS

pypdf = pytest.importorskip("pypdf")
BROWSER = next((shutil.which(b) for b in BROWSERS if shutil.which(b)), None)
SMALL = Path(__file__).resolve().parent / "golden" / "small.yaml"


@pytest.mark.skipif(BROWSER is None, reason="no Chromium or Chrome on this machine (`make browser` installs one)")
def test_the_pdf_has_numbered_pages_a_running_title_and_the_same_bytes_twice(tmp_path):
    for name in ("a", "b"):
        assert main(["build", str(SMALL), "-o", str(tmp_path / name), "--pdf", "--no-cache", "--quiet"]) == 0
    pdf = (tmp_path / "a" / "report.pdf").read_bytes()
    digests = [hashlib.sha256((tmp_path / n / "report.pdf").read_bytes()).hexdigest() for n in ("a", "b")]
    assert digests[0] == digests[1]  # compared by digest: a byte diff of a PDF takes pytest minutes
    assert b"file://" not in pdf  # no link into the folder it was printed from
    reader = pypdf.PdfReader(tmp_path / "a" / "report.pdf")
    pages = len(reader.pages)
    assert 5 <= pages <= 60
    texts = [page.extract_text() for page in reader.pages]
    for number, text in enumerate(texts[1:], start=2):  # the title page carries neither
        assert f"{number} / {pages}" in text and "Golden study" in text
    assert "Figure 2.3" in "".join(texts)


def test_a_pdf_without_a_browser_names_what_to_install(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("PATH", str(tmp_path))  # no browser to be found
    assert main(["build", str(SMALL), "-o", str(tmp_path / "o"), "--pdf", "--no-cache", "--quiet"]) == 1
    err = capsys.readouterr().err
    assert "needs Chromium or Chrome" in err and "apt-get install chromium" in err
    assert not (tmp_path / "o").exists()


@pytest.mark.skipif(BROWSER is None, reason="no Chromium or Chrome on this machine (`make browser` installs one)")
def test_a_pdf_after_a_cached_build_without_one(tmp_path):
    cache = ["--cache", str(tmp_path / "cache")]
    assert main(["build", str(SMALL), "-o", str(tmp_path / "a"), "--quiet", *cache]) == 0
    assert main(["build", str(SMALL), "-o", str(tmp_path / "b"), "--quiet", "--pdf", *cache]) == 0
    assert (tmp_path / "b" / "report.pdf").stat().st_size > 10_000
    assert (tmp_path / "a" / "index.html").read_bytes() == (tmp_path / "b" / "index.html").read_bytes()
