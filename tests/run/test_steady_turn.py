"""Steady turning of the tractor–semitrailer in the linear range against the linear
single-track model (:mod:`truckdyn.analysis.single_track`, whose docstring derives it):
road-wheel steer angle and articulation within 1 %."""

import math

import numpy as np
import pytest

from truckdyn.analysis.single_track import SingleTrack, measured, steady_turns
from truckdyn.constants import G
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.run import prepare


@pytest.fixture(scope="module")
def vm():
    return prepare(shipped_vehicle("tractor_semitrailer_4x2"), "rigid")


@pytest.fixture(scope="module")
def turns(vm):
    return steady_turns(vm)


def test_steady_steer_and_articulation_follow_the_linear_single_track_model(vm, turns):
    """δ and Γ within 1 % of the model (its module docstring) at 20 m/s, 0.016 g; the same
    comparison fails with any axle's (or the tridem's) cornering stiffness 5 % off."""
    model = SingleTrack(vm)
    ratio = vm.combination.units[0].axles[0].steering.ratio
    v, rho, delta, gamma = measured(turns, ratio)
    assert v * v * rho < 0.05 * G and 1.0 / rho > 1000.0  # the linear range
    d_model, g_model = model.solve(v, rho)
    print(
        f"R {1 / rho:.1f} m, a_y {v * v * rho:.4f} m/s²: δ {delta:.7f} vs {d_model:.7f} "
        f"({delta / d_model - 1:+.2%}), Γ {gamma:.7f} vs {g_model:.7f} "
        f"({gamma / g_model - 1:+.2%}); kinematic L1/R {model.axles[1]['s'] * rho:.7f}"
    )
    assert delta == pytest.approx(d_model, rel=0.01)
    assert gamma == pytest.approx(g_model, rel=0.01)
    for k, tag in ((0, "steer"), (1, "drive"), (2, "tridem")):
        for f in (0.95, 1.05):
            scale = np.ones(len(model.axles))
            scale[k if k < 2 else slice(2, None)] = f
            d_off, g_off = model.solve(v, rho, scale)
            assert not (
                math.isclose(delta, d_off, rel_tol=0.01)
                and math.isclose(gamma, g_off, rel_tol=0.01)
            ), (tag, f)
