"""No key is accepted and then ignored, for the files other than vehicles: manoeuvres (with
their road and driver), chassis cases and field tests. As in ``test_no_ignored_keys.py``,
each field of each spec class is changed once and what the file builds is compared:

* a manoeuvre: what :func:`~truckdyn.run.simulation.start_run` prepares for a run of the
  4x2 tractor-semitrailer (step, output interval, step count, stop limits, driver arrays and
  state, input state, the starting q and v) and the road's arrays, not a run;
* a chassis case: the solved :class:`~truckdyn.chassis.values.Deformation`;
* a field test: :func:`~truckdyn.chassis.field_tests.identify_file`'s dict.

Every shipped file is walked, plus a few written here (``EXTRA_*``) for the kinds no shipped
file uses. A field is changed where it has a value (the first file that gives it one), else
where it is left out, with a value from ``OPTIONAL_VALUES``; a word from a fixed set is
changed to another of the set. Chassis cases and field tests go through their file readers
again (written out as JSON, which is YAML), so their cross-field checks run; a change that
is refused fails the walk unless the key is ``CROSS_CHECKED`` (whose errors are tested
below). Metadata keys are on ``METADATA``; the last tests check they reach the result.
"""

from __future__ import annotations

import json
import typing
from typing import Any

import numpy as np
import pytest
from pydantic import BaseModel
from test_no_ignored_keys import _arrays, _changed, _leaves, _replace, _same

from truckdyn.chassis.case import load_case
from truckdyn.chassis.field_tests import describe, identify_file
from truckdyn.cli import shipped_chassis
from truckdyn.describe.chassis_case import _POINT_KEYS, _UNIFORM_KEYS, LoadSpec, read_case
from truckdyn.describe.field_tests import read_field_test
from truckdyn.describe.files import SpecError
from truckdyn.describe.manoeuvre import Manoeuvre, Stop, load_manoeuvre, shipped_manoeuvres
from truckdyn.road import build_road
from truckdyn.run.simulation import prepare, start_run

VEHICLE = "tractor_semitrailer_4x2"
CHASSIS = f"{shipped_chassis('flatbed').parent}/"  # the shipped chassis folder

METADATA = {
    # names and free text: they label results and summaries (the last tests check where),
    # the physics never reads them
    ("Manoeuvre", "name"),
    ("Manoeuvre", "description"),
    ("Road", "name"),
    ("Road", "description"),
    ("ChassisCase", "name"),
    ("ChassisCase", "description"),
    ("_FieldTest", "name"),
    ("_FieldTest", "description"),
    ("LoadCaseSpec", "name"),
    # file format version: checked on load (only 1 exists)
    ("Manoeuvre", "schema_version"),
    ("ChassisCase", "schema_version"),
    ("_FieldTest", "schema_version"),
}
STRUCTURAL = {
    # ``kind`` / ``test`` select the model class (changing it needs the other class's keys)
    ("*", "kind"),
    ("*", "test"),
    # the same angle in rad or in degrees: exactly one is given (an error otherwise); each
    # is walked where a file gives it
    ("InclinometerSpec", "roll"),
    ("InclinometerSpec", "roll_deg"),
    # a list of profiles: each profile's keys are walked
    ("Road", "profiles"),
}
CROSS_CHECKED = {
    # keys that act only with something else; without it they are an error (tested below)
    ("Manoeuvre", "controller_rate_hz"): "a controller passed to simulate",
    # where the shim is sets the sign of the roll along the chassis, which only the
    # inclinometers see: flipped alone the readings contradict it (an error naming them)
    ("TorsionTest", "shim_at"): "inclinometers",
    ("TorsionTest", "shim_side"): "inclinometers",
}
OPTIONAL_VALUES = {
    # a value for optional keys the walked files leave out (None there)
    ("Manoeuvre", "stop"): Stop(speed_below=1.0),
    ("Manoeuvre", "output_rate_hz"): 100.0,
    ("Stop", "speed_below"): 1.0,
    ("Stop", "speed_above"): 30.0,
    ("Stop", "x_above"): 200.0,
    ("ChassisSpec", "cg_height"): 1.3,
    ("SupportSpec", "kz"): 1.0e6,
    ("SupportSpec", "ky"): 1.0e6,
    ("SupportSpec", "k_roll"): 1.0e6,
    ("LoadSpec", "z"): 1.5,
}
CHANGES = {
    # a change of its own where 0.9 × the value is not valid
    ("Driver", "gear"): lambda v: [[0.0, 2.0]] if v == "auto" else [[r[0], r[1] + 1] for r in v],
    ("_FieldTest", "sections"): lambda v: [*v, v[-1] + 0.5],
    ("_FieldTest", "chassis_length"): lambda v: 1.1 * v,
    ("ISO8608Profile", "band"): lambda v: [1.1 * v[0], 0.9 * v[1]],
    ("ChassisSpec", "length"): lambda v: 1.1 * v,
    ("SupportSpec", "kz"): lambda v: 5.0e7 if v == "rigid" else 0.9 * v,
    ("SupportSpec", "ky"): lambda v: 5.0e7 if v == "rigid" else 0.9 * v,
    ("_FieldTest", "supports"): lambda v: [v[0], v[1] - 0.2],  # the gauges stay outside
    ("InclinometerSpec", "x"): lambda v: v + 0.5,  # the first one is at a support
}

