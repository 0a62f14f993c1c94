"""Assembled vehicles: equilibrium against the weight and the hand calculation, limit
identities between chassis kinds, symmetry, a quarter-car frequency, levelling, bad files."""

import json

import numpy as np
import pytest
import typer
from typer.testing import CliRunner

from truckdyn.assemble import build_vehicle, vehicle_info
from truckdyn.assemble.cli import vehicle_app
from truckdyn.assemble.elements import ST_CBAR
from truckdyn.constants import G
from truckdyn.describe.files import SpecError, read_yaml
from truckdyn.describe.vehicle import load_vehicle, shipped_vehicle, with_chassis
from truckdyn.tyres import load_tyre, radii, vertical_force
from truckdyn.tyres.params import P

SHIPPED = [
    "tractor_semitrailer_4x2",
    "flatbed",
    "tractor_semitrailer_6x4",
    "truck_full_trailer",
    "b_double",
]
MODULES = shipped_vehicle("flatbed").parent / "modules"

# a rigid two-axle unit, symmetric about its CG (bounce and pitch uncoupled), no damping
QUARTER = """\
schema_version: 1
units:
  - name: truck
    kind: rigid_truck
    chassis: {kind: rigid, length: 8.0}
    masses:
      - {name: body, mass: 12000.0, cg: [4.0, 0.0, 1.2], box: [6.0, 2.5, 2.0]}
    driveline: {include: MODULES/driveline_325kw_amt12.yaml, mount: [ENGINE, 0.0, 0.8],
                driven_axles: [rear]}
    axles:
      - {name: front, x: FRONT, include: MODULES/trailer_axle.yaml, DAMPER}
      - {name: rear, x: REAR, kind: drive, include: MODULES/trailer_axle.yaml, DAMPER}
"""
ZERO_DAMPER = (
    "suspension: {spring: {kind: linear, rate: 3.94e5}, spring_spacing: 1.30, "
    "damper: {kind: table, table: [[-1.0, 0.0], [1.0, 0.0]]}, damper_spacing: 1.0, "
    "bump_stops: {bump: 0.08, rebound: 0.08, rate: 2.0e6}, "
    "anti_roll_stiffness: 1.0e6, roll_centre_height: 0.70}"
)


def write(tmp_path, text, name="vehicle.yaml"):
    path = tmp_path / name
    path.write_text(text.replace("MODULES", str(MODULES)))
    return path


def two_axle(tmp_path, front=2.0, rear=6.0, damper=""):
    """The unit with its engine's CG at the body's, 4.0 m."""
    engine = 4.0 - read_yaml(MODULES / "driveline_325kw_amt12.yaml")["cg"][0]
    text = (
        QUARTER.replace("FRONT", str(front))
        .replace("REAR", str(rear))
        .replace("ENGINE", str(engine))
    )
    return write(tmp_path, text.replace(", DAMPER", damper))


@pytest.fixture(scope="module")
def reference():
    vm = build_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    return vm, vm.equilibrium()


@pytest.mark.parametrize("name", SHIPPED)
def test_every_shipped_vehicle_builds_and_stands_on_its_weight(name):
    vm = build_vehicle(shipped_vehicle(name))
    eq = vm.equilibrium()
    weight = vm.total_mass * G
    assert eq.max_acceleration < 1e-9
    assert abs(eq.tyre_loads().sum() - weight) < 1e-9 * weight
    assert vm.total_mass == pytest.approx(vm.static_loads.weight / G, rel=1e-12)


def test_the_reference_vehicle_has_the_degrees_of_freedom_of_model_md(reference):
    vm, _ = reference
    assert vm.dof == 45  # the reference's 44 and the engine's rotation (the drive-line)
    assert [u.chassis.kind for u in vm.units] == ["lumped", "lumped"]


def test_axle_loads_of_the_reference_vehicle_match_the_hand_calculation(reference):
    """Air springs of the tridem share their load, as the hand calculation assumes."""
    vm, eq = reference
    fz = eq.tyre_loads()
    for a, hand in zip(vm.axles, vm.static_loads.axles, strict=True):
        assert fz[list(a.left)].sum() == pytest.approx(hand.fz_left, rel=2e-5)
        assert fz[list(a.right)].sum() == pytest.approx(hand.fz_right, rel=2e-5)


def test_a_rigid_two_axle_unit_against_the_hand_calculation(tmp_path):
    """Axle heights at the tyres' loaded radii for the hand-calculated loads, so the unit
    stands level (a pitched unit moves its CG over the axles)."""
    vm = build_vehicle(two_axle(tmp_path, 1.5, 5.5))
    tyre = load_tyre(vm.combination.units[0].axles[0].tyre.path)
    heights = [float(radii(tyre, a.fz_left)["rl"][0]) for a in vm.static_loads.axles]
    text = two_axle(tmp_path, 1.5, 5.5).read_text()
    text = text.replace("x: 1.5,", f"x: 1.5, z: {heights[0]!r},").replace(
        "x: 5.5,", f"x: 5.5, z: {heights[1]!r},"
    )
    vm = build_vehicle(write(tmp_path, text, "level.yaml"))
    eq = vm.equilibrium()
    fz = eq.tyre_loads()
    engine = vm.combination.units[0].driveline
    mass = 12000.0 + engine.mass + 2 * 550.0
    moment = 12000.0 * 4.0 + engine.mass * (engine.mount[0] + engine.cg[0]) + 550.0 * (1.5 + 5.5)
    rear = G * (moment - mass * 1.5) / 4.0  # moments about the front axle, wheelbase 4 m
    assert fz[list(vm.axles[1].left + vm.axles[1].right)].sum() == pytest.approx(rear, rel=1e-5)
    assert fz.sum() == pytest.approx(mass * G, rel=1e-12)


