"""The beam chassis' coupling with the dynamics, converged each step: in the first lane change
of the 60 km/h double lane change (1.5–3.5 s, both units of the 4x2 on beam chassis), the
peaks at the default step are as close to a 0.25 ms run as the rigid chassis' are (the
integrator's own error), and the frame twist is as smooth from sample to sample as the fine
run's (a coupling lagged by a step alternates: its second difference doubles)."""

import numpy as np
import pytest

from truckdyn.describe.manoeuvre import find_manoeuvre, load_manoeuvre
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.run import prepare, simulate

PEAKS = (
    "tractor.chassis.cg.ay",
    "trailer.chassis.cg.ay",
    "tractor.chassis.cg.yaw_rate",
    "tractor.cabin.roll_rate",
    "trailer.articulation",
)  # benchmarks/bench_run.py's
FINE = 2.5e-4  # s; the output rate (250 Hz) samples both runs at the same instants
START = 1.5  # s, the window's start (the steering starts at 1.4 s)


@pytest.fixture(scope="module")
def lane_change():
    man = load_manoeuvre(find_manoeuvre("double_lane_change_60kmh"))
    return man.model_copy(update={"duration": 3.5})


def _runs(kind, man):
    vm = prepare(shipped_vehicle("tractor_semitrailer_4x2"), kind)
    return simulate(vm, man), simulate(vm, man, dt=FINE)


def _window(r, channel):
    return np.asarray(r[channel])[r["time"] >= START]


def _peak_errors(run, fine) -> np.ndarray:
    return np.array(
        [abs(np.abs(_window(run, c)).max() / np.abs(_window(fine, c)).max() - 1.0) for c in PEAKS]
    )


@pytest.fixture(scope="module")
def beam(lane_change):
    return _runs("beam", lane_change)


def test_the_beam_peaks_at_the_default_step_are_as_close_as_the_rigid_ones(beam, lane_change):
    """The step's own error — the integrator's, the driver reading the last step's state —
    is the rigid chassis' (largest 0.66 %, the articulation angle); the beam's is the same
    within 20 % (0.76 %, same channel; 0.79 % over the whole manoeuvre): its coupling
    tolerances (0.01°, 0.1 mm, the load tolerances) add nothing visible. Before the coupling
    was converged (a re-solve moved the deformation half way, the roll feedback's couple
    lagged a step) the beam's error was 2.1 % over the whole manoeuvre, on the tractor's
    lateral acceleration, and this test failed."""
    beam_error = _peak_errors(*beam).max()
    rigid_error = _peak_errors(*_runs("rigid", lane_change)).max()
    assert beam[0].info.solver["beam_resolves"] > 0
    assert beam_error < 1.2 * rigid_error


@pytest.mark.parametrize("unit", ["tractor", "trailer"])
def test_the_twist_does_not_alternate_from_step_to_step(beam, unit):
    run, fine = beam
    channel = f"{unit}.frame.twist"

    def roughness(r):  # largest second difference of the samples over the peak
        x = _window(r, channel)
        return np.abs(np.diff(x, 2)).max() / np.abs(x).max()

    assert roughness(run) < 1.2 * roughness(fine)
