"""Synthetic truth: a hidden perturbed copy of the reference 4x2 simulated through a shortened
double lane change, sensor noise added at the seed's rms, the shipped values fitted back."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from truckdyn.analysis.compare import Measurement
from truckdyn.describe.manoeuvre import load_manoeuvre
from truckdyn.describe.vehicle import load_vehicle
from truckdyn.fit.identify import Case, Parameter, fit
from truckdyn.run.simulation import prepare, simulate

VEHICLE = "tractor_semitrailer_4x2"
ACC, RATE = 0.1, np.radians(0.025)  # seed's noise rms: m/s^2, rad/s
NOISE = {
    "tractor.cabin.front_centre.ay": ACC,
    "trailer.chassis.cg.ay": ACC,
    "tractor.cabin.roll_rate": RATE,
    "tractor.chassis.cg.roll_rate": RATE,
    "trailer.chassis.cg.roll_rate": RATE,
}
TRUTH = {
    "units[trailer].payload[cargo].cg[2]": 2.39 + 0.25,
    "units[trailer].chassis.GJ": 1.0e6 * 0.6,
    "units[tractor].cabin.roll_stiffness": 3.7e5 * 1.3,
}
PARAMS = [
    Parameter("units[trailer].payload[cargo].cg[2]", 1.9, 3.0),
    Parameter("units[trailer].chassis.GJ", 2.0e5, 3.0e6),
    Parameter("units[tractor].cabin.roll_stiffness", 1.0e5, 1.5e6),
]
UNSEEN = Parameter("units[trailer].axles[axle1].brake.gain", 1.0e4, 1.0e5)  # no braking


def manoeuvre():
    return load_manoeuvre("double_lane_change_60kmh", {"duration": 7.0})


def measured(seed: int = 19) -> Measurement:
    """The hidden vehicle's record with white noise (the channels' rms in NOISE)."""
    result = simulate(prepare(load_vehicle(VEHICLE, TRUTH)), manoeuvre())
    rng = np.random.default_rng(seed)
    signals = {c: result[c] + rng.normal(0.0, s, result.time.size) for c, s in NOISE.items()}
    return Measurement(Path("synthetic-truth.csv"), result.time, signals, dict.fromkeys(NOISE))


@pytest.mark.slow
def test_recovers_the_hidden_vehicle_and_flags_what_it_cannot_see():
    out = fit(VEHICLE, [Case(manoeuvre(), measured())], [*PARAMS, UNSEEN], list(NOISE), NOISE)
    print("\n" + out.table())
    for k, p in enumerate(PARAMS):
        truth, value, se = TRUTH[p.path], out.value[k], out.std_error[k]
        print(f"{p.path}: truth {truth:.6g} fitted {value:.6g} ± {se:.3g}")
        assert abs(value - truth) <= 2.0 * se, p.path
        assert abs(value - truth) <= 0.05 * truth, p.path
        assert p.path not in out.unidentifiable
    assert UNSEEN.path in out.unidentifiable
    assert out.cost_final < out.cost_initial
