"""Performance-Based Standards report (docs/standards.md): the measures of a vehicle from the
shipped standard manoeuvres and the static model, each with its pass level.

* SRT: the static rollover threshold of the steady model (:mod:`truckdyn.steady`), pass at
  ≥ 0.35 g.
* RA and HSTO from ``sae_j2179_single_lane_change``: RA = peak lateral acceleration of the
  rearmost unit's CG ÷ that of the first unit's CG (the steer axle's is not a channel; the
  first unit's CG stands in for it — time-domain RA), pass at ≤ 5.7 × SRT; HSTO from the
  last and the first axle's lateral paths, levels 1–4.
* LSSP from ``pbs_low_speed_turn``: the swept width of every wheel's path (axle centre ±
  half its track across the unit's heading), levels 1–4.
* YDC from ``pulse_steer``: the rearmost unit's yaw rate, half-cycle formula, pass at ≥ 0.15.
"""

from __future__ import annotations

import numpy as np

from truckdyn.analysis.metrics import (
    MetricError,
    high_speed_transient_offtracking,
    pbs_level,
    rearward_amplification,
    swept_path_width,
    yaw_damping,
)
from truckdyn.constants import G
from truckdyn.describe.manoeuvre import find_manoeuvre
from truckdyn.run.simulation import VehicleModel, simulate
from truckdyn.steady.rollover import rollover_threshold

SRT_PASS_G = 0.35
RA_PER_SRT = 5.7
YDC_PASS = 0.15


def _wheel_paths(result, vm: VehicleModel) -> list[np.ndarray]:
    paths = []
    for u in vm.combination.units:
        yaw = result[f"{u.name}.chassis.cg.yaw"]
        across = np.column_stack([-np.sin(yaw), np.cos(yaw)])
        for a in u.axles:
            centre = np.column_stack(
                [result[f"{u.name}.{a.name}.x"], result[f"{u.name}.{a.name}.y"]]
            )
            paths += [centre + 0.5 * a.track * across, centre - 0.5 * a.track * across]
    return paths


def pbs_report(vm: VehicleModel) -> dict:
    """The PBS measures of an assembled vehicle: ``{measure: {value, unit, level or pass,
    limit, manoeuvre}}`` (JSON-ready)."""
    c = vm.combination
    first, last = c.units[0], c.units[-1]
    srt = rollover_threshold(c).srt_g
    out: dict[str, dict] = {
        "srt": {
            "value": srt,
            "unit": "g",
            "pass": srt >= SRT_PASS_G,
            "limit": f">= {SRT_PASS_G} g",
            "source": "steady model",
        }
    }
    lane = simulate(vm, find_manoeuvre("sae_j2179_single_lane_change"))
    t = lane["time"]
    ra = rearward_amplification(
        t, lane[f"{last.name}.chassis.cg.ay"], lane[f"{first.name}.chassis.cg.ay"]
    )
    out["ra"] = {
        "value": ra.value,
        "unit": "1",
        "pass": ra.value <= RA_PER_SRT * srt,
        "limit": f"<= {RA_PER_SRT} x SRT = {RA_PER_SRT * srt:.3f}",
        "manoeuvre": "sae_j2179_single_lane_change",
        "status": lane.info.status,
    }
    hsto = high_speed_transient_offtracking(
        lane[f"{first.name}.{first.axles[0].name}.y"], lane[f"{last.name}.{last.axles[-1].name}.y"]
    )
    out["hsto"] = {
        "value": hsto,
        "unit": "m",
        "level": pbs_level("hsto", hsto),
        "manoeuvre": "sae_j2179_single_lane_change",
    }
    turn = simulate(vm, find_manoeuvre("pbs_low_speed_turn"))
    lssp = swept_path_width(_wheel_paths(turn, vm)).width
    out["lssp"] = {
        "value": lssp,
        "unit": "m",
        "level": pbs_level("lssp", lssp),
        "manoeuvre": "pbs_low_speed_turn",
        "status": turn.info.status,
    }
    pulse = simulate(vm, find_manoeuvre("pulse_steer"))
    try:
        ydc = yaw_damping(
            pulse["time"],
            pulse[f"{last.name}.chassis.cg.yaw_rate"],
            ay=pulse[f"{last.name}.chassis.cg.ay"],
        )
        out["ydc"] = {
            "value": ydc.zeta_half,
            "unit": "1",
            "pass": ydc.zeta_half >= YDC_PASS and ydc.valid,
            "limit": f">= {YDC_PASS}",
            "manoeuvre": "pulse_steer",
            "validity": ydc.reason,
        }
    except MetricError as err:
        out["ydc"] = {
            "value": None,
            "unit": "1",
            "pass": False,
            "manoeuvre": "pulse_steer",
            "validity": str(err),
        }
    out["srt"]["value_m_s2"] = srt * G
    return out
