"""Tyres: Magic Formula (MF 5.2 / PAC2002, MF 6.1 / 6.2) read from ``.tir`` files, linear and
Fiala models, vertical force, relaxation and a standstill-safe transient formulation.

Axes ISO-W (contact point, x forward, y left, z up), SI units, radians (docs/tyres.md).

    tyre = load_tyre("CityBus_Pac02Tire")            # a shipped file, or any path
    r = steady_state(tyre, fz=35e3, kappa=-0.05, alpha=0.04, gamma=0.0, vx=20.0)
    r["fx"], r["fy"], r["mz"]                         # combined slip, limit checks on
    fiala = FialaTyre.from_mf(tyre)                   # same slopes at small slip
    ts = TyreSet([tyre] * 4 + [fiala] * 2, sides=["left", "right"] * 3)
    ts.steady_state_into(...)                         # all tyres, one compiled call
    ts.transient_step(state, ...)                     # relaxation, standstill

The kernels (:mod:`.kernel`, :mod:`.mf`, :mod:`.simple`, :mod:`.vertical`) work on flat
parameter rows (:mod:`.params`); :mod:`.reference` is a slow NumPy copy used as test oracle.
"""

from truckdyn.lazy import lazy_exports

__getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "FialaTyre": "truckdyn.tyres.model",
        "LinearTyre": "truckdyn.tyres.model",
        "TyreSet": "truckdyn.tyres.model",
        "flags_for": "truckdyn.tyres.model",
        "load_tyre": "truckdyn.tyres.model",
        "radii": "truckdyn.tyres.model",
        "shipped_tyre_path": "truckdyn.tyres.model",
        "shipped_tyres": "truckdyn.tyres.model",
        "steady_state": "truckdyn.tyres.model",
        "vertical_force": "truckdyn.tyres.model",
        "with_rolling_resistance": "truckdyn.tyres.model",
        "MagicFormulaTyre": "truckdyn.tyres.tir",
        "TyreFileError": "truckdyn.tyres.tir",
        "load_tir": "truckdyn.tyres.tir",
        "read_tir": "truckdyn.tyres.tir",
    },
)

__all__ = [
    "FialaTyre",
    "LinearTyre",
    "MagicFormulaTyre",
    "TyreFileError",
    "TyreSet",
    "flags_for",
    "load_tir",
    "load_tyre",
    "radii",
    "read_tir",
    "shipped_tyre_path",
    "shipped_tyres",
    "steady_state",
    "vertical_force",
    "with_rolling_resistance",
]
