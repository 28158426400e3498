"""A read-only install: the wheel in a venv nobody can write, run with no writable home, builds a report."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

SPECTRUM = """\
title: Read-only install
chapters:
  - title: Spectra
    cases:
      - id: kobe
        title: Kobe, Nishi-Akashi
        analysis: response_spectrum
        loading: {type: ground, record: NIS090.AT2}
        periods: {start: 0.1, stop: 3, count: 20}
        zeta: [0.05]
"""


def _read_only(path: Path) -> None:
    for p in [path, *path.rglob("*")]:
        if not p.is_symlink():
            p.chmod(p.stat().st_mode & ~0o222)


@pytest.fixture
def installed(tmp_path):
    """The project's wheel unpacked into a fresh venv's site-packages (dependencies from this one)."""
    wheel_dir = tmp_path / "wheel"
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation", "-w", wheel_dir, ROOT],
        check=True,
        capture_output=True,
    )
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", venv], check=True)
    site = next((venv / "lib").glob("python*/site-packages"))
    with zipfile.ZipFile(next(wheel_dir.glob("*.whl"))) as wheel:
        wheel.extractall(site)
    (site / "deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    _read_only(venv)
    yield venv / "bin" / "python"
    for p in [venv, *venv.rglob("*")]:
        if not p.is_symlink():
            p.chmod(p.stat().st_mode | 0o200)


def _command(python: Path, venv: Path, home: Path) -> list[str]:
    """The build command; as root (who ignores write bits), in a mount namespace with venv and home read-only."""
    build = [str(python), "-m", "reportgen", "build", "study.yaml", "-o", "out", "--quiet"]
    if os.geteuid() != 0:
        return build
    mounts = " && ".join(f"mount --bind {p} {p} && mount -o remount,ro,bind {p} {p}" for p in (venv, home))
    return ["unshare", "-m", "sh", "-c", f'{mounts} && exec "$@"', "sh", *build]


def _can_unshare() -> bool:
    if os.geteuid() != 0:
        return True
    probe = subprocess.run(["unshare", "-m", "true"], capture_output=True) if shutil.which("unshare") else None
    return probe is not None and probe.returncode == 0


@pytest.mark.skipif(not _can_unshare(), reason="as root, a read-only install needs a mount namespace (unshare -m)")
def test_read_only_install_with_no_writable_home_builds_a_spectrum(installed, tmp_path):
    work = tmp_path / "work"
    work.mkdir()
    (work / "study.yaml").write_text(SPECTRUM)
    shutil.copy(ROOT / "tests" / "data" / "NIS090.AT2", work)
    home = tmp_path / "home"
    home.mkdir()
    _read_only(home)
    venv = Path(installed).parent.parent
    env = {"PATH": os.environ.get("PATH", "/usr/bin"), "HOME": str(home), "LANG": "C.UTF-8"}
    done = subprocess.run(
        _command(installed, venv, home), cwd=work, env=env, capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, done.stderr
    assert (work / "out" / "index.html").is_file() and (work / "out" / "data" / "kobe.csv").is_file()
    assert not list(venv.rglob("*.nbi")) and not list(home.rglob("*"))  # nothing written into either
