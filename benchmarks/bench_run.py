"""Run figures: the 60 km/h double lane change of tractor_semitrailer_4x2 with each chassis
kind — real-time factor (simulated time ÷ wall time of ``simulate``, equilibrium and results
included, compiled cache warm), the beam chassis' re-solve fraction, and the largest relative
error of the peak channels against a reference run with a ten times smaller step (the
adaptive reference the issue names is not built yet; this is the fixed-step stand-in).
"""

from __future__ import annotations

import time

import numpy as np

from truckdyn.run import prepare, simulate
from truckdyn.spec.manoeuvre import find_manoeuvre, load_manoeuvre
from truckdyn.spec.vehicle import shipped_vehicle

PEAKS = ("tractor.chassis.cg.ay", "trailer.chassis.cg.ay", "tractor.chassis.cg.yaw_rate",
         "tractor.cabin.roll_rate", "trailer.articulation")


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
            out["beam_resolve_fraction_dlc"] = (r.info.solver["beam_resolves"]
                                                / r.info.solver["beam_steps"])
        if kind == "lumped":
            fine = simulate(vm, man, dt=1e-4, output_rate_hz=1000.0)
            out["dlc_peak_error_vs_reference"] = max(
                abs(np.abs(r[c]).max() - np.abs(fine[c]).max()) / np.abs(fine[c]).max()
                for c in PEAKS)
    return out
