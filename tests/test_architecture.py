"""The package's layers import one way: no cycle, and the numerical core and the readers stand alone."""

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "reportgen"
# each layer may import only the layers listed before it
LAYERS = [
    "errors",
    "limits",
    "dynamics",
    "inputs",
    "study",
    "present",
    "model",
    "analyses",
    "runner",
    "report",
    "output",
    "cache",
    "incremental",
    "engine",
    "build",
    "watch",
    "cli",
    "__main__",
]


def _imports() -> dict[str, set[str]]:
    found: dict[str, set[str]] = {}
    for path in PACKAGE.rglob("*.py"):
        rel = path.relative_to(PACKAGE)
        layer = rel.parts[0].removesuffix(".py")
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("reportgen."):
                target = node.module.split(".")[1]
                if target != layer:
                    found.setdefault(layer, set()).add(target)
    return found


def test_every_import_points_to_an_earlier_layer():
    upward = [
        f"{layer} imports {target}"
        for layer, targets in _imports().items()
        for target in targets
        if LAYERS.index(target) >= LAYERS.index(layer)
    ]
    assert upward == []


def test_the_numerical_core_imports_no_files_plots_or_study():
    for path in (PACKAGE / "dynamics").rglob("*.py"):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        names = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        names |= {n.module or "" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
        assert not {m for m in names if m.split(".")[0] in ("matplotlib", "yaml", "openpyxl", "jinja2")}, path
        assert not {m for m in names if m.startswith("reportgen.") and not m.startswith("reportgen.dynamics")}, path
