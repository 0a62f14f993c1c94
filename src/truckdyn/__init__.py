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
    cosim = truckdyn.Cosim(vehicle, initial_speed=16.7)          # stepped by a host
    truckdyn.identify(vehicle, cases, params, channels)          # fit to measurements

Everything else lives in the packages (``docs/architecture.md``).
"""

from importlib import metadata

from truckdyn.lazy import lazy_exports

# the curated API, imported on first use so that ``import truckdyn.cli`` (``truckdyn --help``)
# does not load the simulator
__getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "G": "truckdyn.constants",
        "Cosim": "truckdyn.cosim",
        "SpecError": "truckdyn.describe.files",
        "identify": "truckdyn.fit.identify:fit",
        "load_manoeuvre": "truckdyn.describe.manoeuvre",
        "shipped_manoeuvres": "truckdyn.describe.manoeuvre",
        "load_study": "truckdyn.describe.study",
        "shipped_studies": "truckdyn.describe.study",
        "load_vehicle": "truckdyn.describe.vehicle",
        "shipped_vehicles": "truckdyn.describe.vehicle",
        "Result": "truckdyn.io.result",
        "ControlView": "truckdyn.run.simulation",
        "simulate": "truckdyn.run.simulation",
        "build": "truckdyn.run.simulation:prepare",
        "steady_state": "truckdyn.steady.solve",
        "rollover_threshold": "truckdyn.steady.rollover",
        "run_study": "truckdyn.study.engine",
    },
)


__version__ = metadata.version("truckdyn")
__all__ = [
    "ControlView",
    "Cosim",
    "G",
    "Result",
    "SpecError",
    "build",
    "identify",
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
