"""Vehicle files: the shipped vehicles, includes and module swaps, and bad input of every kind."""

import shutil
from pathlib import Path

import pytest

from truckdyn.assemble.statics import mass_properties, static_axle_loads
from truckdyn.describe.chassis_case import ChassisCase
from truckdyn.describe.files import SpecError, load
from truckdyn.describe.vehicle import (
    COUPLINGS,
    FORCE_LAWS,
    GEARBOXES,
    load_vehicle,
    shipped_vehicle,
)

SHIPPED = [
    "tractor_semitrailer_4x2",
    "flatbed",
    "tractor_semitrailer_6x4",
    "truck_full_trailer",
    "b_double",
]
VEHICLES = shipped_vehicle("flatbed").parent


@pytest.fixture
def vehicles(tmp_path) -> Path:
    """A writable copy of the shipped vehicle files and their parts."""
    return Path(shutil.copytree(VEHICLES, tmp_path / "vehicles"))


def edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, (path.name, old)
    path.write_text(text.replace(old, new, 1))


@pytest.mark.parametrize("name", SHIPPED)
def test_every_shipped_vehicle_loads_with_its_tyres(name):
    c = load_vehicle(shipped_vehicle(name))
    assert c.name == name and len(c.units) == len(c.couplings) + 1
    for u in c.units:
        for a in u.axles:
            assert a.tyre.path.is_file() and a.tyre.path.suffix == ".tir"


def test_the_reference_vehicle_is_the_44_dof_layout():
    c = load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    tractor, trailer = c.units
    assert (tractor.chassis.kind, trailer.chassis.kind) == ("lumped", "lumped")
    assert len(tractor.chassis.lumped.split_stations) == 1
    assert trailer.chassis.lumped.split_stations is None and trailer.chassis.lumped.bodies == 3
    assert tractor.cabin is not None and tractor.driveline is not None
    assert [a.kind for a in tractor.axles] == ["steer", "drive"]
    assert tractor.axles[1].tyres == "twin" and len(trailer.axles) == 3
    assert trailer.axles[0].suspension.levelling is not None  # air-sprung
    assert c.couplings[0].kind == "fifth_wheel" and c.couplings[0].lash_deg == 0.5


def test_the_flatbed_vehicle_keeps_the_chassis_case_numbers():
    case = load(ChassisCase, VEHICLES.parent / "chassis" / "flatbed.yaml")
    trailer = load_vehicle(shipped_vehicle("flatbed")).unit("trailer")
    ch = trailer.chassis
    assert ch.kind == "beam"
    for key in (
        "length",
        "EI_vertical",
        "EI_lateral",
        "GJ",
        "mass_per_length",
        "neutral_axis_height",
    ):
        assert getattr(ch, key) == getattr(case.chassis, key), key
    assert ch.beam.segments == case.chassis.segments
    assert [s.x for s in case.supports] == [1.60] + [a.x for a in trailer.axles]
    assert sorted(ld.x for ld in case.loads) == [p.cg[0] for p in trailer.payload]
    assert {ld.z for ld in case.loads} == {p.cg[2] for p in trailer.payload}
    assert {-ld.fz / 9.81 for ld in case.loads} == {p.mass for p in trailer.payload}


def test_the_same_parts_serve_several_combinations():
    four = load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    six = load_vehicle(shipped_vehicle("tractor_semitrailer_6x4"))
    bdouble = load_vehicle(shipped_vehicle("b_double"))
    assert six.unit("tractor") == bdouble.unit("tractor")
    assert four.unit("tractor").cabin == six.unit("tractor").cabin
    # the 6x4 combination replaces only the payload of the curtain-sider part
    a, b = four.unit("trailer"), six.unit("trailer")
    assert a.payload != b.payload
    assert a.model_dump(exclude={"payload"}) == b.model_dump(exclude={"payload"})
    # the steer module with one key overridden at the mount
    steer4, steer6 = four.unit("tractor").axles[0], six.unit("tractor").axles[0]
    assert (steer4.unsprung_mass, steer6.unsprung_mass) == (600.0, 650.0)
    assert steer4.model_dump(exclude={"unsprung_mass"}) == steer6.model_dump(
        exclude={"unsprung_mass"}
    )


