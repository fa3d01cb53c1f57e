"""The package graph the code has is the graph the package.xml files declare, read bottom-up.

Layers (docs/CONTRACTS.md, "Package graph"): interfaces (fairsep_msgs), then the shared building
blocks (fairsep_common), then the simulator side, the controller side and the flight analysis
(fairsep_sim, fairsep_control, fairsep_analysis: none imports another), then orchestration
(fairsep_bringup), then campaigns (fairsep_montecarlo: its refly drives bringup's scenario
runner). A module may import its own package, a declared package of a lower layer, the
standard library, and third-party modules its package.xml declares (rosdep keys below). The
ROS-free cores (fairsep_common outside ``fairsep_common.ros``, ``fairsep_sim.core``,
``fairsep_control.core``, fairsep_analysis) import neither rclpy nor message packages.
"""

from __future__ import annotations

import ast
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SRC = REPO / "ros2_ws" / "src"

LAYERS = {
    "fairsep_msgs": 0,
    "fairsep_common": 1,
    "fairsep_sim": 2,
    "fairsep_control": 2,
    "fairsep_analysis": 2,
    "fairsep_bringup": 3,
    "fairsep_montecarlo": 4,
}

#: Top-level Python module -> the rosdep key (or ROS package) that provides it.
THIRD_PARTY = {
    "numpy": "python3-numpy",
    "yaml": "python3-yaml",
    "scipy": "python3-scipy",
    "cvxpy": "python3-cvxpy",
    "numba": "python3-numba",
    "clarabel": "python3-clarabel",
    "matplotlib": "python3-matplotlib",
    "rosbags": "python3-rosbags",
    "mcap": "python3-mcap",
    "mcap_ros2": "python3-mcap",
    "pytest": "python3-pytest",
    "dask": "python3-dask",
    "distributed": "python3-distributed",
    "pyarrow": "python3-pyarrow",
    "tqdm": "python3-tqdm",
    "hypothesis": "python3-hypothesis",
    "rclpy": "rclpy",
    "ament_index_python": "ament_index_python",
    "std_msgs": "std_msgs",
    "builtin_interfaces": "builtin_interfaces",
    "rosgraph_msgs": "rosgraph_msgs",
    "diagnostic_msgs": "diagnostic_msgs",
    "rcl_interfaces": "rcl_interfaces",
    "rosidl_parser": "rosidl_parser",
}
ROS_MODULES = {
    "rclpy",
    "std_msgs",
    "builtin_interfaces",
    "rosgraph_msgs",
    "diagnostic_msgs",
    "rcl_interfaces",
    "rosidl_parser",
}


@dataclass(frozen=True)
class Package:
    """A package of the workspace: its name, folder and declared dependencies."""

    name: str
    path: Path
    run_depends: frozenset[str]
    test_depends: frozenset[str]


def read_packages(src: Path) -> dict[str, Package]:
    """Every ``<src>/*/package.xml``: name -> declared run (depend/exec_depend) and test deps."""
    packages = {}
    for xml in sorted(src.glob("*/package.xml")):
        root = ET.parse(xml).getroot()

        def texts(*tags: str, root: ET.Element = root) -> frozenset[str]:
            return frozenset((e.text or "").strip() for tag in tags for e in root.iter(tag))

        name = (root.findtext("name") or "").strip()
        packages[name] = Package(
            name, xml.parent, texts("depend", "exec_depend"), texts("test_depend")
        )
    return packages


def imported_modules(path: Path) -> set[str]:
    """Absolute imports of a module, anywhere in it (lazy imports in functions too)."""
    modules: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            modules.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            modules.add(node.module)
    return modules


def _ros_free(package: str, module: str) -> bool:
    if package == "fairsep_common":
        return not module.startswith("fairsep_common.ros")
    if package == "fairsep_analysis":
        return True
    return module.startswith((f"{package}.core.", f"{package}.core"))


