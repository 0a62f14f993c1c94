"""The house's layering: data flow describe → compile → run → look, imports walk one way.

Every ``import``/``from`` of truckdyn in every module (at any depth, in functions too) is
read with ``ast``; a module may import its own package or a package of a lower layer. The
command front-ends (modules named ``cli``, the top-level ``truckdyn.cli`` and the curated API
in ``truckdyn/__init__.py``) sit above everything. The imports that run (at any depth)
form no cycle.
The layout and a sentence per package: ``docs/architecture.md``.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "truckdyn"

LAYERS = {
    "constants": 0,  # physical constants
    "tables": 0,  # piecewise-constant properties along a chassis
    "io": 0,  # atomic files, the Result container
    "describe": 1,  # file schemas and their validation
    "multibody": 2,  # the kinematic tree, ABA/RNEA, equilibrium
    "tyres": 2,  # .tir files, Magic Formula and simple models
    "road": 2,  # road profiles and their kernel
    "chassis": 2,  # the beam chassis solver, field-test identification
    "driver": 3,  # open-loop and path-following drivers (reads the road)
    "assemble": 4,  # compile: a vehicle file into one multibody model
    "steady": 5,  # steady turning and rollover threshold
    "run": 5,  # the time simulation
    "analysis": 6,  # look: filters, metrics, comparison, figures, PBS
    "view": 6,  # look: the animated 3-D view (HTML, three.js) and its video
    "study": 7,  # many runs on a Dask cluster: sweeps, Monte Carlo, their summary
}
TOP = 99


def _layer(module: str) -> int:
    parts = module.split(".")
    if module == "truckdyn" or parts[-1] == "cli":
        return TOP
    return LAYERS[parts[1]]


def _modules() -> dict[str, Path]:
    out = {}
    for path in sorted(SRC.rglob("*.py")):
        parts = path.relative_to(SRC.parent).with_suffix("").parts
        out[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return out


def _imports(module: str, path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    typing_only = {
        id(n)
        for node in ast.walk(tree)
        if isinstance(node, ast.If) and getattr(node.test, "id", None) == "TYPE_CHECKING"
        for stmt in node.body
        for n in ast.walk(stmt)
    }
    found = set()
    for node in ast.walk(tree):
        if id(node) in typing_only:  # annotations only: never run
            continue
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.startswith("truckdyn")}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                name = ".".join(base + ([node.module] if node.module else []))
            else:
                name = node.module or ""
            if name.startswith("truckdyn"):
                found.add(name)
                found |= {f"{name}.{a.name}" for a in node.names}
    return found


MODULES = _modules()


def _resolve(name: str) -> str | None:
    """The module an imported name lives in (``truckdyn.chassis.kernel`` for ``from
    truckdyn.chassis import kernel``), or None for a name that is not a module."""
    return name if name in MODULES else None


def test_every_package_has_a_layer():
    packages = {m.split(".")[1] for m in MODULES if m not in ("truckdyn", "truckdyn.cli")}
    assert packages == set(LAYERS), sorted(packages ^ set(LAYERS))


@pytest.mark.parametrize("module", sorted(MODULES))
def test_imports_walk_down_the_layers(module):
    own = _layer(module)
    pkg = module.split(".")[1] if "." in module else ""
    wrong = []
    for name in _imports(module, MODULES[module]):
        target = _resolve(name)
        if target is None:
            continue
        if target == "truckdyn":
            if own != TOP:
                wrong.append(target)
            continue
        same_package = target.split(".")[1] == pkg
        if own != TOP and not same_package and _layer(target) >= own:
            wrong.append(target)
        if same_package and _layer(target) == TOP and own != TOP:
            wrong.append(target)
    assert not wrong, f"{module} (layer {own}) imports {sorted(set(wrong))}"


def test_no_import_cycles():
    # a submodule's own parent packages are initialised before it: not an edge
    graph = {
        m: {
            t for n in _imports(m, p) if (t := _resolve(n)) and t != m and not m.startswith(t + ".")
        }
        for m, p in MODULES.items()
    }

    def package_of(m):  # importing a package runs its __init__
        return m if MODULES[m].name == "__init__.py" else m.rsplit(".", 1)[0]

    for m in graph:
        graph[m] |= {
            p
            for t in list(graph[m])
            if (p := package_of(t)) in MODULES and p != m and not m.startswith(p + ".")
        }
    state: dict[str, int] = {}
    path: list[str] = []

    def visit(m):
        state[m] = 1
        path.append(m)
        for t in sorted(graph[m]):
            if state.get(t) == 1:
                cycle = [*path[path.index(t) :], t]
                pytest.fail("import cycle: " + " → ".join(cycle))
            if t not in state:
                visit(t)
        path.pop()
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m)


def test_the_checker_sees_a_wrong_import(tmp_path):
    """The rules catch an upward import (a describe module importing the run layer)."""
    bad = tmp_path / "bad.py"
    bad.write_text("def f():\n    from truckdyn.run.simulation import simulate\n")
    names = _imports("truckdyn.describe.bad", bad)
    assert "truckdyn.run.simulation" in names
    assert _layer("truckdyn.run.simulation") >= _layer("truckdyn.describe.bad")
