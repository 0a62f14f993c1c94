"""Plausibility: values no real heavy vehicle has are validation errors naming the file, the
key and the bound (docs/file-formats.md, Plausibility); every shipped file passes."""

import re
import shutil
from pathlib import Path

import pytest

from truckdyn.describe.chassis_case import read_case
from truckdyn.describe.files import SpecError
from truckdyn.describe.manoeuvre import load_manoeuvre, manoeuvres_dir
from truckdyn.describe.plausible import BOUNDS
from truckdyn.describe.vehicle import load_vehicle, shipped_tyres, shipped_vehicle
from truckdyn.tyres import TyreFileError, load_tir

VEHICLES = shipped_vehicle("x").parent
DOCS = Path(__file__).resolve().parents[2] / "docs" / "file-formats.md"
BOUND = r"is outside the plausible range .* \(docs/file-formats\.md, Plausibility\)"


def edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, (path.name, old)
    path.write_text(text.replace(old, new, 1))


@pytest.fixture
def vehicles(tmp_path) -> Path:
    return Path(shutil.copytree(VEHICLES, tmp_path / "vehicles"))


CURTAIN = "parts/semitrailer_curtainsider.yaml"
CARGO = "{name: cargo, mass: 25800.0, cg: [6.80, 0.0, 2.39], box: [13.6, 2.48, 2.19]}"
TRACTOR = "parts/tractor_4x2.yaml"
BAD_VEHICLES = [
    (
        TRACTOR,
        "mass: 2875.52",
        "mass: 1.0e30",
        rf"tractor_4x2\.yaml: masses\[0\]\.mass: 1e\+30 kg {BOUND}",
    ),
    (TRACTOR, "length: 6.24", "length: 1.0e30", r"tractor_4x2\.yaml: chassis\.length: 1e\+30 m"),
    (
        TRACTOR,
        "neutral_axis_height: 0.95",
        "neutral_axis_height: -10.0",
        rf"chassis\.neutral_axis_height: -10 m {BOUND}",
    ),
    (TRACTOR, "GJ: 8.0e5", "GJ: 1.0e30", r"chassis: GJ: 1e\+30 N m² is outside"),
    (
        TRACTOR,
        "inertia: [1230.0, 8684.0, 9614.0]",
        "inertia: [1230.0, 8684.0, 99614.0]",
        r"masses\[0\]\.inertia: izz 99614 kg m² exceeds the sum of the other two \(9914\)",
    ),
    (
        CURTAIN,
        CARGO,
        CARGO.replace("2.39]", "-1.0]"),
        r"payload\[0\]\.cg: cargo is not above the ground: its box's bottom at -2\.095 m",
    ),
    (
        CURTAIN,
        CARGO,
        CARGO.replace("[13.6,", "[100.0,"),
        r"payload\[0\]\.box: the box of cargo spans -43.2 to 56.8 m, beyond the chassis of "
        r"trailer \[0, 13.6\] m and an overhang of 5 m",
    ),
    (
        CURTAIN,
        CARGO,
        CARGO.replace("0.0, 2.39]", "20.0, 2.39]"),
        r"payload\[0\]\.cg: cargo reaches 21.24 m from the centre line of trailer",
    ),
    (
        CURTAIN,
        CARGO,
        CARGO + "\n  - " + CARGO,
        r"payload\[1\]\.name: the name 'cargo' is used twice among the masses and payload",
    ),
    ("modules/steer_axle.yaml", "track: 2.05", "track: 50.0", r"steer_axle\.yaml: track: 50 m"),
    (
        "modules/steer_axle.yaml",
        "spring: {kind: linear, rate: 3.0e5}",
        "spring: {kind: linear, rate: 1.0e-9}",
        rf"steer_axle\.yaml: suspension: spring\.rate: 1e-09 N/m {BOUND}",
    ),
    (
        "modules/steer_axle.yaml",
        "dead_time: 0.10",
        "dead_time: 1.0e30",
        r"steer_axle\.yaml: brake\.dead_time: 1e\+30 s is outside",
    ),
    (
        "tractor_semitrailer_4x2.yaml",
        "lash_deg: 0.5",
        "lash_deg: 10000.0",
        r"couplings\[0\]\.lash_deg: 10000 deg is outside",
    ),
    (
        "tractor_semitrailer_4x2.yaml",
        "schema_version: 1",
        "schema_version: true",
        r"tractor_semitrailer_4x2\.yaml: schema_version: unsupported schema_version True",
    ),
    (
        TRACTOR,
        "beam: {segments: 62}",
        "beam: {segments: 1000000000}",
        r"chassis\.beam\.segments: 1e\+09 is outside the plausible range \[1, 1000\]",
    ),
]


