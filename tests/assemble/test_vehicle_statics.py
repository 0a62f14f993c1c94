"""Static axle loads: hand calculations, the sheet's axle-load table, balance, bad layouts."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from truckdyn.assemble.statics import static_axle_loads
from truckdyn.constants import G
from truckdyn.describe.files import SpecError
from truckdyn.describe.plausible import allowing
from truckdyn.describe.vehicle import Combination, load_vehicle, shipped_vehicle

MODULES = shipped_vehicle("flatbed").parent / "modules"

TWO_AXLE = """\
schema_version: 1
units:
  - name: truck
    kind: rigid_truck
    chassis: {kind: rigid, length: 8.0}
    masses:
      - {name: body, mass: 10000.0, cg: [3.0, 0.0, 1.2], box: [6.0, 2.5, 2.0]}
    driveline: {include: MODULES/driveline_325kw_amt12.yaml, mount: [1.0, 0.0, 0.8],
                driven_axles: [rear]}
    axles:
      - {name: front, x: 1.0, include: MODULES/steer_axle.yaml, unsprung_mass: 500.0}
      - {name: rear, x: 5.0, include: MODULES/drive_axle.yaml, unsprung_mass: 1000.0}
"""

# docs/vehicle-data.md §1.2 and §1.9 mass items exactly as the sheet's hand calculation lists them
# (x behind the front axle at station 1.44; behind the kingpin at station 1.60)
SHEET_4X2 = """\
schema_version: 1
units:
  - name: tractor
    kind: tractor
    chassis: {kind: rigid, length: 6.24}
    masses:
      - {name: frame, mass: 3200.0, cg: [2.94, 0.0, 0.95], box: [6.0, 0.9, 0.5]}
    cabin: {include: MODULES/sleeper_cab.yaml, mount: [0.21, 0.0, 1.20]}
    driveline: {include: MODULES/driveline_325kw_amt12.yaml, mount: [1.44, 0.0, 0.85],
                driven_axles: [drive]}
    axles:
      - {name: steer, x: 1.44, include: MODULES/steer_axle.yaml}
      - {name: drive, x: 5.24, include: MODULES/drive_axle.yaml}
  - name: trailer
    kind: semitrailer
    chassis: {kind: rigid, length: 13.6}
    masses:
      - {name: body, mass: 4850.0, cg: [7.00, 0.0, 1.40], box: [13.6, 2.55, 1.5]}
    payload:
      - {name: cargo, mass: 25800.0, cg: [6.80, 0.0, 2.39], box: [13.6, 2.48, 2.19]}
    axles:
      - {name: a1, x: 7.92, include: MODULES/trailer_axle.yaml}
      - {name: a2, x: 9.23, include: MODULES/trailer_axle.yaml}
      - {name: a3, x: 10.54, include: MODULES/trailer_axle.yaml}
    axle_groups: [{name: tridem, axles: [a1, a2, a3]}]
couplings:
  - {kind: fifth_wheel, towing: tractor, towed: trailer, x_towing: 4.50, x_towed: 1.60,
     height: 1.15, roll_stiffness: 3.55e6}