def test_swapping_a_module_file_changes_only_that_module(vehicles):
    before = load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml")
    soft = vehicles / "modules" / "steer_axle_soft.yaml"
    shutil.copy(vehicles / "modules" / "steer_axle.yaml", soft)
    edit(
        soft,
        "spring: {kind: linear, rate: 3.0e5}",
        "spring: {kind: table, table: [[-0.08, -2.0e4], [0.0, 0.0], [0.08, 3.0e4]]}",
    )
    edit(
        soft,
        "damper: {kind: linear, rate: 1.5e4}",
        "damper: {kind: table, table: [[-0.5, -9.0e3], [0.0, 0.0], [0.5, 4.0e3]]}",
    )
    edit(
        vehicles / "parts" / "tractor_4x2.yaml",
        "modules/steer_axle.yaml",
        "modules/steer_axle_soft.yaml",
    )
    after = load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml")
    old, new = before.model_dump(), after.model_dump()
    assert old["units"][0]["axles"][0] != new["units"][0]["axles"][0]
    assert new["units"][0]["axles"][0]["suspension"]["damper"]["kind"] == "table"
    old["units"][0]["axles"][0] = new["units"][0]["axles"][0] = None
    assert old == new


def test_a_tyre_is_found_next_to_the_file_that_names_it_before_the_shipped_ones(vehicles):
    local = vehicles / "modules" / "CityBus_Pac02Tire.tir"
    local.write_text("[MODEL]\n")  # contents are the tyre layer's business
    c = load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml")
    assert c.unit("tractor").axles[0].tyre.path == local.resolve()
    assert c.unit("trailer").axles[0].tyre.path.parent.name == "tyres"


def test_registries_list_the_kinds():
    assert set(COUPLINGS) == {"fifth_wheel", "turntable", "drawbar"}
    assert set(FORCE_LAWS) == {"linear", "table"} and set(GEARBOXES) == {"gears", "cvt"}


