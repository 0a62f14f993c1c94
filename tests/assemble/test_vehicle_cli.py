"""`truckdyn vehicle check` and `truckdyn schema`, and random damage to a vehicle file."""

import json
import shutil
from pathlib import Path

import pytest
import typer
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from truckdyn.assemble.cli import schema, vehicle_app
from truckdyn.assemble.statics import static_axle_loads
from truckdyn.describe.files import SpecError
from truckdyn.describe.vehicle import load_vehicle, shipped_vehicle

# registered as the lead registers them in truckdyn.cli
app = typer.Typer()
app.add_typer(vehicle_app, name="vehicle")
app.command("schema")(schema)
runner = CliRunner()


def test_check_prints_units_masses_and_static_axle_loads():
    result = runner.invoke(app, ["vehicle", "check", "tractor_semitrailer_4x2"])
    assert result.exit_code == 0, result.output
    out = result.output
    assert (
        "tractor        tractor       chassis lumped     7700.0 kg  CG x  2.636 z 1.066 m  axles: 2"
    ) in out
    assert "total mass 40000.0 kg; axles: 5; couplings: 1" in out
    assert "    7152.5" in out and "   10181.8" in out and out.count("    7555.2") == 3
    assert "tyre loads sum to 392400.0 N = weight 392400.0 N" in out


def test_check_of_a_file_path(tmp_path):
    result = runner.invoke(app, ["vehicle", "check", str(shipped_vehicle("b_double"))])
    assert result.exit_code == 0 and "semitrailer    semitrailer" in result.output


def test_check_of_a_bad_file_is_one_line_per_problem_and_exit_2(tmp_path):
    folder = Path(shutil.copytree(shipped_vehicle("flatbed").parent, tmp_path / "v"))
    path = folder / "flatbed.yaml"
    path.write_text(path.read_text().replace("towed: trailer", "towed: trailr"))
    result = runner.invoke(app, ["vehicle", "check", str(path)])
    assert result.exit_code == 2
    assert result.output.strip() == (
        f"error: {path}: couplings[0].towed: unknown unit 'trailr'; units are: tractor, trailer"
    )
    missing = runner.invoke(app, ["vehicle", "check", str(tmp_path / "none.yaml")])
    assert missing.exit_code == 2 and "none.yaml: cannot read" in missing.output
    assert "Traceback" not in result.output + missing.output


def test_schema_writes_editor_schemas(tmp_path):
    result = runner.invoke(app, ["schema", "--out", str(tmp_path)])
    assert result.exit_code == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == sorted(
        f"{n}.schema.json"
        for n in (
            "vehicle",
            "vehicle-unit",
            "vehicle-axle",
            "vehicle-cabin",
            "vehicle-driveline",
            "chassis-case",
            "study",
        )
    )
    vehicle = json.loads((tmp_path / "vehicle.schema.json").read_text())
    axle = vehicle["$defs"]["Axle"]
    assert axle["additionalProperties"] is False and "include" in axle["properties"]
    assert {"required": ["include"]} in axle["anyOf"]
    assert vehicle["properties"]["schema_version"]["const"] == 1
    part = json.loads((tmp_path / "vehicle-axle.schema.json").read_text())
    assert part["required"] == ["schema_version"] and "anyOf" not in part
    case = json.loads((tmp_path / "chassis-case.schema.json").read_text())
    assert "supports" in case["required"]
    study = json.loads((tmp_path / "study.schema.json").read_text())
    assert study["properties"]["schema_version"]["const"] == 1
    assert study["$defs"]["Parameter"]["additionalProperties"] is False


# ------------------------------------------------------------- random damage


VALUES = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**6), 10**6),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=4),
    st.lists(st.floats(-10.0, 20.0), max_size=4),
    st.just({}),
    st.just({"include": "nowhere.yaml"}),
    st.just({"include": "../modules/steer_axle.yaml"}),
    st.just({"file": "CityBus_Pac02Tire.tir"}),
)


@pytest.fixture(scope="module")
def damaged(tmp_path_factory):
    folder = tmp_path_factory.mktemp("damage")
    return Path(shutil.copytree(shipped_vehicle("flatbed").parent, folder / "v"))


@settings(max_examples=50, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    data=st.data(),
    which=st.sampled_from(
        [
            "tractor_semitrailer_4x2.yaml",
            "parts/tractor_4x2.yaml",
            "parts/semitrailer_curtainsider.yaml",
            "modules/drive_axle.yaml",
            "modules/sleeper_cab.yaml",
            "modules/driveline_325kw_amt12.yaml",
        ]
    ),
)
def test_random_damage_gives_a_spec_error_or_a_valid_vehicle(damaged, key_paths, data, which):
    original = (shipped_vehicle("flatbed").parent / which).read_text()
    tree = yaml.safe_load(original)
    paths = list(key_paths(tree))[1:]
    where = data.draw(st.sampled_from(paths))
    parent = tree
    for part in where[:-1]:
        parent = parent[part]
    action = data.draw(st.sampled_from(["replace", "delete", "add"]))
    if action == "replace":
        parent[where[-1]] = data.draw(VALUES)
    elif action == "delete":
        del parent[where[-1]]
    elif isinstance(parent, dict):
        parent[data.draw(st.text("abcdeg_", min_size=1, max_size=6))] = data.draw(VALUES)
    else:
        parent.append(data.draw(VALUES))
    (damaged / which).write_text(yaml.safe_dump(tree))
    try:
        static_axle_loads(load_vehicle(damaged / "tractor_semitrailer_4x2.yaml"))
    except SpecError as err:
        assert str(err).startswith(str(damaged)) and "Traceback" not in str(err)
    finally:
        (damaged / which).write_text(original)
