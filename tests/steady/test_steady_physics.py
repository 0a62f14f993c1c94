"""The steady-state model against closed forms (docs/standards.md), conservation and symmetry."""

import math

import numpy as np
import pytest
from steady_vehicles import CG_HEIGHT, ROLL_CENTRE, SPRUNG_MASS, TRACK, cabin

from truckdyn.assemble.statics import lumped_splits, mass_properties
from truckdyn.constants import G
from truckdyn.describe.vehicle import load_vehicle, shipped_vehicle, with_chassis
from truckdyn.steady.rollover import rollover_threshold
from truckdyn.steady.solve import equilibrium, steady_state
from truckdyn.steady.vehicle import SteadyVehicle

SPRING = 2.0e5  # N/m per side, spacing 1.0 m
ANTI_ROLL = 4.0e5  # N m/rad per axle
ROLL_STIFFNESS = 2 * (SPRING * 1.0**2 / 2 + ANTI_ROLL)  # both axles, about the roll centres


def _roll_rate(g_vertical: float = G) -> float:
    """Sprung-mass roll per g of lateral acceleration (rad/g), roll feedback included."""
    w = SPRUNG_MASS * g_vertical * (CG_HEIGHT - ROLL_CENTRE)
    return SPRUNG_MASS * G * (CG_HEIGHT - ROLL_CENTRE) / (ROLL_STIFFNESS - w)


@pytest.mark.parametrize("chassis", ["rigid", "lumped", "beam"])
def test_rigid_vehicle_rolls_over_at_track_over_twice_the_cg_height(truck, chassis):
    c = truck(spring=1e10, anti_roll=1e12, tyre_stiffness=1e11, chassis=chassis, gj=1e12)
    h = mass_properties(c.units[0]).cg[2]
    r = rollover_threshold(c)
    assert r.srt_g == pytest.approx(TRACK / (2 * h), rel=5e-3)
    # tilt table = steady turn to first order: for a rigid vehicle tan θ is the SRT
    assert math.tan(math.radians(r.tilt_table_deg)) == pytest.approx(r.srt_g, rel=5e-3)
    if chassis == "rigid":  # equal axles lift together at the threshold
        assert [v for *_, v in r.lift_off] == pytest.approx([r.srt_g] * 2, abs=1e-3)


def test_compliant_suspension_matches_the_closed_form(truck):
    c = truck(spring=SPRING, anti_roll=ANTI_ROLL, tyre_stiffness=1e11)
    h = mass_properties(c.units[0]).cg[2]
    closed = (TRACK / 2) / (h + (h - ROLL_CENTRE) * _roll_rate())
    r = rollover_threshold(c)
    assert r.srt_g == pytest.approx(closed, rel=1e-2)
    # and the roll angle on the way, against the roll rate itself
    s = steady_state(c, 0.2 * G)
    assert s.units[0].roll == pytest.approx(0.2 * _roll_rate(), rel=1e-2)


def test_tilt_table_matches_its_closed_form_and_the_steady_turn_to_first_order(truck):
    c = truck(spring=SPRING, anti_roll=ANTI_ROLL, tyre_stiffness=1e11)
    h = mass_properties(c.units[0]).cg[2]
    theta = 0.5
    for _ in range(50):  # tan θ = (T/2) / (h + (h - h_r) R_φ(g cos θ)), R_φ per tan θ
        rate = _roll_rate(G * math.cos(theta)) * math.cos(theta)
        theta = math.atan((TRACK / 2) / (h + (h - ROLL_CENTRE) * rate))
    r = rollover_threshold(c)
    assert math.radians(r.tilt_table_deg) == pytest.approx(theta, rel=1e-2)
    tilt = math.tan(math.radians(r.tilt_table_deg))
    assert 0.0 < tilt - r.srt_g < r.srt_g * math.radians(r.tilt_table_deg) ** 2


@pytest.mark.parametrize("name", ["tractor_semitrailer_4x2", "truck_full_trailer", "b_double"])
def test_tilt_table_and_steady_turn_agree_to_first_order_on_shipped_vehicles(name):
    r = rollover_threshold(load_vehicle(shipped_vehicle(name)))
    theta = math.radians(r.tilt_table_deg)
    assert abs(math.tan(theta) - r.srt_g) < r.srt_g * theta**2


def test_zero_roll_at_zero_lateral_acceleration_of_a_symmetric_vehicle():
    c = load_vehicle(shipped_vehicle("truck_full_trailer"))
    vehicle = SteadyVehicle(c)
    start = np.random.default_rng(1).normal(0.0, 0.01, vehicle.n)  # off the static state
    q = equilibrium(vehicle, 0.0, q0=start)
    from truckdyn.steady.results import result_of

    r = result_of(vehicle, q, 0.0)
    assert max(np.max(np.abs(u.roll)) for u in r.units) < 1e-9
    assert np.max(np.abs(r.ltr())) < 1e-9


