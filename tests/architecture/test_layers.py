"""The package's layers import only downward: walked from the source, every import of every module."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "src" / "cvgrader"

# Bottom to top. A module may import its own layer and the ones below it, never one above.
LAYERS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("values", ("__init__", "registry", "paths", "yamlio", "values", "transforms", "exact", "cachedir", "course",
                "parsing", "roster")),
    ("model", ("model", "parameters", "results", "classresults", "formatting", "prompts", "echo")),
    ("kinds and engine", ("kinds", "engine", "variants")),
    ("answer types", ("answers",)),
    ("specs and grading", ("spec", "bankcache", "grading", "copies", "soundness", "answers_file", "identity",
                           "answers_schema", "skeleton")),
    ("outputs", ("writers", "report", "sheets", "classwriters", "preview")),
    ("api", ("api", "extensions", "checks", "gradescope", "batch")),
    ("cli", ("cli", "__main__")),
)
LAYER_OF = {top: index for index, (_, tops) in enumerate(LAYERS) for top in tops}


def _modules() -> list[tuple[str, Path]]:
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE).with_suffix("").parts
        found.append((".".join(parts), path))
    return found


def _imports(module: str, path: Path) -> list[tuple[str, int]]:
    """Every cvgrader module `module` imports (relative imports resolved), with its line."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = module.split(".")[:-1] if path.name != "__init__.py" else module.split(".")
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - (node.level - 1)] if node.level > 1 else package
                target = ".".join([*base, node.module] if node.module else base)
                names = [f"{target}.{alias.name}" if target else alias.name for alias in node.names]
                found += [(target or names[0], node.lineno)] if node.module else [(name, node.lineno) for name in names]
            elif node.module and node.module.startswith("cvgrader"):
                found.append((node.module.removeprefix("cvgrader").lstrip("."), node.lineno))
        elif isinstance(node, ast.Import):
            found += [(alias.name.removeprefix("cvgrader").lstrip("."), node.lineno)
                      for alias in node.names if alias.name.startswith("cvgrader")]
    return found


def _top(module: str) -> str:
    return module.split(".")[0] if module else "__init__"


@pytest.mark.parametrize("module, path", _modules(), ids=[name for name, _ in _modules()])
def test_module_imports_only_its_own_layer_and_below(module: str, path: Path) -> None:
    assert _top(module) in LAYER_OF, f"{module} belongs to no layer: add it to LAYERS (and the README's table)"
    mine = LAYER_OF[_top(module)]
    upward = [(target, line) for target, line in _imports(module, path)
              if LAYER_OF.get(_top(target), -1) > mine]
    assert not upward, "\n".join(
        f"{path.relative_to(PACKAGE.parent)}:{line}: {module} ({LAYERS[mine][0]}) imports {target} "
        f"({LAYERS[LAYER_OF[_top(target)]][0]})" for target, line in upward)


def test_the_walk_sees_imports_inside_functions(tmp_path: Path) -> None:
    # The test above is only as good as the import walk: a cycle dodged by an import inside a
    # function must still be seen.
    source = tmp_path / "probe.py"
    source.write_text("def f():\n    from ..api import submit\n    import cvgrader.cli\n")
    assert [target for target, _ in _imports("kinds.probe", source)] == ["api", "cli"]


def test_no_import_inside_a_function_without_a_reason() -> None:
    # Imports inside functions are kept only for start-up time, and each says so.
    silent = []
    for module, path in _modules():
        lines = path.read_text(encoding="utf-8").splitlines()
        for node in ast.walk(ast.parse("\n".join(lines))):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                for inner in ast.walk(node):
                    if isinstance(inner, (ast.Import, ast.ImportFrom)) and inner is not node:
                        around = " ".join(lines[max(0, inner.lineno - 3): inner.lineno])
                        if "lazy" not in around.lower():
                            silent.append(f"{module}:{inner.lineno}")
    assert not silent, f"imports inside functions without a 'lazy … start-up' reason: {silent}"
