"""The compiled run: driver, actuators, vehicle dynamics, beam chassis, tyre relaxation and
levelling advanced together, one step of ``dt`` at a time, recording every ``every``-th
step. Python is re-entered only between calls (a controller's rate). :func:`run_steps` is
the one step of every run: ``simulate``'s and a co-simulation host's (:mod:`truckdyn.cosim`).

The step is leapfrog: the stored velocity v is the one of the half step before t, the
velocity-dependent forces see v(t) ≈ v + ½dt·a(t − dt) (the last step's accelerations), then
v += dt·a(t), q ⊕= dt·v. For position forces this is the second-order Störmer–Verlet
scheme (the semi-implicit Euler update, read with half-step velocities), and the
extrapolated velocity keeps the dampers, tyres and brakes near second order too: peak errors
in a lane change fall from ≈ 0.3 %/ms of step to ≈ 0.1 %/ms. Stable while ω·dt < 2 for
the stiffest spring; a damper extrapolated so only while c·dt/m < 1, so the stiff ones, on
the wheels' spin (brakes, the tyres' low-speed damper), are made trapezoidal
(:func:`_implicit_spin_dampers`).

Each step: the driver reads the tractor's front-axle centre (position, heading, forward
speed) from the last evaluated kinematics (one step old) → actuators → joint accelerations
→ beam chassis (error estimate; a re-solve converged with the dynamics) → record (q and the
velocity at t) → v, q → tyre deflections, levelling → stops. Status codes:
:data:`RUNNING` (the call's steps done), :data:`STOPPED` (a stop condition of the
manoeuvre), :data:`DIVERGED` (a state not finite, or beyond :data:`RUNAWAY` m/s),
:data:`LIFTED` (a unit rolled past its tipping point: rollover, :func:`_rolled_over`),
:data:`AIRBORNE` (every tyre of a unit off the ground for longer than a wheel hop or a
drop lasts, :data:`AIRBORNE_TIME`).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from truckdyn.assemble.beam_kernel import DPHI, DW, BeamArrays
from truckdyn.assemble.elements import (
    ST_C,
    ST_F,
    TY_DAMPER_X,
    TY_FX,
    TY_FY,
    TY_FZ,
    TY_PX,
    TY_PY,
    TY_RE,
    ElementArrays,
)
from truckdyn.assemble.kernel import (
    Work,
    accelerations,
    advance,
    coupled_beam_step,
    predict_beam,
)
from truckdyn.driver.kernel import DriverArrays, driver_step, stop_reached
from truckdyn.multibody.dynamics import body_point, body_point_acceleration, kinematics
from truckdyn.multibody.model import Data, ModelArrays

from .inputs import BRAKE_DAMPING, S_RATIO, InputArrays, apply_inputs

RUNNING, STOPPED, DIVERGED, LIFTED, AIRBORNE = 0, 1, 2, 3, 4
SENSOR_COLUMNS = (
    "x",
    "y",
    "z",
    "vx",
    "vy",
    "vz",
    "roll_rate",
    "pitch_rate",
    "yaw_rate",
    "roll",
    "pitch",
    "yaw",
    "ax",
    "ay",
    "az",
)
"""A sensor's recorded values: world position [m], velocity and angular velocity in the
body's axes [m/s, rad/s], ZYX attitude [rad], accelerometer (gravity included) [m/s²]."""
RUNAWAY = 1.0e3
"""m/s (or rad/s): a velocity beyond this is a diverged run."""
AIRBORNE_TIME = 1.0
"""s: the longest every tyre of a unit may be off the ground before the run ends. A wheel
hop (the axle bouncing on its springs, the tyre off the road) lasts at most half the axle's
period on its springs, π√(m_u / 2k_s): 0.08 s for 800 kg on two 300 kN/m springs, 0.13 s
for a 400 kg dolly axle on two 120 kN/m air springs; a unit thrown up by a 10 cm bump
(v_z ≲ √(2 g 0.1) = 1.4 m/s) flies 2v_z/g ≤ 0.29 s, one driven off a 0.5 m ledge falls
for √(2·0.5/g) = 0.32 s. One second off the ground is a fall of 4.9 m: no road event."""


