"""Co-simulation figures on tractor_semitrailer_4x2 (rigid chassis), rolling at 60 km/h with
a steering input changed every step: ``cosim_step_us``, one 4 ms step through the step API
from Python (``set_inputs`` then ``step``; one internal step); ``cosim_loop_step_us``, one
internal step inside one long ``step`` call (the compiled loop's own cost: the rest of
``cosim_step_us`` is the call from Python); ``cosim_get_us``, reading six channels after it;
``fmu_step_us``, one 4 ms communication step through FMPy's low-level API (``setReal``,
``doStep``, ``getReal`` of the six outputs); ``fmu_first_load_s``, a fresh process's first
FMU instance from extraction to the end of initialization (truckdyn imported, the vehicle
built, its compiled loop loaded from Numba's cache); ``fmu_warm_load_s``, a second instance
in that process. Targets: cosim_step_us ≤ 20, fmu_step_us ≤ 100.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from truckdyn.cosim import Cosim
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.run import prepare

H = 4e-3
N = 2000
OUTPUTS = [
    "tractor.chassis.cg.y",
    "tractor.chassis.cg.ay",
    "tractor.chassis.cg.yaw_rate",
    "trailer.chassis.cg.roll",
    "trailer.articulation",
    "tractor.steer.left.fz",
]
LOAD = r"""
import json, sys, time
t0 = time.perf_counter()
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
path = sys.argv[1]
md = read_model_description(path)
times = []
for k in range(2):
    t = time.perf_counter()
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName=f"i{k}")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    times.append(time.perf_counter() - (t0 if k == 0 else t))
print(json.dumps(times))
"""


def _cosim_step_us() -> tuple[float, float, float]:
    vm = prepare(shipped_vehicle("tractor_semitrailer_4x2"), "rigid")
    c = Cosim(vm, initial_speed=16.6667)
    for k in range(200):  # warm
        c.set_inputs(steering_wheel_angle=0.1 * (k % 7))
        c.step(H)
    t = time.perf_counter()
    for k in range(N):
        c.set_inputs(steering_wheel_angle=0.1 * (k % 7))
        c.step(H)
    step = (time.perf_counter() - t) / N * 1e6
    c.step(N * H)  # warm the long call
    t = time.perf_counter()
    c.step(N * H)
    inner = (time.perf_counter() - t) / N * 1e6
    c.get(OUTPUTS)  # finds the readers
    t = time.perf_counter()
    for _ in range(200):
        c.get(OUTPUTS)
    return step, inner, (time.perf_counter() - t) / 200 * 1e6


def _fmu(folder: Path) -> Path:
    from truckdyn.cosim.fmu import build_fmu

    return build_fmu(
        shipped_vehicle("tractor_semitrailer_4x2"),
        folder / "truck.fmu",
        outputs=OUTPUTS,
        chassis="rigid",
        dt=H,
    )


def _fmu_step_us(path: Path) -> float:
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(path))
    refs = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(
        guid=md.guid,
        unzipDirectory=extract(str(path)),
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="bench",
    )
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    swa, out = [refs["steering_wheel_angle"]], [refs[n] for n in OUTPUTS]
    t_sim = 0.0
    for k in range(200 + N):
        if k == 200:
            t = time.perf_counter()
        s.setReal(swa, [0.1 * (k % 7)])
        s.doStep(currentCommunicationPoint=t_sim, communicationStepSize=H)
        s.getReal(out)
        t_sim += H
    us = (time.perf_counter() - t) / N * 1e6
    s.terminate()
    s.freeInstance()
    return us


def run() -> dict[str, float]:
    step, inner, get = _cosim_step_us()
    out = {"cosim_step_us": step, "cosim_loop_step_us": inner, "cosim_get_us": get}
    with tempfile.TemporaryDirectory() as tmp:
        path = _fmu(Path(tmp))
        out["fmu_step_us"] = _fmu_step_us(path)
        done = subprocess.run(
            [sys.executable, "-c", LOAD, str(path)], capture_output=True, text=True, check=True
        )
        first, warm = json.loads(done.stdout.splitlines()[-1])
    return out | {"fmu_first_load_s": first, "fmu_warm_load_s": warm}


if __name__ == "__main__":
    print(json.dumps(run(), indent=2))