EXTRA_MANOEUVRES = {
    # the kinds no shipped manoeuvre uses
    "random_road_polyline": {
        "duration": 2.0,
        "initial_speed": 10.0,
        "road": {
            "track_y": 0.9,
            "grade": 0.02,
            "crossfall": 0.01,
            "friction": {"left": [[0.0, 1.0], [20.0, 0.5]], "right": 0.8},
            "profiles": [
                {"kind": "iso8608", "road_class": "C", "length": 200.0, "seed": 3},
                {"kind": "table", "side": "left", "points": [[10.0, 0.0], [12.0, 0.05]]},
            ],
        },
        "driver": {
            "steering": {
                "kind": "path_follower",
                "path": {"kind": "polyline", "points": [[0.0, 0.0], [50.0, 0.0], [100.0, 2.0]]},
            },
            "pedals": {
                "kind": "tables",
                "throttle": [[0.0, 0.2]],
                "brake": [[0.0, 0.0], [1.0, 0.3]],
            },
            "gear": [[0.0, 3.0]],
        },
        "stop": {"min_time": 0.5, "speed_above": 30.0},
    },
    "iso3888_1_gd_n0": {
        "duration": 2.0,
        "initial_speed": 10.0,
        "road": {
            "profiles": [
                {
                    "kind": "iso8608",
                    "gd_n0": 2.0e-5,
                    "side": "right",
                    "length": 200.0,
                    "seed": 1,
                    "tracks": "identical",
                }
            ]
        },
        "driver": {
            "steering": {
                "kind": "path_follower",
                "path": {"kind": "iso3888_1", "offset_between": "centre_lines"},
            }
        },
    },
}
EXTRA_CASE_LOAD = {
    "kind": "uniform",
    "x_start": 3.0,
    "x_end": 10.0,
    "qz": -1000.0,
    "qy": -100.0,
    "tx": 50.0,
    "y": 0.1,
    "z": 1.5,
}


def _manoeuvres() -> dict[str, Manoeuvre]:
    out = {name: load_manoeuvre(name) for name in shipped_manoeuvres()}
    for name, keys in EXTRA_MANOEUVRES.items():
        out[name] = Manoeuvre.model_validate({"schema_version": 1, "name": name, **keys})
    return out


def _chassis_cases() -> dict[str, BaseModel]:
    flatbed = read_case(CHASSIS + "flatbed.yaml")
    return {
        "flatbed": flatbed,
        "flatbed+uniform": type(flatbed).model_validate(
            flatbed.model_dump(exclude_unset=True)
            | {"loads": [*flatbed.model_dump(exclude_unset=True)["loads"], EXTRA_CASE_LOAD]}
        ),
    }


def _field_tests() -> dict[str, BaseModel]:
    out = {
        name: read_field_test(f"{CHASSIS}flatbed_{name}_test.yaml")
        for name in ("bending", "torsion")
    }
    data = out["torsion"].model_dump(exclude_unset=True)
    data["inclinometers"] = [
        {"x": i["x"], "roll": np.radians(i["roll_deg"]).item()} for i in data["inclinometers"]
    ]
    out["torsion_rad"] = type(out["torsion"]).model_validate(data)
    return out


# ----------------------------------------------------------------------------- the walk


def _words(annotation: Any) -> tuple[str, ...]:
    """The strings of every ``Literal`` inside a field's annotation."""
    if typing.get_origin(annotation) is typing.Literal:
        return tuple(a for a in typing.get_args(annotation) if isinstance(a, str))
    return tuple(w for a in typing.get_args(annotation) for w in _words(a))


