"""Ackermann steering (``steering.ackermann``, :mod:`truckdyn.run.inputs`): at A = 1 the
steered wheels' angles satisfy the Ackermann condition cot δ_o − cot δ_i = e / l (e the
kingpin track, l the wheelbase to the unit's unsteered axles), at A = 0 they are parallel,
between they blend linearly; and in a low-speed turn full Ackermann takes out the fight
between the two steered tyres that parallel steer has."""

import math

import numpy as np
import pytest

from truckdyn.describe.manoeuvre import Manoeuvre
from truckdyn.describe.vehicle import load_vehicle, shipped_vehicle
from truckdyn.run import prepare, simulate
from truckdyn.run.inputs import wheel_angle
from truckdyn.run.simulation import input_arrays


def _with_ackermann(value: float, kingpin_track: float | None = None):
    c = load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    tractor = c.units[0]
    steer = tractor.axles[0]
    steering = steer.steering.model_copy(
        update={"ackermann": value, "kingpin_track": kingpin_track}
    )
    tractor = tractor.model_copy(
        update={"axles": [steer.model_copy(update={"steering": steering}), *tractor.axles[1:]]}
    )
    return prepare(c.model_copy(update={"units": [tractor, *c.units[1:]]}))


def _angles(vm, swa: float) -> tuple[float, float]:
    ia, _ = input_arrays(vm, 4e-3)
    a = vm.axles[0]
    return wheel_angle(ia, a.left[0], swa), wheel_angle(ia, a.right[0], swa)


@pytest.mark.parametrize("kingpin_track", [None, 1.80])
def test_full_ackermann_meets_the_ackermann_condition(kingpin_track):
    vm = _with_ackermann(1.0, kingpin_track)
    tractor = vm.combination.units[0]
    steer, drive = tractor.axles
    e = steer.track if kingpin_track is None else kingpin_track
    ratio = steer.steering.ratio
    for sign in (1.0, -1.0):
        for road_deg in (1.0, 10.0, 25.0):
            left, right = _angles(vm, sign * math.radians(road_deg) * ratio)
            inner, outer = (left, right) if sign > 0 else (-right, -left)
            assert inner > outer > 0.0
            assert 1 / math.tan(outer) - 1 / math.tan(inner) == pytest.approx(
                e / (drive.x - steer.x), rel=1e-12
            )
            # the reference angle is the one midway: cot δ = (cot δ_o + cot δ_i) / 2
            assert (1 / math.tan(outer) + 1 / math.tan(inner)) / 2 == pytest.approx(
                1 / math.tan(math.radians(road_deg)), rel=1e-12
            )


def test_parallel_steer_and_the_blend():
    swa = math.radians(15.0) * 20.0
    parallel = _angles(_with_ackermann(0.0), swa)
    full = _angles(_with_ackermann(1.0), swa)
    half = _angles(_with_ackermann(0.5), swa)
    assert parallel == pytest.approx((math.radians(15.0),) * 2, rel=1e-12)
    assert half == pytest.approx(
        tuple(0.5 * (p + f) for p, f in zip(parallel, full, strict=True)), rel=1e-12
    )
    # the inner wheel stops at max_angle_deg
    limit = math.radians(_with_ackermann(1.0).combination.units[0].axles[0].steering.max_angle_deg)
    assert _angles(_with_ackermann(1.0), math.radians(44.0) * 20.0)[0] == limit


def test_full_ackermann_takes_out_the_steered_tyres_fight_at_low_speed():
    """5 km/h, road-wheel angle 15° (R ≈ 11 m): with parallel steer the inner tyre runs at
    the larger slip angle and the outer one is dragged the other way; the two tyres'
    lateral forces differ by far more than with Ackermann geometry."""
    man = Manoeuvre.model_validate(
        {
            "schema_version": 1,
            "name": "slow_turn",
            "duration": 30.0,
            "initial_speed": 1.3889,
            "driver": {
                "steering": {"kind": "table", "angle_deg": [[0.0, 0.0], [5.0, 0.0], [10.0, 300.0]]},
                "pedals": {"kind": "speed_controller", "speed": [[0.0, 1.3889]]},
            },
            "output_rate_hz": 20.0,
        }
    )
    fight = {}
    for value in (0.0, 1.0):
        r = simulate(_with_ackermann(value), man)
        assert r.info.status == "success"
        tail = r["time"] > 20.0
        fight[value] = np.mean(r["tractor.steer.left.fy"][tail] - r["tractor.steer.right.fy"][tail])
    assert abs(fight[1.0]) < 0.2 * abs(fight[0.0])