def _with_chassis(name, **update):
    c = load_vehicle(shipped_vehicle(name))
    units = [u.model_copy(update={"chassis": u.chassis.model_copy(update=update)}) for u in c.units]
    return c.model_copy(update={"units": units})


def _without_lash(c):
    return c.model_copy(
        update={"couplings": [cp.model_copy(update={"lash_deg": 0.0}) for cp in c.couplings]}
    )


def test_a_lumped_chassis_with_stiff_torsion_joints_is_the_rigid_one():
    """Without the fifth wheel's lash: inside its dead band the trailer's roll rests on
    its own suspension alone, and the two equilibria there differ by round-off that the
    roll modes feel (0.1 %)."""
    rigid = build_vehicle(_without_lash(_with_chassis("tractor_semitrailer_4x2", kind="rigid")))
    stiff = build_vehicle(_without_lash(_with_chassis("tractor_semitrailer_4x2", GJ=1e12)))
    assert stiff.dof == rigid.dof + 3  # one torsion joint in the tractor, two in the trailer
    f_rigid = vehicle_info(rigid)
    f_stiff = vehicle_info(stiff)
    loads = [f for a in f_rigid["static_axle_loads"] for f in (a["fz_left"], a["fz_right"])]
    assert [
        f for a in f_stiff["static_axle_loads"] for f in (a["fz_left"], a["fz_right"])
    ] == pytest.approx(loads, rel=1e-6)
    low = [m["frequency_hz"] for m in f_rigid["modes"] if m["frequency_hz"] < 5.0]
    stiff_low = [m["frequency_hz"] for m in f_stiff["modes"]][: len(low)]
    assert stiff_low == pytest.approx(low, rel=5e-4)


def test_a_symmetric_vehicle_on_a_flat_road_has_no_lateral_response(parked):
    """A vertical push on the trailer's centre line for 3 s: nothing leaves the symmetry
    plane (every right tyre is the mirror image of its left one) but round-off. The vehicle
    is the reference without its drive-line: the idling engine's spin and torque about x are
    the one thing not mirrored (with them, the tractor rolls at up to 6e-4 rad/s)."""
    c = load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    tractor = c.units[0].model_copy(update={"driveline": None})
    vm = build_vehicle(c.model_copy(update={"units": [tractor, *c.units[1:]]}))
    run = parked(vm, 3.0, {"trailer.frame_2": (0.0, 0.0, -3.0e4, 0.0, 0.0, 0.0)})
    assert run.result.info.status == "success"
    lateral = [
        k
        for k, n in enumerate(vm.tree.v_names)
        if n.endswith((".vy", ".wx", ".wz", ".roll_rate", ".yaw_rate"))
        or (n.endswith(".rate") and ("frame" in n or "roll" in n))
    ]
    assert np.abs(run.v).max() > 1e-2  # it did move vertically
    assert np.abs(run.v[:, lateral]).max() < 1e-9 * np.abs(run.v).max()


def _tyre_rate(tyre, fz):
    """dFz/dρ of the tyre's vertical model at load fz (central difference)."""
    lo, hi = 0.0, 0.2
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if vertical_force(tyre, mid)[0] < fz else (lo, mid)
    h = 1e-6
    return (vertical_force(tyre, lo + h)[0] - vertical_force(tyre, lo - h)[0]) / (2 * h)


def test_bounce_and_axle_hop_frequencies_of_a_quarter_car(tmp_path):
    """Symmetric two-axle unit without dampers: its bounce and in-phase axle-hop modes are
    the two-mass quarter car's, sprung mass on 4 springs, unsprung on 4 tyres."""
    vm = build_vehicle(two_axle(tmp_path, 2.0, 6.0, damper=", " + ZERO_DAMPER))
    info = vehicle_info(vm)
    axle = vm.combination.units[0].axles[0]
    tyre = load_tyre(axle.tyre.path)
    kt = 4.0 * _tyre_rate(tyre, vm.total_mass * G / 4.0)
    ks = 4.0 * axle.suspension.spring.rate
    mu = 2.0 * axle.unsprung_mass
    ms = vm.total_mass - mu
    K = np.array([[ks, -ks], [-ks, ks + kt]])
    M = np.diag([ms, mu])
    closed = np.sqrt(np.linalg.eigvals(np.linalg.solve(M, K)).real) / (2 * np.pi)
    found = np.array([m["frequency_hz"] for m in info["modes"]])
    for f in closed:
        assert np.abs(found - f).min() < 0.01 * f, (f, found)
    assert tyre.params[P.VERTICAL_DAMPING] >= 0.0


