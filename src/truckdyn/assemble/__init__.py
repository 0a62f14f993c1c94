"""Assembly: vehicle files → one compiled model (tree + force elements), its equilibrium and
modes. Modules plug into a chassis body through one mount each (:mod:`.modules`,
:mod:`.couplings`, :mod:`.chassis`); :mod:`.elements` and :mod:`.kernel` are compiled."""

from truckdyn.lazy import lazy_exports

__getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "Equilibrium": "truckdyn.assemble.vehicle",
        "VehicleModel": "truckdyn.assemble.vehicle",
        "build_vehicle": "truckdyn.assemble.vehicle",
        "vehicle_info": "truckdyn.assemble.vehicle",
    },
)

__all__ = ["Equilibrium", "VehicleModel", "build_vehicle", "vehicle_info"]
