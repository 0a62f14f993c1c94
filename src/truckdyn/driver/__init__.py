"""Drivers: open-loop tables (steering-wheel angle, throttle, brake, gear, clutch), a preview
path follower on the standard manoeuvres' paths and a PI speed controller.

:class:`Driver` (spec) → ``build_driver(driver, steering_ratio, wheelbase)`` →
(:class:`DriverArrays`, state), stepped by the compiled
``driver_step(drv, dstate, t, dt, x, y, yaw, speed, ratio, out)``.
"""

from truckdyn.describe.driver import Driver
from truckdyn.driver.build import build_driver, path_of
from truckdyn.driver.kernel import N_OUT, DriverArrays, driver_step, stop_reached

__all__ = [
    "N_OUT",
    "Driver",
    "DriverArrays",
    "build_driver",
    "driver_step",
    "path_of",
    "stop_reached",
]
