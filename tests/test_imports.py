"""The package's import graph, read from the source (ast): no import cycle, and the layer order of :data:`LAYERS`.

Every import counts: at the top of a module, inside functions (lazy imports) and under
``TYPE_CHECKING``. The implicit import of a module's parent packages is not an edge.
"""

from __future__ import annotations

import ast
import importlib
from pathlib import Path

import pytest

import sb3_maddpg

PACKAGE = Path(sb3_maddpg.__file__).parent
NAME = "sb3_maddpg"
# Top to bottom: a module imports only from its own layer and the layers above it. A module belongs to
# the layer of its first name below the package ("envs" holds sb3_maddpg.envs.*); "" is the package itself.
LAYERS: tuple[tuple[str, ...], ...] = (
    ("common",),
    ("envs",),
    ("maddpg", "baselines", "controllers"),
    ("runs", "algos", "config"),  # the run-folder record, the algorithm registry, the hyperparameter files
    ("evaluation", "plotting"),
    ("checkpoint", "validation", "run_folder", "divergence", "learning_curve", "model_builder", "training_env", "training"),
    ("compare", "tune"),
    ("cli", "zoo", ""),
)


def _modules() -> dict[str, Path]:
    """Every module of the package by its dotted name (a package by its own name)."""
    found = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = (NAME, *path.relative_to(PACKAGE).with_suffix("").parts)
        found[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return found


MODULES = _modules()


def _imported(module: str, node: ast.Import | ast.ImportFrom) -> set[str]:
    """The package's modules an import statement of ``module`` names."""
    if isinstance(node, ast.Import):
        return {alias.name for alias in node.names if alias.name in MODULES}
    if node.level:  # relative: from the module's package, one level up per extra dot
        package = (module if MODULES[module].name == "__init__.py" else module.rpartition(".")[0]).split(".")
        base = ".".join([*package[: len(package) - node.level + 1], *([node.module] if node.module else [])])
    else:
        base = node.module or ""
    # `from P import x` names the module P.x when there is one, else P itself (x is one of P's names).
    return {f"{base}.{alias.name}" if f"{base}.{alias.name}" in MODULES else base for alias in node.names} & set(MODULES)


def _graph() -> dict[str, set[str]]:
    graph = {}
    for module, path in MODULES.items():
        nodes = ast.walk(ast.parse(path.read_text(), str(path)))
        imports = (node for node in nodes if isinstance(node, (ast.Import, ast.ImportFrom)))
        graph[module] = {target for node in imports for target in _imported(module, node)} - {module}
    return graph


GRAPH = _graph()


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan's algorithm)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    found = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        for target in sorted(graph[node]):
            if target not in index:
                visit(target)
                low[node] = min(low[node], low[target])
            elif target in stack:
                low[node] = min(low[node], index[target])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return found


def _layer(module: str) -> int:
    first = module.removeprefix(NAME).removeprefix(".").split(".")[0]
    return next(i for i, names in enumerate(LAYERS) if first in names)


def test_every_module_has_a_layer() -> None:
    names = {name for layer in LAYERS for name in layer}
    missing = sorted(m for m in MODULES if m.removeprefix(NAME).removeprefix(".").split(".")[0] not in names)
    assert not missing, f"add these modules to a layer of LAYERS: {missing}"


def test_the_graph_sees_lazy_and_type_checking_imports() -> None:
    """The reader finds what a cycle would hide in: imports inside functions and under TYPE_CHECKING."""
    assert "sb3_maddpg.maddpg" in GRAPH["sb3_maddpg.algos"]  # inside a function
    assert "sb3_maddpg.envs.network" in GRAPH["sb3_maddpg.algos"]  # under TYPE_CHECKING
    assert "sb3_maddpg.envs.network" in GRAPH["sb3_maddpg.runs"]  # at the top


def test_no_import_cycle() -> None:
    cycles = _cycles(GRAPH)
    assert not cycles, "import cycles: " + "; ".join(" <-> ".join(c) for c in cycles)


def test_modules_import_only_their_own_layer_and_the_layers_above() -> None:
    wrong = [
        f"{module} (layer {_layer(module)}) imports {target} (layer {_layer(target)})"
        for module, targets in sorted(GRAPH.items())
        for target in sorted(targets)
        if _layer(target) > _layer(module)
    ]
    assert not wrong, "imports against the layer order of LAYERS:\n" + "\n".join(wrong)


@pytest.mark.parametrize("module", sorted(MODULES))
def test_every_module_imports(module: str) -> None:
    importlib.import_module(module)
