"""Modules keep their private names to themselves and import one another without cycles.

Scanned: every module of the packages in ``ros2_ws/src`` (their ``test`` folders aside), with
every import, also those inside functions (a lazy import closes a cycle as well as a top-level
one). A name that starts with one underscore is its module's own: another module neither
imports it (``from fairsep_x.m import _name``) nor reaches it through the module
(``m._name``). Dunder names (``__version__``) are public.
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SRC = REPO / "ros2_ws" / "src"

#: Allowed cross-module private imports (importing module, "module:name"): none. An entry that
#: no longer occurs fails the test, so the list can only shrink.
KNOWN_PRIVATE_IMPORTS: frozenset[tuple[str, str]] = frozenset()
#: Import cycles allowed the same way: each as the sorted tuple of its modules.
KNOWN_CYCLES: frozenset[tuple[str, ...]] = frozenset()


@dataclass(frozen=True)
class Module:
    """One module of the workspace: its dotted name, file, and whether it is a package."""

    name: str
    path: Path
    is_package: bool


def workspace_modules() -> dict[str, Module]:
    """Every module of every package under ros2_ws/src, by dotted name (test folders aside)."""
    modules: dict[str, Module] = {}
    for package_xml in sorted(SRC.glob("*/package.xml")):
        root = package_xml.parent
        for path in sorted(root.rglob("*.py")):
            relative = path.relative_to(root)
            parts = relative.with_suffix("").parts
            if parts[0] in {"test", "build", "install"} or parts[0] == "setup":
                continue
            if not (root / parts[0] / "__init__.py").is_file():
                continue  # not inside an importable package
            is_package = parts[-1] == "__init__"
            name = ".".join(parts[:-1] if is_package else parts)
            modules[name] = Module(name, path, is_package)
    return modules


def _absolute(module: Module, node: ast.ImportFrom) -> str:
    """The dotted module an ImportFrom names (relative imports resolved against ``module``)."""
    if not node.level:
        return node.module or ""
    package = module.name.split(".") if module.is_package else module.name.split(".")[:-1]
    base = package[: len(package) - (node.level - 1)]
    return ".".join([*base, node.module] if node.module else base)


@dataclass(frozen=True)
class Imports:
    """What one module imports from the workspace: module edges and private names reached."""

    edges: frozenset[str]
    private: frozenset[str]  # "module:name"


def scan(module: Module, modules: dict[str, Module]) -> Imports:
    """The workspace modules ``module`` imports (anywhere in it) and the private names it uses."""
    tree = ast.parse(module.path.read_text(encoding="utf-8"), filename=str(module.path))
    edges: set[str] = set()
    private: set[str] = set()
    aliases: dict[str, str] = {}  # local name -> workspace module it is bound to
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name in modules:
                    edges.add(alias.name)
                    if alias.asname:
                        aliases[alias.asname] = alias.name
                private.update(
                    f"{'.'.join(alias.name.split('.')[:i])}:{part}"
                    for i, part in enumerate(alias.name.split("."))
                    if i and _is_private(part) and alias.name.split(".")[0] in _roots(modules)
                )
        elif isinstance(node, ast.ImportFrom):
            source = _absolute(module, node)
            if source.split(".")[0] not in _roots(modules):
                continue
            for alias in node.names:
                submodule = f"{source}.{alias.name}"
                if submodule in modules:
                    edges.add(submodule)
                    aliases[alias.asname or alias.name] = submodule
                else:
                    if source in modules:
                        edges.add(source)
                    if _is_private(alias.name):
                        private.add(f"{source}:{alias.name}")
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Attribute)
            and isinstance(node.value, ast.Name)
            and node.value.id in aliases
            and _is_private(node.attr)
        ):
            private.add(f"{aliases[node.value.id]}:{node.attr}")
    edges.discard(module.name)
    return Imports(frozenset(edges), frozenset(private))


def _is_private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def _roots(modules: dict[str, Module]) -> set[str]:
    return {name.split(".")[0] for name in modules}


def cycles(graph: dict[str, frozenset[str]]) -> list[tuple[str, ...]]:
    """The import cycles: strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[tuple[str, ...]] = []

    def visit(start: str) -> None:
        # Iterative Tarjan: (node, iterator over its successors).
        work: list[tuple[str, Iterator[str]]] = [(start, iter(sorted(graph.get(start, ()))))]
        index[start] = low[start] = len(index)
        stack.append(start)
        on_stack.add(start)
        while work:
            node, successors = work[-1]
            for successor in successors:
                if successor not in index:
                    index[successor] = low[successor] = len(index)
                    stack.append(successor)
                    on_stack.add(successor)
                    work.append((successor, iter(sorted(graph.get(successor, ())))))
                    break
                if successor in on_stack:
                    low[node] = min(low[node], index[successor])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    component = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        component.append(member)
                        if member == node:
                            break
                    if len(component) > 1:
                        found.append(tuple(sorted(component)))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return sorted(found)


@pytest.fixture(scope="module")
def scanned() -> dict[str, Imports]:
    modules = workspace_modules()
    assert len(modules) > 50, sorted(modules)  # the scan sees the workspace
    return {name: scan(module, modules) for name, module in modules.items()}


def test_no_module_imports_another_modules_private_names(scanned: dict[str, Imports]) -> None:
    hits = {(name, target) for name, imports in scanned.items() for target in imports.private}
    assert sorted(hits - KNOWN_PRIVATE_IMPORTS) == []
    assert sorted(KNOWN_PRIVATE_IMPORTS - hits) == [], "fixed: remove from KNOWN_PRIVATE_IMPORTS"


def test_no_import_cycle(scanned: dict[str, Imports]) -> None:
    found = set(cycles({name: imports.edges for name, imports in scanned.items()}))
    assert sorted(found - KNOWN_CYCLES) == []
    assert sorted(KNOWN_CYCLES - found) == [], "fixed: remove from KNOWN_CYCLES"


def test_the_scan_sees_private_imports_and_cycles(tmp_path: Path) -> None:
    """The checks can fail: a private import and a lazy two-module cycle are both found."""
    package = tmp_path / "fairsep_demo"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "a.py").write_text("from fairsep_demo.b import _hidden\n")
    (package / "b.py").write_text(
        "def f():\n    from fairsep_demo import a\n    return a._other\n\n_hidden = 1\n"
    )
    modules = {
        name: Module(name, path, name == "fairsep_demo")
        for name, path in (
            ("fairsep_demo", package / "__init__.py"),
            ("fairsep_demo.a", package / "a.py"),
            ("fairsep_demo.b", package / "b.py"),
        )
    }
    imports = {name: scan(module, modules) for name, module in modules.items()}
    assert imports["fairsep_demo.a"].private == {"fairsep_demo.b:_hidden"}
    assert imports["fairsep_demo.b"].private == {"fairsep_demo.a:_other"}
    graph = {name: found.edges for name, found in imports.items()}
    assert cycles(graph) == [("fairsep_demo.a", "fairsep_demo.b")]