# (file edited, old text, new text, expected message: file, key path, reason)
BAD = [
    (
        "tractor_semitrailer_4x2.yaml",
        "towed: trailer",
        "towed: trailr",
        r"tractor_semitrailer_4x2\.yaml: couplings\[0\]\.towed: unknown unit 'trailr'; "
        r"units are: tractor, trailer$",
    ),
    (
        "tractor_semitrailer_4x2.yaml",
        "lash_deg: 0.5",
        "lash: 0.5",
        r"tractor_semitrailer_4x2\.yaml: couplings\[0\]\.lash: unknown key \(this angle is given "
        r"in degrees as lash_deg\)",
    ),
    (
        "tractor_semitrailer_4x2.yaml",
        "height: 1.15",
        "height: .nan",
        r"tractor_semitrailer_4x2\.yaml: couplings\[0\]\.height: .*finite number",
    ),
    (
        "tractor_semitrailer_4x2.yaml",
        "height: 1.15",
        "height: '1.15'",
        r"tractor_semitrailer_4x2\.yaml: couplings\[0\]\.height: .*valid number",
    ),
    (
        "tractor_semitrailer_4x2.yaml",
        "kind: fifth_wheel",
        "kind: fifth_whel",
        r"couplings\[0\]\.kind: expected kind to be one of: fifth_wheel, turntable, drawbar "
        r"\(got 'fifth_whel'\)",
    ),
    (
        "tractor_semitrailer_4x2.yaml",
        "  - kind: fifth_wheel\n",
        "  - roll_deg: 1\n",
        r"couplings\[0\]\.kind: expected kind to be one of: .* \(kind is missing\)",
    ),
    (
        "modules/steer_axle.yaml",
        "spring: {kind: linear, rate: 3.0e5}",
        "spring: 3.0e5",
        r"steer_axle\.yaml: suspension\.spring: expected a mapping with a kind key: expected kind "
        r"to be one of: linear, table \(got 300000\.0\)",
    ),
    (
        "tractor_semitrailer_4x2.yaml",
        "roll_stiffness: 3.55e6",
        "roll_stiffness: 3.55e6\n    roll_stiffnes: 1.0",
        r"couplings\[0\]\.roll_stiffnes: unknown key \(did you mean roll_stiffness\?\)",
    ),
    (
        "tractor_semitrailer_4x2.yaml",
        "schema_version: 1",
        "schema_version: 2",
        r"tractor_semitrailer_4x2\.yaml: schema_version: unsupported",
    ),
    (
        "tractor_semitrailer_4x2.yaml",
        "x_towing: 4.50",
        "x_towing: 7.50",
        r"couplings\[0\]\.x_towing: the fifth_wheel at 7.5 m is outside the chassis of tractor",
    ),
    (
        "tractor_semitrailer_4x2.yaml",
        "towing: tractor\n    towed: trailer",
        "towing: trailer\n    towed: tractor",
        r"couplings\[0\]\.towed: tractor must come after trailer",
    ),
    (
        "tractor_semitrailer_4x2.yaml",
        "lash_deg: 0.5",
        "lash_deg: yes",
        r"couplings\[0\]\.lash_deg: .*valid number \(got 'yes'\)",
    ),  # YAML 1.2: a string
    (
        "tractor_semitrailer_4x2.yaml",
        "{name: trailer, include",
        "{name: tractor, include",
        r"units\[1\]\.name: unit name 'tractor' is used twice",
    ),
    (
        "parts/tractor_4x2.yaml",
        "mass: 2875.52",
        "mass: -2875.52",
        r"parts/tractor_4x2\.yaml: masses\[0\]\.mass: Input should be greater than 0 .*"
        r"\(included from .*tractor_semitrailer_4x2\.yaml at units\[0\]\.include\)",
    ),
    (
        "parts/tractor_4x2.yaml",
        "x: 5.24",
        "x: 7.24",
        r"parts/tractor_4x2\.yaml: axles\[1\]\.x: axle drive at 7.24 m is outside the chassis",
    ),
    (
        "parts/tractor_4x2.yaml",
        "x: 5.24",
        "x: 1.00",
        r"axles\[1\]\.x: axles are listed front to rear: 1 m is not behind axle steer",
    ),
    (
        "parts/tractor_4x2.yaml",
        "drive_axle.yaml",
        "drive_axel.yaml",
        r"parts/tractor_4x2\.yaml: axles\[1\]\.include: included file "
        r"'\.\./modules/drive_axel\.yaml' not found",
    ),
    (
        "parts/tractor_4x2.yaml",
        "kind: lumped",
        "kind: lumpy",
        r"parts/tractor_4x2\.yaml: chassis\.kind: .*'rigid', 'lumped' or 'beam'",
    ),
    (
        "parts/tractor_4x2.yaml",
        "GJ: 8.0e5",
        "GJ: -8.0e5",
        r"parts/tractor_4x2\.yaml: chassis: GJ: must be positive",
    ),
    ("parts/tractor_4x2.yaml", "kind: lumped", "kind: beam\n  x: 1", r"chassis\.x: unknown key"),
    (
        "parts/tractor_4x2.yaml",
        "split_stations: [3.34]",
        "split_stations: [3.34, 2.0]",
        r"chassis\.lumped\.split_stations: .*must increase strictly",
    ),
    (
        "parts/tractor_4x2.yaml",
        "split_stations: [3.34]",
        "split_stations: [9.0]",
        r"chassis\.lumped\.split_stations\[0\]: split station 9 m is not inside the chassis",
    ),
    (
        "parts/tractor_4x2.yaml",
        "driven_axles: [drive]",
        "driven_axles: [steer]",
        r"driveline\.driven_axles\[0\]: 'steer' is not a drive axle of tractor; drive axles are: "
        r"drive",
    ),
    (
        "parts/tractor_4x2.yaml",
        "inertia: [1230.0, 8684.0, 9614.0]",
        "inertia: [1230.0, 8684.0, 9614.0]\n    box: [1.0, 1.0, 1.0]",
        r"masses\[0\]: give exactly one of inertia",
    ),
    (
        "parts/tractor_4x2.yaml",
        "cg: [2.9197, 0.0, 0.95]",
        "cg: [2.9197, 0.0]",
        r"masses\[0\]\.cg: .*at least 3 items",
    ),
    (
        "parts/tractor_4x2.yaml",
        "mount: [0.21, 0.0, 1.20]",
        "mount: [-2.0, 0.0, 1.20]",
        r"sleeper_cab\.yaml: front\.x: cabin front corners at -2 m is outside the chassis",
    ),
    (
        "parts/semitrailer_curtainsider.yaml",
        "axles: [axle1, axle2, axle3]",
        "axles: [axle1, axle2, axle4]",
        r"semitrailer_curtainsider\.yaml: axle_groups\[0\]\.axles\[2\]: unknown axle 'axle4'; "
        r"axles of trailer are: axle1, axle2, axle3",
    ),
    (
        "parts/semitrailer_curtainsider.yaml",
        "kind: semitrailer",
        "kind: full_trailer",
        r"couplings\[0\]\.kind: a full_trailer is not towed by a fifth_wheel; it is towed by: "
        r"drawbar, turntable",
    ),
    (
        "parts/semitrailer_curtainsider.yaml",
        "kind: semitrailer",
        "kind: tractor",
        r"semitrailer_curtainsider\.yaml: kind: a tractor must be the first unit",
    ),
    (
        "parts/semitrailer_curtainsider.yaml",
        "{name: axle1, x: 7.92, include",
        "{name: axle1, x: 7.92, kind: drive, include",
        r"axles\[0\]\.kind: a semitrailer has no drive axle",
    ),
    (
        "parts/semitrailer_curtainsider.yaml",
        "EI_vertical: [[0.0, 1.98e7], [2.0, 9.3e7]]",
        "EI_vertical: [[0.0, 1.98e7], [20.0, 9.3e7]]",
        r"chassis: EI_vertical: x_from 20 m is not below the length 13.6 m",
    ),
    (
        "modules/steer_axle.yaml",
        "CityBus_Pac02Tire.tir",
        "CityBus.tir",
        r"modules/steer_axle\.yaml: tyre\.file: tyre file 'CityBus\.tir' not found next to "
        r"steer_axle\.yaml nor among the shipped tyres: .*CityBus_Pac02Tire\.tir",
    ),
    (
        "modules/steer_axle.yaml",
        "CityBus_Pac02Tire.tir",
        "CityBus_Pac02Tire.yaml",
        r"steer_axle\.yaml: tyre\.file: expected a \.tir tyre file",
    ),
    (
        "modules/steer_axle.yaml",
        "max_angle_deg",
        "max_angle",
        r"steer_axle\.yaml: steering\.max_angle: unknown key \(this angle is given in degrees as "
        r"max_angle_deg\); keys here are: ratio, ackermann, kingpin_track, max_angle_deg",
    ),
    (
        "modules/steer_axle.yaml",
        "max_angle_deg: 45.0",
        "max_angle_deg: 450.0",
        r"steering\.max_angle_deg: .*less than or equal to 90",
    ),
    (
        "modules/steer_axle.yaml",
        "roll_centre_height: 0.60",
        "roll_centre_height_deg: 0.60",
        r"suspension\.roll_centre_height_deg: unknown key \(this quantity is in SI units: "
        r"roll_centre_height\)",
    ),
    (
        "modules/steer_axle.yaml",
        "kind: steer",
        "kind: trailer",
        r"steer_axle\.yaml: steering: a trailer axle takes no steering",
    ),
    (
        "modules/drive_axle.yaml",
        "twin_spacing: 0.35",
        "wheel_base: 0.35",
        r"drive_axle\.yaml: wheel_base: unknown key",
    ),
    (
        "modules/drive_axle.yaml",
        "tyres: twin",
        "tyres: single",
        r"drive_axle\.yaml: twin_spacing: an axle with single tyres takes no twin_spacing",
    ),
    (
        "modules/drive_axle.yaml",
        "kind: linear, rate: 3.2e5",
        "kind: table, table: [[0.0, 0.0], [-0.1, 1.0]]",
        r"drive_axle\.yaml: suspension\.spring\.table: the first column must increase strictly",
    ),
    (
        "modules/drive_axle.yaml",
        "kind: linear, rate: 1.5e4",
        "kind: table, table: [[-0.1, 1.0], [0.1, -1.0]]",
        r"suspension\.damper\.table: the force column must not decrease",
    ),
    (
        "modules/sleeper_cab.yaml",
        "schema_version: 1\n",
        "",
        r"modules/sleeper_cab\.yaml: schema_version: required key is missing",
    ),
    (
        "modules/driveline_325kw_amt12.yaml",
        "throttle: [0.0, 1.0]",
        "throttle: [0.0, 0.5, 1.0]",
        r"driveline_325kw_amt12\.yaml: torque: the torque table needs 3 rows",
    ),
    (
        "modules/driveline_325kw_amt12.yaml",
        "1.28, 1.00]",
        "1.00, 1.28]",
        r"gearbox: ratios: gear 12 \(1.28\) is not below gear 11",
    ),
    (
        "modules/driveline_325kw_amt12.yaml",
        "final_drive: 2.64",
        "final_drive: 2.64\nfinal_drive: 3",
        r"driveline_325kw_amt12\.yaml.*duplicate key 'final_drive'",
    ),
]