def test_a_right_turn_mirrors_a_left_turn():
    c = load_vehicle(shipped_vehicle("flatbed"))
    left, right = steady_state(c, 0.25 * G), steady_state(c, -0.25 * G)
    for a, b in zip(left.units, right.units, strict=True):
        assert b.roll == pytest.approx(-a.roll, abs=1e-10)
    assert right.axle_loads()[:, ::-1] == pytest.approx(left.axle_loads(), rel=1e-9)


def test_tyre_loads_carry_the_weight_in_any_turn():
    c = load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    vehicle = SteadyVehicle(c)
    for ay in (0.1, 0.3, 0.36):  # bump stops and lift-off near the end (SRT 0.367 g)
        r = steady_state(c, ay * G, compiled=vehicle)
        assert r.axle_loads().sum() == pytest.approx(vehicle.weight, rel=1e-9)


def test_radius_and_speed_give_the_same_turn():
    c = load_vehicle(shipped_vehicle("flatbed"))
    a = steady_state(c, 20.0**2 / 250.0)
    b = steady_state(c, radius=250.0, speed=20.0)
    assert b.axle_loads() == pytest.approx(a.axle_loads(), rel=1e-12)


def test_a_very_stiff_beam_is_the_rigid_chassis():
    c = load_vehicle(shipped_vehicle("flatbed"))
    trailer = c.unit("trailer")
    stiff = trailer.chassis.model_copy(update={"GJ": 1e12, "EI_vertical": 1e14, "EI_lateral": 1e14})
    units = [c.units[0], trailer.model_copy(update={"chassis": stiff})]
    beam = c.model_copy(update={"units": units})
    rigid = with_chassis(beam, {"trailer": "rigid"})
    # at 0.18 g, 58 % of the flatbed's SRT of 0.31 g (near lift-off the inner wheels' small
    # loads would compare the two models' lift-off points instead)
    rb, rr = steady_state(beam, 0.18 * G), steady_state(rigid, 0.18 * G)
    # 1 %: the beam's roll feedback acts about the roll axis through the roll centres and
    # the kingpin, the rigid body's about the neutral axis with the loads its roll centres
    # carry at their heights (roll and axle loads 0.7 % apart on the flatbed)
    assert rb.unit("trailer").roll == pytest.approx(rr.unit("trailer").roll, rel=1e-2)
    assert rb.axle_loads() == pytest.approx(rr.axle_loads(), rel=1e-2)


def test_lumped_joints_follow_gj_over_the_frame_between_the_spans_midpoints():
    # the curtain-sider in equal thirds of 13.6 m: span midpoints 2.267, 6.8, 11.333 m, so
    # each joint spans 4.533 m; the 4x2 tractor split at 3.34 of 6.24: midpoints 1.67, 4.79 m
    from truckdyn.assemble import build_vehicle

    c = load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    vehicle = SteadyVehicle(c)
    tractor, trailer = vehicle.chassis
    assert list(lumped_splits(trailer.unit)) == pytest.approx([13.6 / 3, 2 * 13.6 / 3])
    k = -trailer.K_el[2, 3], -trailer.K_el[3, 4], -tractor.K_el[2, 3]
    assert k == pytest.approx((1.0e6 / (13.6 / 3), 1.0e6 / (13.6 / 3), 8.0e5 / 3.12), rel=1e-9)
    # the time simulation's torsion joints are the same springs
    vm = build_vehicle(c)
    joints = ["trailer.frame_2", "trailer.frame_3", "tractor.frame_2"]
    from_tree = [float(vm.tree.arrays.stiffness[vm.tree.v_slice(j)][0]) for j in joints]
    assert from_tree == pytest.approx(k, rel=1e-12)


def test_a_lumped_chassis_with_stiff_joints_is_the_rigid_chassis():
    c = load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    stiff = c.model_copy(
        update={
            "units": [
                u.model_copy(update={"chassis": u.chassis.model_copy(update={"GJ": 1e13})})
                for u in c.units
            ]
        }
    )
    assert [u.chassis.kind for u in stiff.units] == ["lumped", "lumped"]
    rigid = with_chassis(stiff, {"tractor": "rigid", "trailer": "rigid"})
    lumped_vehicle, rigid_vehicle = SteadyVehicle(stiff), SteadyVehicle(rigid)
    for ay in (0.1, 0.3):
        rl = steady_state(stiff, ay * G, compiled=lumped_vehicle)
        rr = steady_state(rigid, ay * G, compiled=rigid_vehicle)
        for u in ("tractor", "trailer"):
            assert rl.roll(u, [0.5, 5.0, 6.0]) == pytest.approx(
                rr.roll(u, [0.5, 5.0, 6.0]), rel=1e-5
            )
        assert rl.axle_loads() == pytest.approx(rr.axle_loads(), rel=1e-6)
    srt = [
        rollover_threshold(x, tilt_table=False, compiled=m).srt_g
        for x, m in ((stiff, lumped_vehicle), (rigid, rigid_vehicle))
    ]
    assert srt[0] == pytest.approx(srt[1], abs=2e-4)