"""


def write(tmp_path, text, name="vehicle.yaml"):
    path = tmp_path / name
    path.write_text(text.replace("MODULES", str(MODULES)))
    return path


def kg(loads):
    return {(a.unit, a.axle): a.kg for a in loads.axles}


def test_a_two_axle_rigid_unit_against_the_hand_calculation(tmp_path):
    c = load_vehicle(write(tmp_path, TWO_AXLE))
    loads = static_axle_loads(c)
    # driveline 1 500 kg at station 1.0 + 0.5; moments about the front axle (station 1.0)
    total = 10000.0 + 1500.0 + 500.0 + 1000.0
    rear = (10000.0 * 2.0 + 1500.0 * 0.5 + 1000.0 * 4.0) / 4.0
    front, back = loads.axles
    assert back.kg == pytest.approx(rear, rel=1e-12)
    assert front.kg == pytest.approx(total - rear, rel=1e-12)
    assert front.fz_left == front.fz_right == pytest.approx(0.5 * (total - rear) * G, rel=1e-12)
    assert loads.weight == pytest.approx(total * G, rel=1e-15)


def test_the_sheets_worked_example_for_the_4x2_and_tridem(tmp_path):
    loads = static_axle_loads(load_vehicle(write(tmp_path, SHEET_4X2)))
    r_tridem = (4850 * 5.40 + 1650 * 7.63 + 25800 * 5.20) / 7.63  # docs/vehicle-data.md §4
    f_kp = 32300 - r_tridem
    curb_moment = -1300 * 0.40 + 1500 * 0.50 + 3200 * 1.50 + 1100 * 3.80  # §1.2, ≈ 9 209 (§4)
    r_drive = (curb_moment + f_kp * 3.06) / 3.80
    got = kg(loads)
    assert sum(got[("trailer", a)] for a in ("a1", "a2", "a3")) == pytest.approx(r_tridem, 1e-12)
    assert loads.couplings[0] / G == pytest.approx(f_kp, rel=1e-12)
    assert got[("tractor", "drive")] == pytest.approx(r_drive, rel=1e-12)
    assert round(r_tridem) == 22666 and round(f_kp) == 9634  # the sheet's rounded figures
    assert round(got[("tractor", "steer")]) == 7152 and round(r_drive) == 10182


# docs/vehicle-data.md §4 axle-load table (kg): steer, drive group, trailer group 1, group 2
SHEET_TABLE = {
    "tractor_semitrailer_4x2": [7152, 10182, 22666],
    "tractor_semitrailer_6x4": [6762, 13676, 23562],
    "truck_full_trailer": [7461, 13539, 9749, 9251],
    "b_double": [6743, 13447, 20894, 18916],
}


def group_loads(c: Combination, loads) -> list[float]:
    """Axle loads summed per unit and axle group, front to rear."""
    by_axle = kg(loads)
    out = []
    for u in c.units:
        grouped = {n: g.name for g in u.axle_groups for n in g.axles}
        sums: dict[str, float] = {}
        for a in u.axles:
            key = grouped.get(a.name, a.name)
            sums[key] = sums.get(key, 0.0) + by_axle[(u.name, a.name)]
        out += list(sums.values())
    return out


@pytest.mark.parametrize("name", list(SHEET_TABLE))
def test_shipped_vehicles_reproduce_the_sheets_axle_loads(name):
    c = load_vehicle(shipped_vehicle(name))
    loads = static_axle_loads(c)
    assert group_loads(c, loads) == pytest.approx(SHEET_TABLE[name], abs=1.0)


@pytest.mark.parametrize("name", [*SHEET_TABLE, "flatbed"])
def test_shipped_static_loads_balance_and_stay_within_the_limits(name):
    c = load_vehicle(shipped_vehicle(name))
    loads = static_axle_loads(c)
    total = math.fsum(a.fz_left + a.fz_right for a in loads.axles)
    assert abs(total / loads.weight - 1.0) < 1e-9
    assert all(a.fz_left == a.fz_right > 0 for a in loads.axles)
    # docs/vehicle-data.md §4 limits: steer 7.5 t, driven axle 11.5 t, other single axle 10 t,
    # tandem 19 t, tridem 24 t; kingpin 12 t
    limits = {"steer": 7500, "drive": 11500, "trailer": 10000}
    kinds = {(u.name, a.name): a.kind for u in c.units for a in u.axles}
    for key, load in kg(loads).items():
        assert load <= limits[kinds[key]] + 1.0, key
    for unit in c.units:
        for g in unit.axle_groups:
            group = sum(kg(loads)[(unit.name, n)] for n in g.axles)
            assert group <= (19000 if len(g.axles) == 2 else 24000) + 1.0, (unit.name, g.name)
    assert all(0 <= f / G <= 12000 for f in loads.couplings)


def test_three_ungrouped_axles_are_indeterminate(tmp_path):
    text = SHEET_4X2.replace("    axle_groups: [{name: tridem, axles: [a1, a2, a3]}]\n", "")
    with pytest.raises(
        SpecError,
        match=r"vehicle\.yaml: the static axle loads are indeterminate "
        r"\(6 supports .* for 4 balance equations\): put axles "
        r"that share load into axle_groups",
    ):
        static_axle_loads(load_vehicle(write(tmp_path, text)))


def test_a_dolly_on_a_hinged_drawbar_under_a_fifth_wheel_cannot_stand(tmp_path):
    text = (
        TWO_AXLE
        + """\
  - name: dolly
    kind: dolly
    chassis: {kind: rigid, length: 4.0}
    axles:
      - {name: d1, x: 3.0, include: MODULES/trailer_axle.yaml}
  - name: semi
    kind: semitrailer
    chassis: {kind: rigid, length: 12.0}
    axles:
      - {name: s1, x: 10.0, include: MODULES/trailer_axle.yaml}
