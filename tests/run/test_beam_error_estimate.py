"""The beam chassis' error estimate in a run: a step that keeps the extrapolated deformation
(no re-solve) keeps it within the stated bound of the solve of that step's loads — 0.1 mm
deflection, 0.01° twist at every node (``deflection_tol``, ``twist_tol_deg``) — over the
60 km/h lane change and the right-side obstacle crossing, both units of the 4x2 on beam
chassis; and a share of the steps is kept even there (40 % of the lane change's most
active two seconds; over the whole manoeuvre the re-solves are ``beam_resolve_fraction_dlc``
of benchmarks/bench_run.py). The same check with the estimate's weights a tenth of
the compliance's (a tolerance planted ten times too loose) finds the bound broken, so the
check can fail."""

import numpy as np
import pytest

from truckdyn.assemble.beam_kernel import DPHI, BeamWork, solve_beam
from truckdyn.describe.manoeuvre import find_manoeuvre, load_manoeuvre
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.run import prepare
from truckdyn.run.simulation import start_run

WINDOWS = {  # s: the lane change's first change, the obstacle under the tractor's axles
    "double_lane_change_60kmh": (1.5, 3.5),
    "obstacle_right": (1.0, 3.0),
}


@pytest.fixture(scope="module")
def vm():
    return prepare(shipped_vehicle("tractor_semitrailer_4x2"), "beam")


def _kept_errors(vm, name: str) -> tuple[float, float]:
    """Over the window: the largest error of a kept deformation against the solve of its
    step's loads (in tolerances: 1 is the bound), and the share of steps kept."""
    man = load_manoeuvre(find_manoeuvre(name))
    start, end = WINDOWS[name]
    run = start_run(vm, man)
    first, last = round(start / run.dt), round(end / run.dt)
    run.advance(0, first)
    ba, bw = vm.beams, run.x.beam
    tol = np.repeat(ba.tol[:, :2], np.diff(ba.ptr), axis=0)  # per node: deflection, twist
    worst, kept = 0.0, 0
    for step in range(first, last):
        resolves = bw.counts[1]
        run.advance(step, 1)
        if bw.counts[1] != resolves:
            continue
        kept += 1
        probe = BeamWork(*(a.copy() for a in bw))
        probe.previous[:, :] = probe.deformation
        solve_beam(vm.tree.arrays, ba, vm.elements, run.q, probe, True)
        change = np.abs(probe.deformation - bw.deformation)
        scaled = np.column_stack([change[:, :DPHI] / tol[:, :1], change[:, DPHI] / tol[:, 1]])
        worst = max(worst, scaled.max())
    return worst, kept / (last - first)


@pytest.mark.parametrize("name", list(WINDOWS))
def test_a_kept_deformation_is_within_the_stated_bound(vm, name):
    worst, kept = _kept_errors(vm, name)
    assert kept > 0.3
    assert worst <= 1.0


@pytest.mark.parametrize("name", list(WINDOWS))
def test_with_a_tolerance_ten_times_too_loose_the_bound_breaks(vm, name):
    weight = vm.beams.weight.copy()
    vm.beams.weight[:, :] *= 0.1
    try:
        worst, _ = _kept_errors(vm, name)
    finally:
        vm.beams.weight[:, :] = weight
    assert worst > 1.0