def test_levelling_restores_the_ride_height_after_a_load_change(reference, parked):
    vm, _ = reference
    run = parked(vm, 40.0, {"trailer.frame_3": (0.0, 0.0, -2.0e4, 0.0, 0.0, 0.0)}, rate=10.0)
    k = vm.strut_names.index("trailer.axle2.left.spring")  # 2 t more payload at the rear
    sag = run.struts[run.t.searchsorted(1.0), k, ST_CBAR]
    assert sag > 2e-3  # the springs gave way first
    assert abs(run.struts[-1, k, ST_CBAR]) < 0.05 * sag


def test_an_axle_too_light_for_its_wheels_is_named(tmp_path):
    path = write(
        tmp_path,
        QUARTER.replace("FRONT", "2.0")
        .replace("REAR", "6.0")
        .replace("ENGINE", "2.0")
        .replace(", DAMPER", ", unsprung_mass: 200.0", 1)
        .replace(", DAMPER", ""),
    )
    with pytest.raises(SpecError, match=r"truck\.axles\.front: unsprung_mass 200 kg"):
        build_vehicle(path)


def test_a_lumped_span_with_only_the_frame_line_mass_is_named():
    """The flatbed's middle span (4.143–6.687 m) carries only the rails' line mass, which has
    no roll inertia: a SpecError naming the span, not the tree's positive-definite check."""
    c = load_vehicle(shipped_vehicle("flatbed"))
    lumped = with_chassis(c, {"trailer": "lumped"})
    with pytest.raises(
        SpecError,
        match=r"trailer\.chassis: the span 4\.143–6\.687 m carries no "
        r"mass with a positive inertia",
    ):
        build_vehicle(lumped)


def test_a_lumped_span_without_mass_is_named():
    lumped = load_vehicle(shipped_vehicle("flatbed")).units[0].chassis.lumped
    c = _with_chassis(
        "flatbed", mass_per_length=0.0, lumped=lumped.model_copy(update={"split_stations": [6.2]})
    )
    with pytest.raises(SpecError, match=r"tractor\.chassis: the span 6\.2–6\.24 m carries no mass"):
        build_vehicle(c)


def test_vehicle_info_json_has_exactly_the_issue_keys(tmp_path):
    app = typer.Typer()
    app.add_typer(vehicle_app, name="vehicle")
    out = tmp_path / "info.json"
    res = CliRunner().invoke(app, ["vehicle", "info", "flatbed", "--json", str(out)])
    assert res.exit_code == 0, res.output
    data = json.loads(out.read_text())
    assert set(data) == {"dof", "total_mass", "units", "static_axle_loads", "modes"}
    assert set(data["units"][0]) == {"name", "mass", "chassis"}
    assert set(data["static_axle_loads"][0]) == {"unit", "axle", "fz_left", "fz_right"}
    assert set(data["modes"][0]) == {"frequency_hz", "damping_ratio", "label"}
    freqs = [m["frequency_hz"] for m in data["modes"]]
    assert freqs == sorted(freqs) and freqs[0] > 0.01
    bad = CliRunner().invoke(app, ["vehicle", "info", str(tmp_path / "missing.yaml")])
    assert bad.exit_code == 2 and "missing.yaml" in bad.output


def test_a_tyre_fitted_in_braking_only_also_drives_in_the_vehicle(reference):
    """The trailer's G275 file is valid for κ in [−0.8, 0] (KPUMAX = 0); its limit checks
    would clip every positive slip to no force. The vehicle widens the range to ±0.8, so a
    trailer wheel rolled back against its brake pushes: Fx(+κ) ≈ −Fx(−κ) (PEX4 is small)."""
    from truckdyn.tyres.kernel import steady
    from truckdyn.tyres.mf import LIMITS

    vm, _ = reference
    t = vm.tyre_names.index("trailer.axle1.left")
    ea = vm.elements
    row = ea.ty_params[t]
    file_row = vm.tyre_models[t].params
    assert file_row[P.KPUMAX] == 0.0 and row[P.KPUMAX] == -file_row[P.KPUMIN] == 0.8
    out = np.zeros((2, 12))

    def fx(params, kappa):
        one = np.array([1.0])
        steady(
            np.stack([params]),
            ea.ty_kind[t : t + 1],
            ea.ty_version[t : t + 1],
            np.array([LIMITS]),
            np.array([0]),
            3.5e4 * one,
            kappa * one,
            0.0 * one,
            0.0 * one,
            10.0 * one,
            np.nan * one,
            one,
            out,
        )
        return out[0, 0]

    assert fx(file_row, 0.05) == fx(file_row, 0.0)
    assert fx(row, 0.05) > 0.25 * 3.5e4
    assert fx(row, 0.05) == pytest.approx(-fx(row, -0.05), rel=0.1)
