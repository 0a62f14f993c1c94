"""The synthetic-truth case of docs/fit.md: a hidden copy of ``tractor_semitrailer_4x2`` with
three values changed (payload CG height +0.25 m, trailer frame GJ ×0.6, cab roll stiffness
×1.3) driven through the first 7 s of the 60 km/h double lane change, its record given white
noise at the seed's sensor rms (0.1 m/s² accelerations, 0.025 °/s rates). Fitting the shipped
values to it must give the hidden ones back; the trailer's first-axle brake gain, which a lane
change without braking cannot see, must come out unidentifiable.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from truckdyn.analysis.compare import Measurement
from truckdyn.describe.manoeuvre import Manoeuvre, load_manoeuvre
from truckdyn.describe.vehicle import load_vehicle
from truckdyn.fit.identify import Parameter
from truckdyn.run.simulation import prepare, simulate

VEHICLE = "tractor_semitrailer_4x2"
ACCELERATION_RMS = 0.1  # m/s^2
RATE_RMS = float(np.radians(0.025))  # rad/s
NOISE = {
    "tractor.cabin.front_centre.ay": ACCELERATION_RMS,
    "trailer.chassis.cg.ay": ACCELERATION_RMS,
    "tractor.cabin.roll_rate": RATE_RMS,
    "tractor.chassis.cg.roll_rate": RATE_RMS,
    "trailer.chassis.cg.roll_rate": RATE_RMS,
}
TRUTH = {
    "units[trailer].payload[cargo].cg[2]": 2.39 + 0.25,
    "units[trailer].chassis.GJ": 1.0e6 * 0.6,
    "units[tractor].cabin.roll_stiffness": 3.7e5 * 1.3,
}
PARAMETERS = [
    Parameter("units[trailer].payload[cargo].cg[2]", 1.9, 3.0),
    Parameter("units[trailer].chassis.GJ", 2.0e5, 3.0e6),
    Parameter("units[tractor].cabin.roll_stiffness", 1.0e5, 1.5e6),
]
UNSEEN = Parameter("units[trailer].axles[axle1].brake.gain", 1.0e4, 1.0e5)


def manoeuvre() -> Manoeuvre:
    """The lane change cut to its first 7 s (both lane changes and the settling)."""
    return load_manoeuvre("double_lane_change_60kmh", {"duration": 7.0})


def measurement(seed: int = 19) -> Measurement:
    """The hidden vehicle's record with white noise of the rms in :data:`NOISE`."""
    result = simulate(prepare(load_vehicle(VEHICLE, TRUTH)), manoeuvre())
    rng = np.random.default_rng(seed)
    signals = {c: result[c] + rng.normal(0.0, s, result.time.size) for c, s in NOISE.items()}
    return Measurement(Path("synthetic-truth"), result.time, signals, dict.fromkeys(NOISE))
