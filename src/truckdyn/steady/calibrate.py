"""Calibrating a unit's payload height to a static rollover threshold.

:func:`payload_height_for_srt` root-finds (Brent) the common CG height of a unit's payload
items at which the steady model's :func:`~truckdyn.steady.rollover.rollover_threshold`
equals a target. Each item stands on the deck as a uniform block: its box height is
2 (z − deck), so its roll inertia follows its height. The SRT falls as the payload rises,
so the root is bracketed by the deck (the lowest the payload can sit) and ``z_max``.
"""

from __future__ import annotations

from dataclasses import dataclass

from scipy.optimize import brentq

from truckdyn.describe.vehicle import Combination, MassItem
from truckdyn.steady.rollover import rollover_threshold
from truckdyn.steady.solve import steady_state


@dataclass(frozen=True)
class Calibration:
    """The payload CG height [m above ground] that gives the target SRT [g], the SRT there,
    and the unit's largest static vertical deflection [m] on its mounts (beam chassis)."""

    z: float
    srt_g: float
    deflection: float


def with_payload_height(c: Combination, unit: str, z: float, deck: float) -> Combination:
    """``c`` with every payload item of ``unit`` at CG height ``z`` [m], a block standing
    on the deck at ``deck`` [m] (box height 2 (z − deck))."""
    if not z > deck:
        raise ValueError(f"payload height {z:g} m must be above the deck at {deck:g} m")

    def moved(item: MassItem) -> MassItem:
        box = None if item.box is None else [item.box[0], item.box[1], 2.0 * (z - deck)]
        return item.model_copy(update={"cg": [item.cg[0], item.cg[1], z], "box": box})

    units = [
        u.model_copy(update={"payload": [moved(p) for p in u.payload]}) if u.name == unit else u
        for u in c.units
    ]
    return c.model_copy(update={"units": units})


def static_deflection(c: Combination, unit: str) -> float:
    """m, the largest vertical deflection of ``unit``'s chassis on its mounts at rest."""
    vertical = steady_state(c, 0.0).unit(unit).vertical
    return float(abs(vertical).max())


def payload_height_for_srt(
    c: Combination, unit: str, srt_g: float, deck: float, z_max: float = 5.0, tol: float = 1e-3
) -> Calibration:
    """The payload CG height of ``unit`` (see :func:`with_payload_height`) at which the
    combination's SRT is ``srt_g`` [g], to ``tol`` [m]."""

    def excess(z: float) -> float:
        return (
            rollover_threshold(with_payload_height(c, unit, z, deck), tilt_table=False).srt_g
            - srt_g
        )

    low = deck + 0.05  # m: a block 0.1 m tall
    if excess(low) < 0.0 or excess(z_max) > 0.0:
        raise ValueError(
            f"SRT {srt_g:g} g is not reached with the payload of {unit} between "
            f"{low:g} and {z_max:g} m"
        )
    z = brentq(excess, low, z_max, xtol=tol)
    calibrated = with_payload_height(c, unit, z, deck)
    return Calibration(
        z,
        rollover_threshold(calibrated, tilt_table=False).srt_g,
        static_deflection(calibrated, unit),
    )
