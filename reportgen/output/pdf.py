"""report.pdf: the HTML report printed by headless Chromium (or Chrome), byte-identical between builds.

The print stylesheet sets A4 pages, the report title as a running header and ``page / pages``
in the footer (CSS page-margin boxes), keeps figures and tables whole and starts chapters on a new
page. Chromium writes the time of printing into the file; those dates are replaced by a fixed one
(same length, so the cross-reference offsets stay valid).
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from reportgen.errors import Problem, StudyError

BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable", "chrome")
_DATE = re.compile(rb"\((D:\d{14})([^)]*)\)")
_FIXED = b"D:20000101000000"


def find_browser() -> str:
    """The first headless-capable browser on PATH; :class:`StudyError` naming what to install when none is."""
    for name in BROWSERS:
        path = shutil.which(name)
        if path:
            return path
    raise StudyError(
        [
            Problem(
                "report.pdf",
                None,
                "",
                "printing the PDF needs Chromium or Chrome on PATH: install it (Debian/Ubuntu: apt-get install "
                "chromium; reportgen's own checkout: make browser), or drop pdf from output.formats",
            )
        ]
    )


def _fixed_dates(pdf: bytes) -> bytes:
    return _DATE.sub(lambda m: b"(" + _FIXED + m.group(2) + b")", pdf)


def print_pdf(html: Path, timeout: float = 300) -> bytes:
    """Print the page ``html`` (with its figures beside it) to PDF; offline, no network of any kind."""
    browser = find_browser()
    with tempfile.TemporaryDirectory(prefix="reportgen-pdf-") as tmp:
        target = Path(tmp) / "report.pdf"
        command = [
            browser,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
            "--no-pdf-header-footer",
            "--run-all-compositor-stages-before-draw",
            "--font-render-hinting=none",
            "--virtual-time-budget=10000",  # let late font fallback and layout settle before printing
            f"--user-data-dir={Path(tmp) / 'profile'}",
            f"--print-to-pdf={target}",
            html.resolve().as_uri(),
        ]
        try:
            done = subprocess.run(command, capture_output=True, timeout=timeout, stdin=subprocess.DEVNULL)
        except subprocess.TimeoutExpired:
            raise StudyError(
                [Problem("report.pdf", None, "", f"{browser} did not print within {timeout:g} s")]
            ) from None
        if done.returncode != 0 or not target.is_file():
            detail = done.stderr.decode("utf-8", "replace").strip().splitlines()[-1:] or ["no output"]
            raise StudyError([Problem("report.pdf", None, "", f"{browser} could not print the report: {detail[0]}")])
        return _fixed_dates(target.read_bytes())
