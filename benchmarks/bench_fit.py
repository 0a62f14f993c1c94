"""Parameter identification: the synthetic-truth fit of docs/fit.md
(``truckdyn.fit.synthetic``): three parameters of ``tractor_semitrailer_4x2`` (payload CG
height, trailer frame GJ, cab roll stiffness) fitted from the shipped values to a noisy
record of 7 s of the 60 km/h double lane change. The record is made and the kernels loaded
before the clock starts; the timed fit includes every simulation and the Jacobian."""

from __future__ import annotations

import time


def run() -> dict[str, float]:
    from truckdyn.fit import synthetic as s
    from truckdyn.fit.identify import Case, fit

    case = Case(s.manoeuvre(), s.measurement())
    start = time.perf_counter()
    out = fit(s.VEHICLE, [case], s.PARAMETERS, list(s.NOISE), s.NOISE)
    wall = time.perf_counter() - start
    return {"fit_s_3params_dlc": wall, "fit_simulations_3params_dlc": float(out.simulations)}
