"""The report in a real browser: headless Chromium loads index.html offline with figures and equations.

Chromium comes from Debian's packages (`make browser` installs it); without it the test is skipped
with that reason. Screenshots are kept in test-artifacts/ for a person to look at: the first page,
and an equation, a table and a figure each on a page of its own. The geometry of the equations is
asserted: the shipped math font loaded, matrix brackets as tall as their matrix, radicals over
their radicand.
"""

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from reportgen.cli import main

HERE = Path(__file__).resolve().parent
ARTIFACTS = HERE.parent / "test-artifacts"
BROWSER = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--allow-file-access-from-files",
    "--hide-scrollbars",
]

CHECK_PAGE = """<!DOCTYPE html><html><body><iframe id="f" src="index.html" width="1200" height="900"></iframe>
<script>
const f = document.getElementById('f');
f.onload = () => {
  const d = f.contentDocument;
  const imgs = Array.from(d.images);
  const maths = Array.from(d.getElementsByTagName('math'));
  document.body.setAttribute('data-result', JSON.stringify({
    images: imgs.length,
    broken: imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute('src')),
    math: maths.length,
    math_drawn: maths.filter(m => m.getBoundingClientRect().width > 0).length,
    scripts: d.scripts.length,
    title: d.title,
    math_font: Array.from(d.fonts).filter(x => x.family.includes('STIX Two Math')).map(x => x.status),
    // a matrix bracket stretched to its table, and a radical taller than its radicand
    brackets: Array.from(d.querySelectorAll('mo + mtable')).map(t => {
      const mo = t.previousElementSibling;
      return [mo.textContent, mo.getBoundingClientRect().height / t.getBoundingClientRect().height];
    }),
    radicals: Array.from(d.querySelectorAll('msqrt')).map(r => {
      const inner = r.firstElementChild.getBoundingClientRect().height;
      return r.getBoundingClientRect().height / inner;
    }),
  }));
};
</script></body></html>"""


@pytest.mark.skipif(BROWSER is None, reason="no chromium on this machine (`make browser` installs it from Debian)")
def test_report_loads_offline_in_chromium(tmp_path):
    out = tmp_path / "out"
    assert main(["build", str(HERE / "golden" / "small.yaml"), "-o", str(out), "--quiet"]) == 0
    html = (out / "index.html").read_text()
    # offline: nothing is fetched from a network, and no script is needed
    assert not re.search(r'(src|href)="(https?:)?//', html)
    (out / "check.html").write_text(CHECK_PAGE)
    profile = tmp_path / "profile"
    dom = subprocess.run(
        [
            BROWSER,
            *FLAGS,
            f"--user-data-dir={profile}",
            "--virtual-time-budget=10000",
            "--dump-dom",
            (out / "check.html").as_uri(),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    match = re.search(r"data-result=\"([^\"]*)\"", dom.stdout)
    assert match, dom.stderr[-2000:]
    result = json.loads(match.group(1).replace("&quot;", '"'))
    assert result["title"] == "Golden study"
    assert result["images"] == 6 and result["broken"] == []
    assert result["math"] >= 3 and result["math_drawn"] == result["math"]
    assert result["scripts"] == 0
    # the shipped math font is used: brackets reach across their matrix, radicals over their radicand
    assert result["math_font"] and set(result["math_font"]) == {"loaded"}
    brackets = [ratio for text, ratio in result["brackets"] if text == "["]
    assert brackets and min(brackets) > 0.9, result["brackets"]
    assert result["radicals"] and min(result["radicals"]) > 1.05, result["radicals"]
    _screenshots(out, profile)


PLACES = {"equation": "theory-sdof-free", "table": "tab-1-1", "figure": "fig-1-1"}
"""Three fixed places of the golden report, shot for a person to look at."""


def _screenshots(out: Path, profile: Path) -> None:
    """Each place on a page of its own: the report's styles and the markup from the element with that id on."""
    ARTIFACTS.mkdir(exist_ok=True)
    html = (out / "index.html").read_text()
    style = re.search(r"<style>.*?</style>", html, re.S).group(0)
    for name, anchor in PLACES.items():
        start = html.rindex("<", 0, html.index(f'id="{anchor}"'))
        page = out / f"place-{name}.html"
        page.write_text(
            f'<!DOCTYPE html><html><head><meta charset="utf-8">{style}</head><body>{html[start : start + 6000]}'
        )
        shot = ARTIFACTS / f"browser-{name}.png"
        subprocess.run(
            [BROWSER, *FLAGS, f"--user-data-dir={profile}", "--window-size=900,600", f"--screenshot={shot}",
             page.as_uri()],
            capture_output=True,
            timeout=120,
        )  # fmt: skip
        assert shot.is_file() and shot.stat().st_size > 10_000, name
    shot = ARTIFACTS / "report-small.png"
    subprocess.run(
        [
            BROWSER,
            *FLAGS,
            f"--user-data-dir={profile}",
            "--window-size=1100,2400",
            f"--screenshot={shot}",
            (out / "index.html").as_uri(),
        ],
        capture_output=True,
        timeout=120,
    )
    assert shot.is_file() and shot.stat().st_size > 10_000
