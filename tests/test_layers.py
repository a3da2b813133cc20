"""The layering of DESIGN.md: a module imports only from layers to its right; siblings stay apart.

cli -> sweep | view -> run -> io | render -> solvers -> sim -> geometry -> core
"""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).parents[1] / "src" / "clothsim"
RANK = {"core": 0, "geometry": 1, "sim": 2, "solvers": 3, "io": 4, "render": 4, "run": 5, "view": 6, "sweep": 6, "cli": 7}


def layer(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[0] == "clothsim" and parts[1] in RANK else None


def imports(path: Path):
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module:
            yield node.module
        elif isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)


MODULES = sorted(
    p for p in PACKAGE.rglob("*.py") if layer("clothsim." + ".".join(p.relative_to(PACKAGE).with_suffix("").parts))
)


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_imports_go_rightwards_only(path):
    own = layer("clothsim." + ".".join(path.relative_to(PACKAGE).with_suffix("").parts))
    for module in imports(path):
        other = layer(module)
        if other is None or other == own:
            continue
        assert RANK[other] < RANK[own], f"{path.relative_to(PACKAGE)} ({own}) imports {module} ({other})"
