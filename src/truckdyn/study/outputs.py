"""A study run's outputs: numbers from its time simulation (:mod:`truckdyn.analysis.metrics`),
its steady model or its PBS report, one per output of the study file.

Units are SI (s, m, rad), accelerations' ratios dimensionless, SRT in g; an output that does
not exist for a run (no lift-off) is NaN.
"""

from __future__ import annotations

import math

import numpy as np

from truckdyn.analysis.metrics import (
    high_speed_transient_offtracking,
    load_transfer_ratio,
    peaks,
    rearward_amplification,
    wheel_lift_off,
)
from truckdyn.analysis.pbs import pbs_report
from truckdyn.constants import G
from truckdyn.describe.study import RUN_OUTPUTS
from truckdyn.describe.vehicle import Combination
from truckdyn.io.result import Result
from truckdyn.run.simulation import VehicleModel
from truckdyn.steady.model import steady_state
from truckdyn.steady.rollover import rollover_threshold


def channel_stat(time: np.ndarray, x: np.ndarray, stat: str) -> float:
    """A channel's summary over a run: abs_max, max, min, mean, rms or final."""
    if stat in ("abs_max", "max", "min"):
        p = peaks(time, x)
        return {"abs_max": p.abs_max, "max": p.max, "min": p.min}[stat]
    if stat == "mean":
        return float(np.mean(x))
    if stat == "rms":
        return float(np.sqrt(np.mean(np.square(x))))
    return float(x[-1])


def _sides(result: Result, c: Combination, units: list[str]) -> tuple[list, list]:
    left = [
        result[f"{u.name}.{a.name}.left.fz"] for u in c.units if u.name in units for a in u.axles
    ]
    right = [
        result[f"{u.name}.{a.name}.right.fz"] for u in c.units if u.name in units for a in u.axles
    ]
    return left, right


def from_run(output, result: Result, c: Combination) -> float:
    """An output read from a time simulation's result."""
    t = result["time"]
    first, last = c.units[0], c.units[-1]
    kind = output.kind
    if kind == "channel":
        return channel_stat(t, result[output.channel], output.stat)
    if kind == "rearward_amplification":
        ay_last, ay_first = (result[f"{u.name}.chassis.cg.ay"] for u in (last, first))
        return rearward_amplification(t, ay_last, ay_first).value
    if kind == "ltr":
        c.unit(output.unit)
        left, right = _sides(result, c, [output.unit])
        return float(np.nanmax(np.abs(load_transfer_ratio(left, right))))
    if kind == "lift_off":
        fz = {
            f"{u.name}.{a.name}.{side}": result[f"{u.name}.{a.name}.{side}.fz"]
            for u in c.units
            for a in u.axles
            for side in ("left", "right")
        }
        lifted = wheel_lift_off(t, fz)
        return math.nan if lifted is None else lifted.time
    return high_speed_transient_offtracking(
        result[f"{first.name}.{first.axles[0].name}.y"],
        result[f"{last.name}.{last.axles[-1].name}.y"],
    )


def from_models(output, c: Combination, vm: VehicleModel) -> float:
    """An output of the steady model (SRT, a steady turn) or of the PBS report."""
    if output.kind == "srt":
        return rollover_threshold(c, tilt_table=False).srt_g
    if output.kind == "steady":
        turn = steady_state(c, output.ay_g * G)
        if output.quantity == "ltr":
            return float(max(abs(a.ltr) for a in turn.axles if a.unit == output.unit))
        unit = turn.unit(output.unit)
        return float(np.abs(unit.roll).max() if output.quantity == "roll" else unit.twist)
    report = pbs_report(vm)[output.measure]
    return math.nan if report["value"] is None else float(report["value"])


def is_run_output(output) -> bool:
    """Whether the output is read from the study's time simulation."""
    return output.kind in RUN_OUTPUTS
