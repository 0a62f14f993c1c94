"""The steady vehicle's force laws: piecewise linear, with their potential energy."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from truckdyn.chassis import kernel
from truckdyn.describe.vehicle import Axle
from truckdyn.tyres import load_tyre, radii, vertical_force


@dataclass(frozen=True)
class Law:
    """A piecewise-linear force law, extrapolated with its end slopes: ``force`` at
    ``compression`` (m or rad); total force, static preload included."""

    comp: np.ndarray
    force: np.ndarray

    def __call__(self, delta: float) -> tuple[float, float]:
        """(force, slope) at ``delta``."""
        f, k = kernel.spring_force(self.comp, self.force, float(delta))
        return float(f), float(k)

    def __post_init__(self) -> None:
        c, f = self.comp, self.force
        cum = np.concatenate(([0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(c))))
        object.__setattr__(self, "_cum", cum)
        object.__setattr__(self, "_zero", self._integral(0.0))

    def energy(self, delta: float) -> float:
        """∫ force from 0 to ``delta`` (J): the element's potential energy."""
        return self._integral(delta) - self._zero

    def _integral(self, delta: float) -> float:
        c, f = self.comp, self.force
        j = int(kernel.spring_branch(c, float(delta)))
        slope = (f[j + 1] - f[j]) / (c[j + 1] - c[j])
        d = delta - c[j]
        return float(self._cum[j] + f[j] * d + 0.5 * slope * d * d)


def suspension_law(axle: Axle, preload: float) -> Law:
    """One side's spring: ``preload`` plus the spring law (linear or table) plus the stops."""
    return spring_law(axle.suspension.spring, axle.suspension.bump_stops, preload)


def spring_law(
    spring, stops, preload: float, *, spring_part: float = 1.0, stop_part: float = 1.0
) -> Law:
    """``preload`` (N) plus a spec spring law (linear or table, N against compression m) plus
    its bump stops: the force of an axle's or a cabin corner's spring. ``spring_part`` and
    ``stop_part`` scale the two (a load-sharing group's spring: its members' springs on
    their mean compression, the stops on each member's own)."""
    pts = {-stops.rebound - 1.0, -stops.rebound, 0.0, stops.bump, stops.bump + 1.0}
    if spring.kind == "table":
        table = np.array(spring.table)
        pts |= set(table[:, 0].tolist())
    d = np.array(sorted(pts))
    if spring.kind == "linear":
        f = spring.rate * d
    else:
        f, _ = np.array([kernel.spring_force(table[:, 0], table[:, 1], v) for v in d]).T
    f = (
        preload
        + spring_part * f
        + stop_part
        * stops.rate
        * (np.maximum(d - stops.bump, 0.0) + np.minimum(d + stops.rebound, 0.0))
    )
    return Law(d, f)


def tyre_law(axle: Axle, load: float, cache: dict) -> Law:
    """A tyre's vertical force against its compression from the static load ``load`` (N):
    the ``.tir`` file's law, zero once the tyre leaves the ground."""
    path = axle.tyre.path
    if path not in cache:
        cache[path] = load_tyre(path)
    tyre = cache[path]
    rho0 = float(radii(tyre, load)["rho"][0])
    rho = rho0 * np.linspace(0.0, 3.0, 31)
    f = vertical_force(tyre, rho)
    d = np.concatenate(([-rho0 - 1.0], rho - rho0))
    return Law(d, np.concatenate(([0.0], f)))


def lash_law(stiffness: float, lash: float) -> Law:
    """Roll moment through a coupling free within ±``lash`` (rad; docs/vehicle-data.md quotes
    the fifth wheel's lash as ±0.5°)."""
    h = lash
    if h == 0.0:
        return Law(np.array([-1.0, 1.0]), np.array([-stiffness, stiffness]))
    return Law(np.array([-h - 1.0, -h, h, h + 1.0]), np.array([-stiffness, 0.0, 0.0, stiffness]))