couplings:
  - {kind: drawbar, towing: truck, towed: dolly, x_towing: 7.9, x_towed: 0.0, height: 0.9,
     hinged_at_towed: true}
  - {kind: fifth_wheel, towing: dolly, towed: semi, x_towing: 3.0, x_towed: 1.0,
     height: 1.15, roll_stiffness: 3.0e6}
"""
    )
    with pytest.raises(
        SpecError,
        match=r"the combination cannot stand: 5 supports and coupling "
        r"loads for 6 balance equations",
    ):
        static_axle_loads(load_vehicle(write(tmp_path, text)))
    rigid_bar = text.replace("hinged_at_towed: true", "hinged_at_towed: false")
    loads = static_axle_loads(load_vehicle(write(tmp_path, rigid_bar)))
    assert math.fsum(2 * a.fz_left for a in loads.axles) == pytest.approx(loads.weight, 1e-12)


def test_a_kingpin_over_the_tridem_centre_leaves_the_trailer_free_in_pitch(tmp_path):
    text = SHEET_4X2.replace("x_towed: 1.60", "x_towed: 9.23")
    with pytest.raises(
        SpecError,
        match=r"cannot stand: the supports of a unit do not hold it "
        r"in pitch",
    ):
        static_axle_loads(load_vehicle(write(tmp_path, text)))


def test_an_axle_that_lifts_off_is_an_error(tmp_path):
    text = TWO_AXLE.replace("cg: [3.0, 0.0, 1.2]", "cg: [7.9, 0.0, 1.2]")
    with pytest.raises(
        SpecError,
        match=r"vehicle\.yaml: axles lift off in the static state: "
        r"truck\.front",
    ):
        static_axle_loads(load_vehicle(write(tmp_path, text)))


@pytest.fixture(scope="module")
def two_axle(tmp_path_factory) -> Combination:
    return load_vehicle(write(tmp_path_factory.mktemp("statics"), TWO_AXLE))


@settings(max_examples=60, deadline=None)
@given(
    masses=st.lists(st.tuples(st.floats(1.0, 2e4), st.floats(0.0, 8.0)), min_size=1, max_size=6),
    front=st.floats(0.0, 3.0),
    wheelbase=st.floats(1.0, 5.0),
)
def test_any_two_axle_unit_balances_force_and_moment_or_lifts_off(
    two_axle, masses, front, wheelbase
):
    data = two_axle.model_dump()
    unit = data["units"][0]
    unit["masses"] = [
        {"name": f"m{i}", "mass": m, "cg": [x, 0.0, 1.0], "box": [1.0, 1.0, 1.0]}
        for i, (m, x) in enumerate(masses)
    ]
    unit["axles"][0]["x"], unit["axles"][1]["x"] = front, front + wheelbase
    mass = math.fsum([m for m, _ in masses]) + 1500.0 + 500.0 + 1000.0
    moment = (
        math.fsum(m * x for m, x in masses)
        + 1500.0 * 1.5
        + 500.0 * front
        + 1000.0 * (front + wheelbase)
    )
    try:  # the balance is the point here, not whether the shipped springs sag too far under it
        with allowing(["suspension_load"]):
            loads = static_axle_loads(Combination.model_validate(data))
    except SpecError as err:
        assert not front < moment / mass < front + wheelbase and "lift off" in str(err)
        return
    a, b = loads.axles
    assert 2 * (a.fz_left + b.fz_left) == pytest.approx(mass * G, rel=1e-9)
    assert 2 * (a.fz_left * front + b.fz_left * (front + wheelbase)) == pytest.approx(
        moment * G, rel=1e-9
    )