def test_the_beam_solved_on_its_mounts_reproduces_the_condensed_solution():
    # the beam re-solved with its mounts at the model's displacements puts, at every mount,
    # the roll the model has there and reactions equal to the mount forces of its elements
    c = load_vehicle(shipped_vehicle("flatbed"))
    vehicle = SteadyVehicle(c)
    r = steady_state(c, 0.3 * G, compiled=vehicle)
    beam = vehicle.chassis[1]
    u = r.q[beam.start : beam.start + beam.n]
    assert r.roll("trailer", beam.mounts) == pytest.approx(u[1::2], abs=1e-12)
    reactions = beam._reactions(u, gravity=1.0, lateral=0.3 * G)
    f, _ = vehicle.forces(r.q)
    from_elements = vehicle.A[:, beam.start : beam.start + beam.n].T @ -f
    k_arb = vehicle.K_el[beam.start : beam.start + beam.n, :] @ r.q - beam.K_el @ u
    roll = reactions[1::2]
    assert roll == pytest.approx((from_elements - k_arb)[1::2], rel=1e-6, abs=1.0)


def test_a_spring_table_of_the_same_rate_gives_the_same_turn(truck):
    linear = steady_state(truck(spring=SPRING, anti_roll=ANTI_ROLL, tyre_stiffness=1e7), 2.0)
    table = steady_state(
        truck(spring=SPRING, anti_roll=ANTI_ROLL, tyre_stiffness=1e7, table=True), 2.0
    )
    assert table.units[0].roll == pytest.approx(linear.units[0].roll, rel=1e-12)
    assert table.axle_loads() == pytest.approx(linear.axle_loads(), rel=1e-12)


def test_bump_stops_engage_where_the_outer_spring_reaches_its_clearance(truck):
    bump = 0.01  # m; springs 0.5 m either side, tyres rigid: compression = 0.5 × roll
    c = truck(spring=SPRING, anti_roll=ANTI_ROLL, tyre_stiffness=1e11, bump=bump)
    engage = bump / (0.5 * _roll_rate())  # g
    kinks = np.array([p.s for p in rollover_threshold(c, tilt_table=False).ramp.points])
    assert np.min(np.abs(kinks - engage)) < 1e-3 * engage
    below = steady_state(c, 0.9 * engage * G).units[0].roll[0]
    above = steady_state(c, 1.2 * engage * G).units[0].roll[0]
    assert below == pytest.approx(0.9 * engage * _roll_rate(), rel=1e-2)
    assert above < 1.2 * engage * _roll_rate() * 0.99


def test_softer_tyres_roll_the_axles_and_lower_the_threshold(truck):
    stiff = rollover_threshold(
        truck(spring=SPRING, anti_roll=ANTI_ROLL, tyre_stiffness=1e11), tilt_table=False
    )
    soft = rollover_threshold(
        truck(spring=SPRING, anti_roll=ANTI_ROLL, tyre_stiffness=5e5), tilt_table=False
    )
    assert soft.srt_g < stiff.srt_g
    r = steady_state(truck(spring=SPRING, anti_roll=ANTI_ROLL, tyre_stiffness=5e5), 0.2 * G)
    # the axle rolls on its tyres by the roll moment they carry over their roll stiffness
    moment = (r.axles[0].fz_right - r.axles[0].fz_left) * TRACK / 2
    assert r.units[0].axle_roll[0] == pytest.approx(moment / (5e5 * TRACK**2 / 2), rel=1e-6)