class Probes(NamedTuple):
    """What is recorded besides q and v: accelerometers (body, point in its frame; a path
    sensor records its position only), the reference of the driver (front axle body, heading
    body), the tyres' unit, and what a controller sets: ``override`` (5,) driver commands where
    ``mask`` is 1, ``wrench`` (nb, 6) external loads [N, N m] at the bodies' origins, world
    axes, force first; each unit's CG sensor and how long it has been off the ground (the
    rollover check's, :func:`_rolled_over`)."""

    sensor_body: np.ndarray  # int64[nsens]
    sensor_point: np.ndarray  # float64[nsens, 3]
    sensor_path: np.ndarray  # int64[nsens], 1: position only
    reference: np.ndarray  # int64[2]: front axle body, its chassis body
    tyre_unit: np.ndarray  # int64[nt]
    n_units: int
    override: np.ndarray  # float64[5]
    mask: np.ndarray  # float64[5]
    wrench: np.ndarray  # float64[nb, 6]: a controller's loads on the bodies (see simulation)
    unit_sensor: np.ndarray  # int64[n_units]: the sensor at each unit's CG
    airborne: np.ndarray  # float64[n_units]: how long every tyre of the unit has been off [s]


class Record(NamedTuple):
    """Recorded rows (one per kept step)."""

    t: np.ndarray  # (n,)
    q: np.ndarray  # (n, nq)
    v: np.ndarray  # (n, nv)
    cmd: np.ndarray  # (n, 5) driver commands
    engine: np.ndarray  # (n, 3) engine speed, torque, gear
    tyres: np.ndarray  # (n, nt, 3) fx, fy, fz
    struts: np.ndarray  # (n, ns, 2) compression, force
    sensors: np.ndarray  # (n, nsens, 15): SENSOR_COLUMNS
    beam: np.ndarray  # (n, nf, 3) twist at the front and rear ends [rad] (about the
    #                   floating frame), largest vertical deflection [m]
    deformation: np.ndarray  # (n, nn, 3) every beam node's vertical and lateral deflection
    #                          [m] and twist [rad] (DW, DV, DPHI)


@njit(cache=True, error_model="numpy", inline="always")
def _record(rec: Record, row: int, t: float, q, v, cmd, istate, x: Work, d: Data,
            pr: Probes, ba: BeamArrays) -> None:  # fmt: skip
    rec.t[row] = t
    rec.q[row] = q
    rec.v[row] = v
    rec.cmd[row] = cmd
    rec.engine[row, 0], rec.engine[row, 1], rec.engine[row, 2] = istate[2], istate[3], istate[0]
    for k in range(x.tyres.shape[0]):
        rec.tyres[row, k, 0] = x.tyres[k, TY_FX]
        rec.tyres[row, k, 1] = x.tyres[k, TY_FY]
        rec.tyres[row, k, 2] = x.tyres[k, TY_FZ]
    for e in range(x.struts.shape[0]):
        rec.struts[row, e, 0] = x.struts[e, ST_C]
        rec.struts[row, e, 1] = x.struts[e, ST_F]
    for s in range(pr.sensor_body.shape[0]):
        i = pr.sensor_body[s]
        R, out = d.R[i], rec.sensors[row, s]
        sx, sy, sz = pr.sensor_point[s, 0], pr.sensor_point[s, 1], pr.sensor_point[s, 2]
        px, py, pz, vx, vy, vz = body_point(d, i, sx, sy, sz)
        out[0], out[1], out[2] = px + d.origin[0], py + d.origin[1], pz + d.origin[2]
        if pr.sensor_path[s]:
            continue
        ax, ay, az = body_point_acceleration(d, i, sx, sy, sz)
        for c in range(3):
            out[3 + c] = R[0, c] * vx + R[1, c] * vy + R[2, c] * vz
            out[6 + c] = R[0, c] * d.vel[i, 3] + R[1, c] * d.vel[i, 4] + R[2, c] * d.vel[i, 5]
            out[12 + c] = R[0, c] * ax + R[1, c] * ay + R[2, c] * az
        out[9] = math.atan2(R[2, 1], R[2, 2])
        out[10] = -math.asin(min(1.0, max(-1.0, R[2, 0])))
        out[11] = math.atan2(R[1, 0], R[0, 0])
    for f in range(ba.body.shape[0]):
        lo, hi = ba.ptr[f], ba.ptr[f + 1]
        rec.beam[row, f, 0] = x.beam.deformation[lo, DPHI]
        rec.beam[row, f, 1] = x.beam.deformation[hi - 1, DPHI]
        w = 0.0
        for n in range(lo, hi):
            if abs(x.beam.deformation[n, DW]) > abs(w):
                w = x.beam.deformation[n, DW]
        rec.beam[row, f, 2] = w
    rec.deformation[row] = x.beam.deformation


