"""A unit's chassis as bodies of the tree, by kind (docs/physics.md, chassis kinds).

* ``rigid``: one body carrying the frame, the equipment and the payload.
* ``lumped``: one body per span between ``lumped.split_stations`` (or ``lumped.bodies``
  equal spans), joined by torsion joints (revolute about x on the neutral axis). The joint
  between spans i and i+1 has the stiffness of the frame between the spans' midpoints
  (:func:`~truckdyn.assemble.statics.lumped_joint_stiffness`, the steady model's too): the
  relative roll of the two spans' mean sections of a uniformly twisted beam. A mass item
  spread along x is shared between the spans it covers
  (:func:`~truckdyn.assemble.statics.split_item`).
* ``beam``: one floating-frame body as for ``rigid``; the beam's deformation relative to it
  is the deformable chassis' (docs/physics.md, beam in the multibody model).

Every module attaches to the body of the span holding its mount station (:func:`body_at`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from truckdyn.assemble.statics import (
    Body,
    combine,
    frame_bodies,
    lumped_joint_stiffness,
    lumped_splits,
    split_item,
)
from truckdyn.describe.files import SpecError
from truckdyn.describe.vehicle import Unit

from .builder import VehicleBuilder


@dataclass(frozen=True)
class ChassisBodies:
    """The bodies of one unit's chassis, front to rear, with the stations where they end."""

    unit: str
    kind: str
    names: tuple[str, ...]
    ends: tuple[float, ...]

    def body_at(self, station: float) -> str:
        """The chassis body carrying the station [m]."""
        for name, end in zip(self.names, self.ends, strict=True):
            if station < end:
                return name
        return self.names[-1]


def add_chassis(vb: VehicleBuilder, unit: Unit, parent: str, joint: str, at: np.ndarray,
                removed: list[Body], **joint_options) -> ChassisBodies:  # fmt: skip
    """Adds the chassis bodies of ``unit``; the first on ``joint`` to ``parent`` with its
    frame origin at the world point ``at``. ``removed``: masses counted in the unit's file
    but carried by other bodies (a fifth-wheel plate), given as negative masses here."""
    c = unit.chassis
    cuts = list(lumped_splits(unit))
    ends = [*cuts, c.length]
    parts = [piece for item in frame_bodies(unit, tuple(cuts)) for piece in split_item(item, cuts)]
    parts += [Body(-b.mass, b.at, b.inertia) for b in removed]
    names = (
        [f"{unit.name}.frame"]
        if not cuts
        else [f"{unit.name}.frame_{k + 1}" for k in range(len(ends))]
    )
    stiffness = lumped_joint_stiffness(unit) if cuts else ()
    starts = [0.0, *cuts]
    for k, (name, s0, s1) in enumerate(zip(names, starts, ends, strict=True)):
        mine = [b for b in parts if s0 <= b.at[0] < s1 or (k == len(ends) - 1 and b.at[0] >= s1)
                or (k == 0 and b.at[0] < s0)]  # fmt: skip
        mp = combine(mine) if mine else None
        if mp is None or mp.mass <= 0.0 or min(mp.inertia) <= 1e-9 * max(mp.inertia):
            raise SpecError(
                f"{unit.name}.chassis: the span {s0:g}–{s1:g} m carries no mass with a "
                "positive inertia (a frame's line mass has none in roll); give masses there, "
                "or move split_stations"
            )
        cg = vb.world(unit.name, *mp.cg)
        if k == 0:
            vb.add_body(
                name,
                parent,
                joint,
                at,
                mass=mp.mass,
                cg=cg,
                inertia=mp.inertia,
                unit=unit.name,
                **joint_options,
            )
        else:
            vb.add_body(name, names[k - 1], "revolute",
                        vb.world(unit.name, s0, 0.0, c.neutral_axis_height), mass=mp.mass,
                        cg=cg, inertia=mp.inertia, unit=unit.name, axis=(1.0, 0.0, 0.0),
                        stiffness=float(stiffness[k - 1]))  # fmt: skip
    return ChassisBodies(unit.name, c.kind, tuple(names), tuple(ends))
