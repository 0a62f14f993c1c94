"""The FMU (pythonfmu, FMI 2.0 co-simulation) through FMPy: the model description passes FMPy's
validation; ``simulate_fmu`` with an input table is ``simulate`` with the same table; two
instances in one process stay apart; a saved FMU state rolls back exactly; bad inputs give
fmi2Error and a log line naming them, not a crash. And a plain C host (dlopen, libpython
loaded first) runs it. Slow: building and loading FMUs."""

import os
import subprocess
import sys
import sysconfig
from pathlib import Path

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import extract, read_model_description, simulate_fmu  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmpy.fmi2 import FMU2Slave, fmi2Discard  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from truckdyn.cosim.fmu import build_fmu  # noqa: E402
from truckdyn.describe.manoeuvre import Manoeuvre  # noqa: E402
from truckdyn.describe.vehicle import shipped_vehicle  # noqa: E402
from truckdyn.run import prepare, simulate  # noqa: E402

pytestmark = pytest.mark.slow

H = 0.02  # s, communication step: 5 internal steps
SPEED = 16.6667  # m/s
STRUT = "tractor.steer.left.spring"
OUTPUTS = [
    "tractor.chassis.cg.y",
    "tractor.chassis.cg.ay",
    "tractor.chassis.cg.yaw_rate",
    "trailer.chassis.cg.roll",
    "trailer.articulation",
    "tractor.steer.left.fz",
]


@pytest.fixture(scope="module")
def fmu(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("fmu") / "truck.fmu"
    return build_fmu(
        shipped_vehicle("tractor_semitrailer_4x2"),
        path,
        inputs=["steering_wheel_angle", f"{STRUT}.force", "tractor.steer.left.road_height"],
        outputs=OUTPUTS,
        initial_speed=SPEED,
    )


@pytest.fixture(scope="module")
def unzipped(fmu):
    return extract(str(fmu))


def _slave(unzipped, name: str) -> tuple[FMU2Slave, dict]:
    """An initialized instance (FMPy's default logger prints the FMU's log) and the value
    references by name."""
    md = read_model_description(unzipped)
    refs = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipped,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName=name,
    )
    slave.instantiate(loggingOn=True)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    return slave, refs


def test_the_model_description_passes_fmpys_validation(fmu):
    problems = validate_fmu(str(fmu))
    assert problems == []
    md = read_model_description(str(fmu))
    variables = {v.name: v for v in md.modelVariables}
    assert variables["tractor.chassis.cg.ay"].unit == "m/s^2"
    assert variables["steering_wheel_angle"].causality == "input"
    assert {"payload_mass", "payload_cg_height", "initial_speed"} <= set(variables)
    assert len(md.initialUnknowns) == len(md.outputs) == len(OUTPUTS)


def test_simulate_fmu_with_an_input_table_is_simulate_with_that_table(fmu):
    """FMPy sets the table's value at each communication point and steps 20 ms; simulate
    with a controller at 50 Hz returning the table's value at its call is the same input
    history over the same steps, so the outputs (the sample of each step's last internal
    step) are simulate's bit for bit (one internal step off they differ by up to 15 %)."""
    t = np.array([0.0, 0.5, 1.0, 1.5, 2.0, 3.0])
    swa = np.array([0.0, 0.0, 0.8, -0.8, 0.0, 0.0])
    table = np.array(
        list(zip(t, swa, strict=True)), dtype=[("time", float), ("steering_wheel_angle", float)]
    )
    out = simulate_fmu(
        str(fmu), stop_time=3.0, step_size=H, output_interval=H, input=table, output=OUTPUTS
    )
    vm = prepare(shipped_vehicle("tractor_semitrailer_4x2"))
    man = Manoeuvre.model_validate(
        {
            "schema_version": 1,
            "name": "table",
            "duration": 3.0,
            "initial_speed": SPEED,
            "driver": {"pedals": {"kind": "speed_controller", "speed": [[0.0, SPEED]]}},
        }
    )
    reference = simulate(
        vm,
        man,
        controller_rate_hz=1.0 / H,
        controller=lambda v: {"steering_wheel_angle": np.interp(v.t, t, swa)},
    )
    dt = reference.info.solver["dt"]
    times = out["time"][1:]
    index = np.round(times / dt).astype(int) - 1  # the last internal step before each point
    for name in OUTPUTS:
        assert np.array_equal(out[name][1:], reference[name][index]), name
    assert np.abs(out["tractor.chassis.cg.ay"]).max() > 0.5  # m/s²: it turned