@njit(cache=True, error_model="numpy", inline="always")
def _implicit_spin_dampers(m: ModelArrays, ea: ElementArrays, ia: InputArrays, x: Work, d: Data,
                           qdd: np.ndarray, dt: float) -> None:  # fmt: skip
    """Makes the dampers on the wheels' spin (the brakes', and the tyres' low-speed damper at
    R², from the last evaluation) trapezoidal over the step: c·dt/2 goes into the joint's
    articulated inertia (``d.armature``) and c·dt/2·q̈ of the last step into its torque, so
    they act at v + ½dt·q̈ of this step, not at the extrapolated velocity. Extrapolated, a
    damper holds only while c·dt/I < 1: a braked truck wheel near standstill (c ≈ 6 kN m s,
    I ≈ 16 kg m²) chattered at 2 ms and diverged at 4 ms."""
    arm = d.armature
    for t in range(ea.ty_body.shape[0]):
        arm[m.iv[ea.ty_body[t]]] = 0.0
    for w in range(ia.brake_iv.shape[0]):
        arm[ia.brake_iv[w]] = 0.0
    h = 0.5 * dt
    for t in range(ea.ty_body.shape[0]):
        re = x.tyres[t, TY_RE]
        arm[m.iv[ea.ty_body[t]]] += h * x.tyres[t, TY_DAMPER_X] * re * re
    for w in range(ia.brake_iv.shape[0]):
        arm[ia.brake_iv[w]] += h * BRAKE_DAMPING
    for a in range(arm.shape[0]):
        x.tau[a] += arm[a] * qdd[a]


