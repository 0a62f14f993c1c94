"""The beam chassis' value types: springs, supports and loads going in, the deformation and
support reactions coming out (conventions: :mod:`truckdyn.chassis.beam`)."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from truckdyn.chassis import kernel

if TYPE_CHECKING:
    from truckdyn.chassis.beam import BeamLoadCase


class BeamInputError(ValueError):
    """Invalid chassis, support or load data; the message names the field."""


def _finite(value: float, name: str) -> float:
    value = float(value)
    if not math.isfinite(value):
        raise BeamInputError(f"{name}: must be a finite number, got {value}")
    return value


# ----------------------------------------------------------------------------- springs


@dataclass(frozen=True)
class Spring:
    """Force–deflection law of one support direction.

    ``compression`` (m or rad) is how far the chassis has moved *towards* the support's
    base (down for a vertical support: base − deflection); ``force`` (N or N m) is what the
    support then exerts on the chassis, along +z, +y or +x. Piecewise linear through the
    points, extrapolated linearly with the end slopes. ``rigid`` supports have no law.
    """

    compression: tuple[float, ...] = ()
    force: tuple[float, ...] = ()
    rigid: bool = False

    @classmethod
    def linear(cls, stiffness: float, name: str = "stiffness") -> Spring:
        k = float(stiffness)
        if math.isinf(k) and k > 0:
            return cls.rigid_support()
        if not math.isfinite(k) or k <= 0.0:
            raise BeamInputError(f"{name}: stiffness must be positive, got {stiffness}")
        return cls((-1.0, 1.0), (-k, k))

    @classmethod
    def rigid_support(cls) -> Spring:
        return cls(rigid=True)

    @classmethod
    def table(cls, points: Sequence[Sequence[float]], name: str = "table") -> Spring:
        """Piecewise-linear law from ``[[compression, force], ...]`` (at least two points)."""
        pts = np.asarray(points, dtype=float)
        if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < 2:
            raise BeamInputError(f"{name}: expected at least two [compression, force] pairs")
        if not np.all(np.isfinite(pts)):
            raise BeamInputError(f"{name}: table values must be finite numbers")
        if np.any(np.diff(pts[:, 0]) <= 0.0):
            raise BeamInputError(f"{name}: compressions must increase strictly")
        if np.any(np.diff(pts[:, 1]) < 0.0) or np.all(np.diff(pts[:, 1]) == 0.0):
            raise BeamInputError(
                f"{name}: force must not decrease with compression and must not be constant"
            )
        return cls(tuple(pts[:, 0]), tuple(pts[:, 1]))

    @classmethod
    def with_bump_stops(
        cls,
        stiffness: float,
        jounce_clearance: float,
        stop_stiffness: float,
        rebound_clearance: float | None = None,
        preload: float = 0.0,
        name: str = "spring",
    ) -> Spring:
        """Linear spring ``preload + k δ`` stiffened by ``stop_stiffness`` beyond the stops.

        A bump stop engages once the compression exceeds ``jounce_clearance``; a rebound
        stop (optional) once the extension exceeds ``rebound_clearance``.
        """
        k = Spring.linear(stiffness, name).force[1]
        ks = Spring.linear(stop_stiffness, f"{name}.stop_stiffness").force[1]
        if jounce_clearance <= 0.0:
            raise BeamInputError(f"{name}: jounce clearance must be positive")
        c = [-1.0, 0.0, jounce_clearance, jounce_clearance + 1.0]
        if rebound_clearance is not None:
            if rebound_clearance <= 0.0:
                raise BeamInputError(f"{name}: rebound clearance must be positive")
            c = [
                -rebound_clearance - 1.0,
                -rebound_clearance,
                0.0,
                jounce_clearance,
                jounce_clearance + 1.0,
            ]
        c_arr = np.array(c)
        f = preload + k * c_arr
        f = f + ks * np.maximum(c_arr - jounce_clearance, 0.0)
        if rebound_clearance is not None:
            f = f + ks * np.minimum(c_arr + rebound_clearance, 0.0)
        return cls(tuple(c_arr), tuple(f))

    def force_at(self, compression: float) -> float:
        """Support force (N or N m) at ``compression``."""
        f, _ = kernel.spring_force(
            np.array(self.compression), np.array(self.force), float(compression)
        )
        return float(f)


SpringLike = Spring | float | str | Sequence[Sequence[float]] | None


def as_spring(value: SpringLike, name: str) -> Spring | None:
    """Spring from a number (stiffness), ``"rigid"``/∞, a ``[[compression, force]]`` table
    or a :class:`Spring`; ``None`` means the direction is free."""
    if value is None or isinstance(value, Spring):
        return value
    if isinstance(value, str):
        if value.strip().lower() == "rigid":
            return Spring.rigid_support()
        raise BeamInputError(f"{name}: expected a stiffness, 'rigid' or a table, got {value!r}")
    if isinstance(value, int | float | np.floating | np.integer):
        if math.isnan(float(value)):
            raise BeamInputError(f"{name}: stiffness is NaN")
        return Spring.linear(float(value), name)
    return Spring.table(value, name)


# ---------------------------------------------------------------------------- inputs


@dataclass(frozen=True)
class Support:
    """A support at station ``x`` (m): vertical, lateral and roll springs (None = free).

    ``psi`` (rad): articulation angle of the support's roll axis from the chassis x axis;
    its roll moment M acts as torsion M cos ψ and as vertical bending M sin ψ, and it resists
    the chassis rotation about its own axis, φ cos ψ + θ sin ψ. ``base_z`` (m),
    ``base_y`` (m), ``base_roll`` (rad) displace the support's base (a shim, an axle's motion).
    """

    x: float
    kz: Spring | None = None
    ky: Spring | None = None
    k_roll: Spring | None = None
    psi: float = 0.0
    base_z: float = 0.0
    base_y: float = 0.0
    base_roll: float = 0.0

    @classmethod
    def of(
        cls,
        x: float,
        kz: SpringLike = None,
        ky: SpringLike = None,
        k_roll: SpringLike = None,
        psi: float = 0.0,
        base_z: float = 0.0,
        base_y: float = 0.0,
        base_roll: float = 0.0,
        name: str = "support",
    ) -> Support:
        """A support from loosely typed springs (numbers, ``"rigid"``, tables)."""
        return cls(
            _finite(x, f"{name}.x"),
            as_spring(kz, f"{name}.kz"),
            as_spring(ky, f"{name}.ky"),
            as_spring(k_roll, f"{name}.k_roll"),
            _finite(psi, f"{name}.psi"),
            _finite(base_z, f"{name}.base_z"),
            _finite(base_y, f"{name}.base_y"),
            _finite(base_roll, f"{name}.base_roll"),
        )

    def springs(self) -> tuple[Spring | None, Spring | None, Spring | None]:
        return self.kz, self.ky, self.k_roll


@dataclass(frozen=True)
class PointLoad:
    """Forces (N) and moments (N m) at station ``x``, applied at (``y``, ``z``) in the unit
    frame (``z`` None = on the neutral axis). A vertical force above the neutral axis rolls
    with the chassis (roll feedback, docs/physics.md)."""

    x: float
    fz: float = 0.0
    fy: float = 0.0
    mx: float = 0.0
    my: float = 0.0
    mz: float = 0.0
    y: float = 0.0
    z: float | None = None


@dataclass(frozen=True)
class UniformLoad:
    """Distributed loads over stations [``x_start``, ``x_end``]: ``qz``, ``qy`` (N/m) and
    torque ``tx`` (N m/m), applied at (``y``, ``z``) in the unit frame."""

    x_start: float
    x_end: float
    qz: float = 0.0
    qy: float = 0.0
    tx: float = 0.0
    y: float = 0.0
    z: float | None = None


Load = PointLoad | UniformLoad


# --------------------------------------------------------------------------- results


@dataclass(frozen=True)
class SupportReaction:
    """Force (N) and moment (N m) a support exerts on the chassis, ISO axes."""

    x: float
    fz: float
    fy: float
    mx: float
    my: float

    def to_dict(self) -> dict[str, float]:
        return {"x": self.x, "fz": self.fz, "fy": self.fy, "mx": self.mx}


@dataclass
class Deformation:
    """Chassis deformation at ``stations`` (m from the front end); SI units, ISO axes.

    Deflections in m, slopes and twist in rad, moments and torque in N m, shears in N.
    ``residuals`` are the solution's equilibrium residuals (N, N m), ``iterations`` the
    Newton iterations (non-linear supports) and roll-feedback iterations it took.
    """

    stations: np.ndarray
    vertical_deflection: np.ndarray
    lateral_deflection: np.ndarray
    twist: np.ndarray
    vertical_slope: np.ndarray
    lateral_slope: np.ndarray
    bending_moment_vertical: np.ndarray
    bending_moment_lateral: np.ndarray
    shear_vertical: np.ndarray
    shear_lateral: np.ndarray
    torque: np.ndarray
    support_reactions: list[SupportReaction]
    residuals: dict[str, float]
    iterations: dict[str, int]
    _problem: BeamLoadCase = field(repr=False)

    def at(self, stations: Iterable[float]) -> Deformation:
        """The same solution evaluated at other stations (exact, anywhere on the chassis)."""
        return self._problem.deformation(np.asarray(list(stations), dtype=float))

    def to_dict(self) -> dict:
        """The JSON form: the keys of ``truckdyn chassis solve --json``."""
        return {
            "stations": self.stations.tolist(),
            "vertical_deflection": self.vertical_deflection.tolist(),
            "lateral_deflection": self.lateral_deflection.tolist(),
            "twist": self.twist.tolist(),
            "vertical_slope": self.vertical_slope.tolist(),
            "bending_moment_vertical": self.bending_moment_vertical.tolist(),
            "bending_moment_lateral": self.bending_moment_lateral.tolist(),
            "torque": self.torque.tolist(),
            "support_reactions": [r.to_dict() for r in self.support_reactions],
            "residuals": dict(self.residuals),
        }


@dataclass(frozen=True)
class ResolveCheck:
    """The error estimate (docs/physics.md): residuals of a kept solution under new loads."""

    force: float  # N, |ΣF| of the new loads with the kept reactions
    moment: float  # N m, |ΣM| about the front end
    support_mismatch: float  # m or rad, worst support deflection off its spring law
    needs_resolve: bool


class BeamSolveError(RuntimeError):
    """A solve that did not converge; the message says why and what to change."""