def test_a_cabin_rolls_on_its_mounts_as_its_closed_form(truck):
    """A cabin on four corners (k at ±y) and a roll stiffness k_r, held laterally at its
    mounts' height, its CG h above them: on the chassis rolled by φ it rolls by
    θ = m (a_y + g φ) h / (4 k y² + k_r − m g h) on its mounts, and its CG's shift −θ h
    rolls the chassis further by m g h θ over the chassis' roll stiffness less its feedback."""
    m, h, k, y, k_r = 1000.0, 1.0, 2.5e4, 0.5, 5.0e4
    c = truck(
        spring=SPRING,
        anti_roll=ANTI_ROLL,
        tyre_stiffness=1e11,
        cabin=cabin(mass=m, height=h, corner_rate=k, half_spacing=y, roll_stiffness=k_r),
    )
    ay = 0.1 * G
    u = steady_state(c, ay).units[0]
    phi, theta = u.roll[0], u.modules["cabin"][3]
    assert theta == pytest.approx(
        m * (ay + G * phi) * h / (4 * k * y**2 + k_r - m * G * h), rel=1e-3
    )
    rigid = steady_state(c, ay, compiled=SteadyVehicle(c, suspended_modules=False)).units[0]
    sprung = mass_properties(c.units[0], sprung_only=True)
    k_net = ROLL_STIFFNESS - sprung.mass * G * (sprung.cg[2] - ROLL_CENTRE)
    assert phi - rigid.roll[0] == pytest.approx(m * G * h * theta / k_net, rel=1e-2)


def test_modules_on_very_stiff_mounts_are_the_rigid_ones():
    """The reference tractor's cabin and drive-line on mounts 10⁴ times stiffer: the
    model with them rigid on the chassis (SRT to 5e-4 g)."""
    c = with_chassis(
        load_vehicle(shipped_vehicle("tractor_semitrailer_4x2")),
        {"tractor": "rigid", "trailer": "rigid"},
    )
    f = 1.0e4
    tractor = c.unit("tractor")
    cab, dl = tractor.cabin, tractor.driveline

    def stiff(corner):
        return corner.model_copy(
            update={"spring": corner.spring.model_copy(update={"rate": corner.spring.rate * f})}
        )

    def bushes(pair):
        return pair.model_copy(
            update={k: getattr(pair, k) * f for k in ("vertical", "lateral", "longitudinal")}
        )

    cab = cab.model_copy(
        update={
            "front": stiff(cab.front),
            "rear": stiff(cab.rear),
            "front_pivots": cab.front_pivots.model_copy(
                update={k: getattr(cab.front_pivots, k) * f for k in ("lateral", "longitudinal")}
            ),
            "rear_lateral": cab.rear_lateral.model_copy(update={"rate": cab.rear_lateral.rate * f}),
            "roll_stiffness": cab.roll_stiffness * f,
        }
    )
    dl = dl.model_copy(
        update={"front_mounts": bushes(dl.front_mounts), "rear_mounts": bushes(dl.rear_mounts)}
    )
    units = [
        u.model_copy(update={"cabin": cab, "driveline": dl}) if u.name == "tractor" else u
        for u in c.units
    ]
    stiff_c = c.model_copy(update={"units": units})
    suspended = rollover_threshold(stiff_c, tilt_table=False).srt_g
    rigid = rollover_threshold(
        c, tilt_table=False, compiled=SteadyVehicle(c, suspended_modules=False)
    ).srt_g
    assert suspended == pytest.approx(rigid, abs=5e-4)
    # and on the shipped mounts the cabin's compliance lowers the threshold: on its
    # anti-roll tube it rolls about 0.2° per 0.1 g, its CG (1.3 t) shifting 3.3 mm per 0.1 g
    soft = rollover_threshold(c, tilt_table=False).srt_g
    assert rigid - 0.001 < soft < rigid - 1e-4


def test_load_sharing_air_springs_carry_equal_loads_on_a_twisting_chassis(truck):
    """A tandem whose axles stand under two bodies of a soft lumped chassis, no anti-roll
    bars: on steel springs (the group shares the static load only) the axles take unequal
    load transfer (0.33 and 0.19 at 0.1 g); on air springs, interconnected side by side as
    the time simulation builds them, the springs of a side carry equal forces, so the
    axles' LTRs are equal however the chassis twists (3.2° here)."""
    own = truck(
        spring=SPRING, anti_roll=0.0, tyre_stiffness=1e11, chassis="lumped", gj=2.0e5, shared=True
    )
    unit = own.units[0]  # the same group without levelling: steel springs, each its own
    axles = [
        a.model_copy(update={"suspension": a.suspension.model_copy(update={"levelling": None})})
        for a in unit.axles
    ]
    own = own.model_copy(update={"units": [unit.model_copy(update={"axles": axles})]})
    shared = truck(
        spring=SPRING, anti_roll=0.0, tyre_stiffness=1e11, chassis="lumped", gj=2.0e5, shared=True
    )
    a, b = steady_state(own, 0.1 * G), steady_state(shared, 0.1 * G)
    assert abs(a.ltr()[1] - a.ltr()[2]) > 0.01
    assert abs(b.units[0].twist) > math.radians(0.01)
    assert b.ltr()[1] == pytest.approx(b.ltr()[2], abs=1e-6)
