"""Assembly: vehicle files → one compiled model (tree + force elements), its equilibrium and
modes. Modules plug into a chassis body through one mount each (:mod:`.modules`,
:mod:`.couplings`, :mod:`.chassis`); :mod:`.elements` and :mod:`.kernel` are compiled."""

from .vehicle import Equilibrium, VehicleModel, build_vehicle, vehicle_info

__all__ = ["Equilibrium", "VehicleModel", "build_vehicle", "vehicle_info"]
