"""The compiled driver: :class:`DriverArrays`, its state vector and :func:`driver_step`.

``driver_step`` is called once per integration step at t = 0, dt, 2 dt, … with the vehicle's
reference point (the tractor's front-axle centre) position, heading and forward speed. It
advances its states from the previous call to t and writes the inputs to hold until the next
call: ``out[0]`` steering-wheel angle [rad] (positive left), ``out[1]`` throttle 0..1,
``out[2]`` brake pedal 0..1, ``out[3]`` gear (a whole number as float; 0 neutral, -1 the
drive-line chooses), ``out[4]`` clutch 0..1 (1 engaged).

Steering filter: first order, H(s) = 1 / (1 + s/ωc), stepped exactly for an input that is
linear between calls (first-order hold): y₁ = a y₀ + (1 − a) u₀ + (u₁ − u₀)(1 − (1 − a)/(ωc dt)),
a = exp(−ωc dt). The first call starts it at rest on its input.

Path follower: the path's curvature fed forward plus a pure-pursuit feedback (R. C. Coulter,
"Implementation of the pure pursuit path tracking algorithm", CMU-RI-TR-92-01, 1992; a
single-point preview law, cf. C. C. MacAdam, IEEE Trans. SMC-11, 1981), at the front axle.
The reference point F is projected on the path at P; the target T lies a preview distance
max(preview_min, preview_time · speed) further along it. Pure pursuit at the front axle: a
kinematic single-track vehicle whose front axle runs on the circle through F, tangent to the
front wheel's heading yaw + δ, and through T has sin δ = (2L/d) sin(γ − δ), i.e.
δ_pp = atan2(a sin γ, 1 + a cos γ), a = gain · 2L/d, d = |FT|, γ = bearing of T − yaw, L the
wheelbase. The steering is δ = δ_ff + δ_pp(F, yaw) − δ_pp(P, θ_P − δ_ff), θ_P the path's
heading at P and δ_ff the road-wheel angle with which a kinematic single-track vehicle keeps
its front axle on the path (dδ/ds = κ − sin(δ)/L along the path, κ its curvature; computed
when the driver is built): on the path the two pursuit terms cancel, so the front axle follows
it without cutting corners; off it they steer back as pure pursuit does. Tyre slip leaves a
steady error that the gain reduces. Steering-wheel angle = ratio · δ.

Speed controller: e = v_target(t) − speed, throttle = clip(s·kp e + ki ∫e dt, 0, 1), brake =
clip(−brake_gain · (kp e + ki ∫e dt), 0, 1); the integral is not advanced while the pedal it
drives is saturated in the direction of e. s = i_top / i (the drive-line's total ratio in its
top gear over the engaged one; 1 without a drive-line or in neutral) keeps the throttle's
proportional tractive force per m/s of error the same in every gear: with the top gear's kp
in first gear (a 15 times larger ratio) the loop drove the drive-line's 1 Hz shuffle into a
limit cycle, the drive tyres swinging ±10 kN at a steady 1.5 m/s. The integral, which finds
the throttle that holds the speed against the resistances and acts far below the shuffle,
and the brake, whose torque does not go through the gears, are not scaled.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

# time tables (DriverArrays.tab_*)
SWA, THROTTLE, BRAKE, GEAR, CLUTCH, TARGET_SPEED = range(6)
N_TABLES = 6
# DriverArrays.params
(
    STEER_MODE,
    PEDAL_MODE,
    GEAR_AUTO,
    OMEGA_C,
    RATIO,
    WHEELBASE,
    PREVIEW_TIME,
    PREVIEW_MIN,
    GAIN,
    KP,
    KI,
    BRAKE_GAIN,
    TOP_RATIO,
) = range(13)
N_PARAMS = 13
STEER_TABLE, STEER_PATH = 0, 1
PEDAL_TABLES, PEDAL_SPEED = 0, 1
# driver state
STARTED, SWA_OUT, SWA_IN, SPEED_INTEGRAL, PATH_SEGMENT = range(5)
STATE_SIZE = 5
N_OUT = 5


class DriverArrays(NamedTuple):
    """The driver's numbers (read-only). Table k (``SWA`` rad, ``THROTTLE``, ``BRAKE``,
    ``GEAR`` stepwise, ``CLUTCH``, ``TARGET_SPEED`` m/s; over t in s) owns the rows
    ``tab_start[k]:tab_start[k+1]`` of ``tab_t`` and ``tab_v``. ``path[0]``, ``path[1]``: the
    path's x, y [m]; ``path[2]`` the arc length at each point [m]; ``path[3]`` the kinematic
    road-wheel angle that keeps the front axle on the path [rad]; ``path[4]`` the path's
    heading [rad] (two dummy points without a path). ``params``: see the index names (modes,
    ωc [rad/s], steering ratio, wheelbase [m], preview time [s], minimum preview [m], gain,
    kp [1/(m/s)], ki [1/m], brake gain, the drive-line's top-gear total ratio or 0)."""

    params: np.ndarray  # float64[N_PARAMS]
    tab_start: np.ndarray  # int64[N_TABLES + 1]
    tab_t: np.ndarray  # float64[nt]
    tab_v: np.ndarray  # float64[nt]
    path: np.ndarray  # float64[5, np], np >= 2


@njit(cache=True)
def driver_step(
    drv: DriverArrays,
    dstate: np.ndarray,
    t: float,
    dt: float,
    x: float,
    y: float,
    yaw: float,
    speed: float,
    ratio: float,
    out: np.ndarray,
) -> None:
    """Driver inputs at time t [s] (see the module docstring); ``dt`` [s] is the time since
    the previous call (unused on the first); ``ratio`` the drive-line's engaged total ratio
    (0: none, or neutral). Allocates nothing."""
    p, start, ts, vs, path = drv.params, drv.tab_start, drv.tab_t, drv.tab_v, drv.path
    started = dstate[STARTED] != 0.0
    # every table at t (linear; the gear stepwise), written out rather than called
    swa = throttle = brake = gear = clutch = target = 0.0
    for k in range(N_TABLES):
        lo, hi = start[k], start[k + 1] - 1
        if t < ts[lo]:
            v = vs[lo]
        elif t >= ts[hi]:
            v = vs[hi]
        else:
            while hi - lo > 1:  # ts[lo] <= t < ts[hi]
                mid = (lo + hi) >> 1
                if ts[mid] <= t:
                    lo = mid
                else:
                    hi = mid
            v = (
                vs[lo]
                if k == GEAR
                else vs[lo] + (vs[hi] - vs[lo]) * (t - ts[lo]) / (ts[hi] - ts[lo])
            )
        if k == SWA:
            swa = v
        elif k == THROTTLE:
            throttle = v
        elif k == BRAKE:
            brake = v
        elif k == GEAR:
            gear = v
        elif k == CLUTCH:
            clutch = v
        else:
            target = v

    if p[STEER_MODE] == STEER_PATH:
        m = path.shape[1]
        seg = int(dstate[PATH_SEGMENT])
        if not started:  # nearest segment over the whole path
            best = np.inf
            for i in range(m - 1):
                ex, ey = path[0, i + 1] - path[0, i], path[1, i + 1] - path[1, i]
                u = ((x - path[0, i]) * ex + (y - path[1, i]) * ey) / (ex * ex + ey * ey)
                u = min(max(u, 0.0), 1.0)
                dist = (x - path[0, i] - u * ex) ** 2 + (y - path[1, i] - u * ey) ** 2
                if dist < best:
                    best, seg = dist, i
        # walk to the segment the point projects on: forward first, else back
        moved = False
        while True:
            ex, ey = path[0, seg + 1] - path[0, seg], path[1, seg + 1] - path[1, seg]
            u = ((x - path[0, seg]) * ex + (y - path[1, seg]) * ey) / (ex * ex + ey * ey)
            if u > 1.0 and seg < m - 2:
                seg += 1
                moved = True
            elif u < 0.0 and seg > 0 and not moved:
                seg -= 1
            else:
                break
        dstate[PATH_SEGMENT] = seg
        # the projection P, the path's heading and kinematic steering angle there
        ds = path[2, seg + 1] - path[2, seg]
        px, py = path[0, seg] + u * ex, path[1, seg] + u * ey
        uc = min(max(u, 0.0), 1.0)
        delta_ff = path[3, seg] + uc * (path[3, seg + 1] - path[3, seg])
        theta = path[4, seg] + uc * (path[4, seg + 1] - path[4, seg])
        # the target T a preview distance further along the path
        s_target = path[2, seg] + u * ds + max(p[PREVIEW_MIN], p[PREVIEW_TIME] * abs(speed))
        lo, hi = seg, m - 1
        if s_target >= path[2, hi]:
            lo = m - 2
        else:
            while hi - lo > 1:
                mid = (lo + hi) >> 1
                if path[2, mid] <= s_target:
                    lo = mid
                else:
                    hi = mid
        f = (s_target - path[2, lo]) / (path[2, lo + 1] - path[2, lo])
        tx = path[0, lo] + f * (path[0, lo + 1] - path[0, lo])
        ty = path[1, lo] + f * (path[1, lo + 1] - path[1, lo])
        # pursuit from the vehicle, minus pursuit from P on the path (the feedback is zero on
        # the path), plus the path's own steady angle
        delta = delta_ff
        for sign, fx, fy, heading in ((1.0, x, y, yaw), (-1.0, px, py, theta - delta_ff)):
            gamma = math.atan2(ty - fy, tx - fx) - heading
            gamma -= 2.0 * math.pi * math.floor((gamma + math.pi) / (2.0 * math.pi))
            a = p[GAIN] * 2.0 * p[WHEELBASE] / math.hypot(tx - fx, ty - fy)
            delta += sign * math.atan2(a * math.sin(gamma), 1.0 + a * math.cos(gamma))
        swa = p[RATIO] * delta

    if not started:
        dstate[SWA_OUT] = swa
        dstate[SPEED_INTEGRAL] = 0.0
    elif dt > 0.0:
        wdt = p[OMEGA_C] * dt
        c = -math.expm1(-wdt)  # 1 - a
        u0 = dstate[SWA_IN]
        dstate[SWA_OUT] = (1.0 - c) * dstate[SWA_OUT] + c * u0 + (swa - u0) * (1.0 - c / wdt)
    dstate[SWA_IN] = swa
    dstate[STARTED] = 1.0

    if p[PEDAL_MODE] == PEDAL_SPEED:
        e = target - speed
        integral = dstate[SPEED_INTEGRAL] + (e * dt if started else 0.0)
        scale = p[TOP_RATIO] / ratio if ratio > 0.0 and p[TOP_RATIO] > 0.0 else 1.0
        pe = p[KP] * e
        if (scale * pe + p[KI] * integral > 1.0 and e > 0.0) or (
            -p[BRAKE_GAIN] * (pe + p[KI] * integral) > 1.0 and e < 0.0
        ):  # windup
            integral = dstate[SPEED_INTEGRAL]
        dstate[SPEED_INTEGRAL] = integral
        throttle = min(max(scale * pe + p[KI] * integral, 0.0), 1.0)
        brake = min(max(-p[BRAKE_GAIN] * (pe + p[KI] * integral), 0.0), 1.0)

    out[0] = dstate[SWA_OUT]
    out[1] = throttle
    out[2] = brake
    out[3] = -1.0 if p[GEAR_AUTO] != 0.0 else gear
    out[4] = clutch


@njit(cache=True)
def stop_reached(limits: np.ndarray, t: float, x: float, speed: float) -> bool:
    """Whether a manoeuvre's stop condition holds: ``limits`` = [min_time s, speed_below m/s,
    speed_above m/s, x_above m] (see ``truckdyn.describe.manoeuvre.stop_limits``)."""
    if t < limits[0]:
        return False
    return speed < limits[1] or speed > limits[2] or x > limits[3]