def _new_value(model: BaseModel, owner: str, key: str) -> Any:
    value = getattr(model, key)
    if (owner, key) in CHANGES:
        return CHANGES[(owner, key)](value)
    if isinstance(value, str):
        others = [w for w in _words(type(model).model_fields[key].annotation) if w != value]
        return others[0] if others else None
    if isinstance(value, list) and value and all(isinstance(r, list) for r in value):
        return [[r[0], *(x * 0.9 if x else 0.1 for x in r[1:])] for r in value]  # zero too
    return _changed(value, owner, key, OPTIONAL_VALUES)


def _takes(model: BaseModel, key: str) -> bool:
    """Whether ``model`` takes ``key``: a load takes its kind's keys only (another kind's key
    is an error, tests/chassis/test_case_files.py)."""
    if isinstance(model, LoadSpec):
        return key in (_POINT_KEYS if model.kind == "point" else _UNIFORM_KEYS)
    return True


def _skipped(owner: str, key: str) -> bool:
    return (owner, key) in METADATA | STRUCTURAL | set(CROSS_CHECKED) or ("*", key) in STRUCTURAL


def _cases(files: dict[str, BaseModel]) -> list[tuple[str, tuple, str, str]]:
    """(file, path, owner, key) of each field's first occurrence with a value (else its
    first occurrence)."""
    first: dict[tuple[str, str], tuple[str, tuple]] = {}
    given: dict[tuple[str, str], tuple[str, tuple]] = {}
    for name, root in files.items():
        for path, model, owner, key, value in _leaves(root):
            if _skipped(owner, key) or not _takes(model, key):
                continue
            first.setdefault((owner, key), (name, path))
            if value is not None:
                given.setdefault((owner, key), (name, path))
    return [(*(given.get(k) or first[k]), *k) for k in first]


def _ids(cases):
    return [f"{f}:{'.'.join(map(str, p))}" for f, p, _, _ in cases]


def _mutated(root: BaseModel, path: tuple, owner: str, key: str) -> BaseModel:
    model = root
    for part in path[:-1]:
        model = model[part] if isinstance(model, list) else getattr(model, part)
    value = _new_value(model, owner, key)
    if value is None:
        pytest.skip(f"no simple change for {owner}.{key} = {getattr(model, key)!r}")
    return _replace(root, path, value)


MANOEUVRES = _manoeuvres()
MANOEUVRE_CASES = _cases(MANOEUVRES)
CHASSIS_CASES = _chassis_cases()
CASE_CASES = _cases(CHASSIS_CASES)
FIELD_TESTS = _field_tests()
FIELD_TEST_CASES = _cases(FIELD_TESTS)


@pytest.fixture(scope="module")
def vm():
    return prepare(VEHICLE)


def _run_fingerprint(vm, man: Manoeuvre) -> dict[str, np.ndarray]:
    run = start_run(vm, man)
    prepared = {
        "dt": run.dt,
        "every": run.every,
        "n_steps": run.n_steps,
        "limits": run.limits,
        "driver": run.drv,
        "driver_state": run.dstate,
        "inputs": run.ia,
        "input_state": run.istate,
        "q": run.q,
        "v": run.v,
    }
    return _arrays(prepared, "run") | _arrays(build_road(man.road), "road")


@pytest.mark.parametrize(
    ("file", "path", "owner", "key"), MANOEUVRE_CASES, ids=_ids(MANOEUVRE_CASES)
)
def test_changing_a_manoeuvre_key_changes_the_run(file, path, owner, key, vm):
    man = MANOEUVRES[file]
    mutated = _mutated(man, path, owner, key)
    assert not _same(_run_fingerprint(vm, man), _run_fingerprint(vm, mutated)), (
        f"{file}: {'.'.join(map(str, path))} changed and nothing a run starts from did"
    )


def _through_file(root: BaseModel, tmp_path, read) -> Any:
    """``root`` written out (the keys it was given) and read back by ``read``."""
    path = tmp_path / "file.yaml"
    path.write_text(json.dumps(root.model_dump(exclude_unset=True)))
    return read(path)


def _solved(path) -> dict[str, np.ndarray]:
    chassis, loads, options = load_case(path)
    d = chassis.solve(loads, **options)
    return _arrays({k: getattr(d, k) for k in d.__dataclass_fields__ if not k.startswith("_")})


