"""No key is accepted and then ignored: every key of the shipped vehicle files (and the
optional keys they leave out, given a value) changes the built model when its value
changes — the multibody arrays, the force elements, the beam tables, the static loads or
the actuator tables a run uses — unless it is metadata on the allow-list below.

Each field of each spec class is changed once, at its first occurrence in the shipped files
(a module included many times is one set of fields), so the walk stays fast: the model is
built, not run. Options of a chassis kind (``lumped``, ``beam``) are compared with the unit
switched to that kind. Covered here: the vehicle schema (``truckdyn.describe.vehicle``);
manoeuvre (road, driver), chassis case and field-test files: ``test_no_ignored_keys_files.py``.
Keys that act only with another key are an error without it (``CROSS_CHECKED``, tested at
the end).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from pydantic import BaseModel

from truckdyn.assemble import build_vehicle
from truckdyn.describe.vehicle import (
    Combination,
    load_vehicle,
    shipped_tyres,
    shipped_vehicle,
    with_chassis,
)
from truckdyn.run.simulation import input_arrays

VEHICLES = (
    "tractor_semitrailer_4x2",
    "tractor_semitrailer_6x4",
    "b_double",
    "truck_full_trailer",
    "flatbed",
)

METADATA = {
    # names and free text: they label results and messages, the physics never reads them
    ("Combination", "name"),
    ("Combination", "description"),
    ("Unit", "description"),
    # file format version: checked on load (only 1 exists)
    ("Combination", "schema_version"),
}
STRUCTURAL = {
    # names that other keys refer to (couplings name units, groups name axles): renaming one
    # alone makes the file invalid, not ignored
    ("Unit", "name"),
    ("Axle", "name"),
    ("AxleGroup", "name"),
    ("AxleGroup", "axles"),
    ("MassItem", "name"),
    ("_Coupling", "towing"),
    ("_Coupling", "towed"),
    # a drawbar hinged at the towed unit or not: the other choice makes the full trailer's
    # static loads indeterminate (an error on load), so it cannot be flipped alone
    ("Drawbar", "hinged_at_towed"),
    # ``kind`` selects the model class (changing it needs the other class's keys)
    ("*", "kind"),
}
CROSS_CHECKED = {
    # keys that only matter with another key: given without it (or against it) they are an
    # error on load, which test_a_key_that_would_be_ignored_is_an_error checks
    ("LumpedOptions", "bodies"): "split_stations",
    ("Steering", "kingpin_track"): "ackermann",
}
OPTIONAL_VALUES = {
    # a value for optional keys the shipped files leave out (None there)
    ("Steering", "kingpin_track"): 1.80,
    ("TyreRef", "rolling_resistance"): 0.006,
    ("FifthWheel", "pitch_limit_deg"): 12.0,
    ("Drawbar", "roll_stiffness"): 1.0e6,
}


def _arrays(obj: Any, prefix: str = "") -> dict[str, np.ndarray]:
    """Every array and number reachable in ``obj`` (named tuples, dataclasses, dicts)."""
    out: dict[str, np.ndarray] = {}
    if isinstance(obj, np.ndarray):
        out[prefix] = obj
    elif isinstance(obj, (int, float, np.number)):
        out[prefix] = np.asarray(obj)
    elif isinstance(obj, tuple) and hasattr(obj, "_fields"):
        for name in obj._fields:
            out |= _arrays(getattr(obj, name), f"{prefix}.{name}")
    elif isinstance(obj, (list, tuple)):
        for i, x in enumerate(obj):
            out |= _arrays(x, f"{prefix}[{i}]")
    elif isinstance(obj, dict):
        for k, x in obj.items():
            out |= _arrays(x, f"{prefix}[{k}]")
    elif hasattr(obj, "__dataclass_fields__"):
        for name in obj.__dataclass_fields__:
            out |= _arrays(getattr(obj, name), f"{prefix}.{name}")
    return out


def _fingerprint(c: Combination) -> dict[str, np.ndarray]:
    vm = build_vehicle(c)
    ia, _ = input_arrays(vm, 4e-3)
    return (
        _arrays(vm.tree.arrays, "tree")
        | _arrays(vm.elements, "elements")
        | _arrays(vm.beams, "beams")
        | _arrays(vm.static_loads, "loads")
        | _arrays(ia, "inputs")
        | _arrays(vm.tyre_models, "tyres")
    )


def _same(a: dict[str, np.ndarray], b: dict[str, np.ndarray]) -> bool:
    return a.keys() == b.keys() and all(
        a[k].shape == b[k].shape and np.array_equal(a[k], b[k]) for k in a
    )


def _changed(value: Any, owner: str, key: str, optional: dict | None = None) -> Any:
    """A different valid value for a leaf (``optional``: the values of unset optional keys,
    default :data:`OPTIONAL_VALUES`), or None when there is no simple one."""
    if value is None:
        return (OPTIONAL_VALUES if optional is None else optional).get((owner, key))
    if isinstance(value, bool):
        return not value
    if isinstance(value, int) and not isinstance(value, bool):
        return value + 1
    if isinstance(value, float):
        return value * 0.9 if value else 0.1
    if isinstance(value, list) and value and all(isinstance(x, float) for x in value):
        return [x * 0.9 if x else 0.1 for x in value]  # a vector: every entry
    if isinstance(value, list) and value and all(isinstance(r, list) for r in value):
        return [[r[0], *(x * 0.9 for x in r[1:])] for r in value]  # a table: its values
    return None


def _owner(model: BaseModel, key: str) -> str:
    """The class that declares field ``key`` of ``model`` (a base class for shared keys)."""
    return next(
        k.__name__
        for k in reversed(type(model).__mro__)
        if key in getattr(k, "__annotations__", {})
    )


def _leaves(model: BaseModel, path: tuple = ()):
    """(path, owner class, key, value) of every field below ``model``."""
    for key in type(model).model_fields:
        value = getattr(model, key)
        owner = _owner(model, key)
        if isinstance(value, BaseModel):
            yield from _leaves(value, (*path, key))
        elif isinstance(value, list) and value and isinstance(value[0], BaseModel):
            for i, item in enumerate(value):
                yield from _leaves(item, (*path, key, i))
        else:
            yield (*path, key), model, owner, key, value


def _replace(model: BaseModel, path: tuple, value: Any) -> BaseModel:
    head, rest = path[0], path[1:]
    if isinstance(model, list):
        items = list(model)
        items[head] = _replace(items[head], rest, value) if rest else value
        return items
    current = getattr(model, head)
    return model.model_copy(update={head: _replace(current, rest, value) if rest else value})


def _skipped(owner: str, key: str) -> bool:
    return (owner, key) in METADATA | STRUCTURAL | set(CROSS_CHECKED) or ("*", key) in STRUCTURAL


def _cases():
    seen, out = set(), []
    for name in VEHICLES:
        c = load_vehicle(shipped_vehicle(name))
        for path, _model, owner, key, _value in _leaves(c):
            if (owner, key) in seen or _skipped(owner, key):
                continue
            seen.add((owner, key))
            out.append((name, path, owner, key))
    return out


CASES = _cases()


@pytest.fixture(scope="module")
def bases():
    return {}


@pytest.mark.parametrize(
    ("vehicle", "path", "owner", "key"),
    CASES,
    ids=[f"{v}:{'.'.join(map(str, p))}" for v, p, _, _ in CASES],
)
def test_changing_a_key_changes_the_model(vehicle, path, owner, key, bases):
    c = load_vehicle(shipped_vehicle(vehicle))
    model = c
    for part in path[:-1]:
        model = model[part] if isinstance(model, list) else getattr(model, part)
    value = _changed(getattr(model, key), owner, key)
    if owner == "TyreRef" and key == "file":
        other = next(p for p in sorted(shipped_tyres().glob("*.tir")) if p.name != model.file)
        ref = model.model_copy(update={"file": other.name})
        ref._path = other
        mutated = _replace(c, path[:-1], ref)
    elif value is None:
        pytest.skip(f"no simple change for {owner}.{key} = {getattr(model, key)!r}")
    else:
        mutated = _replace(c, path, value)
    kinds = (None,)
    if len(path) > 3 and path[0] == "units" and path[2] == "chassis":
        kinds = (path[3],) if path[3] in ("lumped", "beam") else ("rigid", "lumped", "beam")
    changed = False
    for kind in kinds:

        def switched(x, kind=kind):
            return x if kind is None else with_chassis(x, {x.units[path[1]].name: kind})

        if (vehicle, kind) not in bases:
            bases[(vehicle, kind)] = _fingerprint(switched(c))
        changed |= not _same(bases[(vehicle, kind)], _fingerprint(switched(mutated)))
    assert changed, (
        f"{vehicle}: {'.'.join(map(str, path))} changed and nothing in the built model did"
    )


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        (
            "split_stations: [3.34]}",
            "split_stations: [3.34], bodies: 3}",
            r"bodies is 3 but 1 split_stations make 2",
        ),
        (
            "  ratio: 20.0 ",
            "  kingpin_track: 1.8\n  ratio: 20.0 ",
            r"kingpin_track: has no effect with "
            r"ackermann 0",
        ),
        (
            "beam: {segments: 62}",
            "beam: {segments: 62, segment_load: point}",
            r"segment_load: a vehicle's beam carries the frame's mass at its nodes",
        ),
    ],
)
def test_a_key_that_would_be_ignored_is_an_error(tmp_path, old, new, message):
    """A key that would change nothing where it stands is refused, naming itself."""
    import shutil

    from truckdyn.describe.files import SpecError

    folder = tmp_path / "vehicles"
    shutil.copytree(shipped_vehicle("x").parent, folder)
    files = [p for p in folder.rglob("*.yaml") if old in p.read_text()]
    assert files, old
    files[0].write_text(files[0].read_text().replace(old, new, 1))
    with pytest.raises(SpecError, match=message):
        load_vehicle(folder / "tractor_semitrailer_4x2.yaml")


def test_a_gearbox_that_is_not_modelled_is_refused_by_a_run():
    from truckdyn.describe.files import SpecError
    from truckdyn.describe.vehicle import CVT
    from truckdyn.run.simulation import prepare

    c = load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    dl = c.units[0].driveline.model_copy(
        update={"gearbox": CVT(kind="cvt", ratio_min=0.8, ratio_max=15.0)}
    )
    tractor = c.units[0].model_copy(update={"driveline": dl})
    vm = prepare(c.model_copy(update={"units": [tractor, *c.units[1:]]}))
    with pytest.raises(
        SpecError,
        match=r"tractor\.driveline\.gearbox: kind cvt is not "
        r"modelled in a run yet",
    ):
        input_arrays(vm, 4e-3)