@pytest.mark.parametrize(
    ("file", "old", "new", "message"), BAD_VEHICLES, ids=[b[2][:30] for b in BAD_VEHICLES]
)
def test_an_impossible_vehicle_is_an_error_naming_file_and_key(vehicles, file, old, new, message):
    edit(vehicles / file, old, new)
    with pytest.raises(SpecError, match=message):
        load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml")


@pytest.fixture
def manoeuvres(tmp_path) -> Path:
    return Path(shutil.copytree(manoeuvres_dir(), tmp_path / "manoeuvres"))


DLC = "double_lane_change_60kmh.yaml"
BAD_MANOEUVRES = [
    (DLC, "duration: 10.0", "duration: 1.0e30", r"duration: 1e\+30 s is outside"),
    (
        DLC,
        ("duration: 10.0", "output_rate_hz: 250.0"),
        ("duration: 3000.0", "output_rate_hz: 1000.0"),
        r"\(top level\): duration × output_rate_hz is 3e\+06 samples, above the 1e\+06",
    ),
    (
        DLC,
        "output_rate_hz: 250.0",
        "output_rate_hz: 1.0e9",
        r"output_rate_hz: 1e\+09 Hz is outside",
    ),
]


@pytest.mark.parametrize(
    ("file", "old", "new", "message"), BAD_MANOEUVRES, ids=[str(b[2])[:30] for b in BAD_MANOEUVRES]
)
def test_an_impossible_manoeuvre_is_an_error_naming_file_and_key(
    manoeuvres, file, old, new, message
):
    for o, n in zip(*((old, new) if isinstance(old, tuple) else ((old,), (new,))), strict=True):
        edit(manoeuvres / file, o, n)
    with pytest.raises(SpecError, match=rf"{re.escape(file)}: {message}"):
        load_manoeuvre(manoeuvres / file)


@pytest.mark.parametrize(
    ("profile", "message"),
    [
        (
            "{kind: iso8608, road_class: A, length: 1.0e9, seed: 1}",
            r"profiles\[0\]\.length: 1e\+09 m is outside",
        ),
        (
            "{kind: iso8608, road_class: A, length: 1000.0, spacing: 1.0e-7, seed: 1, "
            "band: [0.011, 0.02]}",
            r"profiles\[0\]\.spacing: 1e-07 m is outside",
        ),
        (
            "{kind: iso8608, road_class: A, length: 20000.0, spacing: 0.01, seed: 1}",
            r"profiles\[0\]: length / spacing is 2e\+06 points, above the 1e\+06",
        ),
    ],
)
def test_a_road_that_does_not_fit_in_memory_is_an_error(tmp_path, profile, message):
    path = tmp_path / "m.yaml"
    path.write_text(
        f"schema_version: 1\nname: m\nduration: 1.0\ninitial_speed: 1.0\n"
        f"road:\n  profiles: [{profile}]\n"
    )
    with pytest.raises(SpecError, match=rf"m\.yaml: road\.{message}"):
        load_manoeuvre(path)


