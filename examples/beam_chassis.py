"""The flatbed chassis from Python: solve, look at it, change a spring, re-solve in time.

Run: .venv/bin/python examples/beam_chassis.py  (writes beam_chassis.png here)
"""

import numpy as np

from truckdyn.chassis.case import load_case
from truckdyn.chassis.plots import plot_chassis_deformation
from truckdyn.chassis.values import PointLoad, Spring
from truckdyn.cli import shipped_chassis

# 1. the shipped case: 13.6 m flatbed, kingpin + tridem, two 10 t blocks, 0.2 g left turn
chassis, loads, options = load_case(shipped_chassis("flatbed"))
d = chassis.solve(loads, **options)
print(f"twist front to rear: {np.degrees(d.twist[-1] - d.twist[0]):.3f} deg")
for r in d.support_reactions:
    print(f"  support at {r.x:5.2f} m carries {r.fz / 1e3:7.2f} kN")
at_sensors = d.at([2.0, 9.5])  # roll sensors 10 m and 2.5 m from the rear
print("roll at the sensors [deg]:", np.round(np.degrees(at_sensors.twist), 4))
plot_chassis_deformation(d, "beam_chassis.png", title="flatbed, 0.2 g")

# 2. a bump stop on the rear axle: a piecewise-linear spring, solved by Newton iteration
stop = Spring.with_bump_stops(5.73e5, jounce_clearance=0.08, stop_stiffness=5e6)
print("rear-axle spring force at 0.10 m compression:", round(stop.force_at(0.10)), "N")

# 3. in a time simulation: lay the loads out once, update amplitudes, re-solve only when
#    the error estimate (docs/physics.md, error estimate) says the kept deformation is off
case = chassis.load_case(loads, **options)
case.solve()
kept = case.deformation(chassis.x_nodes)
braking = [PointLoad(ld.x, fz=1.05 * ld.fz, fy=ld.fy, z=ld.z) for ld in loads]
check = chassis.check_resolve(kept, braking, **options, force_tol=2e3, moment_tol=1e4)
print(
    f"after a 5 % load change: force residual {check.force:.0f} N, "
    f"re-solve needed: {check.needs_resolve}"
)