def graph_violations(packages: dict[str, Package]) -> list[str]:
    """Every import the declared graph does not allow, as one line each."""
    problems: list[str] = []
    for package in packages.values():
        layer = LAYERS.get(package.name)
        if layer is None:
            problems.append(f"{package.name}: not placed in a layer (add it to LAYERS)")
            continue
        for dep in sorted(package.run_depends & LAYERS.keys()):
            if LAYERS[dep] >= layer:
                problems.append(f"{package.name} declares {dep}, which is not a lower layer")
        for path in sorted(package.path.rglob("*.py")):
            relative = path.relative_to(package.path)
            is_test = relative.parts[0] == "test" or relative.name == "setup.py"
            declared = package.run_depends | (package.test_depends if is_test else frozenset())
            module = ".".join(relative.with_suffix("").parts)
            for imported in sorted(imported_modules(path)):
                top = imported.split(".")[0]
                where = f"{package.name}/{relative} imports {imported}"
                if top == package.name or top in sys.stdlib_module_names or top == "setuptools":
                    continue
                if top in LAYERS:
                    if top not in declared:
                        problems.append(f"{where}: {top} is not declared in its package.xml")
                    elif LAYERS[top] >= layer and not is_test:
                        problems.append(f"{where}: {top} is not a lower layer")
                elif top in THIRD_PARTY:
                    if THIRD_PARTY[top] not in declared:
                        problems.append(f"{where}: {THIRD_PARTY[top]} is not declared")
                else:
                    problems.append(f"{where}: unknown module (add its rosdep key to THIRD_PARTY)")
                if (
                    not is_test
                    and _ros_free(package.name, module)
                    and (top in ROS_MODULES or top == "fairsep_msgs")
                ):
                    problems.append(f"{where}: a ROS-free core module imports ROS")
    return problems


def test_the_workspace_graph_is_declared_acyclic_and_bottom_up() -> None:
    """No undeclared, sideways or upward import anywhere in ros2_ws/src."""
    packages = read_packages(SRC)
    assert set(packages) == set(LAYERS), "a package was added or removed: update LAYERS"
    assert graph_violations(packages) == []


def _package(root: Path, name: str, depends: list[str], modules: dict[str, str]) -> None:
    folder = root / name
    (folder / name).mkdir(parents=True)
    deps = "".join(f"<exec_depend>{dep}</exec_depend>" for dep in depends)
    (folder / "package.xml").write_text(
        f'<?xml version="1.0"?><package format="3"><name>{name}</name>{deps}</package>'
    )
    for module, text in modules.items():
        (folder / name / f"{module}.py").write_text(text)


@pytest.mark.parametrize(
    ("depends", "source", "expected"),
    [
        (["fairsep_common"], "from fairsep_common import plant\n", None),
        ([], "import fairsep_common.plant\n", "fairsep_common is not declared"),
        (["fairsep_common", "fairsep_control"], "import fairsep_control\n", "not a lower layer"),
        (["fairsep_common"], "def f():\n    import numpy\n", "python3-numpy is not declared"),
        (["fairsep_common"], "import leftpad\n", "unknown module"),
        (["rclpy", "fairsep_common"], "import rclpy\n", "ROS-free core module imports ROS"),
    ],
)
def test_the_checker_finds_each_kind_of_violation(
    tmp_path: Path, depends: list[str], source: str, expected: str | None
) -> None:
    """The graph check itself: a clean tree passes, each kind of violation is named."""
    _package(tmp_path, "fairsep_common", [], {"plant": '"""A plant."""\n'})
    _package(tmp_path, "fairsep_control", ["fairsep_common"], {})
    for name in set(LAYERS) - {"fairsep_common", "fairsep_control", "fairsep_sim"}:
        _package(tmp_path, name, [], {})
    _package(tmp_path, "fairsep_sim", depends, {"core": source})
    problems = graph_violations(read_packages(tmp_path))
    if expected is None:
        assert problems == []
    else:
        assert len(problems) >= 1 and all("fairsep_sim" in p for p in problems), problems
        assert any(expected in problem for problem in problems), problems
