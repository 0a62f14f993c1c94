"""The loads on a unit's chassis in the steady vehicle: its sprung masses, cut into pieces."""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from truckdyn.assemble.statics import (
    LateralShares,
    StaticLoads,
    item_bodies,
    item_length,
    lumped_splits,
    module_bodies,
)
from truckdyn.constants import G
from truckdyn.describe.vehicle import Combination, Unit
from truckdyn.tables import Piecewise

PIECE = 0.5
"""m, the longest piece a distributed mass is cut into (its roll-axis arm is taken at the
piece's centre)."""


@dataclass(frozen=True)
class ChassisLoad:
    """A load on a chassis: ``fz`` (N, +z) at (``x``, ``y``, ``z``) and ``fy`` (N) at height
    ``z``, at station ``x``, or spread uniformly over [``x0``, ``x1``]. Its roll feedback acts
    about the neutral axis: arm ``z − z_na``."""

    x0: float
    x1: float
    y: float
    z: float
    fz: float = 0.0
    fy: float = 0.0

    @property
    def x(self) -> float:
        return 0.5 * (self.x0 + self.x1)


def _pieces(x0: float, x1: float, cuts: np.ndarray) -> np.ndarray:
    """Edges cutting [x0, x1] at ``cuts`` and into pieces no longer than :data:`PIECE`."""
    inner = cuts[(cuts > x0) & (cuts < x1)]
    edges = np.unique(np.concatenate(([x0, x1], inner)))
    out = [edges[:1]]
    for a, b in itertools.pairwise(edges):
        out.append(np.linspace(a, b, math.ceil((b - a) / PIECE) + 1)[1:])
    return np.concatenate(out)


def sprung_masses(u: Unit, cuts: np.ndarray) -> list[tuple[float, float, float, float, float]]:
    """The sprung mass of a unit as (x0, x1, kg, y, z), the masses of
    :mod:`truckdyn.assemble.statics` but the axles: the frame's line mass, the equipment
    and the payload (:func:`~truckdyn.assemble.statics.item_bodies`), the cabin and the
    drive-line (:func:`~truckdyn.assemble.statics.module_bodies`). An equipment or payload
    item is spread uniformly over :func:`~truckdyn.assemble.statics.item_length` about its
    CG (a box over its length; one given by its inertia over the bar of its second moment
    along x), as the time simulation shares it between lumped bodies
    (:func:`~truckdyn.assemble.statics.split_item`); pieces beyond the chassis ends keep
    their mass at the end. The cabin and the drive-line are points (they load the chassis
    through their mounts)."""
    c = u.chassis
    out = []
    for x0, x1, q in Piecewise.of(c.mass_per_length).spans(0.0, c.length):
        if q * (x1 - x0) > 0.0:
            e = _pieces(x0, x1, cuts)
            out += [
                (a, b, q * (b - a), 0.0, c.neutral_axis_height) for a, b in itertools.pairwise(e)
            ]
    for b in item_bodies(u):
        x, y, z = b.at
        half = 0.5 * item_length(b)
        if half <= 0.0:
            out.append((x, x, b.mass, y, z))
            continue
        e = _pieces(x - half, x + half, cuts)
        out += [
            (
                min(max(a, 0.0), c.length),
                min(max(bb, 0.0), c.length),
                b.mass * (bb - a) / (2 * half),
                y,
                z,
            )
            for a, bb in itertools.pairwise(e)
        ]
    out += [(b.at[0], b.at[0], b.mass, b.at[1], b.at[2]) for b in module_bodies(u)]
    return out


def chassis_loads(
    c: Combination, static: StaticLoads, lateral: LateralShares
) -> tuple[list[list[ChassisLoad]], list[list[ChassisLoad]]]:
    """Per unit, the loads on its chassis at G and per m/s² of a_y: its sprung masses (cut at
    its axles, its towed coupling and its lumped splits), the lateral force each axle passes
    at its roll centre less the axle's own inertia, and each coupling's vertical and lateral
    force at its height (``static``, ``lateral``: :mod:`truckdyn.assemble.statics`)."""
    order = {u.name: i for i, u in enumerate(c.units)}
    cuts_at: list[list[float]] = [[a.x for a in u.axles] for u in c.units]
    for cp in c.couplings:
        cuts_at[order[cp.towed]].append(cp.x_towed)
    grav: list[list[ChassisLoad]] = [[] for _ in c.units]
    lat: list[list[ChassisLoad]] = [[] for _ in c.units]
    for i, u in enumerate(c.units):
        cuts = np.concatenate((cuts_at[i], lumped_splits(u)))
        for x0, x1, m, y, z in sprung_masses(u, cuts):
            grav[i].append(ChassisLoad(x0, x1, y, z, fz=-m * G))
            lat[i].append(ChassisLoad(x0, x1, y, z, fy=-m))
        for k, a in enumerate(u.axles):
            s = lateral.axles[i][k] - a.unsprung_mass
            lat[i].append(ChassisLoad(a.x, a.x, 0.0, a.suspension.roll_centre_height, fy=s))
    for j, cp in enumerate(c.couplings):
        a, b = order[cp.towing], order[cp.towed]
        wc, sc = static.couplings[j], lateral.couplings[j]
        xa, xb = cp.x_towing, cp.x_towed
        grav[a].append(ChassisLoad(xa, xa, 0.0, cp.height, fz=-wc))
        grav[b].append(ChassisLoad(xb, xb, 0.0, cp.height, fz=wc))
        lat[a].append(ChassisLoad(xa, xa, 0.0, cp.height, fy=-sc))
        lat[b].append(ChassisLoad(xb, xb, 0.0, cp.height, fy=sc))
    return grav, lat
