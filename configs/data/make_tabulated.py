"""Write the workbooks of configs/tabulated.yaml: measured-like load histories and a case table.

``loads.xlsx`` (sheet ``Loads``): a time column ``t`` at 0.005 s and load columns ``P1..Pn``, each a
seeded random mix of a decaying burst, harmonic components and noise, as a wind-tunnel or
machine-foundation campaign delivers them. ``cases.xlsx`` (sheet ``Cases``): one row per load case,
the header naming the study keys each row sets. Run from the repository root; the benchmark
``benchmarks/bench_tabulated.py`` calls :func:`write_loads` for its own sizes.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import xlsxwriter

HERE = Path(__file__).resolve().parent


def load_histories(columns: int, rows: int, dt: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Time [s] (rows,) and loads [N] (rows, columns), reproducible from ``seed``."""
    rng = np.random.default_rng(seed)
    t = dt * np.arange(rows)
    loads = np.empty((rows, columns))
    for j in range(columns):
        f1, f2 = rng.uniform(0.3, 3.0, 2)
        burst = rng.uniform(500, 2000) * np.exp(-(((t - rng.uniform(5, 60)) / rng.uniform(1, 8)) ** 2))
        harmonic = rng.uniform(50, 400) * np.sin(2 * np.pi * f1 * t) + rng.uniform(20, 200) * np.sin(2 * np.pi * f2 * t)
        loads[:, j] = np.round(burst + harmonic + rng.normal(0, 30, rows), 3)
    return t, loads


def write_loads(path: Path, columns: int = 50, rows: int = 20_001, dt: float = 0.005, seed: int = 2026) -> Path:
    """The load workbook: sheet ``Loads``, header ``t, P1..Pn``."""
    t, loads = load_histories(columns, rows, dt, seed)
    book = xlsxwriter.Workbook(str(path), {"constant_memory": True})
    book.set_properties({"created": None, "author": "reportgen"})
    sheet = book.add_worksheet("Loads")
    sheet.write_row(0, 0, ["t"] + [f"P{j + 1}" for j in range(columns)])
    for i in range(rows):
        sheet.write_row(i + 1, 0, [round(float(t[i]), 6), *loads[i].tolist()])
    book.close()
    return path


def write_cases(path: Path, columns: int, seed: int = 7) -> Path:
    """The case table: one row per load column, with a damping ratio and a stiffness per case."""
    rng = np.random.default_rng(seed)
    book = xlsxwriter.Workbook(str(path))
    book.set_properties({"created": None, "author": "reportgen"})
    sheet = book.add_worksheet("Cases")
    sheet.write_row(0, 0, ["loading.columns", "system.zeta", "system.k"])
    for j in range(columns):
        zeta = float(rng.choice([0.02, 0.05]))
        sheet.write_row(j + 1, 0, [f"t, P{j + 1}", zeta, float(round(rng.uniform(2.0e5, 8.0e5), -3))])
    book.close()
    return path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--columns", type=int, default=24)
    parser.add_argument("--rows", type=int, default=12_001)
    args = parser.parse_args()
    loads = write_loads(HERE / "loads.xlsx", args.columns, args.rows)
    print("wrote", loads, write_cases(HERE / "cases.xlsx", args.columns))


if __name__ == "__main__":
    main()