@pytest.mark.parametrize(("file", "old", "new", "message"), BAD, ids=[b[3][:40] for b in BAD])
def test_bad_files_name_the_file_and_the_key(vehicles, file, old, new, message):
    edit(vehicles / file, old, new)
    with pytest.raises(SpecError, match=message) as err:
        load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml")
    assert "Traceback" not in str(err.value)


def test_an_include_that_is_not_a_path_or_loops_is_named(vehicles):
    part = vehicles / "parts" / "tractor_4x2.yaml"
    edit(part, "include: ../modules/steer_axle.yaml", "include: 3")
    with pytest.raises(
        SpecError,
        match=r"tractor_4x2\.yaml: axles\[0\]\.include: expected the "
        r"path of a YAML file \(got 3\)",
    ):
        load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml")
    edit(part, "include: 3", "include: tractor_4x2.yaml")
    with pytest.raises(
        SpecError,
        match=r"axles\[0\]\.include: 'tractor_4x2\.yaml' includes "
        r"itself",
    ):
        load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml")


def test_a_drive_axle_needs_a_driveline_on_its_unit(vehicles):
    edit(vehicles / "parts" / "tractor_4x2.yaml", "  driven_axles: [drive]\n", "")
    edit(vehicles / "parts" / "tractor_4x2.yaml", "driveline:\n", "driveline_off:\n")
    with pytest.raises(SpecError, match=r"driveline_off: unknown key"):
        load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml")
    text = (vehicles / "parts" / "tractor_4x2.yaml").read_text()
    start = text.index("driveline_off:")
    end = text.index("axles:")
    (vehicles / "parts" / "tractor_4x2.yaml").write_text(text[:start] + text[end:])
    with pytest.raises(
        SpecError,
        match=r"tractor_4x2\.yaml: axles\[1\]: drive axle drive is not "
        r"among the driven_axles of a driveline on tractor",
    ):
        load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml")


