"""Two independent paths, one answer: the steady model (:mod:`truckdyn.steady`) against the
time simulation's quasi-static ramp steer (the shipped ``ramp_steer_rollover``: 60 km/h,
2 deg/s of steering wheel, friction scale 2) on the same vehicle, the reference tractor
semi-trailer with rigid chassis, and (at the end) with its shipped lumped chassis.

The ramp's lateral acceleration is the trailer's: its CG accelerometer (body axes, gravity
included) less g sin φ cos θ, over cos φ (φ roll, θ pitch): the CG's acceleration across the
unit's heading, the a_y the steady model applies. Not v·ψ̇: the trailer's body sideslip β
grows through the ramp (tyre slip), so v·ψ̇ = a_y − v β̇ reads high (2.3 % at 0.1 g, 2.7 % at
0.3 g, 3.7 % at 0.35 g at this rate; more at faster ones). SRT on the ramp is the PBS
reading (docs/standards.md): a_y where the trailer's load transfer ratio (all its wheels) reaches
1; the steady model's SRT is the loss of its stable equilibrium, a little after the last
trailer axle lifts. Angles in rad, accelerations in m/s² (g in the SRT).

What the run has and the steady model leaves out, each worth about 0.003 g of SRT in
opposite directions: the propshaft torque that holds the speed against the tyres'
cornering drag (0.5, 1.9, 2.8 kN m at 0.1, 0.3, 0.35 g; it rolls the tractor's sprung mass
right side down in this left turn: the tractor rolls 1.7 % more than the steady model's at
0.3 g, 0.2 % more once that torque is put on the steady model, whose SRT 3 kN m lowers by
0.0031 g), and lateral forces shared by the axles' slip rather than as the loads are (at
0.3 g the tridem's rear axle carries 1.11, its front one 0.84 times its share and the
kingpin 1.06: the rear axle lifts first, 0.354 against 0.359 g for the front one; that
split on the steady model raises its SRT by 0.0022 g).
"""

import numpy as np
import pytest

from truckdyn.analysis.metrics import load_transfer_ratio, static_rollover_threshold_from_ramp
from truckdyn.constants import G
from truckdyn.describe.manoeuvre import find_manoeuvre
from truckdyn.describe.vehicle import load_vehicle, shipped_vehicle, with_chassis
from truckdyn.run import prepare, simulate
from truckdyn.steady.model import SteadyModel, steady_state
from truckdyn.steady.rollover import rollover_threshold

TRAILER_AXLES = ("axle1", "axle2", "axle3")


def trailer_ay(r) -> np.ndarray:
    """The trailer CG's lateral acceleration (m/s²) across its heading, from its
    accelerometer."""
    roll, pitch = r["trailer.chassis.cg.roll"], r["trailer.chassis.cg.pitch"]
    return (r["trailer.chassis.cg.ay"] - G * np.sin(roll) * np.cos(pitch)) / np.cos(roll)


def ramp_with(kinds: dict[str, str]):
    """The reference 4x2 with these chassis kinds, its steady model and its ramp run."""
    c = with_chassis(load_vehicle(shipped_vehicle("tractor_semitrailer_4x2")), kinds)
    r = simulate(prepare(c), find_manoeuvre("ramp_steer_rollover"), output_rate_hz=20.0)
    return c, SteadyModel(c), r


@pytest.fixture(scope="module")
def ramp():
    return ramp_with({"tractor": "rigid", "trailer": "rigid"})


@pytest.mark.parametrize("ay_g", [0.1, 0.2, 0.3, 0.35])
def test_trailer_roll_of_the_ramp_steer_matches_the_steady_model(ramp, ay_g):
    """Within 2 % up to 0.35 g (measured: −0.4, +0.4, +0.6, +0.8 % at 0.1, 0.2, 0.3,
    0.35 g); the trailer's inner wheels lift from 0.354 g on the ramp, at 0.358 g in the
    steady model, and beyond that the roll runs away on both paths."""
    c, model, r = ramp
    ay = trailer_ay(r)
    i = int(np.argmax(ay > ay_g * G))
    steady = steady_state(c, ay[i], model=model).roll("trailer", [5.0])[0]
    assert r["trailer.chassis.cg.roll"][i] == pytest.approx(steady, rel=0.02)


