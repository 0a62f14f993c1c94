"""Runs: a vehicle driven through a manoeuvre (:func:`simulate`), compiled end to end."""

from .simulation import ControlView, prepare, simulate

__all__ = ["ControlView", "prepare", "simulate"]