def test_a_trailer_without_a_coupling_and_a_trailer_first_are_errors(vehicles):
    top = vehicles / "tractor_semitrailer_4x2.yaml"
    text = top.read_text()
    top.write_text(text[: text.index("couplings:")])
    with pytest.raises(
        SpecError,
        match=r"units\[1\]: unit trailer is not towed: add a coupling "
        r"with towed: trailer",
    ):
        load_vehicle(top)
    top.write_text(text.replace("  - {name: tractor, include: parts/tractor_4x2.yaml}\n", ""))
    with pytest.raises(
        SpecError,
        match=r"curtainsider\.yaml: kind: the first unit must be a "
        r"motor unit",
    ):
        load_vehicle(top)


def test_an_unknown_key_does_not_hide_the_other_problems_of_its_mapping(vehicles):
    edit(
        vehicles / "tractor_semitrailer_4x2.yaml",
        "kind: fifth_wheel",
        "kind: drawbar\n    hinged_at_towed: 1",
    )
    with pytest.raises(SpecError) as err:
        load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml")
    lines = sorted(ln.split(": ", 1)[1] for ln in str(err.value).splitlines())
    assert [ln.split(":")[0] for ln in lines] == [
        "couplings[0].hinged_at_towed",
        "couplings[0].lash_deg",
        "couplings[0].pitch_limit_deg",
    ]
    assert "valid boolean" in lines[0]
    assert (
        "lash_deg: unknown key (degrees are accepted only under the keys ending _deg listed "
        "here); keys here are: towing, towed, x_towing, x_towed, height, kind, "
        "hinged_at_towed, roll_stiffness" in lines[1]
    )


def test_several_problems_are_reported_together(vehicles):
    edit(vehicles / "tractor_semitrailer_4x2.yaml", "height: 1.15", "height: -1.0")
    edit(vehicles / "parts" / "tractor_4x2.yaml", "length: 6.24", "length: 0")
    with pytest.raises(SpecError) as err:
        load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml")
    lines = str(err.value).splitlines()
    assert any(
        ln.startswith(str(vehicles / "tractor_semitrailer_4x2.yaml") + ": couplings[0].height:")
        for ln in lines
    )
    assert any("parts/tractor_4x2.yaml: chassis.length:" in ln for ln in lines)


def test_unit_masses_of_the_reference_vehicle():
    c = load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    assert mass_properties(c.unit("tractor")).mass == pytest.approx(7700.0, abs=1e-9)
    assert mass_properties(c.unit("trailer")).mass == pytest.approx(32300.0, abs=1e-9)
    with pytest.raises(KeyError, match="unknown unit 'dolly'; units are: tractor, trailer"):
        c.unit("dolly")
    assert static_axle_loads(c).weight == pytest.approx(40000.0 * 9.81, rel=1e-12)


