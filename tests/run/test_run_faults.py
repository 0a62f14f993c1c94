"""Run-time faults: a rollover is a unit past its tipping point, not one step of unloaded
tyres (a dolly hopping over a bump, a drop and a ledge run on); a violent steer ends with its
status and keeps its samples; a vehicle started off the ground settles, one dropped from
high stops cleanly; runs repeat bit for bit; a brake that would act only after the run ends
is refused."""

from __future__ import annotations

import hashlib
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from truckdyn.describe.files import SpecError
from truckdyn.describe.manoeuvre import Manoeuvre
from truckdyn.describe.plausible import allowing
from truckdyn.describe.vehicle import load_vehicle, shipped_vehicle
from truckdyn.io.result import Result
from truckdyn.run import loop
from truckdyn.run.simulation import prepare, simulate, start_run


def manoeuvre(duration: float, speed: float, steering: dict | None = None, **keys) -> Manoeuvre:
    """At ``speed`` m/s (held by the speed controller), straight unless ``steering``."""
    driver = {"pedals": {"kind": "speed_controller", "speed": [[0.0, speed]]}}
    return Manoeuvre.model_validate(
        {
            "schema_version": 1,
            "name": "fault",
            "duration": duration,
            "initial_speed": speed,
            "driver": driver | ({"steering": steering} if steering else {}),
            **keys,
        }
    )


def both_tracks(profile: dict) -> dict:
    return {"profiles": [profile | {"side": "left"}, profile | {"side": "right"}]}


@pytest.fixture(scope="module")
def full_trailer():
    return prepare("truck_full_trailer")


def dolly_load(r: Result) -> np.ndarray:
    return r["turntable.front.left.fz"] + r["turntable.front.right.fz"]


BUMP = {"kind": "trapezium", "x_start": 20.0, "ramp_up": 0.1, "plateau": 0.3, "ramp_down": 0.1}


@pytest.mark.parametrize(
    ("road", "speed"),
    [
        (both_tracks(BUMP | {"height": 0.10}), 16.667),  # a 10 cm bump at 60 km/h
        (both_tracks({"kind": "table", "points": [[20.0, 0.0], [20.01, -0.20]]}), 8.333),
        (both_tracks({"kind": "table", "points": [[20.0, 0.0], [20.01, 0.10]]}), 8.333),
    ],
    ids=["bump_10cm", "drop_20cm", "ledge_10cm"],
)
def test_a_dolly_wheel_hop_is_not_a_rollover(full_trailer, road, speed):
    """The full trailer's one-axle dolly leaves the road over a 10 cm bump at 60 km/h and
    over a 20 cm drop (every tyre off for a few steps: which ended the run as a rollover
    before) and lands again; the run goes on to its end."""
    r = simulate(full_trailer, manoeuvre(4.0, speed, road=road))
    assert r.info.status == "success", r.info.message
    assert r["time"][-1] == pytest.approx(4.0)
    load = dolly_load(r)
    assert load[-1] > 0.5 * load[0]  # back on its wheels at the end
    if road["profiles"][0]["kind"] == "trapezium" or road["profiles"][0]["points"][1][1] < 0:
        assert np.any(load <= 0.0)  # it did fly, so the case tests what it says


def test_a_violent_steer_at_90_kmh_ends_with_its_status_and_keeps_its_samples(tmp_path):
    """A full turn of the steering wheel in 0.3 s at 90 km/h rolls the combination over:
    the run ends early with status rollover, every sample up to then finite, the unit past
    its tyres and still rolling; the results file says so."""
    vm = prepare("tractor_semitrailer_4x2")
    steer = {"kind": "table", "angle_deg": [[0.0, 0.0], [0.5, 0.0], [0.8, 360.0]]}
    r = simulate(vm, manoeuvre(8.0, 25.0, steering=steer))
    assert r.info.status == "rollover" and "rolled over" in r.info.message
    t = r["time"]
    assert 1.0 < t[-1] < 8.0 and np.all(np.diff(t) > 0)
    assert all(np.all(np.isfinite(r[c])) for c in r.channels)
    roll = max(np.abs(r["trailer.chassis.cg.roll"][-1]), np.abs(r["tractor.chassis.cg.roll"][-1]))
    assert roll > np.radians(15.0)  # past the tipping point (about 25° for a 2 m CG on a 2 m track)
    back = Result.read_parquet(r.write_parquet(tmp_path / "r.parquet"))
    assert back.info.status == "rollover" and back["time"][-1] == t[-1]


