"""Every shipped manoeuvre on every shipped vehicle (as shipped: their own chassis kinds),
each cut to its first few seconds (``model_copy(duration=...)``) so the whole set stays
cheap: the run ends as it should (success; success or rollover for the manoeuvres that
may roll a vehicle), every channel is finite, and the manoeuvre did what it is for in that
time (the speed rises, falls or holds, the vehicle turns, the bump lifts a wheel)."""

from functools import cache

import numpy as np
import pytest

from truckdyn.describe.manoeuvre import load_manoeuvre, shipped_manoeuvre, shipped_manoeuvres
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.run import prepare, simulate

VEHICLES = sorted(p.stem for p in shipped_vehicle("x").parent.glob("*.yaml"))
MAY_ROLL = {"ramp_steer_rollover", "steady_circle_iso14792"}


def _first(r, unit, name):
    return r[f"{unit}.{name}"]


def _rises(r, man, u):
    v = _first(r, u, "chassis.cg.vx")
    assert v[-1] > v[0] + 0.5, "first gear from rest: the speed rises"


def _falls(r, man, u):
    v = _first(r, u, "chassis.cg.vx")
    assert v[-1] < v[0] - 3.0 and _first(r, u, "chassis.cg.ax").min() < -2.0, "it brakes"


def _holds(r, man, u):
    v = _first(r, u, "chassis.cg.vx")
    assert np.abs(v - man.initial_speed).max() < max(0.1 * man.initial_speed, 0.5), "speed held"


def _turns(threshold):
    def check(r, man, u):
        _holds(r, man, u)
        assert np.abs(_first(r, u, "chassis.cg.yaw_rate")).max() > threshold, "it turns"

    return check


def _leaves_the_lane(offset):
    def check(r, man, u):
        _holds(r, man, u)
        assert np.abs(_first(r, u, "chassis.cg.y")).max() > offset, "it moves sideways"

    return check


def _bump(r, man, u):
    _holds(r, man, u)
    fz = _first(r, u, "steer.right.fz")
    late = r["time"] > 2.0  # settled before the bump (x = 30 m at 3.6 s)
    assert np.ptp(fz[late]) > 5e3, "the bump under the right track loads the right wheel"


# manoeuvre: (seconds to run, what must have happened by then)
CASES = {
    "acceleration_first_gear": (3.0, _rises),
    "double_lane_change_60kmh": (3.0, _turns(0.05)),
    "emergency_braking_60kmh": (3.0, _falls),
    "iso3888_2": (5.0, _leaves_the_lane(0.5)),  # lanes from x = 50 m
    "obstacle_right": (5.0, _bump),
    "pbs_low_speed_turn": (16.0, _turns(0.05)),  # 18.3 m straight at 1.39 m/s first
    "pulse_steer": (3.0, _turns(0.01)),
    "ramp_steer_rollover": (5.0, _turns(0.01)),
    "sae_j2179_single_lane_change": (5.0, _leaves_the_lane(0.3)),  # from x = 60 m
    "steady_circle_iso14792": (8.0, _turns(0.03)),  # 30 m straight at 5.6 m/s first
}


def test_every_shipped_manoeuvre_has_a_case():
    assert set(CASES) == set(shipped_manoeuvres())
    assert len(VEHICLES) >= 5


@cache
def _vehicle(name):
    return prepare(shipped_vehicle(name))


@pytest.mark.parametrize("manoeuvre", sorted(CASES))
@pytest.mark.parametrize("vehicle", VEHICLES)
def test_a_shipped_manoeuvre_runs_on_a_shipped_vehicle(vehicle, manoeuvre):
    seconds, check = CASES[manoeuvre]
    man = load_manoeuvre(shipped_manoeuvre(manoeuvre))
    man = man.model_copy(update={"duration": min(seconds, man.duration), "output_rate_hz": 20.0})
    vm = _vehicle(vehicle)
    r = simulate(vm, man)
    allowed = {"success", "rollover"} if manoeuvre in MAY_ROLL else {"success"}
    assert r.info.status in allowed, r.info.message
    if r.info.status == "success" and man.stop is None:
        assert r["time"][-1] == pytest.approx(man.duration)
    for name in r.channels:
        assert np.all(np.isfinite(r[name])), name
    check(r, man, vm.combination.units[0].name)  # a tractor or a rigid truck