def test_the_ramp_steer_rolls_the_trailer_over_without_sliding(ramp):
    """The ramp measures a rollover, not a slide: the trailer's body sideslip stays small
    up to the moment all its inner wheels have lifted."""
    _, _, r = ramp
    assert r.info.status == "rollover"
    ltr = load_transfer_ratio(
        [r[f"trailer.{a}.left.fz"] for a in TRAILER_AXLES],
        [r[f"trailer.{a}.right.fz"] for a in TRAILER_AXLES],
    )
    i = int(np.argmax(ltr >= 1.0))
    beta = np.arctan2(r["trailer.chassis.cg.vy"], r["trailer.chassis.cg.vx"])
    assert i > 0 and np.abs(beta[:i]).max() < np.radians(8.0)


def test_srt_of_the_ramp_steer_matches_the_steady_model(ramp):
    """SRT within 0.01 g; and the like-for-like reading, the a_y at which the trailer's last
    inner wheels lift, within 0.005 g (measured: steady SRT 0.3594 g, its last lift-off
    0.3580 g; ramp 0.3592 g)."""
    c, model, r = ramp
    ltr = load_transfer_ratio(
        [r[f"trailer.{a}.left.fz"] for a in TRAILER_AXLES],
        [r[f"trailer.{a}.right.fz"] for a in TRAILER_AXLES],
    )
    dynamic = static_rollover_threshold_from_ramp(trailer_ay(r), ltr)
    steady = rollover_threshold(c, tilt_table=False, model=model)
    last_lift = max(g for unit, _, g in steady.lift_off if unit == "trailer")
    assert dynamic == pytest.approx(steady.srt_g, abs=0.01)
    assert dynamic == pytest.approx(last_lift, abs=0.005)


# ------------------------------------------------------------------ lumped chassis
# The shipped 4x2 as it is: lumped tractor (2 bodies) and trailer (3 equal bodies), on both
# paths the same torsion joints (GJ over the frame between the spans' midpoints: trailer 221
# and 221, tractor 256 kN m/rad), the same mass shares per body and the roll feedback about
# the neutral axis, where the joints are. The tractor's front body
# carries the engine, on which the propshaft torque reacts (its other end on the drive
# axle): on a lumped tractor it twists the frame (0.47, 0.86, 1.77 kN m at 0.1, 0.2,
# 0.3 g; on the steady model it brings the front body to +5.7, +3.5, +2.4 %).

LUMPED_BODIES = (
    "tractor.frame_1",
    "tractor.frame_2",
    "trailer.frame_1",
    "trailer.frame_2",
    "trailer.frame_3",
)


def _ramp(vm, index, sign: float):
    """The shipped ramp steer turning left (``sign`` 1) or right (−1): the result and every
    chassis body's roll (ZYX) at the output samples."""
    from truckdyn.describe.manoeuvre import load_manoeuvre
    from truckdyn.multibody import forward_kinematics

    man = load_manoeuvre(find_manoeuvre("ramp_steer_rollover"))
    steering = man.driver.steering.model_copy(
        update={"angle_deg": [[t, sign * a] for t, a in man.driver.steering.angle_deg]}
    )
    man = man.model_copy(update={"driver": man.driver.model_copy(update={"steering": steering})})
    rolls = []

    def record(view):
        k = forward_kinematics(view.vehicle.model, view.q, view.v)
        rolls.append([np.arctan2(k.R[i][2, 1], k.R[i][2, 2]) for i in index])

    r = simulate(vm, man, output_rate_hz=20.0, controller=record, controller_rate_hz=20.0)
    return r, np.array(rolls)[: len(r["trailer.chassis.cg.ay"])]


@pytest.fixture(scope="module")
def lumped_ramp():
    c = load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    vm = prepare(c)
    index = [vm.model.body_index(b) for b in LUMPED_BODIES]
    left, rolls = _ramp(vm, index, 1.0)
    right, rolls_right = _ramp(vm, index, -1.0)
    return c, SteadyModel(c), left, rolls, right, rolls_right


