"""An external controller drives the tractor semi-trailer FMU through FMPy's low-level API: a
driver in plain Python steers it through a 3.5 m lane change at 60 km/h (preview of the path
1.2 s ahead), and a damping loop on top steers against the tractor's yaw rate and with the
articulation rate: the trailer swings less (peak articulation 3.8 -> 3.2 deg) for a little
overshoot of the path. The FMU holds the speed with its internal
speed controller (steering is its only input). Needs the fmu extra (pythonfmu, fmpy).

Run: .venv/bin/python examples/fmu_lane_change.py  (writes fmu_lane_change.fmu and
fmu_lane_change.png here)
"""

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from truckdyn.cosim.fmu import build_fmu
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.io.result import save_figure

SPEED = 16.6667  # m/s
H = 0.02  # s, the controller's period and the FMU's communication step
T = 9.0  # s
PREVIEW = 1.2  # s
OUTPUTS = [
    "tractor.chassis.cg.x",
    "tractor.chassis.cg.y",
    "tractor.chassis.cg.yaw",
    "tractor.chassis.cg.yaw_rate",
    "trailer.articulation",
    "trailer.chassis.cg.ay",
]


def path_y(x):
    """m, the lane change: 3.5 m to the left over 30 m from x = 30 m, back over 30 m from 85 m."""
    up = np.clip((x - 30.0) / 30.0, 0.0, 1.0)
    down = np.clip((x - 85.0) / 30.0, 0.0, 1.0)
    smooth = lambda s: s * s * (3.0 - 2.0 * s)  # noqa: E731
    return 3.5 * (smooth(up) - smooth(down))


def controller(x, y, yaw, yaw_rate, articulation_rate, damping):
    """Steering-wheel angle [rad]: the heading to the previewed path point, plus (``damping``)
    a yaw-rate loop and articulation-rate feedback."""
    ahead = SPEED * PREVIEW
    heading = np.arctan2(path_y(x + ahead) - y, ahead)
    swa = 16.0 * (heading - yaw)  # about the steering ratio: road wheels on the heading error
    if damping:
        swa += -2.0 * yaw_rate + 3.0 * articulation_rate
    return float(np.clip(swa, -8.0, 8.0))


fmu = build_fmu(
    shipped_vehicle("tractor_semitrailer_4x2"),
    "fmu_lane_change.fmu",
    inputs=["steering_wheel_angle"],
    outputs=OUTPUTS,
    initial_speed=SPEED,
)
md = read_model_description(str(fmu))
refs = {v.name: v.valueReference for v in md.modelVariables}
folder = extract(str(fmu))
runs = {}
for damping in (False, True):
    slave = FMU2Slave(
        guid=md.guid,
        unzipDirectory=folder,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="truck",
    )
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.setReal([refs["initial_speed"]], [SPEED])
    slave.exitInitializationMode()
    rows, t, last = [], 0.0, 0.0
    while t < T - 1e-9:
        x, y, yaw, r, art, ay = slave.getReal([refs[n] for n in OUTPUTS])
        swa = controller(x, y, yaw, r, (art - last) / H, damping)
        last = art
        slave.setReal([refs["steering_wheel_angle"]], [swa])
        slave.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        t += H
        rows.append((t, x, y, art, ay, swa))
    slave.terminate()
    slave.freeInstance()
    runs[damping] = np.array(rows)

import matplotlib.pyplot as plt  # noqa: E402

fig, axes = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
for damping, label in ((False, "path preview only"), (True, "with yaw-rate loop")):
    t, x, y, art, ay, swa = runs[damping].T
    axes[0].plot(t, y, label=label)
    axes[1].plot(t, np.degrees(art), label=label)
    axes[2].plot(t, np.degrees(swa), label=label)
    print(
        f"{label:20s} peak trailer ay {np.abs(ay).max():.2f} m/s², articulation "
        f"{np.degrees(np.abs(art)).max():.2f} deg, final offset {y[-1] - path_y(x[-1]):+.2f} m"
    )
axes[0].plot(runs[True][:, 0], path_y(runs[True][:, 1]), "k:", label="path")
axes[0].set_ylabel("tractor y [m]")
axes[1].set_ylabel("articulation [deg]")
axes[2].set_ylabel("steering wheel [deg]")
axes[2].set_xlabel("time [s]")
axes[0].legend()
fig.suptitle("FMU driven by an external controller through FMPy, 60 km/h lane change")
save_figure(fig, "fmu_lane_change.png")
print("wrote fmu_lane_change.png")
