"""Tabulated-load studies from an Excel workbook at the size engineers bring them.

The workbook (made here, seeded): sheet ``Loads``, a time column and 50 load columns of 20,001 rows at
0.005 s (about 7 MB), as ``configs/data/make_tabulated.py`` writes it. One SDoF case runs a case
table of 1, 50 or 500 rows (500 runs cycle over the 50 columns with ten damping ratios). Each build
runs in a fresh process; printed: wall time, peak memory (max RSS), and per phase the time spent.

Targets (2-core machine): 50 runs within 4x the 1-run build; 500 runs within 1.3x the memory of 50
runs; 50 runs no slower with --jobs 2 than with --jobs 1.
"""

from __future__ import annotations

import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "configs" / "data"))
from make_tabulated import write_loads  # noqa: E402

STUDY = """\
title: Tabulated loads benchmark
chapters:
  - title: Loads
    cases:
      - id: tab
        title: Load cases from a table
        system: {type: sdof, m: 1000, k: 400000, zeta: 0.05}
        loading: {type: table, file: loads.xlsx, sheet: Loads}
        method: exact
        time: {end: 100, dt: 0.005}
        sweep: {rows: {file: cases.csv}}
"""
PHASES = """
import cProfile, pstats, sys
from reportgen.build import build
profile = cProfile.Profile()
profile.runcall(build, sys.argv[1], sys.argv[2], jobs=int(sys.argv[3]))
stats = pstats.Stats(profile).stats
def total(name):
    return max((v[3] for (f, _, fn), v in stats.items() if fn == name), default=0.0)
names = ("prepare_all", "solve_for_report", "_draw_all", "_report_files", "_finish_data")
print("phases:", {p: round(total(p), 2) for p in names})
"""


def _cases(folder: Path, runs: int) -> None:
    lines = ["loading.columns,system.zeta"]
    lines += [f'"t, P{1 + k % 50}",{0.02 + 0.01 * (k // 50):.2f}' for k in range(runs)]
    (folder / "cases.csv").write_text("\n".join(lines) + "\n")


def _build(folder: Path, runs: int, jobs: int) -> tuple[float, float]:
    _cases(folder, runs)
    out = folder / f"out-{runs}-{jobs}"
    start = time.perf_counter()
    cmd = [sys.executable, "-m", "reportgen", "build", str(folder / "study.yaml"), "-o", str(out), "--quiet"]
    subprocess.run([*cmd, "--jobs", str(jobs)], check=True)
    seconds = time.perf_counter() - start
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    return seconds, peak


def _memory(folder: Path, runs: int) -> float:
    """Peak RSS [MB] of one build in its own process (ru_maxrss of children is a running maximum)."""
    _cases(folder, runs)
    code = f"import resource, sys; from reportgen.build import build; build({str(folder / 'study.yaml')!r}, "
    code += f"{str(folder / f'mem-{runs}')!r}); print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)"
    done = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True)
    return int(done.stdout.split()[-1]) / 1024


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        start = time.perf_counter()
        write_loads(folder / "loads.xlsx", columns=50, rows=20_001)
        print(f"workbook: 50 columns x 20,001 rows, {(folder / 'loads.xlsx').stat().st_size / 1e6:.1f} MB, "
              f"made in {time.perf_counter() - start:.1f} s")  # fmt: skip
        (folder / "study.yaml").write_text(STUDY)
        rows = []
        for runs, jobs in ((1, 1), (50, 1), (50, 2), (500, 1)):
            seconds, _ = _build(folder, runs, jobs)
            rows.append((runs, jobs, seconds, _memory(folder, runs) if jobs == 1 else float("nan")))
            print(f"  {runs:4d} runs, --jobs {jobs}: {seconds:6.1f} s   peak memory {rows[-1][3]:7.0f} MB")
        _cases(folder, 50)
        phases = subprocess.run(
            [sys.executable, "-c", PHASES, str(folder / "study.yaml"), str(folder / "prof"), "1"],
            check=True, capture_output=True, text=True,
        )  # fmt: skip
        print("  50 runs, cumulative seconds by phase (under cProfile):", phases.stdout.split("phases:")[-1].strip())
        t1, t50, t50j2 = (r[2] for r in rows[:3])
        m50, m500 = rows[1][3], rows[3][3]
        print(f"50 runs / 1 run:          {t50 / t1:5.2f}x   (target <= 4)")
        print(f"500-run / 50-run memory:  {m500 / m50:5.2f}x   (target <= 1.3)")
        print(f"--jobs 2 / --jobs 1 (50): {t50j2 / t50:5.2f}x   (target <= 1.0)")


if __name__ == "__main__":
    main()
