"""Runs of assembled vehicles through manoeuvres: coasting straight, a lane change, a rollover
that stops cleanly, braking to a stop, a stop condition, a controller, results files."""

import math

import numpy as np
import pytest

from truckdyn.io.result import Result
from truckdyn.run import prepare, simulate
from truckdyn.spec.manoeuvre import Manoeuvre, find_manoeuvre, load_manoeuvre
from truckdyn.spec.vehicle import shipped_vehicle


@pytest.fixture(scope="module")
def rigid():
    return prepare(shipped_vehicle("tractor_semitrailer_4x2"), "rigid")


def _coast(duration: float, speed: float) -> Manoeuvre:
    return Manoeuvre.model_validate({
        "schema_version": 1, "name": "coast", "duration": duration, "initial_speed": speed,
        "driver": {"pedals": {"kind": "tables", "throttle": [[0.0, 0.0]],
                              "brake": [[0.0, 0.0]]}, "gear": [[0.0, 0]]},
        "output_rate_hz": 100.0})


def test_coasting_straight_stays_straight_and_slows_down(rigid):
    """100 m of coasting: the tyre files' ply-steer and conicity pull the vehicle sideways
    by about 0.4 mm per metre (as real tyres do); nothing else does."""
    r = simulate(rigid, _coast(5.0, 20.0))
    assert r.info.status == "success"
    assert np.abs(r["tractor.chassis.cg.y"]).max() < 0.05
    assert np.abs(r["tractor.chassis.cg.yaw_rate"]).max() < 5e-3  # the pull setting in
    vx = r["tractor.chassis.cg.vx"]
    assert 19.0 < vx[-1] < vx[0] == pytest.approx(20.0, abs=0.05)  # rolling resistance only


def test_the_double_lane_change_turns_and_comes_back(rigid):
    r = simulate(rigid, find_manoeuvre("double_lane_change_60kmh"))
    assert r.info.status == "success" and r["time"][-1] == pytest.approx(10.0)
    ay = r["tractor.chassis.cg.ay"]
    assert 1.5 < np.abs(ay).max() < 6.0  # m/s²: a lane change, far from rollover
    assert np.abs(r["tractor.chassis.cg.yaw_rate"]).max() > 0.1
    assert r.unit("tractor.chassis.cg.ay") == "m/s^2"
    assert abs(r["trailer.articulation"][-1]) < 0.02


def test_a_rollover_stops_the_run_and_keeps_its_samples(rigid):
    r = simulate(rigid, find_manoeuvre("ramp_steer_rollover"))
    assert r.info.status == "rollover"
    assert "left the ground" in r.info.message
    t = r["time"]
    assert np.all(np.diff(t) > 0) and t[-1] < load_manoeuvre(
        find_manoeuvre("ramp_steer_rollover")).duration
    assert np.all(np.isfinite(r["tractor.chassis.cg.roll"]))


def test_emergency_braking_comes_to_a_stop(rigid):
    r = simulate(rigid, find_manoeuvre("emergency_braking_60kmh"))
    vx = r["tractor.chassis.cg.vx"]
    assert vx[0] == pytest.approx(60 / 3.6, rel=1e-3)
    assert abs(vx[-1]) < 0.1
    assert r["tractor.chassis.cg.ax"].min() < -3.0  # m/s²: it did brake hard


def test_a_stop_condition_ends_the_run_with_increasing_time(rigid):
    r = simulate(rigid, find_manoeuvre("obstacle_right"))
    assert r.info.status == "success"
    assert np.all(np.diff(r["time"]) > 0)


def test_a_controller_sets_active_suspension_forces(rigid):
    """An active roll controller: forces on the trailer's springs against its roll rate
    (a sketch of what `examples/active_roll.py` shows)."""
    calls = []

    def controller(view):
        calls.append(view.t)
        roll, rate = view.roll("trailer")
        push = -4e4 * roll - 4e3 * rate
        return {"strut_forces": {f"trailer.axle{k}.{side}.spring": sign * push
                                 for k in (1, 2, 3)
                                 for side, sign in (("left", 1.0), ("right", -1.0))}}

    man = find_manoeuvre("double_lane_change_60kmh")
    passive = simulate(rigid, man)
    active = simulate(rigid, man, controller=controller, controller_rate_hz=50.0)
    assert len(calls) == pytest.approx(50 * 10, abs=2)
    assert np.abs(active["trailer.chassis.cg.roll"]).max() < \
        np.abs(passive["trailer.chassis.cg.roll"]).max()


def test_results_files_round_trip(rigid, tmp_path):
    r = simulate(rigid, _coast(0.5, 10.0))
    path = r.write_parquet(tmp_path / "coast.parquet")
    back = Result.read_parquet(path)
    assert back.channels == r.channels
    assert np.array_equal(back["tractor.chassis.cg.vx"], r["tractor.chassis.cg.vx"])
    assert back.info.solver["dt"] == 1e-3
    assert math.isclose(back["time"][-1], 0.5)
