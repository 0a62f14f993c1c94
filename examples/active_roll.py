"""An active roll controller on the trailer of the reference tractor semi-trailer, in the
60 km/h double lane change: a Python function called at 50 Hz reads the trailer's roll and
roll rate and pushes on its air springs (left against right) to hold it upright.

Run: .venv/bin/python examples/active_roll.py  (writes active_roll.png here)
"""

import numpy as np

from truckdyn.describe.manoeuvre import find_manoeuvre
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.io.result import save_figure
from truckdyn.run import prepare, simulate

vehicle = prepare(shipped_vehicle("tractor_semitrailer_4x2"), "rigid")
manoeuvre = find_manoeuvre("double_lane_change_60kmh")
springs = [
    (f"trailer.axle{k}.{side}.spring", sign)
    for k in (1, 2, 3)
    for side, sign in (("left", 1.0), ("right", -1.0))
]


def roll_controller(view):
    """PD on the trailer's roll [rad] and roll rate [rad/s]: force per spring [N]."""
    roll, rate = view.roll("trailer")
    push = -2.0e5 * roll - 2.0e4 * rate  # positive roll is right side down: lift the right
    return {"strut_forces": {name: sign * push for name, sign in springs}}


passive = simulate(vehicle, manoeuvre)
active = simulate(vehicle, manoeuvre, controller=roll_controller, controller_rate_hz=50.0)
for label, r in (("passive", passive), ("active", active)):
    roll = np.degrees(r["trailer.chassis.cg.roll"])
    print(
        f"{label:8s} trailer roll peak {np.abs(roll).max():.2f} deg, "
        f"largest trailer axle LTR {np.abs(r['trailer.axle3.ltr']).max():.2f}"
    )
fig = passive.plot(["trailer.chassis.cg.roll"], title="trailer roll, passive")
save_figure(fig, "active_roll.png")
print("wrote active_roll.png")
