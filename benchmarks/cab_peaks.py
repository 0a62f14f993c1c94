"""Peaks of the frame (tractor chassis CG) and the cab (front centre, CG) in the four
validation manoeuvres (docs/validation.md) on the reference 4x2, lumped chassis as shipped:

    PYTHONPATH=src python benchmarks/cab_peaks.py [out.json]

Accelerations are accelerometer readings (gravity included): the tables give max |ax|, max
|ay| and max |az − g|; rates max |.| in deg/s. The cab CG is read by a sensor added here (the
run records the cab at its front centre), so the script runs on any checkout."""

from __future__ import annotations

import json
import sys

import numpy as np

import truckdyn.run.simulation as sim
from truckdyn.constants import G
from truckdyn.describe.manoeuvre import find_manoeuvre, load_manoeuvre
from truckdyn.describe.vehicle import shipped_vehicle

VEHICLE = "tractor_semitrailer_4x2"
MANOEUVRES = (
    "acceleration_first_gear",
    "obstacle_right",
    "double_lane_change_60kmh",
    "emergency_braking_60kmh",
)
_sensors = sim._sensors


def _with_cab_cg(vm):
    out = _sensors(vm)
    for u in vm.combination.units:
        if u.cabin is not None:
            cg = np.array(u.cabin.mount) + np.array(u.cabin.cg)
            out.append(
                sim._Sensor(
                    f"{u.name}.cabin.cg",
                    f"{u.name}.cabin",
                    vm.local(f"{u.name}.cabin", u.name, *cg),
                )
            )
    return out


sim._sensors = _with_cab_cg


def peaks(r) -> dict[str, float]:
    out = {}
    for where, acc, rates in (
        ("frame", "tractor.chassis.cg", "tractor.chassis.cg"),
        ("cab front", "tractor.cabin.front_centre", None),
        ("cab CG", "tractor.cabin.cg", "tractor.cabin"),
    ):
        for a in ("ax", "ay", "az"):
            x = r[f"{acc}.{a}"] - (G if a == "az" else 0.0)
            out[f"{where} {a}"] = float(np.max(np.abs(x)))
        if rates:
            for w in ("roll_rate", "pitch_rate", "yaw_rate"):
                out[f"{where} {w}"] = float(np.degrees(np.max(np.abs(r[f"{rates}.{w}"]))))
    rel = r["tractor.cabin.yaw_rate"] - r["tractor.chassis.cg.yaw_rate"]
    out["cab-frame yaw_rate"] = float(np.degrees(np.max(np.abs(rel))))
    if "tractor.cabin.yaw" in r.channels:
        out["cab-frame yaw_deg"] = float(np.degrees(np.max(np.abs(r["tractor.cabin.yaw"]))))
    v, t = r["tractor.chassis.cg.vx"], r["time"]
    pedal, stop = np.flatnonzero(r["driver.brake"] > 0.0), np.flatnonzero(v < 0.1)
    if pedal.size and stop.size:
        out["stop after the pedal, s"] = float(t[stop[0]] - t[pedal[0]])
    return out


def full_pedal(name: str):
    """The braking manoeuvre with its pedal table scaled to full pedal (like for like with
    a file that brakes at another constant pedal)."""
    man = load_manoeuvre(find_manoeuvre(name))
    brake = man.driver.pedals.brake
    top = max(p for _, p in brake)
    pedals = man.driver.pedals.model_copy(update={"brake": [[t, p / top] for t, p in brake]})
    return man.model_copy(update={"driver": man.driver.model_copy(update={"pedals": pedals})})


if __name__ == "__main__":
    table = {}
    cases = {m: find_manoeuvre(m) for m in MANOEUVRES}
    cases["emergency_braking_60kmh (full pedal)"] = full_pedal("emergency_braking_60kmh")
    for man, spec in cases.items():
        r = sim.simulate(shipped_vehicle(VEHICLE), spec)
        table[man] = peaks(r)
        print(man, r.info.status, json.dumps(table[man], indent=1), flush=True)
    if len(sys.argv) > 1:
        with open(sys.argv[1], "w") as f:
            json.dump(table, f, indent=1)