@njit(cache=True, error_model="numpy", inline="always")
def _rolled_over(pr: Probes, x: Work, d: Data, dt: float) -> tuple:
    """(:data:`LIFTED`, unit) for a unit past its static tipping point and still rolling
    over it: the vertical through its CG passes outside the lateral extent (across its
    heading, horizontal) of its tyres' contact points, and it rolls further outward;
    (:data:`AIRBORNE`, unit) for a unit with every tyre off the ground for longer than
    :data:`AIRBORNE_TIME`; else (:data:`RUNNING`, -1). Unloaded tyres alone (a wheel hop, a
    dolly over a bump, a lifted inner wheel) are neither. A coupled unit's support is wider
    than its own tyres' (the coupling), so a towed unit is called over late rather than
    early. Counts each unit's time off the ground in ``pr.airborne``."""
    for u in range(pr.n_units):
        s = pr.unit_sensor[u]
        i = pr.sensor_body[s]
        R = d.R[i]
        cx, cy, _, _, _, _ = body_point(d, i, pr.sensor_point[s, 0], pr.sensor_point[s, 1],
                                        pr.sensor_point[s, 2])  # fmt: skip
        yaw = math.atan2(R[1, 0], R[0, 0])
        left_x, left_y = -math.sin(yaw), math.cos(yaw)  # horizontal, to the unit's left
        lo, hi, grounded = math.inf, -math.inf, False
        for k in range(x.tyres.shape[0]):
            if pr.tyre_unit[k] == u:
                lat = left_x * x.tyres[k, TY_PX] + left_y * x.tyres[k, TY_PY]
                lo, hi = min(lo, lat), max(hi, lat)
                grounded = grounded or x.tyres[k, TY_FZ] > 0.0
        cg = left_x * cx + left_y * cy
        roll_rate = R[0, 0] * d.vel[i, 3] + R[1, 0] * d.vel[i, 4] + R[2, 0] * d.vel[i, 5]
        if (cg < lo and roll_rate > 0.0) or (cg > hi and roll_rate < 0.0):
            return LIFTED, u  # over its right (left) tyres, rolling right (left) side down
        pr.airborne[u] = 0.0 if grounded else pr.airborne[u] + dt
        if pr.airborne[u] > AIRBORNE_TIME:
            return AIRBORNE, u
    return RUNNING, -1


@njit(cache=True, error_model="numpy")
def run_steps(m: ModelArrays, ea: ElementArrays, ba: BeamArrays, ia: InputArrays, d: Data,
              drv: DriverArrays, dstate: np.ndarray, istate: np.ndarray, limits: np.ndarray,
              pr: Probes, q: np.ndarray, v: np.ndarray, x: Work, qdd: np.ndarray,
              cmd: np.ndarray, step0: int, n_steps: int, dt: float, every: int,
              rec: Record) -> tuple:  # fmt: skip
    """Advances the run from step ``step0`` by ``n_steps`` steps (see the module docstring);
    returns (status, the last step recorded or done, the unit that rolled over or flew, or
    -1)."""
    fa, frame = pr.reference[0], pr.reference[1]
    ve = v.copy()
    kinematics(m, d, q, v)
    for step in range(step0, step0 + n_steps):
        t = step * dt
        # the driver reads the last evaluated state (this step's, or the previous one's
        # kinematics at the start of the call)
        rx, ry, _, vx, vy, _ = body_point(d, fa, 0.0, 0.0, 0.0)
        px, py = rx + d.origin[0], ry + d.origin[1]
        yaw = math.atan2(d.R[frame, 1, 0], d.R[frame, 0, 0])
        speed = vx * math.cos(yaw) + vy * math.sin(yaw)
        driver_step(drv, dstate, t, dt, px, py, yaw, speed, istate[S_RATIO], cmd)
        for c in range(5):
            if pr.mask[c] != 0.0:
                cmd[c] = pr.override[c]
        if stop_reached(limits, t, px, speed):
            return STOPPED, step - 1, -1
        for a in range(v.shape[0]):
            ve[a] = v[a] + 0.5 * dt * qdd[a]
        apply_inputs(ia, d, q, ve, cmd, istate, dt, x.steer, x.tau, x.fext)
        x.fext[:, :] += pr.wrench
        _implicit_spin_dampers(m, ea, ia, x, d, qdd, dt)
        predict_beam(ba, ea, x.beam)
        accelerations(m, ea, d, q, ve, x, qdd)
        coupled_beam_step(m, ea, ba, d, q, ve, x, qdd)
        if step % every == 0:  # the rows are a ring (one row: the last sample)
            _record(rec, step // every % rec.t.shape[0], t, q, ve, cmd, istate, x, d, pr, ba)
        status, unit = _rolled_over(pr, x, d, dt)
        if status != RUNNING:
            return status, step, unit
        advance(m, ea, q, v, x, qdd, dt)
        for a in range(v.shape[0]):
            if not (abs(v[a]) < RUNAWAY):
                return DIVERGED, step, -1
    return RUNNING, step0 + n_steps - 1, -1
