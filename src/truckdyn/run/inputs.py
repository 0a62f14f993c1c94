"""The vehicle's actuators in the compiled step: steering, drive-line, brakes, aerodynamic drag
(docs/physics.md, modular vehicle), from the driver's commands (:mod:`truckdyn.driver`).

* Steering: the steering-wheel angle / steering ratio is the steer axle's reference angle δ
  (the angle of a wheel midway between the kingpins). Each wheel turns by
  δ_w = δ + A (δ_A − δ), A the axle's ``ackermann`` (0 parallel steer, 1 full Ackermann, a
  linear blend between), δ_A the Ackermann angle of that wheel: both steered wheels and the
  middle of the unit's unsteered axles on one turn centre, cot δ_A = cot δ ∓ e/(2 l) (− for
  the inner wheel), e the ``kingpin_track`` (default the axle's track), l the wheelbase from
  the steer axle to the mean station of the unit's unsteered axles; so cot δ_o − cot δ_i = e/l
  at A = 1. Each wheel is clipped to ± ``max_angle_deg``. Steering compliance is not
  modelled.
* Drive-line: the rotating engine (its own body, ``engine_inertia``) turns at ω_e; the map
  gives its torque at ω_e and the throttle (speeds held within the map; below the map's
  lowest speed an idle governor adds ``IDLE_GAIN`` (ω_idle − ω_e)). Through the clutch and
  the gears (ratio i = i_g i_f) it drives the wheels by a torsion spring and damper (the
  shafts' ``shaft_stiffness``, ``shaft_damping``, at the wheels) on the twist
  θ_e / i − θ̄_w − θ₀ (θ̄_w the driven wheels' mean angle): the wheels share its torque T
  equally (open differentials) and the engine feels −T / i. The clutch (command 0..1)
  passes at most its share of ``CLUTCH_CAPACITY`` × the map's highest torque; beyond, it
  slips (θ₀ follows). A gear change keeps the twist. The propshaft torque T / i_f reacts on
  the engine body (+) and on the driven axles (−) about the chassis x axis, which twists
  the chassis (the tractor's roll when it pulls away). Gear −1 (automatic): up a gear above
  90 % of the map's highest speed, down below 110 % of its lowest, not again before the
  last shift is done; fuel and clutch cut for ``shift_time`` at each shift. (Without the
  engine's inertia, the map's steep fall near the rated speed, times i², acted as a damper
  on the wheels far beyond what an explicit 1 ms step holds.)
* Brakes: pedal → after the axle's ``dead_time`` and a first-order build-up of
  ``time_constant`` → capacity = torque gain × pressure on the axle, half per side. Each
  brake holds its wheel like dry friction: a stiff torsion spring and damper
  (:data:`BRAKE_STIFFNESS`, :data:`BRAKE_DAMPING`) to an anchor angle, its torque capped at
  the capacity; beyond it the anchor slides with the wheel (the brake slips, its torque the
  capacity against the spin). So a braked vehicle stops and stays parked without creeping.
* Aerodynamic drag ½ ρ CdA u |u| against the unit's forward speed u, at ``height``.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from truckdyn.multibody.dynamics import add_point_force, body_point
from truckdyn.multibody.model import Data

# driver outputs (truckdyn.driver.kernel)
SWA, THROTTLE, BRAKE, GEAR, CLUTCH = range(5)
# input state: current gear, shift timer [s], engine speed [rad/s], engine torque [N m],
# then per brake axle its pressure (0..1); then the pedal history (ring buffer)
S_GEAR, S_SHIFT, S_OMEGA, S_TORQUE, S_RING, S_OFFSET, S_RATIO = range(7)
N_STATE = 7
CLUTCH_CAPACITY = 1.5
"""Clutch torque capacity as a multiple of the map's highest torque."""
IDLE_GAIN = 100.0
"""N m s/rad, the idle governor's gain below the map's lowest speed."""
BRAKE_STIFFNESS = 2.0e5
"""N m/rad, a stuck brake's torsional stiffness at its wheel."""
BRAKE_DAMPING = 2.0e3
"""N m s/rad, its damping."""


