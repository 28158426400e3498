"""Regenerate the golden output of tests/golden/small.yaml (run `make golden`).

The golden files are every text file of the build (index.html, report.md, the CSV files,
results.json without its library versions, the manifest's file names without hashes); figures are
compared by name only, since their pixels depend on the installed matplotlib and FreeType.
"""

from __future__ import annotations

import json
import shutil
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent.parent))

from reportgen.build import build  # noqa: E402
from reportgen.output.outdir import MANIFEST  # noqa: E402

GOLDEN = HERE / "small"
TEXT_SUFFIXES = {".html", ".md", ".csv", ".json"}


def normalised(path: Path) -> bytes:
    """File content as compared: results.json without the versions block, the manifest's names only."""
    data = path.read_bytes()
    if path.name == "results.json":
        doc = json.loads(data)
        doc.pop("versions", None)
        data = (json.dumps(doc, indent=2, ensure_ascii=False) + "\n").encode("utf-8")
    elif path.name == MANIFEST:
        data = ("\n".join(sorted(json.loads(data)["files"])) + "\n").encode("utf-8")
    return data


def golden_files(out: Path) -> dict[str, bytes]:
    """Relative path -> compared content of every text file of a build, plus the figure names."""
    files = {}
    for path in sorted(out.rglob("*")):
        if path.is_file():
            rel = path.relative_to(out).as_posix()
            files[rel] = normalised(path) if path.suffix in TEXT_SUFFIXES else b""
    return files


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "small"
        build(HERE / "small.yaml", out)
        files = golden_files(out)
    shutil.rmtree(GOLDEN, ignore_errors=True)
    for rel, data in files.items():
        target = GOLDEN / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)
    print(f"wrote {len(files)} golden files into {GOLDEN}")


if __name__ == "__main__":
    main()
