"""Runs of assembled vehicles through manoeuvres: coasting straight, a lane change, a rollover
that stops cleanly, braking to a stop, a stop condition, a controller, results files."""

import math

import numpy as np
import pytest

from truckdyn.analysis.offtracking import circle_radius, offtracking_radius
from truckdyn.describe.manoeuvre import Manoeuvre, find_manoeuvre, load_manoeuvre
from truckdyn.describe.vehicle import load_vehicle, shipped_vehicle
from truckdyn.io.result import Result
from truckdyn.run import prepare, simulate
from truckdyn.run.simulation import DEFAULT_DT


@pytest.fixture(scope="module")
def rigid():
    return prepare(shipped_vehicle("tractor_semitrailer_4x2"), "rigid")


def _coast(duration: float, speed: float) -> Manoeuvre:
    return Manoeuvre.model_validate(
        {
            "schema_version": 1,
            "name": "coast",
            "duration": duration,
            "initial_speed": speed,
            "driver": {
                "pedals": {"kind": "tables", "throttle": [[0.0, 0.0]], "brake": [[0.0, 0.0]]},
                "gear": [[0.0, 0]],
            },
            "output_rate_hz": 100.0,
        }
    )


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
    assert "rolled over" in r.info.message and "CG past its tyres" in r.info.message
    t = r["time"]
    assert (
        np.all(np.diff(t) > 0)
        and t[-1] < load_manoeuvre(find_manoeuvre("ramp_steer_rollover")).duration
    )
    assert np.all(np.isfinite(r["tractor.chassis.cg.roll"]))


def test_emergency_braking_comes_to_a_stop(rigid):
    r = simulate(rigid, find_manoeuvre("emergency_braking_60kmh"))
    vx = r["tractor.chassis.cg.vx"]
    assert vx[0] == pytest.approx(60 / 3.6, rel=1e-3)
    assert abs(vx[-1]) < 0.1
    assert r["tractor.chassis.cg.ax"].min() < -3.0  # m/s²: it did brake hard
    # the validation test's constant pedal brought the truck to rest 4-5 s after it
    pedal = r["time"][np.argmax(r["driver.brake"] > 0.0)]
    assert 4.0 < r["time"][np.argmax(vx < 0.1)] - pedal < 5.0
    # after the stop the tyres, brakes and suspensions spring back elastically: 12 cm at
    # 0.6 m/s here. Before the tyres' sliding limit, the locked wheels' slide stayed in their
    # deflection and pushed the truck 0.44 m back at 1.15 m/s
    stop = np.argmax(vx < 0.0)
    x = r["tractor.chassis.cg.x"]
    assert x[stop] - x[stop:].min() < 0.2 and vx.min() > -0.8
    # and the braked wheels do not chatter at the step (an explicit spin damper did, 94 kN
    # from one sample to the next at 4 ms): the stop and the spring-back are the ones an
    # eight times shorter step gives
    assert np.abs(np.diff(r["tractor.drive.left.fx"][stop:])).max() < 5e3
    fine = simulate(rigid, find_manoeuvre("emergency_braking_60kmh"), dt=DEFAULT_DT / 8)
    assert np.abs(fine["tractor.chassis.cg.vx"] - vx).max() < 0.05  # m/s (measured 0.024)
    fine_vx, fine_x = fine["tractor.chassis.cg.vx"], fine["tractor.chassis.cg.x"]
    fine_stop = np.argmax(fine_vx < 0.0)
    assert (fine_x[fine_stop] - fine_x[fine_stop:].min()) == pytest.approx(
        x[stop] - x[stop:].min(), abs=0.01
    )  # m of roll-back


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
        return {
            "strut_forces": {
                f"trailer.axle{k}.{side}.spring": sign * push
                for k in (1, 2, 3)
                for side, sign in (("left", 1.0), ("right", -1.0))
            }
        }

    man = find_manoeuvre("double_lane_change_60kmh")
    passive = simulate(rigid, man)
    active = simulate(rigid, man, controller=controller, controller_rate_hz=50.0)
    assert len(calls) == pytest.approx(50 * 10, abs=2)
    assert (
        np.abs(active["trailer.chassis.cg.roll"]).max()
        < np.abs(passive["trailer.chassis.cg.roll"]).max()
    )


def test_results_files_round_trip(rigid, tmp_path):
    r = simulate(rigid, _coast(0.5, 10.0))
    path = r.write_parquet(tmp_path / "coast.parquet")
    back = Result.read_parquet(path)
    assert back.channels == r.channels
    assert np.array_equal(back["tractor.chassis.cg.vx"], r["tractor.chassis.cg.vx"])
    # the largest step not above DEFAULT_DT that divides the 100 Hz output period
    assert (
        back.info.solver["dt"] == r.info.solver["dt"] == pytest.approx(0.01 / 3)
        and 0.01 / 3 <= DEFAULT_DT < 0.01 / 2
    )
    assert math.isclose(back["time"][-1], 0.5)


@pytest.fixture(scope="module")
def slow_circle(rigid):
    """1.5 m/s on a 25 m circle (the front axle's path), closed loop, 70 s."""
    man = Manoeuvre.model_validate(
        {
            "schema_version": 1,
            "name": "slow_circle",
            "duration": 70.0,
            "initial_speed": 1.5,
            "driver": {
                "steering": {
                    "kind": "path_follower",
                    "path": {
                        "kind": "circle",
                        "radius": 25.0,
                        "direction": "left",
                        "entry_length": 5.0,
                        "laps": 1.0,
                    },
                },
                "pedals": {"kind": "speed_controller", "speed": [[0.0, 1.5]]},
            },
            "output_rate_hz": 20.0,
        }
    )
    r = simulate(rigid, man)
    assert r.info.status == "success"
    return r, r["time"] > 50.0


