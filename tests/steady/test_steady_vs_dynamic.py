"""Two independent paths, one answer: the steady model's roll against the time simulation's
quasi-static ramp steer on the same vehicle (rigid chassis), at the same lateral
acceleration (the trailer's v·ψ̇, inertial — an accelerometer would add g sin φ)."""

import numpy as np
import pytest

from truckdyn.run import prepare, simulate
from truckdyn.spec.manoeuvre import find_manoeuvre, load_manoeuvre
from truckdyn.spec.statics import G
from truckdyn.spec.vehicle import load_vehicle, shipped_vehicle
from truckdyn.steady.model import steady_state, with_chassis


@pytest.fixture(scope="module")
def ramp():
    c = with_chassis(load_vehicle(shipped_vehicle("tractor_semitrailer_4x2")),
                     {"tractor": "rigid", "trailer": "rigid"})
    man = load_manoeuvre(find_manoeuvre("ramp_steer_rollover"))
    slow = man.driver.steering.model_copy(
        update={"angle_deg": [[0.0, 0.0], [2.0, 0.0], [152.0, 150.0]]})  # 1 deg/s
    man = man.model_copy(update={"driver": man.driver.model_copy(update={"steering": slow}),
                                 "duration": 150.0, "output_rate_hz": 20.0})
    return c, simulate(prepare(c), man)


@pytest.mark.parametrize("ay_g", [0.1, 0.2, 0.3])
def test_trailer_roll_of_the_ramp_steer_matches_the_steady_model(ramp, ay_g):
    c, r = ramp
    v = np.hypot(r["trailer.chassis.cg.vx"], r["trailer.chassis.cg.vy"])
    ay = v * r["trailer.chassis.cg.yaw_rate"]
    i = int(np.argmax(ay > ay_g * G))
    steady = steady_state(c, ay[i]).roll("trailer", [5.0])[0]
    assert r["trailer.chassis.cg.roll"][i] == pytest.approx(steady, rel=0.02)