def test_two_instances_in_one_process_stay_apart(unzipped):
    a, refs = _slave(unzipped, "a")
    b, _ = _slave(unzipped, "b")
    lone, _ = _slave(unzipped, "lone")
    swa, yaw = refs["steering_wheel_angle"], refs["tractor.chassis.cg.yaw_rate"]
    t = 0.0
    for _ in range(50):
        a.setReal([swa], [1.0])
        b.setReal([swa], [-1.0])
        lone.setReal([swa], [1.0])
        for s in (a, b, lone):
            s.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        t += H
    (ya,), (yb,), (yl,) = (s.getReal([yaw]) for s in (a, b, lone))
    assert ya > 0.05 and yb < -0.05
    assert ya == yl
    for s in (a, b, lone):
        s.terminate()
        s.freeInstance()


def test_a_saved_fmu_state_rolls_back_exactly(unzipped):
    s, refs = _slave(unzipped, "rollback")
    swa, force = refs["steering_wheel_angle"], refs[f"{STRUT}.force"]
    out = [refs[n] for n in OUTPUTS]

    def run(t0, n):
        rows, t = [], t0
        for k in range(n):
            s.setReal([swa, force], [0.5 * np.sin(k / 10.0), 2000.0 * np.cos(k / 7.0)])
            s.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            t += H
            rows.append(s.getReal(out))
        return np.array(rows)

    run(0.0, 25)
    state = s.getFMUstate()
    first = run(25 * H, 40)
    s.setFMUstate(state)
    again = run(25 * H, 40)
    assert np.array_equal(first, again)
    s.freeFMUstate(state)
    s.terminate()
    s.freeInstance()


def test_bad_inputs_give_an_fmi_error_status_and_a_log_line_not_a_crash(unzipped, capsys):
    s, refs = _slave(unzipped, "bad")
    swa = refs["steering_wheel_angle"]
    s.setReal([10_000], [1.0])  # no such variable: logged, and the next step refused
    assert "[ERROR] setReal: no variable with value reference 10000" in capsys.readouterr().out
    with pytest.raises(FMICallException) as e:
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
    assert e.value.status == fmi2Discard
    assert "value reference 10000 (this FMU's are 0..11): the step is not taken" in (
        capsys.readouterr().out
    )
    assert np.isnan(s.getReal([10_000])[0])
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
    assert "getReal: no variable with value reference 10000" in capsys.readouterr().out
    s.setReal([swa], [float("nan")])
    with pytest.raises(FMICallException) as e:  # pythonfmu's status of a step refused
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
    assert e.value.status == fmi2Discard
    assert "[ERROR] doStep: input steering_wheel_angle: not finite" in capsys.readouterr().out
    s.setReal([swa], [0.1])
    with pytest.raises(FMICallException) as e:
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.005)
    assert e.value.status == fmi2Discard
    assert "whole number of internal steps of 0.004 s" in capsys.readouterr().out
    # accepted at t = 0 (the FMU refuses a step from any other time): the refused ones took
    # nothing
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
    assert "but the FMU is at 0.02 s" in capsys.readouterr().out
    s.terminate()
    s.freeInstance()