def test_a_gear_above_the_top_gear_and_a_too_tight_pbs_turn_name_the_manoeuvre(manoeuvres):
    from truckdyn.run.simulation import _manoeuvre_fits

    c = load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    first = manoeuvres / "acceleration_first_gear.yaml"
    edit(first, "gear: [[0.0, 1]]", "gear: [[0.0, 1], [1.0, 13]]")
    with pytest.raises(
        SpecError,
        match=rf"^{re.escape(str(first))}: driver\.gear\[1\]: gear 13 "
        r"is above the top gear 12 of .*tractor_semitrailer",
    ):
        _manoeuvre_fits(c, load_manoeuvre(first))
    pbs = manoeuvres / "pbs_low_speed_turn.yaml"
    edit(pbs, "outer_wheel_radius: 12.5", "outer_wheel_radius: 3.0")
    with pytest.raises(
        SpecError,
        match=r"pbs_low_speed_turn\.yaml: driver\.steering\.path\."
        r"outer_wheel_radius: 3 m is not above 3\.\d+ m",
    ):
        _manoeuvre_fits(c, load_manoeuvre(pbs))
    _manoeuvre_fits(c, load_manoeuvre(manoeuvres_dir() / "pbs_low_speed_turn.yaml"))


CITYBUS = (shipped_tyres() / "CityBus_Pac02Tire.tir").read_text()


def _set(text: str, key: str, value: str) -> str:
    out, n = re.subn(rf"(?m)^{key}(\s*=\s*)\S+", rf"{key}\g<1>{value}", text, count=1)
    assert n == 1, key
    return out


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("VXLOW", "0", r"\[MODEL\] VXLOW: 0 is outside the plausible range \[0.001, 100\]"),
        ("WIDTH", "-0.3", r"\[DIMENSION\] WIDTH: -0.3 is outside"),
        ("VERTICAL_DAMPING", "-5000", r"VERTICAL_DAMPING: -5000 is outside"),
        ("PCX1", "0", r"PCX1: must not be zero"),
        ("PCY1", "0", r"PCY1: must not be zero"),
        ("FNOMIN", "1e30", r"FNOMIN: 1e\+30 is outside"),
        ("FNOMIN", "1e-30", r"FNOMIN: 1e-30 is outside"),
        ("UNLOADED_RADIUS", "1e30", r"UNLOADED_RADIUS: 1e\+30 is outside"),
        ("RIM_RADIUS", "0.6", r"RIM_RADIUS: 0.6 m is not below UNLOADED_RADIUS"),
        ("LMUY", "-1", r"LMUY: -1 is outside"),
        ("PEY1", "1.5", r"PEY1: 1.5 is outside the plausible range \[-inf, 1\]"),
    ],
)
def test_a_tyre_no_tyre_is_like_is_an_error_naming_the_key(key, value, message):
    with pytest.raises(TyreFileError, match=rf"^mem\.tir:\d+: .*{message}"):
        load_tir("mem.tir", _set(CITYBUS, key, value))


def test_a_load_deflection_table_whose_load_falls_is_an_error():
    text = (shipped_tyres() / "335_65R22_5_G275MSA_40psi.tir").read_text()
    text = text.replace("0.10 40051.666", "0.10 10051.666", 1)
    with pytest.raises(
        TyreFileError,
        match=r"^mem\.tir:\d+: \[DEFLECTION_LOAD_CURVE\]: the load "
        r"must not fall",
    ):
        load_tir("mem.tir", text)


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("gravity: 9.81", "gravity: -9.81", r"gravity: -9.81 m/s² is outside"),
        (
            "lateral_acceleration: 1.962",
            "lateral_acceleration: 1.0e30",
            r"lateral_acceleration: 1e\+30 m/s² is outside",
        ),
        ("segments: 136", "segments: 1000000000", r"chassis\.segments: 1e\+09 is outside"),
    ],
)
def test_an_impossible_chassis_case_is_an_error(tmp_path, old, new, message):
    path = tmp_path / "case.yaml"
    shutil.copy(VEHICLES.parent / "chassis" / "flatbed.yaml", path)
    edit(path, old, new)
    with pytest.raises(SpecError, match=rf"case\.yaml: {message}"):
        read_case(path)


def test_the_documented_bounds_are_the_code_s():
    text = DOCS.read_text(encoding="utf-8")
    section = text.split("## Plausibility", 1)[1]
    rows = re.findall(r"^\| (\w+) \| (\S+) \| (\S+) \| ([^|]*?) ?\|", section, re.M)
    documented = {name: (low, high, unit) for name, low, high, unit in rows if name != "bound"}
    assert documented == {name: (f"{b.low:g}", f"{b.high:g}", b.unit) for name, b in BOUNDS.items()}
