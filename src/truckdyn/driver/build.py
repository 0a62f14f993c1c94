"""Driver spec → :class:`DriverArrays` and its state vector."""

from __future__ import annotations

import numpy as np

from truckdyn.describe.driver import Driver
from truckdyn.driver import kernel as k
from truckdyn.driver.kernel import DriverArrays
from truckdyn.driver.paths import PATH_BUILDERS, offset_path


def _path_arrays(points: np.ndarray, wheelbase: float) -> np.ndarray:
    """Rows x, y, arc length s, the kinematic road-wheel angle δ(s) that keeps the front axle
    on the path, heading θ (at each point the mean of its two segments')."""
    step = np.diff(points, axis=0)
    length = np.hypot(*step.T)
    s = np.concatenate([[0.0], np.cumsum(length)])
    heading = np.unwrap(np.arctan2(step[:, 1], step[:, 0]))
    theta = np.concatenate([heading[:1], 0.5 * (heading[1:] + heading[:-1]), heading[-1:]])
    kappa = np.zeros(len(points))  # the turn at each point over its two segments' mean length
    kappa[1:-1] = np.diff(heading) / (0.5 * (length[1:] + length[:-1]))
    delta = kinematic_steer(s, kappa, wheelbase)
    return np.ascontiguousarray(np.vstack([points.T, s, delta, theta]), dtype=np.float64)


def kinematic_steer(s: np.ndarray, kappa: np.ndarray, wheelbase: float) -> np.ndarray:
    """Road-wheel angle δ(s) [rad] of a kinematic single-track vehicle whose front axle runs
    on a path of curvature κ(s) (piecewise linear): the front wheel's heading yaw + δ turns
    with the path, dδ/ds = κ − sin(δ)/L (yaw rate = front-axle speed · sin δ / L); RK4 over
    each interval, starting from the steady angle asin(L κ(0)); held within ±90° where the
    path turns tighter than the vehicle can."""
    half_pi = 0.5 * np.pi
    delta = np.empty_like(s)
    delta[0] = np.arcsin(np.clip(wheelbase * kappa[0], -1.0, 1.0))

    def rate(d: float, k: float) -> float:
        return k - np.sin(d) / wheelbase

    for i in range(len(s) - 1):
        h, k0, k1 = s[i + 1] - s[i], kappa[i], kappa[i + 1]
        km, d = 0.5 * (k0 + k1), delta[i]
        r1 = rate(d, k0)
        r2 = rate(d + 0.5 * h * r1, km)
        r3 = rate(d + 0.5 * h * r2, km)
        r4 = rate(d + h * r3, k1)
        delta[i + 1] = np.clip(d + h * (r1 + 2.0 * r2 + 2.0 * r3 + r4) / 6.0, -half_pi, half_pi)
    return delta


def path_of(driver: Driver, wheelbase: float, steer_track: float | None = None) -> np.ndarray:
    """The follower's path (N, 2) [m] with its lateral offset applied; (0, 2) for open-loop
    steering."""
    st = driver.steering
    if st.kind != "path_follower":
        return np.zeros((0, 2))
    points = PATH_BUILDERS[st.path.kind](st.path, wheelbase, steer_track)
    return offset_path(points, st.lateral_offset)


def build_driver(driver: Driver, steering_ratio: float, wheelbase: float,
                 steer_track: float | None = None,
                 top_ratio: float = 0.0) -> tuple[DriverArrays, np.ndarray]:  # fmt: skip
    """The compiled driver and its initial state. ``steering_ratio``: steering-wheel angle /
    road-wheel angle; ``wheelbase`` [m] (front axle to the rear axle or the drive axles'
    centre); ``steer_track`` [m]: the steer axle's track (only the pbs_turn_90 path uses it);
    ``top_ratio``: the drive-line's total ratio in its top gear (0: no drive-line), which
    the speed controller's gains refer to."""
    if steering_ratio <= 0 or wheelbase <= 0:
        raise ValueError(
            f"steering_ratio and wheelbase must be positive, got "
            f"{steering_ratio:g} and {wheelbase:g}"
        )
    p = np.zeros(k.N_PARAMS)
    p[k.RATIO], p[k.WHEELBASE] = steering_ratio, wheelbase
    p[k.OMEGA_C] = 2.0 * np.pi * driver.steering_cutoff_hz
    st, ped = driver.steering, driver.pedals
    zero = [[0.0, 0.0]]
    tables: dict[int, list[list[float]]] = {
        k.SWA: [[t, np.radians(a)] for t, a in st.angle_deg] if st.kind == "table" else zero,
        k.THROTTLE: ped.throttle if ped.kind == "tables" else zero,
        k.BRAKE: ped.brake if ped.kind == "tables" else zero,
        k.GEAR: zero if driver.gear == "auto" else driver.gear,
        k.CLUTCH: driver.clutch,
        k.TARGET_SPEED: ped.speed if ped.kind == "speed_controller" else zero,
    }
    p[k.STEER_MODE] = k.STEER_PATH if st.kind == "path_follower" else k.STEER_TABLE
    p[k.PEDAL_MODE] = k.PEDAL_SPEED if ped.kind == "speed_controller" else k.PEDAL_TABLES
    if st.kind == "path_follower":
        p[k.PREVIEW_TIME], p[k.PREVIEW_MIN], p[k.GAIN] = st.preview_time, st.preview_min, st.gain
        path = _path_arrays(path_of(driver, wheelbase, steer_track), wheelbase)
    else:
        path = _path_arrays(np.array([[0.0, 0.0], [1.0, 0.0]]), wheelbase)
    if ped.kind == "speed_controller":
        p[k.KP], p[k.KI], p[k.BRAKE_GAIN] = ped.kp, ped.ki, ped.brake_gain
    p[k.TOP_RATIO] = top_ratio
    p[k.GEAR_AUTO] = float(driver.gear == "auto")
    rows = [np.array(tables[i], dtype=float) for i in range(k.N_TABLES)]
    start = np.cumsum([0] + [len(r) for r in rows]).astype(np.int64)
    arrays = DriverArrays(
        p,
        start,
        np.concatenate([r[:, 0] for r in rows]),
        np.concatenate([r[:, 1] for r in rows]),
        path,
    )
    return arrays, np.zeros(k.STATE_SIZE)
