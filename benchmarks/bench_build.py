"""Builds of configs/seed_report.yaml as CI runs them: cold, no-change, one value changed, two workers.

Each build is a fresh ``reportgen build`` process (start-up included, as in CI). Printed: wall times
and their ratios to the cold serial build, against the targets (2-core machine): a no-change rebuild
within 10 % of the cold build, a rebuild after one case's ``zeta`` changed within 30 %, and
``--jobs 2`` cold at least 1.6x faster than ``--jobs 1``.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SEED = ROOT / "configs" / "seed_report.yaml"


def _build(study: Path, out: Path, *args: str) -> float:
    start = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "reportgen", "build", str(study), "-o", str(out), "--quiet", *args], check=True
    )
    return time.perf_counter() - start


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        shutil.copytree(SEED.parent, folder / "configs")
        study = folder / "configs" / SEED.name
        cache = ["--cache", str(folder / "cache")]
        cold = min(_build(study, folder / f"cold{k}", "--no-cache") for k in range(2))
        jobs2 = min(_build(study, folder / f"jobs{k}", "--no-cache", "--jobs", "2") for k in range(2))
        _build(study, folder / "fill", *cache)
        unchanged = min(_build(study, folder / f"same{k}", *cache) for k in range(2))
        text = study.read_text()
        study.write_text(text.replace("zeta: 0.05", "zeta: 0.051", 1))
        changed = _build(study, folder / "changed", *cache)
        names = [q.relative_to(folder / "cold0") for q in (folder / "cold0").rglob("*") if q.is_file()]
        same = all(len({(folder / o / p).read_bytes() for o in ("cold0", "same0", "jobs0")}) == 1 for p in names)
    print(f"cold build, --jobs 1:        {cold:6.2f} s")
    print(f"cold build, --jobs 2:        {jobs2:6.2f} s   {cold / jobs2:5.2f}x faster   (target >= 1.6x)")
    print(f"no-change rebuild (cache):   {unchanged:6.2f} s   {unchanged / cold:6.1%} of cold (target <= 10 %)")
    print(f"one zeta changed (cache):    {changed:6.2f} s   {changed / cold:6.1%} of cold (target <= 30 %)")
    print(f"outputs byte-identical (cold, cached, --jobs 2): {same}")


if __name__ == "__main__":
    main()
