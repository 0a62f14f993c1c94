"""The step API: a host's loop reproduces ``simulate`` bit for bit (same compiled loop, same
inputs held over the same steps), rolls back exactly, keeps instances apart, and refuses bad
inputs with a message naming them."""

import numpy as np
import pytest

import truckdyn
from truckdyn.cosim import Cosim, CosimError
from truckdyn.describe.driver import Driver
from truckdyn.describe.manoeuvre import load_manoeuvre
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.run import prepare, simulate

H = 0.02  # s, the host's communication step: 5 internal steps of 4 ms
STRUT = "tractor.steer.left.spring"


@pytest.fixture(scope="module")
def vm():
    return prepare(shipped_vehicle("tractor_semitrailer_4x2"), "rigid")


@pytest.fixture(scope="module")
def lane_change():
    man = load_manoeuvre("double_lane_change_60kmh")
    return man.model_copy(update={"duration": 3.0})


def _inputs(t: float) -> dict:
    """A host's inputs at t: a steering sine and an active force on one strut."""
    return {
        "steering_wheel_angle": 0.6 * np.sin(2.0 * np.pi * 0.5 * t),
        "strut_forces": {STRUT: 3000.0 * np.sin(2.0 * np.pi * 1.5 * t)},
    }


def _host(cosim: Cosim, t_end: float, channels: list[str]) -> tuple[np.ndarray, np.ndarray]:
    times, rows = [], []
    while cosim.time < t_end - 1e-9:
        cosim.set_inputs(**_inputs(cosim.time))
        cosim.step(H)
        times.append(cosim.sample_time)
        rows.append(cosim.get(channels))
    return np.array(times), np.array(rows)


def test_a_host_loop_is_simulate_with_a_controller_bit_for_bit(vm, lane_change):
    """Every channel, every sample the host reads (the last internal step of each of its
    steps) equals simulate's, run with a controller at the host's rate returning the same
    inputs: the same compiled loop over the same steps (the bodies' pose quaternions up to
    their sign)."""
    reference = simulate(
        vm, lane_change, controller=lambda view: _inputs(view.t), controller_rate_hz=1.0 / H
    )
    cosim = Cosim(
        vm,
        road=lane_change.road,
        driver=lane_change.driver,
        initial_speed=lane_change.initial_speed,
    )
    assert cosim.dt == reference.info.solver["dt"]
    channels = sorted(cosim.channels())
    assert set(channels) == set(reference.channels)
    times, rows = _host(cosim, lane_change.duration, channels)
    index = np.round(times / cosim.dt).astype(int)
    assert np.array_equal(reference["time"][index], times)
    for k, name in enumerate(channels):
        if ".pose.q" in name:  # q and -q are one rotation: a run keeps the sign continuous
            assert np.array_equal(np.abs(rows[:, k]), np.abs(reference[name][index])), name
            continue
        assert np.array_equal(rows[:, k], reference[name][index]), name
    assert np.abs(reference["tractor.chassis.cg.ay"]).max() > 0.5  # it did turn


def test_rollback_reproduces_the_trajectory(vm):
    cosim = Cosim(vm, initial_speed=15.0)
    channels = ["tractor.chassis.cg.y", "tractor.chassis.cg.roll", "trailer.articulation"]
    _host(cosim, 0.5, channels)
    saved = cosim.state()
    first = _host(cosim, 1.5, channels)
    cosim.restore(saved)
    cosim.set_inputs(steering_wheel_angle=5.0)  # held inputs are part of the state too
    cosim.restore(saved)
    again = _host(cosim, 1.5, channels)
    assert np.array_equal(first[0], again[0]) and np.array_equal(first[1], again[1])
    assert np.abs(first[1][:, 0]).max() > 0.01  # m: it moved sideways


def test_two_instances_are_independent(vm):
    """Stepping one instance changes nothing in another of the same vehicle."""
    a, b = Cosim(vm, initial_speed=15.0), Cosim(vm, initial_speed=15.0)
    names = ["tractor.chassis.cg.y", "tractor.chassis.cg.yaw_rate"]
    b.set_inputs(steering_wheel_angle=-1.0)
    for _ in range(25):
        a.set_inputs(steering_wheel_angle=1.0)
        a.step(H)
        b.step(H)
    ya, yb = a.get(names), b.get(names)
    assert ya[1] > 0.05 and yb[1] < -0.05  # rad/s: turning left and right
    c = Cosim(vm, initial_speed=15.0)
    c.set_inputs(steering_wheel_angle=1.0)
    for _ in range(25):
        c.step(H)
    assert np.array_equal(c.get(names), ya)


