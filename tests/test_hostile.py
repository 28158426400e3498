"""Hostile and malformed studies (tests/hostile/): refused with one located message, never a hang.

Each study runs through ``reportgen validate`` and ``reportgen build`` in a subprocess under a
wall-clock timeout and an address-space limit, so that a regression fails instead of hanging CI
or exhausting the machine.
"""

from __future__ import annotations

import os
import resource
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

HOSTILE = Path(__file__).resolve().parent / "hostile"
TIMEOUT = 60  # [s] per command; each takes well under 5 s
MEMORY = 3 * 2**30  # [bytes] address space of each command


def _limit_memory() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))


def run_cli(args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    """``python -m reportgen ARGS`` under the time and memory limits."""
    return subprocess.run(
        [sys.executable, "-m", "reportgen", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=TIMEOUT,
        preexec_fn=_limit_memory,
        env={**os.environ, "PYTHONPATH": str(HOSTILE.parent.parent)},
    )


def _zip_bomb(path: Path) -> None:
    """An .xlsx of a few MB whose sheet inflates to 1.5 GiB."""
    chunk = b"<row>" + b"0" * (2**20 - 11) + b"</row>"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED, compresslevel=1) as archive:
        archive.writestr("[Content_Types].xml", "<Types/>")
        with archive.open("xl/worksheets/sheet1.xml", "w", force_zip64=True) as sheet:
            for _ in range(1536):
                sheet.write(chunk)


def _record_with_nan(path: Path) -> None:
    header = ["PEER NGA", "Test, 1.1.2000, X, 090", "ACCELERATION TIME SERIES IN UNITS OF G", "NPTS= 8, DT= .0100 SEC"]
    path.write_text("\n".join([*header, "0.0 0.1 0.2 0.3", "nan 0.1 0.2 0.3"]) + "\n")


MAKERS = {
    "fifo.csv": lambda p: os.mkfifo(p),
    "bomb.xlsx": _zip_bomb,
    "huge.csv": lambda p: p.write_bytes(b"t,p\n" + b"0,0\n" * 10_000_000),
    "nan.AT2": _record_with_nan,
    "underscore.csv": lambda p: p.write_text("t,p\n0,0\n0.5,1_000\n1,0\n"),
}


def _header(text: str) -> dict[str, list[str]]:
    found: dict[str, list[str]] = {}
    for line in text.splitlines():
        if line.startswith("# ") and ":" in line:
            key, _, value = line[2:].partition(":")
            found.setdefault(key.strip(), []).append(value.strip())
    return found


def _stage(study: Path, folder: Path) -> Path:
    """Copy a hostile study into ``folder`` with the files it names."""
    text = study.read_bytes().decode("utf-8", "surrogateescape")
    text = text.replace("@MASSES@", "[" + ", ".join(["1"] * 20_000) + "]")
    target = folder / study.name
    target.write_bytes(text.encode("utf-8", "surrogateescape"))
    for name, make in MAKERS.items():
        if name in text:
            make(folder / name)
    return target


@pytest.mark.parametrize("study", sorted(HOSTILE.glob("*.yaml")), ids=lambda p: p.stem)
def test_hostile_study_is_refused_cleanly(study, tmp_path):
    header = _header(study.read_bytes().decode("utf-8", "replace"))
    staged = _stage(study, tmp_path)
    extra = " ".join(header.get("args", [])).split()
    status = int(header.get("exit", ["1"])[0])
    commands = [["build", staged.name, "-o", "out", "--quiet"]]
    if header.get("validate", ["yes"])[0] != "no":
        commands.append(["validate", staged.name])
    for command in commands:
        done = run_cli([*command, *extra], tmp_path)
        err = done.stderr
        assert done.returncode == status, (command, err)
        assert "Traceback" not in err and "internal error" not in err, err
        for fragment in header["expect"]:
            assert fragment in err, (command, err)
        if status == 1:
            assert err.startswith("error: ") and str(staged.name) in err.splitlines()[0] + err
    assert not (tmp_path / "out").exists()


def test_injected_markup_reaches_neither_page_nor_markdown(tmp_path):
    study = tmp_path / "s.yaml"
    study.write_text(
        "title: T\n"
        'abstract: "Math $\\\\href{javascript:alert(1)}{x}$, ![pic](https://example.org/a.png), '
        '[link](javascript:alert(2)), <script>alert(3)</script>, [r]: //example.org/b"\n'
        "chapters:\n  - title: C\n    cases:\n      - id: a\n        title: A\n"
        "        system: {type: sdof, m: 1, k: 1}\n        time: {end: 1, dt: 0.5}\n"
    )
    done = run_cli(["build", "s.yaml", "-o", "out", "--quiet"], tmp_path)
    assert done.returncode == 0, done.stderr
    page = (tmp_path / "out" / "index.html").read_text()
    for bad in ('href="javascript:', 'src="https:', "<script>alert", 'href="//', "<mrow href"):
        assert bad not in page
    assert "[link](javascript:alert(2))" in page  # shown as the text it is
    markdown = (tmp_path / "out" / "report.md").read_text()
    assert "<script>" not in markdown and "\\href" not in markdown
    assert "](https://example.org" not in markdown and "](javascript:" not in markdown


def test_output_onto_a_file_is_refused(tmp_path):
    shutil.copy(HOSTILE.parent / "golden" / "small.yaml", tmp_path / "s.yaml")
    (tmp_path / "taken").write_text("mine")
    done = run_cli(["build", "s.yaml", "-o", "taken"], tmp_path)
    assert done.returncode == 1 and "taken: -o: exists and is not a folder" in done.stderr
    assert (tmp_path / "taken").read_text() == "mine"
