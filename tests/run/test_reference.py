"""The adaptive reference run: it converges on the fixed-step answer and says what it cannot do."""

from __future__ import annotations

import numpy as np
import pytest

from truckdyn.describe.manoeuvre import find_manoeuvre, load_manoeuvre
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.run import prepare, simulate
from truckdyn.run.adaptive import adaptive_run

CHANNELS = ("tractor.chassis.cg.ay", "tractor.chassis.cg.yaw_rate", "trailer.articulation")


@pytest.fixture(scope="module")
def rigid():
    return prepare(shipped_vehicle("tractor_semitrailer_4x2"), "rigid")


def _gap(a, b) -> float:
    return max(float(np.abs(a[c] - b[c]).max() / np.abs(b[c]).max()) for c in CHANNELS)


def test_the_adaptive_run_lands_on_the_converged_answer(rigid):
    """The first lane change (2.5 s): the adaptive run at 1e-6 is far closer to a fixed
    0.05 ms run than the default 4 ms step is (sample by sample, relative to each channel's
    peak: measured 0.14 % against 2.9 % for the tractor's a_y), and it refined its steps."""
    man = load_manoeuvre(find_manoeuvre("double_lane_change_60kmh")).model_copy(
        update={"duration": 2.5}
    )
    fine = simulate(rigid, man, dt=5e-5)
    adaptive = adaptive_run(rigid, man, rtol=1e-6, atol=1e-6)
    default = simulate(rigid, man)
    assert np.array_equal(adaptive["time"], default["time"])
    assert adaptive.info.status == "success" and adaptive.info.solver["dt"] < 1e-4
    assert _gap(adaptive, fine) < 0.2 * _gap(default, fine)
    assert _gap(adaptive, fine) < 3e-3


def test_the_adaptive_run_refuses_a_manoeuvre_that_brakes(rigid):
    man = load_manoeuvre(find_manoeuvre("emergency_braking_60kmh")).model_copy(
        update={"duration": 1.5}
    )
    with pytest.raises(ValueError, match="brakes at"):
        adaptive_run(rigid, man, rtol=1e-4, atol=1e-4)


@pytest.mark.parametrize(("rtol", "atol"), [(0.0, 1e-6), (1e-6, -1.0), (float("nan"), 1e-6)])
def test_the_adaptive_run_names_a_tolerance_that_is_not_positive(rigid, rtol, atol):
    with pytest.raises(ValueError, match="rtol and atol must be positive"):
        adaptive_run(rigid, find_manoeuvre("double_lane_change_60kmh"), rtol=rtol, atol=atol)