def test_reset_starts_again_at_equilibrium(vm):
    cosim = Cosim(vm, initial_speed=10.0)
    start = cosim.state()
    cosim.set_inputs(steering_wheel_angle=1.0, brake=0.3)
    cosim.step(0.2)
    cosim.reset()
    assert cosim.time == 0.0
    for a, b in zip(cosim.state(), start, strict=True):
        assert np.array_equal(a, b)


def test_host_road_height_and_friction_reach_the_tyres(vm):
    """Parked (neutral, brakes on), a 5 cm rise under the steer axle's left wheel warps the
    tractor: that wheel and the diagonal drive wheel take load from the other two, and its
    spring is compressed (by 6 mm: the axle tilts, the frame twists); a friction of 0 under
    a wheel takes its side force away in a turn."""
    parked = Driver.model_validate(
        {"pedals": {"kind": "tables", "brake": [[0.0, 1.0]]}, "gear": [[0.0, 0]]}
    )
    flat, raised = Cosim(vm, driver=parked), Cosim(vm, driver=parked)
    raised.set_inputs(road_height={"tractor.steer.left": 0.05})
    names = [f"tractor.{a}.{s}.fz" for a in ("steer", "drive") for s in ("left", "right")]
    names.append("tractor.steer.left.suspension")
    for c in (flat, raised):
        c.step(3.0)
    change = raised.get(names) - flat.get(names)
    assert change[0] > 1000.0 and change[3] > 1000.0  # N: the loaded diagonal
    assert change[1] < -1000.0 and change[2] < -1000.0
    assert 0.002 < change[4] < 0.05  # m
    slippery = Cosim(vm, initial_speed=15.0)
    slippery.set_inputs(steering_wheel_angle=1.0, friction={"tractor.steer.left": 0.0})
    slippery.step(1.0)
    fy = slippery.get(["tractor.steer.left.fy", "tractor.steer.right.fy"])
    assert abs(fy[0]) < 1.0 < abs(fy[1])  # N


def test_road_wheel_angle_is_the_steering_wheel_angle_over_the_ratio(vm):
    ratio = vm.combination.units[0].axles[0].steering.ratio
    a, b = Cosim(vm, initial_speed=15.0), Cosim(vm, initial_speed=15.0)
    a.set_inputs(road_wheel_angle=0.02)
    b.set_inputs(steering_wheel_angle=0.02 * ratio)
    a.step(0.1)
    b.step(0.1)
    assert np.array_equal(a.get(["tractor.chassis.cg.ay"]), b.get(["tractor.chassis.cg.ay"]))


@pytest.mark.parametrize(
    ("inputs", "message"),
    [
        ({"steer": 1.0}, "unknown input"),
        ({"throttle": float("nan")}, "throttle: expected a finite number"),
        ({"strut_forces": {"nope": 1.0}}, "no strut 'nope'"),
        ({"strut_forces": {STRUT: float("inf")}}, "expected a finite force"),
        ({"road_height": {"tractor.steer.middle": 0.0}}, "no wheel"),
        ({"friction": {"tractor.steer.left": float("nan")}}, "friction"),
    ],
)
def test_bad_inputs_are_refused_by_name_and_change_nothing(vm, inputs, message):
    cosim = Cosim(vm, initial_speed=10.0)
    before = cosim.state()
    with pytest.raises(CosimError, match=message):
        cosim.set_inputs(**inputs)
    for a, b in zip(cosim.state(), before, strict=True):
        assert np.array_equal(a, b, equal_nan=True)


def test_a_step_not_a_whole_number_of_internal_steps_is_refused(vm):
    cosim = Cosim(vm)
    for h in (0.005, 0.0, -0.004, float("nan")):
        with pytest.raises(CosimError, match="whole number of internal steps"):
            cosim.step(h)
    assert cosim.time == 0.0
    with pytest.raises(CosimError, match="no channel"):
        cosim.get(["tractor.chassis.cg.nope"])


def test_the_curated_api_exports_it():
    assert truckdyn.Cosim is Cosim