def _walk_file(files, file, path, owner, key, tmp_path, read):
    root = files[file]
    base = _through_file(root, tmp_path, read)
    try:
        changed = _through_file(_mutated(root, path, owner, key), tmp_path, read)
    except SpecError as err:
        pytest.fail(
            f"{file}: changing {'.'.join(map(str, path))} made the file invalid "
            f"(give the walk a valid change in CHANGES): {err}"
        )
    assert not _same(base, changed), (
        f"{file}: {'.'.join(map(str, path))} changed and the result did not"
    )


@pytest.mark.parametrize(("file", "path", "owner", "key"), CASE_CASES, ids=_ids(CASE_CASES))
def test_changing_a_chassis_case_key_changes_the_deformation(file, path, owner, key, tmp_path):
    _walk_file(CHASSIS_CASES, file, path, owner, key, tmp_path, _solved)


@pytest.mark.parametrize(
    ("file", "path", "owner", "key"), FIELD_TEST_CASES, ids=_ids(FIELD_TEST_CASES)
)
def test_changing_a_field_test_key_changes_the_identification(file, path, owner, key, tmp_path):
    _walk_file(FIELD_TESTS, file, path, owner, key, tmp_path, lambda p: _arrays(identify_file(p)))


# ------------------------------------------------------- keys that would be ignored: errors


def test_a_controller_rate_without_a_controller_is_an_error(vm):
    """``controller_rate_hz`` times a Python controller; a run without one refuses it."""
    from truckdyn.run.adaptive import adaptive_run
    from truckdyn.run.simulation import simulate

    man = MANOEUVRES["pulse_steer"].model_copy(update={"controller_rate_hz": 50.0})
    message = (
        r"manoeuvre pulse_steer: controller_rate_hz: sets how often a Python "
        r"controller passed to simulate is called, and this run has none"
    )
    with pytest.raises(SpecError, match=message):
        simulate(vm, man)
    with pytest.raises(SpecError, match=message):
        adaptive_run(vm, man)


TORSION = FIELD_TESTS["torsion"].model_dump(exclude_unset=True)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"inclinometers": []}, r"shim_at: has no effect without inclinometers"),
        ({"inclinometers": [], "shim_at": None}, r"shim_side: has no effect without inclinometers"),
        ({"shim_side": None}, r"shim_side: needed with inclinometers"),
        ({"shim_side": "right"}, r"inclinometers\[\d\]\.roll_deg: .* against the torque"),
    ],
)
def test_where_the_shim_is_acts_through_the_inclinometers(tmp_path, change, message):
    """Without inclinometers the shim's place changes nothing (an error); with them it sets
    the sign of their readings (flipped alone, the readings contradict it)."""
    path = tmp_path / "torsion.yaml"
    data = {k: v for k, v in (TORSION | change).items() if v is not None}
    path.write_text(json.dumps(data))
    with pytest.raises(SpecError, match=message):
        identify_file(path)


# --------------------------------------------------------- metadata reaches the results


def test_names_and_descriptions_reach_the_run_info(vm):
    from truckdyn.run import loop

    man = MANOEUVRES["obstacle_right"]
    info = start_run(vm, man).finish(loop.RUNNING, 0, -1, {}).info
    assert info.names == {
        "vehicle": vm.combination.name,
        "manoeuvre": man.name,
        "road": man.road.name,
    }
    assert info.descriptions == {
        "vehicle": vm.combination.description,
        "manoeuvre": man.description,
        "road": man.road.description,
    }
    assert all(info.descriptions.values())


def test_a_chassis_case_name_and_description_are_printed():
    from typer.testing import CliRunner

    from truckdyn.cli import app

    case = CHASSIS_CASES["flatbed"]
    out = CliRunner().invoke(app, ["chassis", "solve", CHASSIS + "flatbed.yaml"])
    assert out.exit_code == 0, out.output
    assert f"chassis case: {case.name}\n{case.description}\n" in out.output


@pytest.mark.parametrize("test", ["bending", "torsion"])
def test_a_field_test_name_description_and_load_cases_are_reported(test):
    spec = FIELD_TESTS[test]
    result = identify_file(f"{CHASSIS}flatbed_{test}_test.yaml")
    text = describe(result)
    assert (result["name"], result["description"]) == (spec.name, spec.description)
    assert text.startswith(f"{spec.name}: {test} test") and spec.description in text
    for i, case in enumerate(getattr(spec, "load_cases", [])):
        assert result["load_cases"][i] == case.name and f"{i}: {case.name}" in text