def run_lifted(vm, height: float, duration: float) -> Result:
    """The vehicle parked in neutral, started ``height`` m above its equilibrium."""
    man = Manoeuvre.model_validate(
        {
            "schema_version": 1,
            "name": "lifted",
            "duration": duration,
            "initial_speed": 0.0,
            "driver": {"pedals": {"kind": "tables"}, "gear": [[0.0, 0]]},
            "output_rate_hz": 50.0,
        }
    )
    run = start_run(vm, man)
    root = vm.model.q_slice(vm.model.joint_names[0])
    run.q[root.start + 2] += height
    status, last, unit = run.advance(0, run.n_steps + 1)
    return run.finish(status, last + 1, unit, {"method": "leapfrog", "dt": run.dt})


@pytest.fixture(scope="module")
def tractor_semitrailer():
    return prepare("tractor_semitrailer_4x2")


def test_a_vehicle_started_off_the_ground_lands_and_settles(tractor_semitrailer):
    """Let go 0.3 m above the road (a fall of 0.25 s), it lands on its tyres and bump
    stops and settles back to its static axle loads."""
    r = run_lifted(tractor_semitrailer, 0.3, 5.0)
    assert r.info.status == "success", r.info.message
    fz = r["tractor.steer.left.fz"]
    assert np.any(fz[:15] <= 0.0)  # in the air at first
    assert fz[-1] == pytest.approx(fz[0] if fz[0] > 0 else fz[-50], rel=0.02)
    assert abs(r["tractor.chassis.cg.z"][-1] - r["tractor.chassis.cg.z"][-25]) < 1e-3


def test_a_vehicle_dropped_from_high_stops_cleanly(tractor_semitrailer):
    """From 6 m up every tyre is off for 1.1 s, longer than any hop or road drop
    (loop.AIRBORNE_TIME): the run stops as airborne, its samples finite and kept."""
    r = run_lifted(tractor_semitrailer, 6.0, 3.0)
    assert r.info.status == "airborne" and not r.info.success
    assert r["time"][-1] == pytest.approx(loop.AIRBORNE_TIME, abs=0.03)
    assert all(np.all(np.isfinite(r[c])) for c in r.channels)
    assert r["tractor.chassis.cg.vx"].size == r["time"].size


def digest(r: Result) -> str:
    h = hashlib.sha256()
    for c in r.channels:
        h.update(c.encode() + np.ascontiguousarray(r[c]).tobytes())
    return h.hexdigest()


SHORT = {"duration": 2.0, "output_rate_hz": 100.0}


def short_lane_change() -> Result:
    from truckdyn.describe.manoeuvre import load_manoeuvre

    man = load_manoeuvre("double_lane_change_60kmh").model_copy(update=SHORT)
    return simulate(prepare("tractor_semitrailer_4x2"), man)


def test_two_runs_of_the_same_inputs_are_bitwise_identical():
    assert digest(short_lane_change()) == digest(short_lane_change())


@pytest.mark.slow
def test_runs_are_bitwise_identical_across_processes():
    code = (
        "import sys; sys.path.insert(0, sys.argv[1])\n"
        "from test_run_faults import digest, short_lane_change\n"
        "print(digest(short_lane_change()))\n"
    )
    here = str(Path(__file__).parent)
    out = subprocess.run(
        [sys.executable, "-c", code, here], capture_output=True, text=True, check=True
    )
    assert out.stdout.strip() == digest(short_lane_change())


def test_a_brake_dead_time_longer_than_a_braking_run_is_refused(tmp_path):
    """A 2 s dead time on the trailer axles, a 1 s run that brakes: the brake would never
    act. Refused naming the vehicle file and the key; ``dead_time`` allowed, it starts."""
    vehicles = Path(shutil.copytree(shipped_vehicle("x").parent, tmp_path / "vehicles"))
    module = vehicles / "modules" / "trailer_axle.yaml"
    module.write_text(module.read_text().replace("dead_time: 0.25", "dead_time: 2.0"))
    vm = prepare(load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml"))
    man = manoeuvre(1.0, 10.0)
    with pytest.raises(SpecError) as err:
        start_run(vm, man)
    assert str(err.value).startswith(str(vehicles / "tractor_semitrailer_4x2.yaml"))
    assert (
        "units[1].axles[0].brake.dead_time (trailer.axle1): 2 s is not shorter than the run (1 s"
        in (str(err.value))
    )
    with allowing(["dead_time"]):
        start_run(vm, man)
