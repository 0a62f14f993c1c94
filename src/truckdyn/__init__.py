"""truckdyn: an open simulator of heavy commercial vehicles.

SI units and ISO 8855 axes (x forward, y left, z up) everywhere inside; angles in radians
(only names ending ``_deg`` hold degrees). The curated API, in the order data flows
(describe → compile → run → look)::

    import truckdyn

    vehicle = truckdyn.load_vehicle("tractor_semitrailer_4x2")   # a shipped name or a path
    model = truckdyn.build(vehicle, chassis="rigid")             # 'rigid', 'lumped', 'beam'
    result = truckdyn.simulate(model, "double_lane_change_60kmh")
    result["tractor.chassis.cg.ay"]                              # a channel, SI units
    truckdyn.rollover_threshold(vehicle).srt_g                    # static rollover, in g
    table = truckdyn.run_study("srt_ra_4x2", "results/study")     # many runs: a DataFrame

Everything else lives in the packages (``docs/architecture.md``).
"""

from importlib import metadata

from truckdyn.constants import G
from truckdyn.describe.files import SpecError
from truckdyn.describe.manoeuvre import load_manoeuvre, shipped_manoeuvres
from truckdyn.describe.study import load_study, shipped_studies
from truckdyn.describe.vehicle import load_vehicle, shipped_vehicles
from truckdyn.io.result import Result
from truckdyn.run.simulation import ControlView, simulate
from truckdyn.run.simulation import prepare as build
from truckdyn.steady.model import steady_state
from truckdyn.steady.rollover import rollover_threshold
from truckdyn.study.engine import run_study

__version__ = metadata.version("truckdyn")

__all__ = [
    "ControlView",
    "G",
    "Result",
    "SpecError",
    "build",
    "load_manoeuvre",
    "load_study",
    "load_vehicle",
    "rollover_threshold",
    "run_study",
    "shipped_manoeuvres",
    "shipped_studies",
    "shipped_vehicles",
    "simulate",
    "steady_state",
]
