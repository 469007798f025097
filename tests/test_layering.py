"""The package layers, checked on the source (``ast``, nothing is imported).

(a) Imports point down only: ``experiments`` -> ``training`` -> ``baselines`` -> ``swarm_env``.  A
package may import its own modules and those of the layers below it, never one above: imports
inside functions count too (a lazy import is still a dependency).
(b) No import cycle between modules, inside a package or across packages, among the imports that
run when a module is imported (module level, class bodies included; imports inside functions and
under ``if TYPE_CHECKING:`` do not run then).
(c) No import cycle either when the imports inside functions count too (a lazy import that closes
a cycle is a dependency both ways: the two modules cannot be understood or moved apart); only the
imports under ``if TYPE_CHECKING:``, which never run, are left out.

``from pkg import name`` depends on the module ``pkg.name`` when there is one, else on ``pkg``
itself; the implicit import of a parent package (``pkg/__init__.py`` before ``pkg.sub``) is not
counted, since Python runs it first without a cycle.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
LAYERS = ("swarm_env", "baselines", "training", "experiments")
"""Bottom first: a package may import the packages at or below its own position."""


@dataclass(frozen=True)
class Import:
    """One import statement's dependency of ``module`` on ``target``."""

    module: str
    target: str
    path: Path
    line: int
    at_import_time: bool
    """Runs when ``module`` is imported (module level or a class body, not under TYPE_CHECKING)."""
    type_only: bool = False
    """Under ``if TYPE_CHECKING:``: never runs."""

    def where(self, root: Path) -> str:
        kind = "" if self.at_import_time else ", inside a function or TYPE_CHECKING"
        return f"{self.path.relative_to(root)}:{self.line}{kind}"


def find_modules(root: Path, packages: tuple[str, ...] = LAYERS) -> dict[str, Path]:
    """Dotted module name -> file, for every ``.py`` file of ``packages`` under ``root``."""
    modules = {}
    for package in packages:
        for path in sorted((root / package).rglob("*.py")):
            parts = list(path.relative_to(root).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            modules[".".join(parts)] = path
    return modules


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _statements(tree: ast.Module):
    """Every import node with whether it runs at import time and whether it is type-only."""

    def walk(node: ast.AST, at_import_time: bool, type_only: bool):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.Import, ast.ImportFrom)):
                yield child, at_import_time, type_only
            elif isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
                yield from walk(child, False, type_only)
            elif isinstance(child, ast.If) and _is_type_checking(child.test):
                for stmt in child.body:
                    yield from walk(ast.Module(body=[stmt], type_ignores=[]), False, True)
                for stmt in child.orelse:
                    yield from walk(ast.Module(body=[stmt], type_ignores=[]), at_import_time, type_only)
            else:
                yield from walk(child, at_import_time, type_only)

    yield from walk(tree, True, False)


def _base_of_relative(module: str, is_package: bool, level: int) -> str:
    package = module if is_package else module.rpartition(".")[0]
    for _ in range(level - 1):
        package = package.rpartition(".")[0]
    return package


def find_imports(root: Path, modules: dict[str, Path]) -> list[Import]:
    """The dependencies of every module on the modules (or packages) it imports."""
    found = []
    for module, path in modules.items():
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        for node, at_import_time, type_only in _statements(tree):
            if isinstance(node, ast.Import):
                targets = [alias.name for alias in node.names]
            else:
                base = node.module or ""
                if node.level:
                    prefix = _base_of_relative(module, path.name == "__init__.py", node.level)
                    base = ".".join(part for part in (prefix, base) if part)
                targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in modules else base for a in node.names]
            for target in dict.fromkeys(targets):
                found.append(Import(module, target, path, node.lineno, at_import_time, type_only))
    return found


def layer_of(name: str) -> str | None:
    top = name.split(".")[0]
    return top if top in LAYERS else None


def layering_violations(imports: list[Import], root: Path) -> list[str]:
    """(a): every import of a package above the importer's own."""
    problems = []
    for imp in imports:
        source, target = layer_of(imp.module), layer_of(imp.target)
        if source and target and LAYERS.index(target) > LAYERS.index(source):
            allowed = ", ".join(LAYERS[: LAYERS.index(source) + 1])
            problems.append(
                f"{imp.module} imports {imp.target} ({imp.where(root)}): {source} may import only {allowed}"
            )
    return problems


def import_cycles(imports: list[Import], modules: dict[str, Path], root: Path, *, lazy: bool = False) -> list[str]:
    """(b): one line per cycle of import-time imports, naming each import on it; with ``lazy``,
    (c): of every import that can run (inside functions too, not under TYPE_CHECKING)."""
    edges: dict[str, dict[str, Import]] = {m: {} for m in modules}
    for imp in imports:
        counted = not imp.type_only if lazy else imp.at_import_time
        if counted and imp.target in modules and imp.target != imp.module:
            edges[imp.module].setdefault(imp.target, imp)
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    components: list[list[str]] = []

    def connect(node: str) -> None:  # Tarjan's strongly connected components
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for nxt in edges[node]:
            if nxt not in index:
                connect(nxt)
                low[node] = min(low[node], low[nxt])
            elif nxt in on_stack:
                low[node] = min(low[node], index[nxt])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                components.append(sorted(component))

    for node in sorted(modules):
        if node not in index:
            connect(node)
    problems = []
    for component in components:
        members = set(component)
        path = _cycle_through(component[0], members, edges)
        steps = [f"{edges[a][b].module} imports {b} ({edges[a][b].where(root)})" for a, b in zip(path, path[1:])]
        problems.append("import cycle: " + "; ".join(steps))
    return problems


