"""The cabin and the drive-line as rigid bodies on their own mounts in the steady vehicle."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from truckdyn.assemble.statics import mount_loads
from truckdyn.describe.vehicle import Unit

from .laws import Law, spring_law


@dataclass(frozen=True)
class MountSpring:
    """One spring of a module's mounts: at ``at`` = (X, y, z) m from the mount point (X
    forward, chassis axes), along ``axis`` (0, 1, 2: x, y, z); vertical ones carry the static
    ``preload`` (N, pushing the module up) and follow ``law`` (with its stops) if given,
    else the linear ``rate`` (N/m)."""

    at: tuple[float, float, float]
    axis: int
    rate: float = 0.0
    preload: float = 0.0
    law: Law | None = None


@dataclass(frozen=True)
class SuspendedModule:
    """A rigid body of a unit on its own mounts (the cabin, the drive-line), as the time
    simulation builds it (:mod:`truckdyn.assemble.modules`): ``mass`` (kg) with its CG at
    ``cg`` = (X, y, z) m from the mount point at ``station`` (m from the chassis front,
    height ``z``), its ``springs`` and a roll stiffness (N m/rad) about the mount point."""

    name: str
    station: float
    z: float
    mass: float
    cg: tuple[float, float, float]
    springs: tuple[MountSpring, ...]
    roll_stiffness: float = 0.0


def _mount_points(part, front, rear):
    """Each of a part's four mounts (the ``front`` and ``rear`` pairs, left then right): the
    pair, its point in the part's mount axes [m] and its static load [N]
    (:func:`~truckdyn.assemble.statics.mount_loads`, the time simulation's preloads)."""
    loads = mount_loads(part.mass, part.cg[0], front.x, rear.x)
    for pair, load in zip((front, rear), loads, strict=True):
        for sgn in (1.0, -1.0):
            yield pair, (-pair.x, sgn * pair.y, pair.z), load


def _module(name: str, part, springs: list[MountSpring], roll_stiffness: float = 0.0):
    mx, _, mz = part.mount
    return SuspendedModule(
        name,
        mx,
        mz,
        part.mass,
        (-part.cg[0], part.cg[1], part.cg[2]),
        tuple(springs),
        roll_stiffness,
    )


def suspended_modules(unit: Unit) -> list[SuspendedModule]:
    """The unit's cabin and drive-line as suspended bodies, 6 DOFs each relative to the
    chassis at the mount (small displacements and rotations about the mount point, chassis
    axes): the cabin on its four corners (spring laws with bump stops, preloaded by its
    weight), its front pivots in y and x, its rear lateral links in y and its roll
    stiffness; the drive-line on its four bushings (linear in x, y, z; in the simulation
    their sag under the weight is part of the static state, here the design pose is, with
    the same loads on the bushings).

    Their loads reach the chassis as if the module were rigid at its displaced CG: its
    weight on the rolled chassis adds ``m g φ δy`` (δy the CG's lateral shift on the
    mounts), its own rotation the feedback ``m g (z_cg − z_springs)``. On the reference
    tractor the cabin (1.3 t, CG 1 m above its mounts) rolls 0.2° per 0.1 g on them
    (mostly held by its anti-roll tube), which lowers the combination's SRT by 0.0003 g.
    On a beam chassis the module's chassis roll is the nearest mount station's."""
    out = []
    cab = unit.cabin
    if cab is not None:
        springs = []
        for corner, at, load in _mount_points(cab, cab.front, cab.rear):
            springs.append(
                MountSpring(
                    at, 2, preload=load, law=spring_law(corner.spring, corner.bump_stops, load)
                )
            )
            if corner is cab.front:
                springs += [
                    MountSpring(at, 1, rate=cab.front_pivots.lateral),
                    MountSpring(at, 0, rate=cab.front_pivots.longitudinal),
                ]
            elif cab.rear_lateral.rate > 0.0:
                springs.append(MountSpring(at, 1, rate=cab.rear_lateral.rate))
        out.append(_module("cabin", cab, springs, cab.roll_stiffness))
    dl = unit.driveline
    if dl is not None:
        springs = []
        for pair, at, load in _mount_points(dl, dl.front_mounts, dl.rear_mounts):
            springs += [
                MountSpring(at, 0, rate=pair.longitudinal),
                MountSpring(at, 1, rate=pair.lateral),
                MountSpring(at, 2, rate=pair.vertical, preload=load),
            ]
        out.append(_module("driveline", dl, springs))
    return out


def point_rows(at: tuple[float, float, float], first: int, n: int) -> np.ndarray:
    """(3, n): the displacement (x, y, z) of a module's point ``at`` (X, y, z from the mount)
    per DOF of q, the module's (ux, uy, uz, θx, θy, θz) from ``first``: small rotations
    about the mount point, δ = u + θ × at."""
    X, y, z = at
    out = np.zeros((3, n))
    out[:, first : first + 6] = [
        [1.0, 0.0, 0.0, 0.0, z, -y],
        [0.0, 1.0, 0.0, -z, 0.0, X],
        [0.0, 0.0, 1.0, y, -X, 0.0],
    ]
    return out