def test_a_slow_steady_circle_turns_at_v_over_r(slow_circle):
    """Yaw rate = v/R and the accelerometer's lateral reading = v²/R cos φ + g sin φ (roll
    φ) for the tractor's CG, its R fitted to its own path, within 1 %."""
    r, late = slow_circle
    radius = circle_radius(r["tractor.chassis.cg.x"][late], r["tractor.chassis.cg.y"][late])
    v = np.hypot(r["tractor.chassis.cg.vx"][late], r["tractor.chassis.cg.vy"][late]).mean()
    assert r["tractor.chassis.cg.yaw_rate"][late].mean() == pytest.approx(v / radius, rel=0.01)
    roll = r["tractor.chassis.cg.roll"][late].mean()
    expected = v**2 / radius * math.cos(roll) + 9.81 * math.sin(roll)
    assert r["tractor.chassis.cg.ay"][late].mean() == pytest.approx(expected, rel=0.01)


def test_the_speed_controller_holds_a_slow_speed_without_hunting(slow_circle):
    """In first gear at 1.5 m/s: the top gear's gains unscaled drove the drive-line's 1 Hz
    shuffle into a limit cycle (drive tyres ±10 kN, speed ±0.08 m/s)."""
    r, late = slow_circle
    assert r["tractor.chassis.cg.vx"][late].std() < 0.01
    assert r["tractor.drive.left.fx"][late].std() < 500.0
    assert r["tractor.gearbox.gear"][late].max() == 1.0


def test_low_speed_offtracking_of_the_tractor_semitrailer(slow_circle, rigid):
    """The tridem's middle axle runs on the radius of :func:`_offtracking_closed_form` (each
    unit's equivalent wheelbase): the offtracking R1 − R within 1 % (docs/standards.md's
    R = √(R1² − L1² + c² − L2²) with the tridem's centre, which leaves out the tridem's
    scrub and the drive axle's slip under the kingpin force it causes, is 1.7 % off, two
    larger errors of opposite sign)."""
    r, late = slow_circle
    r1 = circle_radius(r["tractor.steer.x"][late], r["tractor.steer.y"][late])
    v = float(np.hypot(r["tractor.chassis.cg.vx"][late], r["tractor.chassis.cg.vy"][late]).mean())
    closed = offtracking_radius(rigid, r1, v)
    r2 = circle_radius(r["trailer.axle2.x"][late], r["trailer.axle2.y"][late])
    print(f"offtracking {r1 - r2:.4f} m, closed form {r1 - closed:.4f} m")
    assert r1 - r2 == pytest.approx(r1 - closed, rel=0.01)


def test_parked_on_a_ten_percent_grade_with_the_brakes_it_does_not_creep(rigid):
    man = Manoeuvre.model_validate(
        {
            "schema_version": 1,
            "name": "parked",
            "duration": 60.0,
            "initial_speed": 0.0,
            "road": {"grade": 0.10},
            "driver": {
                "pedals": {"kind": "tables", "throttle": [[0.0, 0.0]], "brake": [[0.0, 1.0]]},
                "gear": [[0.0, 0]],
            },
            "output_rate_hz": 10.0,
        }
    )
    r = simulate(rigid, man)
    assert r.info.status == "success"
    assert all(np.all(np.isfinite(r[c])) for c in r.channels)
    for axle in ("tractor.steer", "tractor.drive", "trailer.axle3"):  # the wheels stay put
        x = r[f"{axle}.x"]
        # m over the last 30 s; before, the air springs re-level on the slope and the braked
        # tyres give a few mm as the chassis pitches
        assert abs(x[-1] - x[300]) < 5e-4, axle


def test_starting_from_rest_in_first_gear_pulls_away(rigid):
    r = simulate(rigid, find_manoeuvre("acceleration_first_gear"))
    vx = r["tractor.chassis.cg.vx"]
    assert vx[0] == 0.0 and np.all(np.isfinite(vx))
    assert 2.0 < vx.max() < 3.5  # ≈ 9 km/h in first gear
    assert np.abs(r["tractor.chassis.cg.ay"]).max() < 1.5  # straight: no low-speed instability


def test_the_pbs_report_has_every_measure_with_its_verdict(rigid, tmp_path):
    import json

    import typer
    from typer.testing import CliRunner

    from truckdyn.run.cli import pbs
    from truckdyn.steady.rollover import rollover_threshold

    app = typer.Typer()
    app.command()(pbs)
    app.command("other")(lambda: None)
    out = tmp_path / "pbs.json"
    res = CliRunner().invoke(app, ["pbs", "tractor_semitrailer_4x2", "--json", str(out)])
    assert res.exit_code == 0, res.output
    report = json.loads(out.read_text())
    assert set(report) == {"srt", "ra", "hsto", "lssp", "ydc"}
    srt = rollover_threshold(load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))).srt_g
    assert report["srt"]["value"] == pytest.approx(srt)
    assert 0.8 < report["ra"]["value"] < 2.0  # a tractor semi-trailer barely amplifies
    assert report["lssp"]["value"] > 2.5  # wider than the vehicle
    assert report["hsto"]["level"] in (1, 2, 3, 4, None)


def test_switching_every_chassis_to_a_kind_a_unit_cannot_take_names_the_unit_and_keys():
    """The truck's turntable dolly has no EI or GJ: a clear error, not a failed solve."""
    from truckdyn.describe.files import SpecError

    with pytest.raises(SpecError, match=r"unit turntable: chassis kind beam needs EI_vertical"):
        prepare(shipped_vehicle("truck_full_trailer"), "beam")
