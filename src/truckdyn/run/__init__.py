"""Runs: a vehicle driven through a manoeuvre (:func:`simulate`), compiled end to end."""

from truckdyn.lazy import lazy_exports

__getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "ControlView": "truckdyn.run.simulation",
        "prepare": "truckdyn.run.simulation",
        "simulate": "truckdyn.run.simulation",
    },
)

__all__ = ["ControlView", "prepare", "simulate"]