def test_optional_modules_and_the_other_kinds_validate(vehicles):
    part = vehicles / "parts" / "tractor_4x2.yaml"
    edit(part, "cabin: {include", "aerodynamics: {drag_area: 5.8, height: 2.0}\ncabin: {include")
    edit(part, "  beam: {segments: 62}", "  beam: {segments: [3.0, 3.24]}")
    driveline = vehicles / "modules" / "driveline_325kw_amt12.yaml"
    text = driveline.read_text()
    driveline.write_text(
        text[: text.index("gearbox:")] + "gearbox: {kind: cvt, ratio_min: 0.8, "
        "ratio_max: 15.0}\n" + text[text.index("final_drive:") :]
    )
    tractor = load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml").unit("tractor")
    assert tractor.aerodynamics.air_density == 1.225
    assert tractor.driveline.gearbox.kind == "cvt" and tractor.chassis.beam.segments == [3.0, 3.24]


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        (
            "split_stations: [3.34]}",
            "split_stations: [3.34], bodies: 3}",
            r"chassis\.lumped: bodies is 3 but 1 split_stations make 2",
        ),
        ("  EI_vertical: 1.38e7", "  kind_note: beam\n#", r"chassis\.kind_note: unknown key"),
        (
            "cabin: {include",
            "aerodynamics: {drag_area: 0.0, height: 2.0}\ncabin: {include",
            r"aerodynamics\.drag_area: Input should be greater than 0",
        ),
    ],
)
def test_bad_optional_modules(vehicles, old, new, message):
    edit(vehicles / "parts" / "tractor_4x2.yaml", old, new)
    with pytest.raises(SpecError, match=r"tractor_4x2\.yaml: " + message):
        load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml")


def test_a_beam_chassis_needs_its_stiffnesses(vehicles):
    part = vehicles / "parts" / "tractor_4x2.yaml"
    edit(part, "kind: lumped ", "kind: beam ")
    assert load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml").units[0].chassis.kind == "beam"
    edit(part, "  EI_vertical: 1.38e7", "#")
    edit(part, "kind: beam ", "kind: rigid ")
    assert load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml").units[0].chassis.kind == "rigid"
    edit(part, "kind: rigid ", "kind: beam ")
    with pytest.raises(
        SpecError,
        match=r"tractor_4x2\.yaml: chassis: chassis kind beam needs "
        r"EI_vertical \(beam uses EI_vertical, EI_lateral, GJ\)",
    ):
        load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml")


def test_mass_properties_of_the_shipped_files_match_the_sheet():
    """docs/vehicle-data.md §1.2, §1.3, §1.9, §3.1. Whole-unit roll inertia is left out: the
    axles' roll inertia here (mass at half-track, an upper bound) is not the sheet's."""
    c = load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    tractor, trailer = c.units
    sprung = mass_properties(tractor, sprung_only=True)
    assert sprung.mass == pytest.approx(6000.0)
    assert sprung.cg[0] - 1.44 == pytest.approx(0.84, abs=0.01)
    assert sprung.cg[2] == pytest.approx(1.22, abs=0.005)
    # the sheet's box cab (1 300 / 1 200 / 1 250 kg m²) replaced by the MAN cab model's
    box_cab = (1300.0, 1200.0, 1250.0)
    sheet = [
        s + c - b
        for s, c, b in zip((4410, 16800, 16100), tractor.cabin.inertia, box_cab, strict=True)
    ]
    assert sprung.inertia == pytest.approx(sheet, rel=0.02)
    whole = mass_properties(tractor)
    assert whole.cg[0] - 1.44 == pytest.approx(1.196, abs=0.001)
    assert whole.inertia[1:] == pytest.approx(
        (26700 + sheet[1] - 16800, 25900 + sheet[2] - 16100), rel=0.04
    )
    laden = mass_properties(trailer, sprung_only=True)
    assert laden.inertia == pytest.approx((31700, 488500, 488300), rel=1e-3)
    total = mass_properties(trailer)
    # the axles sit at the shipped tyre's loaded radius, 0.452 m, not the sheet's 0.50 m
    assert (total.cg[0] - 1.60, total.cg[2]) == pytest.approx((5.354, 2.15), abs=0.01)
    six = mass_properties(load_vehicle(shipped_vehicle("tractor_semitrailer_6x4")).units[0])
    assert six.inertia[2] == pytest.approx(29900, rel=0.01)  # PBS yaw inertia
