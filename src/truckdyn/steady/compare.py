"""Rigid against deformable chassis on the same vehicle (docs/physics.md): roll at the front and
rear of a unit, its twist, the roll each model puts at every suspension, and the axle-steer
error that a rigid model's roll error causes through roll steer.

Roll steer: an axle steers by ``roll_steer`` × its suspension roll (chassis roll at the axle
less the axle's own roll on its tyres), rad per rad; the coefficient is the user's (trailer
air suspensions are often quoted near 0.1; no source is claimed here).
"""

from __future__ import annotations

import math

import numpy as np

from truckdyn.constants import G
from truckdyn.describe.vehicle import Combination, with_chassis
from truckdyn.steady.results import SteadyResult
from truckdyn.steady.solve import steady_state


def _summary(r: SteadyResult, unit: str, sensors: np.ndarray) -> dict:
    u = r.unit(unit)
    suspension = u.suspension_roll - u.axle_roll
    return {
        "front_roll_deg": math.degrees(u.roll[0]),
        "rear_roll_deg": math.degrees(u.roll[-1]),
        "twist_deg": math.degrees(u.twist),
        "sensor_roll_deg": np.degrees(r.roll(unit, sensors)).tolist(),
        "suspension_roll_deg": np.degrees(suspension).tolist(),
        "axles": [a.to_dict() for a in r.axles],
    }


def compare_chassis(
    c: Combination,
    unit: str,
    ay: float = 0.2 * G,
    *,
    kinds: tuple[str, ...] = ("rigid", "lumped", "beam"),
    reference: str = "beam",
    roll_steer: float = 0.1,
    sensors_from_rear: tuple[float, ...] = (10.0, 2.5),
) -> dict:
    """``unit`` of ``c`` with each chassis kind in ``kinds`` at lateral acceleration ``ay``
    (m/s²): roll, twist, suspension roll and tyre loads per kind, and each kind's roll error
    at every suspension of ``unit`` against ``reference`` with the steer error
    ``roll_steer`` × roll error. Sensor stations are given from the unit's rear end (m)."""
    if reference not in kinds:
        raise ValueError(f"reference {reference!r} is not among the kinds {kinds}")
    length = c.unit(unit).chassis.length
    sensors = np.array([length - d for d in sensors_from_rear])
    if np.any((sensors < 0.0) | (sensors > length)):
        raise ValueError(f"sensors_from_rear: must lie on the chassis [0, {length:g}] m")
    models = {
        k: _summary(steady_state(with_chassis(c, {unit: k}), ay), unit, sensors) for k in kinds
    }
    axles = [a.name for a in c.unit(unit).axles]
    ref = np.array(models[reference]["suspension_roll_deg"])
    errors = {}
    for k in kinds:
        if k == reference:
            continue
        err = np.array(models[k]["suspension_roll_deg"]) - ref
        errors[k] = [
            {"axle": name, "roll_error_deg": float(e), "steer_error_deg": float(roll_steer * e)}
            for name, e in zip(axles, err, strict=True)
        ]
    return {
        "ay_g": ay / G,
        "unit": unit,
        "reference": reference,
        "roll_steer": roll_steer,
        "sensor_stations": sensors.tolist(),
        "models": models,
        "errors": errors,
    }


def describe_comparison(d: dict) -> str:
    """The comparison as the text table the command prints."""
    lines = [
        f"unit {d['unit']} at a_y = {d['ay_g']:.3f} g; roll in deg (right side down +); "
        f"sensors at x = {', '.join(f'{x:.2f}' for x in d['sensor_stations'])} m"
    ]
    lines.append(
        f"  {'chassis':<8} {'front':>7} {'rear':>7} {'twist':>7}  sensors"
        "          suspension roll (chassis - axle)"
    )
    for k, m in d["models"].items():
        sens = " ".join(f"{v:7.3f}" for v in m["sensor_roll_deg"])
        sus = " ".join(f"{v:7.3f}" for v in m["suspension_roll_deg"])
        lines.append(
            f"  {k:<8} {m['front_roll_deg']:7.3f} {m['rear_roll_deg']:7.3f} "
            f"{m['twist_deg']:7.3f}  {sens}  {sus}"
        )
    lines.append(
        f"error against {d['reference']} at each suspension (roll deg; axle steer "
        f"deg at roll steer {d['roll_steer']:g} rad/rad):"
    )
    for k, rows in d["errors"].items():
        cells = ", ".join(
            f"{r['axle']} {r['roll_error_deg']:+.3f} / {r['steer_error_deg']:+.4f}" for r in rows
        )
        lines.append(f"  {k:<8} {cells}")
    lines.append("tyre loads [N] and LTR:")
    for k, m in d["models"].items():
        cells = ", ".join(
            f"{a['unit']}.{a['axle']} {a['fz_left']:.0f}/{a['fz_right']:.0f} ({a['ltr']:.3f})"
            for a in m["axles"]
        )
        lines.append(f"  {k:<8} {cells}")
    return "\n".join(lines)
