"""Tyres: Magic Formula (MF 5.2 / PAC2002, MF 6.1 / 6.2) read from ``.tir`` files, linear and
Fiala models, vertical force, relaxation and a standstill-safe transient formulation.

Axes ISO-W (contact point, x forward, y left, z up), SI units, radians (TYRES.md §3.7).
"""

from .model import (
    TyreSet,
    flags_for,
    load_tyre,
    radii,
    shipped_tyre_path,
    shipped_tyres,
    steady_state,
    vertical_force,
)
from .simple import FialaTyre, LinearTyre
from .tir import MagicFormulaTyre, TyreFileError, load_tir, read_tir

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
]