def _station(c, body: str) -> float:
    from truckdyn.assemble.statics import lumped_splits

    unit, name = body.split(".")
    u = c.unit(unit)
    edges = np.concatenate(([0.0], lumped_splits(u), [u.chassis.length]))
    k = int(name.split("_")[1]) - 1
    return 0.5 * (edges[k] + edges[k + 1])


@pytest.mark.parametrize("ay_g", [0.1, 0.2, 0.3])
def test_lumped_chassis_rolls_of_the_ramp_steer_match_the_steady_model(lumped_ramp, ay_g):
    """Every body of both units, the left and right ramps halved at the same |a_y|: the
    propshaft torque's roll (the same in both turns, which the steady model lacks) cancels.
    The trailer's within 4 %, its middle body within 6 % (measured −4.8, −5.4, −5.4 % at 0.1,
    0.2, 0.3 g: it carries the tridem's first axle, whose air springs share their load with
    the two under the rear body — the likely cause, not yet shown), the tractor's rear
    within 5 %, its front within 6 % (measured halved: +5.7, +3.7, +2.6 %; the left ramp
    alone +11.8, +7.3, +7.1 % since the trailer's rolling resistance raised the drive
    torque). What is left at the tractor's front is not the propshaft torque and is not
    explained yet."""
    c, model, r, rolls, r_right, rolls_right = lumped_ramp
    ay, ay_right = trailer_ay(r), -trailer_ay(r_right)
    i = int(np.argmax(ay > ay_g * G))
    k = int(np.argmax(ay_right > ay[i]))
    s = (ay[i] - ay_right[k - 1]) / (ay_right[k] - ay_right[k - 1])
    mirrored = rolls_right[k - 1] + s * (rolls_right[k] - rolls_right[k - 1])
    halved = 0.5 * (rolls[i] - mirrored)
    steady = steady_state(c, ay[i], model=model)
    # the trailer CG (6.80 m) is on the middle body
    assert r["trailer.chassis.cg.roll"][i] == pytest.approx(rolls[i, 3], abs=1e-12)
    # the lumped frame channels: the first and last body's roll from the joints' angles
    for unit, first, last in (("tractor", 0, 1), ("trailer", 2, 4)):
        assert r[f"{unit}.frame.front_roll"][i] == pytest.approx(rolls[i, first], abs=1e-12)
        assert r[f"{unit}.frame.rear_roll"][i] == pytest.approx(rolls[i, last], abs=1e-12)
        assert r[f"{unit}.frame.twist"][i] == pytest.approx(rolls[i, first] - rolls[i, last])
    for j, body in enumerate(LUMPED_BODIES):
        expected = steady.roll(body.split(".")[0], [_station(c, body)])[0]
        tol = {"tractor.frame_1": 0.06, "tractor.frame_2": 0.05, "trailer.frame_2": 0.06}.get(
            body, 0.04
        )
        assert halved[j] == pytest.approx(expected, rel=tol), body


def test_lumped_chassis_srt_of_the_ramp_steer_matches_the_steady_model(lumped_ramp):
    """Within 0.01 g (measured: ramp 0.3694 g, steady 0.3673 g; with the trailer split at
    4.143 and 6.687 m its tractor tipped over first and the ramp read 0.395 g). Near the
    threshold the
    tractor's inner drive wheel unloads and spins (open differential): the automatic
    gearbox shifted up three gears within 0.1 s there, dropping the drive torque for a
    second, and the ramp read 0.388 g, until a shift had to wait for the last one."""
    c, model, r, *_ = lumped_ramp
    ltr = load_transfer_ratio(
        [r[f"trailer.{a}.left.fz"] for a in TRAILER_AXLES],
        [r[f"trailer.{a}.right.fz"] for a in TRAILER_AXLES],
    )
    dynamic = static_rollover_threshold_from_ramp(trailer_ay(r), ltr)
    steady = rollover_threshold(c, tilt_table=False, model=model)
    assert dynamic == pytest.approx(steady.srt_g, abs=0.01)
