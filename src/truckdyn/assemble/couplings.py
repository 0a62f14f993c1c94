"""Coupling builders: how a towed unit's chassis hangs on the towing unit (docs/physics.md).

* ``fifth_wheel``: the plate pitches and the kingpin yaws (a pitch + yaw joint at the
  kingpin on the towing chassis, carrying the plate), and the trailer rolls on the plate
  through the lash and the roll stiffness (a roll joint with a lash spring). The plate's
  pitch stops at ±``pitch_limit_deg`` (a lash spring on the pitch, as stiff as the roll:
  guess); without stops a plate articulated by ψ lets the trailer roll on the tractor by
  θ sin ψ through its pitch θ, unbounded (the 4x2's plate pitched 35° in the ISO 3888-2
  rollover, 21° articulated). The plate's mass (:data:`PLATE_MASS`) is counted in the
  towing unit's file and moved to its own body.
* ``turntable``: free in yaw only (a revolute joint about z).
* ``drawbar``: free in pitch and yaw at the eye (pitch + yaw joint on the towing unit, on a
  light eye body), roll free or through ``roll_stiffness``; ``hinged_at_towed``: the bar is
  a body of its own, hinged in pitch on the towed unit at its first axle, so the eye passes
  no vertical load of the towed chassis. Eye and bar are light bodies that carry the joints
  (their masses are taken from the towed unit's; the rest of a drawbar's mass stays with
  the unit's frame, where its file puts it).
"""

from __future__ import annotations

import math

import numpy as np

from truckdyn.assemble.statics import Body
from truckdyn.describe.vehicle import Coupling, Unit

from .builder import VehicleBuilder
from .chassis import ChassisBodies, add_chassis

PLATE_MASS = 150.0
"""kg, fifth-wheel plate and mounting (a typical plate, guess)."""
EYE_MASS = 5.0
"""kg, the drawbar eye body."""
BAR_MASS = 10.0
"""kg, the drawbar body."""


def _box(mass: float, lx: float, ly: float, lz: float) -> tuple[float, float, float]:
    return (mass / 12 * (ly**2 + lz**2), mass / 12 * (lx**2 + lz**2),
            mass / 12 * (lx**2 + ly**2))  # fmt: skip


def removed_masses(cp: Coupling, towing: Unit, towed: Unit) -> dict[str, list[Body]]:
    """The coupling bodies' masses (at their CGs) as counted in the units' files, by unit."""
    point = (0.0, 0.0, 0.0)
    if cp.kind == "fifth_wheel":
        return {towing.name: [Body(PLATE_MASS, (cp.x_towing, 0.0, cp.height), point)]}
    if cp.kind == "drawbar":
        out = [Body(EYE_MASS, (cp.x_towed, 0.0, cp.height), point)]
        if cp.hinged_at_towed:
            middle = 0.5 * (cp.x_towed + towed.axles[0].x)
            out.append(Body(BAR_MASS, (middle, 0.0, cp.height), point))
        return {towed.name: out}
    return {}


def add_towed(vb: VehicleBuilder, cp: Coupling, towing: ChassisBodies, unit: Unit,
              removed: list[Body]) -> ChassisBodies:  # fmt: skip
    """Places the towed unit's front end so the coupling points coincide, then adds its
    coupling bodies and its chassis."""
    vb.unit_x[unit.name] = vb.unit_x[towing.unit] - cp.x_towing + cp.x_towed
    at = vb.world(towing.unit, cp.x_towing, 0.0, cp.height)
    parent = towing.body_at(cp.x_towing)
    roll = (1.0, 0.0, 0.0)
    if cp.kind == "turntable":
        return add_chassis(vb, unit, parent, "revolute", at, removed, axis=(0.0, 0.0, 1.0))
    if cp.kind == "fifth_wheel":
        plate = f"{unit.name}.kingpin"
        vb.add_body(
            plate,
            parent,
            "pitch_yaw",
            at,
            mass=PLATE_MASS,
            cg=at,
            inertia=_box(PLATE_MASS, 1.2, 1.2, 0.2),
            unit=towing.unit,
        )
        if cp.pitch_limit_deg is not None:  # the pitch, the joint's first coordinate
            vb.add_lash(plate, cp.roll_stiffness, 0.0, math.radians(cp.pitch_limit_deg))
        joint = f"{unit.name}.fifth_wheel_roll"
        body = add_chassis(vb, unit, plate, "revolute", at, removed, axis=roll, joint_name=joint)
        vb.add_lash(joint, cp.roll_stiffness, 0.0, math.radians(cp.lash_deg))
        return body
    eye = f"{unit.name}.drawbar_eye"
    vb.add_body(
        eye,
        parent,
        "pitch_yaw",
        at,
        mass=EYE_MASS,
        cg=at,
        inertia=_box(EYE_MASS, 0.3, 0.3, 0.3),
        unit=unit.name,
    )
    stiffness = {} if cp.roll_stiffness is None else {"stiffness": cp.roll_stiffness}
    if not cp.hinged_at_towed:
        return add_chassis(
            vb,
            unit,
            eye,
            "revolute",
            at,
            removed,
            axis=roll,
            joint_name=f"{unit.name}.drawbar_roll",
            **stiffness,
        )
    hinge = vb.world(unit.name, unit.axles[0].x, 0.0, cp.height)
    bar = f"{unit.name}.drawbar"
    vb.add_body(
        bar,
        eye,
        "revolute",
        at,
        mass=BAR_MASS,
        cg=0.5 * (at + hinge),
        inertia=_box(BAR_MASS, float(np.linalg.norm(hinge - at)), 0.2, 0.2),
        unit=unit.name,
        axis=roll,
        joint_name=f"{unit.name}.drawbar_roll",
        **stiffness,
    )
    return add_chassis(
        vb,
        unit,
        bar,
        "revolute",
        hinge,
        removed,
        axis=(0.0, 1.0, 0.0),
        joint_name=f"{unit.name}.drawbar_hinge",
    )