C_HOST = r"""
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
#include "fmi2Functions.h"

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    fprintf(stderr, "[%s] %s\n", category, message);
}

#define LOAD(f) f##TYPE *f = (f##TYPE *)dlsym(lib, #f); if (!f) { puts(dlerror()); return 3; }

int main(int argc, char **argv) {
    /* argv: libpython, FMU binary, resources URI, guid, input vr, output vr */
    if (!dlopen(argv[1], RTLD_NOW | RTLD_GLOBAL)) { puts(dlerror()); return 2; }
    void *lib = dlopen(argv[2], RTLD_NOW);
    if (!lib) { puts(dlerror()); return 2; }
    LOAD(fmi2Instantiate) LOAD(fmi2SetupExperiment) LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode) LOAD(fmi2SetReal) LOAD(fmi2GetReal) LOAD(fmi2DoStep)
    LOAD(fmi2Terminate) LOAD(fmi2FreeInstance)
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2Component c = fmi2Instantiate("c_host", fmi2CoSimulation, argv[4], argv[3], &cb,
                                      fmi2False, fmi2False);
    if (!c) return 4;
    if (fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK) return 5;
    if (fmi2EnterInitializationMode(c) != fmi2OK) return 5;
    if (fmi2ExitInitializationMode(c) != fmi2OK) return 5;
    fmi2ValueReference in = atoi(argv[5]), out = atoi(argv[6]);
    double t = 0.0, h = 0.02, swa = 1.0, y = 0.0;
    for (int k = 0; k < 50; k++) {
        if (fmi2SetReal(c, &in, 1, &swa) != fmi2OK) return 6;
        if (fmi2DoStep(c, t, h, fmi2True) != fmi2OK) return 7;
        t += h;
    }
    if (fmi2GetReal(c, &out, 1, &y) != fmi2OK) return 8;
    printf("%.17g\n", y);
    if (fmi2Terminate(c) != fmi2OK) return 9;
    fmi2FreeInstance(c);
    fflush(stdout);
    _exit(0);  /* not exit(): see docs/cosim.md, a C host's exit */
}
"""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the C host is Linux's dlopen")
def test_a_plain_c_host_runs_it_with_libpython_loaded_first(unzipped, tmp_path):
    """A C program dlopens libpython (RTLD_GLOBAL) and then the FMU's binary, steps it 1 s
    with 1 rad on the steering wheel and prints the yaw rate: the FMPy instance's value. It
    ends with _exit: at a plain exit(), pythonfmu's teardown of its interpreter (Py_FinalizeEx
    in its worker thread) crashes once Numba-compiled code is loaded (docs/cosim.md)."""
    md = read_model_description(unzipped)
    refs = {v.name: v.valueReference for v in md.modelVariables}
    headers = Path(fmpy.__file__).parent / "c-code"
    exe = tmp_path / "host"
    (tmp_path / "host.c").write_text(C_HOST)
    subprocess.run(
        ["gcc", "-o", str(exe), str(tmp_path / "host.c"), f"-I{headers}", "-ldl"], check=True
    )
    libpython = Path(sysconfig.get_config_var("LIBDIR")) / sysconfig.get_config_var("INSTSONAME")
    binary = Path(unzipped) / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so"
    resources = (Path(unzipped) / "resources").as_uri()
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
    done = subprocess.run(
        [
            str(exe),
            str(libpython),
            str(binary),
            resources,
            md.guid,
            str(refs["steering_wheel_angle"]),
            str(refs["tractor.chassis.cg.yaw_rate"]),
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )
    assert done.returncode == 0, done.stdout + done.stderr[-2000:]
    s, _ = _slave(unzipped, "fmpy")
    t = 0.0
    for _ in range(50):
        s.setReal([refs["steering_wheel_angle"]], [1.0])
        s.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        t += H
    assert float(done.stdout.split()[-1]) == s.getReal([refs["tractor.chassis.cg.yaw_rate"]])[0]
    s.terminate()
    s.freeInstance()
