"""A steady state in engineering terms: roll along every chassis, tyre loads, load transfer."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from truckdyn.assemble.statics import AxleLoad
from truckdyn.constants import G
from truckdyn.describe.vehicle import Unit

if TYPE_CHECKING:
    from .vehicle import SteadyVehicle


@dataclass
class UnitResult:
    """Roll (rad) and vertical displacement (m, from the static laden state for rigid and
    lumped chassis; the beam's deflection on its mounts) at ``stations`` (m from the
    chassis front end)."""

    name: str
    kind: str
    stations: np.ndarray
    roll: np.ndarray
    vertical: np.ndarray
    suspension_x: np.ndarray
    suspension_roll: np.ndarray  # chassis roll at each axle (rad)
    axle_roll: np.ndarray  # each axle's roll on its tyres (rad)
    modules: dict[str, np.ndarray] = field(default_factory=dict)
    """Each suspended module's (ux, uy, uz, θx, θy, θz) relative to the chassis at its mount
    (m, rad; chassis axes, x forward, about the mount point): θx its roll on its mounts."""

    @property
    def twist(self) -> float:
        """Front roll − rear roll (rad)."""
        return float(self.roll[0] - self.roll[-1])


@dataclass(frozen=True)
class AxleResult(AxleLoad):
    """An axle's tyre loads per side (N, upward) in the steady state."""

    @property
    def ltr(self) -> float:
        """Load transfer ratio (right − left) / (right + left) (docs/standards.md)."""
        return (self.fz_right - self.fz_left) / (self.fz_right + self.fz_left)

    def to_dict(self) -> dict:
        """The JSON form of ``truckdyn steady``'s axles."""
        return {
            "unit": self.unit,
            "axle": self.axle,
            "fz_left": self.fz_left,
            "fz_right": self.fz_right,
            "ltr": self.ltr,
        }


@dataclass
class SteadyResult:
    """The equilibrium of a steady turn: per unit roll along its chassis, per axle the tyre
    loads. ``roll(unit, stations)`` and ``axle_loads()`` give plain arrays (for comparing
    with other solvers)."""

    ay: float
    gv: float
    units: list[UnitResult]
    axles: list[AxleResult]
    q: np.ndarray = field(repr=False)
    vehicle: SteadyVehicle = field(repr=False)

    def unit(self, name: str) -> UnitResult:
        for u in self.units:
            if u.name == name:
                return u
        raise KeyError(f"unknown unit {name!r}; units are: {', '.join(u.name for u in self.units)}")

    def roll(self, unit: str, stations) -> np.ndarray:
        """Roll (rad) of ``unit``'s chassis at ``stations`` (m from its front end)."""
        i = [u.name for u in self.units].index(self.unit(unit).name)
        ch = self.vehicle.chassis[i]
        st = np.asarray(stations, dtype=float)
        return np.asarray(ch.fields(self.q, st, self.gv, self.ay)["roll"], dtype=float)

    def axle_loads(self) -> np.ndarray:
        """(n_axles, 2) array of [fz_left, fz_right] (N), axles in unit order, front to rear."""
        return np.array([[a.fz_left, a.fz_right] for a in self.axles])

    def ltr(self) -> np.ndarray:
        return np.array([a.ltr for a in self.axles])

    def to_dict(self) -> dict:
        """The JSON form of ``truckdyn steady``."""
        return {
            "ay_g": self.ay / G,
            "units": [
                {
                    "name": u.name,
                    "stations": u.stations.tolist(),
                    "roll_deg": np.degrees(u.roll).tolist(),
                    "twist_deg": math.degrees(u.twist),
                }
                for u in self.units
            ],
            "axles": [a.to_dict() for a in self.axles],
        }


def stations_of(unit: Unit, step: float = 0.5) -> np.ndarray:
    """Report stations: every ``step`` m from the front end to the rear end, inclusive."""
    n = max(2, math.ceil(unit.chassis.length / step) + 1)
    return np.linspace(0.0, unit.chassis.length, n)


def result_of(
    vehicle: SteadyVehicle, q: np.ndarray, ay: float, gv: float = G, fields: bool = True
) -> SteadyResult:
    """The equilibrium ``q`` in engineering terms (``fields``: roll along every chassis)."""
    f, _ = vehicle.forces(q)
    axles = []
    for ref in vehicle.axles:
        ft = f[ref.tyres]
        u = vehicle.combination.units[ref.unit]
        axles.append(
            AxleResult(
                u.name,
                ref.axle.name,
                float(ft[ref.tyre_y > 0].sum()),
                float(ft[ref.tyre_y < 0].sum()),
            )
        )
    units = []
    for i, (u, ch) in enumerate(zip(vehicle.combination.units, vehicle.chassis, strict=True)):
        st = stations_of(u) if fields else np.array([0.0, u.chassis.length])
        fl = ch.fields(q, st, gv, ay)
        refs = [r for r in vehicle.axles if r.unit == i]
        xs = np.array([r.axle.x for r in refs])
        units.append(
            UnitResult(
                u.name,
                u.chassis.kind,
                st,
                np.asarray(fl["roll"], float),
                np.asarray(fl["vertical"], float),
                xs,
                np.asarray(ch.fields(q, xs, gv, ay)["roll"], float),
                np.array([q[r.roll_dof] for r in refs]),
                {
                    mod.name: q[r0 : r0 + 6].copy()
                    for (j, mod), r0 in zip(vehicle.modules, vehicle.module_dofs, strict=True)
                    if j == i
                },
            )
        )
    return SteadyResult(ay, gv, units, axles, q, vehicle)