class InputArrays(NamedTuple):
    """Actuator tables, flat (nt tyres, nd driven wheels, nk braked axles)."""

    steer_gain: np.ndarray  # float64[nt], reference road-wheel per steering-wheel angle
    steer_max: np.ndarray  # float64[nt], rad
    steer_ackermann: np.ndarray  # float64[nt], A (0 parallel .. 1 Ackermann)
    steer_cot: np.ndarray  # float64[nt], ∓e/(2 l): cot δ_A − cot δ (− left, + right wheel)
    drive_iv: np.ndarray  # int64[nd], velocity index of each driven wheel's spin
    drive_iq: np.ndarray  # int64[nd], its coordinate index
    crank: np.ndarray  # int64[2], coordinate and velocity index of the engine's rotation
    drive_axle: np.ndarray  # int64[na], driven axle bodies (propshaft reaction)
    engine: np.ndarray  # int64[2], engine body (-1: none), the chassis body carrying it
    map_speed: np.ndarray  # float64[ns], rad/s
    map_throttle: np.ndarray  # float64[nth]
    map_torque: np.ndarray  # float64[nth, ns], N m
    ratios: np.ndarray  # float64[ng], gear ratios, first gear first
    drive: np.ndarray  # float64[4], final drive ratio, shift time [s], shaft k, shaft c
    brake_axle: np.ndarray  # int64[nw], braked axle index of each braked wheel
    brake_iv: np.ndarray  # int64[nw], velocity index of the wheel's spin
    brake_iq: np.ndarray  # int64[nw], its coordinate index
    brake_gain: np.ndarray  # float64[nw], N m at full pressure
    brake_lag: np.ndarray  # float64[nk, 2], dead time steps, time constant [s]
    aero_body: np.ndarray  # int64[nu], frame body of a unit with drag
    aero: np.ndarray  # float64[nu, 4], ½ ρ CdA [kg/m], point of action (body frame) [m]


def new_input_state(ia: InputArrays, ring: int) -> np.ndarray:
    """Gear, shift timer, engine speed and torque, clutch offset and ratio, brake pressures,
    brake anchors, a pedal ring buffer."""
    s = np.zeros(N_STATE + ia.brake_lag.shape[0] + ia.brake_iv.shape[0] + ring + 1)
    s[S_GEAR] = 1.0
    s[S_RING] = 0.0
    return s


@njit(cache=True, inline="always")
def _interp(xs: np.ndarray, ys, x: float) -> float:
    n = xs.shape[0]
    if x <= xs[0]:
        return ys[0]
    if x >= xs[n - 1]:
        return ys[n - 1]
    k = 0
    while xs[k + 1] < x:
        k += 1
    return ys[k] + (ys[k + 1] - ys[k]) * (x - xs[k]) / (xs[k + 1] - xs[k])


@njit(cache=True)
def engine_torque(ia: InputArrays, omega: float, throttle: float) -> float:
    """Map torque [N m] at engine speed ω [rad/s] (clamped to the map) and throttle 0..1."""
    th = ia.map_throttle
    j = 0
    while j < th.shape[0] - 2 and throttle > th[j + 1]:
        j += 1
    t0 = _interp(ia.map_speed, ia.map_torque[j], omega)
    t1 = _interp(ia.map_speed, ia.map_torque[j + 1], omega)
    w = min(max((throttle - th[j]) / (th[j + 1] - th[j]), 0.0), 1.0)
    return t0 + w * (t1 - t0)


@njit(cache=True)
def _driveline(ia: InputArrays, d: Data, q: np.ndarray, v: np.ndarray, cmd: np.ndarray,
               state: np.ndarray, dt: float, tau: np.ndarray,
               fext: np.ndarray) -> None:  # fmt: skip
    """The drive-line's torques (see the module docstring)."""
    nd = ia.drive_iv.shape[0]
    theta_w, omega_w = 0.0, 0.0
    for k in range(nd):
        theta_w += q[ia.drive_iq[k]] / nd
        omega_w += v[ia.drive_iv[k]] / nd
    theta_e, omega_e = q[ia.crank[0]], v[ia.crank[1]]
    gear = int(state[S_GEAR])
    ng = ia.ratios.shape[0]
    wanted = int(cmd[GEAR])
    speeds = ia.map_speed
    top = speeds[speeds.shape[0] - 1]
    if wanted < 0 and state[S_SHIFT] <= 0.0:  # automatic, once the last shift is done
        if omega_e > 0.9 * top and gear < ng:
            gear += 1
            state[S_SHIFT] = ia.drive[1]
        elif omega_e < 1.1 * speeds[0] and gear > 1:
            gear -= 1
            state[S_SHIFT] = ia.drive[1]
    elif wanted > 0 and wanted != gear:
        gear = min(wanted, ng)
        state[S_SHIFT] = ia.drive[1]
    state[S_GEAR] = gear
    ratio = 0.0 if wanted == 0 else ia.ratios[gear - 1] * ia.drive[0]
    shifting = state[S_SHIFT] > 0.0
    if shifting:
        state[S_SHIFT] -= dt
    torque = 0.0 if shifting else engine_torque(ia, omega_e, cmd[THROTTLE])
    if omega_e < speeds[0]:
        torque = max(torque, IDLE_GAIN * (speeds[0] - omega_e))
    clutch = 0.0 if shifting else min(max(cmd[CLUTCH], 0.0), 1.0)
    shaft = 0.0
    if ratio > 0.0:
        if ratio != state[S_RATIO] and state[S_RATIO] > 0.0:  # keep the twist over a shift
            twist = theta_e / state[S_RATIO] - theta_w - state[S_OFFSET]
            state[S_OFFSET] = theta_e / ratio - theta_w - twist
        elif state[S_RATIO] <= 0.0:
            state[S_OFFSET] = theta_e / ratio - theta_w
        k_s, c_s = ia.drive[2], ia.drive[3]
        rate = omega_e / ratio - omega_w
        shaft = k_s * (theta_e / ratio - theta_w - state[S_OFFSET]) + c_s * rate
        cap = clutch * CLUTCH_CAPACITY * ia.map_torque.max() * ratio
        if abs(shaft) > cap:  # the clutch slips: the twist is held at its capacity
            shaft = math.copysign(cap, shaft)
            state[S_OFFSET] = theta_e / ratio - theta_w - (shaft - c_s * rate) / k_s
    state[S_RATIO] = ratio
    state[S_OMEGA], state[S_TORQUE] = omega_e, torque
    tau[ia.crank[1]] += torque - (shaft / ratio if ratio > 0.0 else 0.0)
    for k in range(nd):
        tau[ia.drive_iv[k]] += shaft / nd
    prop = shaft / ia.drive[0]
    frame = ia.engine[1]
    ex, ey, ez = d.R[frame, 0, 0], d.R[frame, 1, 0], d.R[frame, 2, 0]
    if ia.engine[0] >= 0:
        fext[ia.engine[0], 3] += prop * ex
        fext[ia.engine[0], 4] += prop * ey
        fext[ia.engine[0], 5] += prop * ez
    share = prop / ia.drive_axle.shape[0]
    for a in ia.drive_axle:
        fext[a, 3] -= share * ex
        fext[a, 4] -= share * ey
        fext[a, 5] -= share * ez


