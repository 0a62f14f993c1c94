"""Run figures: the 60 km/h double lane change of tractor_semitrailer_4x2 with each chassis
kind — real-time factor (simulated time ÷ wall time of ``simulate``, equilibrium and results
included, compiled cache warm, the default 4 ms step), the beam chassis' re-solve fraction,
and the largest relative error of the peak channels against a tight-tolerance adaptive run
(:func:`truckdyn.run.adaptive.adaptive_run`, rtol = atol = 1e-7; lumped chassis). Its own
error, ``dlc_reference_error``, is its difference from a fixed 0.05 ms run: two independent
ways to the converged answer. With beam chassis the reference is a fixed 0.1 ms run.
"""

from __future__ import annotations

import time

import numpy as np

from truckdyn.describe.manoeuvre import find_manoeuvre, load_manoeuvre
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.run import prepare, simulate
from truckdyn.run.adaptive import adaptive_run

PEAKS = (
    "tractor.chassis.cg.ay",
    "trailer.chassis.cg.ay",
    "tractor.chassis.cg.yaw_rate",
    "tractor.cabin.roll_rate",
    "trailer.articulation",
)


def run() -> dict[str, float]:
    man = load_manoeuvre(find_manoeuvre("double_lane_change_60kmh"))
    out: dict[str, float] = {}
    for kind in ("rigid", "lumped", "beam"):
        vm = prepare(shipped_vehicle("tractor_semitrailer_4x2"), kind)
        simulate(vm, man)  # warm
        t = time.perf_counter()
        r = simulate(vm, man)
        out[f"rtf_dlc_{kind}"] = man.duration / (time.perf_counter() - t)
        if kind == "beam":
            out["beam_resolve_fraction_dlc"] = (
                r.info.solver["beam_resolves"] / r.info.solver["beam_steps"]
            )
            out["dlc_peak_error_vs_reference_beam"] = _peak_error(r, simulate(vm, man, dt=1e-4))
        if kind == "lumped":
            reference = adaptive_run(vm, man, rtol=1e-7, atol=1e-7)  # sampled as r is
            out["dlc_peak_error_vs_reference"] = _peak_error(r, reference)
            out["dlc_reference_error"] = _peak_error(reference, simulate(vm, man, dt=5e-5))
    return out


def _peak_error(run, reference) -> float:
    """The largest relative difference of the peak |value| of the PEAKS channels."""
    return max(
        abs(np.abs(run[c]).max() - np.abs(reference[c]).max()) / np.abs(reference[c]).max()
        for c in PEAKS
    )