def _cycle_through(start: str, members: set[str], edges: dict[str, dict[str, Import]]) -> list[str]:
    """A shortest path start -> ... -> start inside one strongly connected component."""
    previous: dict[str, str] = {}
    frontier = [start]
    while frontier:
        following = []
        for node in frontier:
            for nxt in edges[node]:
                if nxt not in members:
                    continue
                if nxt == start:
                    path = [node]
                    while path[-1] != start:
                        path.append(previous[path[-1]])
                    return [*reversed(path), start]
                if nxt not in previous:
                    previous[nxt] = node
                    following.append(nxt)
        frontier = following
    raise AssertionError(f"{start} is on no cycle")  # pragma: no cover - Tarjan said it was


# ----------------------------------------------------------------------------------------------
# The checks on this repository
# ----------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def repo_imports():
    modules = find_modules(REPO)
    return modules, find_imports(REPO, modules)


def test_every_layer_has_modules(repo_imports):
    modules, _ = repo_imports
    assert {layer_of(m) for m in modules} == set(LAYERS)
    assert "swarm_env.episodes" in modules and "experiments.tracking.grid" in modules


def test_imports_point_down_only(repo_imports):
    modules, imports = repo_imports
    problems = layering_violations(imports, REPO)
    assert not problems, "imports that point up a layer:\n" + "\n".join(problems)


def test_no_import_cycles(repo_imports):
    modules, imports = repo_imports
    problems = import_cycles(imports, modules, REPO)
    assert not problems, "\n".join(problems)


def test_no_import_cycles_through_functions(repo_imports):
    """A function-level import does not excuse a cycle: the two modules still depend on each
    other (the last one, config <-> formations, went when the slot geometry moved to
    swarm_env/slots.py, below both)."""
    modules, imports = repo_imports
    problems = import_cycles(imports, modules, REPO, lazy=True)
    assert not problems, "import cycles (imports inside functions count):\n" + "\n".join(sorted(problems))


# ----------------------------------------------------------------------------------------------
# The checker itself, on a made-up tree
# ----------------------------------------------------------------------------------------------


def _tree(root: Path, files: dict[str, str]) -> dict[str, Path]:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    for package in LAYERS:
        (root / package).mkdir(exist_ok=True)
        (root / package / "__init__.py").touch()
    return find_modules(root)


def test_checker_names_an_upward_import_even_inside_a_function(tmp_path):
    modules = _tree(tmp_path, {
        "swarm_env/core.py": "def f():\n    from experiments.jobs import run_jobs\n",
        "training/train.py": "import experiments.evaluate\n",
        "experiments/jobs.py": "import swarm_env.core\nfrom training import train\n",
        "experiments/evaluate.py": "",
        "experiments/tracking/grid.py": "from ..jobs import run_jobs\nfrom ...training import train\n",
    })
    problems = layering_violations(find_imports(tmp_path, modules), tmp_path)
    assert problems == [
        "swarm_env.core imports experiments.jobs (swarm_env/core.py:2, inside a function or TYPE_CHECKING): "
        "swarm_env may import only swarm_env",
        "training.train imports experiments.evaluate (training/train.py:1): "
        "training may import only swarm_env, baselines, training",
    ]


def test_checker_finds_cycles_inside_and_across_packages_but_not_lazy_ones(tmp_path):
    modules = _tree(tmp_path, {
        "experiments/a.py": "from . import b\n",
        "experiments/b.py": "from .c import thing\n",
        "experiments/c.py": "from experiments.a import x\n",
        "experiments/lazy.py": "def f():\n    from . import eager\n",
        "experiments/eager.py": "from .lazy import f\n",
        "experiments/typed.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from .hinted import T\n",
        "experiments/hinted.py": "from .typed import U\n",
        "baselines/x.py": "import swarm_env.y\n",
        "swarm_env/y.py": "from baselines.x import z\n",
    })
    problems = import_cycles(find_imports(tmp_path, modules), modules, tmp_path)
    assert sorted(problems) == [
        "import cycle: baselines.x imports swarm_env.y (baselines/x.py:1); swarm_env.y imports baselines.x (swarm_env/y.py:1)",
        "import cycle: experiments.a imports experiments.b (experiments/a.py:1); "
        "experiments.b imports experiments.c (experiments/b.py:1); experiments.c imports experiments.a (experiments/c.py:1)",
    ]


def test_checker_with_lazy_imports_finds_function_level_cycles_but_not_type_only_ones(tmp_path):
    modules = _tree(tmp_path, {
        "training/lazy.py": "def f():\n    from . import eager\n",
        "training/eager.py": "from .lazy import f\n",
        "training/both_lazy.py": "class C:\n    def m(self):\n        import training.other\n",
        "training/other.py": "def g():\n    from .both_lazy import C\n",
        "training/typed.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from .hinted import T\n",
        "training/hinted.py": "from .typed import U\n",
        "training/typed_lazy.py": "import typing\ndef f():\n    if typing.TYPE_CHECKING:\n        from .hinted2 import T\n",
        "training/hinted2.py": "def g():\n    from .typed_lazy import f\n",
    })
    imports = find_imports(tmp_path, modules)
    assert import_cycles(imports, modules, tmp_path) == []  # (b): none of them runs at import time both ways
    assert sorted(import_cycles(imports, modules, tmp_path, lazy=True)) == [
        "import cycle: training.both_lazy imports training.other (training/both_lazy.py:3, inside a function or "
        "TYPE_CHECKING); training.other imports training.both_lazy (training/other.py:2, inside a function or TYPE_CHECKING)",
        "import cycle: training.eager imports training.lazy (training/eager.py:1); training.lazy imports "
        "training.eager (training/lazy.py:2, inside a function or TYPE_CHECKING)",
    ]