@njit(cache=True, inline="always")
def wheel_angle(ia: InputArrays, t: int, swa: float) -> float:
    """Steer angle [rad] of tyre ``t`` at steering-wheel angle ``swa`` [rad] (module doc)."""
    a = swa * ia.steer_gain[t]
    if ia.steer_ackermann[t] > 0.0:  # cot δ_A = cot δ + c, continuous past 90°
        full = math.atan2(math.sin(a), math.cos(a) + ia.steer_cot[t] * math.sin(a))
        a += ia.steer_ackermann[t] * (full - a)
    return min(max(a, -ia.steer_max[t]), ia.steer_max[t])


@njit(cache=True)
def apply_inputs(ia: InputArrays, d: Data, q: np.ndarray, v: np.ndarray, cmd: np.ndarray,
                 state: np.ndarray, dt: float, steer: np.ndarray, tau: np.ndarray,
                 fext: np.ndarray) -> None:  # fmt: skip
    """The actuators' joint torques ``tau`` and wrenches ``fext`` (both overwritten) and the
    tyres' ``steer`` angles, from the driver's commands ``cmd`` (after kinematics); advances
    the input ``state`` by ``dt``."""
    tau[:] = 0.0
    fext[:, :] = 0.0
    for t in range(steer.shape[0]):
        steer[t] = wheel_angle(ia, t, cmd[SWA])
    nd = ia.drive_iv.shape[0]
    if nd > 0:
        _driveline(ia, d, q, v, cmd, state, dt, tau, fext)
    nk, nw = ia.brake_lag.shape[0], ia.brake_iv.shape[0]
    if nk > 0:
        base = N_STATE + nk + nw
        ring = state.shape[0] - base
        head = int(state[S_RING])
        state[base + head] = cmd[BRAKE]
        for k in range(nk):
            delay = int(ia.brake_lag[k, 0])
            pedal = state[base + (head - delay) % ring]
            tc = ia.brake_lag[k, 1]
            p = state[N_STATE + k]
            p = pedal if tc <= 0.0 else p + (pedal - p) * (1.0 - math.exp(-dt / tc))
            state[N_STATE + k] = p
        state[S_RING] = (head + 1) % ring
        for w in range(nw):
            theta, om = q[ia.brake_iq[w]], v[ia.brake_iv[w]]
            cap = ia.brake_gain[w] * state[N_STATE + ia.brake_axle[w]]
            anchor = N_STATE + nk + w
            torque = -BRAKE_STIFFNESS * (theta - state[anchor]) - BRAKE_DAMPING * om
            if abs(torque) > cap:  # slipping: the anchor follows the wheel
                torque = math.copysign(cap, torque)
                state[anchor] = theta + (torque + BRAKE_DAMPING * om) / BRAKE_STIFFNESS
            tau[ia.brake_iv[w]] += torque
    for u in range(ia.aero_body.shape[0]):
        i = ia.aero_body[u]
        px, py, pz, vx, vy, vz = body_point(d, i, ia.aero[u, 1], ia.aero[u, 2], ia.aero[u, 3])
        ex, ey, ez = d.R[i, 0, 0], d.R[i, 1, 0], d.R[i, 2, 0]
        speed = vx * ex + vy * ey + vz * ez
        f = -ia.aero[u, 0] * speed * abs(speed)
        add_point_force(d, fext, i, px, py, pz, f * ex, f * ey, f * ez)
