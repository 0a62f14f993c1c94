"""``simulate(vehicle, manoeuvre)``: a vehicle file driven through a manoeuvre file, one
compiled loop (:mod:`.loop`), into a :class:`~truckdyn.io.result.Result`.

The run starts from the vehicle's static equilibrium, rolling straight at the manoeuvre's
initial speed with its front-axle centre at the world origin (heading +x), on the
manoeuvre's road. A ``controller`` (a Python function) is called every
``1 / controller_rate_hz`` s with a :class:`ControlView` and may return new commands
(``steering_wheel_angle`` [rad], ``throttle``, ``brake``, ``gear``, ``clutch``: they replace
the driver's until changed), ``strut_forces`` (``{strut name: N}``, added to those struts:
an active suspension) and ``body_wrenches`` (``{body name: (fx, fy, fz, mx, my, mz)}`` [N,
N m] at the body's origin, world axes: a payload change, a push, a gust), each held until
changed. A run that diverges, rolls over (a unit past its tipping point) or flies (every
tyre of a unit off the ground longer than a wheel hop or a drop lasts) stops, and keeps
every sample up to that point; its ``info.status`` and ``info.message`` say why.

Channels (SI, body axes of the part they belong to unless said; see README for the list):
``UNIT.chassis.cg.{x,y,z}`` and the axle centres' ``UNIT.AXLE.{x,y}`` (world),
``.{roll,pitch,yaw}`` (ZYX angles), ``.{vx,vy}``,
``.{roll_rate,pitch_rate,yaw_rate}``, ``.{ax,ay,az}`` (an accelerometer: gravity included,
1 g upwards at rest); ``UNIT.cabin.front_centre.{ax,ay,az}``, ``UNIT.cabin.{roll_rate,
pitch_rate,yaw_rate}``; ``UNIT.AXLE.{left,right}.{fx,fy,fz}`` (tyre forces, ISO-W, summed
over twins), ``UNIT.AXLE.{left,right}.suspension`` (spring compression), ``UNIT.AXLE.ltr``;
``UNIT.cabin.CORNER.suspension``, ``UNIT.cabin.{roll,pitch,yaw}`` (ZYX angles of the cab
on its mounts, relative to the chassis); ``UNIT.articulation`` (yaw about the coupling,
ψ_UNIT − ψ_towing: negative in a steady left turn);
``driver.{steering_wheel_angle,throttle,brake,gear,clutch}``; ``UNIT.engine.{speed,torque}``,
``UNIT.gearbox.gear``; ``UNIT.frame.{twist,front_roll,rear_roll,deflection}`` (beam
chassis: twist front − rear end, the roll of each end, the largest vertical deflection;
lumped: the first and last body's roll and their difference, no deflection).
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from truckdyn.assemble import VehicleModel, build_vehicle
from truckdyn.assemble.elements import TY_RE
from truckdyn.assemble.kernel import Work, copy_work
from truckdyn.assemble.statics import mass_properties
from truckdyn.describe.files import SpecError
from truckdyn.describe.manoeuvre import (
    DEFAULT_OUTPUT_HZ,
    Manoeuvre,
    load_manoeuvre,
    stop_limits,
)
from truckdyn.describe.plausible import allowed
from truckdyn.describe.vehicle import Combination, load_vehicle, with_chassis
from truckdyn.driver import build_driver, driver_step
from truckdyn.driver.kernel import DriverArrays
from truckdyn.io.result import POSE, STATION, Result, RunInfo
from truckdyn.multibody import forward_kinematics
from truckdyn.multibody.model import Data
from truckdyn.road import build_road, road_point

from . import loop, scene
from .inputs import GEAR, S_GEAR, InputArrays, new_input_state

Controller = Callable[["ControlView"], dict | None]
DEFAULT_DT = 4e-3
"""s, the step: the leapfrog loop's peak errors in the 60 km/h lane change are within 0.7 %
of a 0.1 ms run's (``benchmarks/bench_run.py``); the stiff low-speed dampers on the wheels'
spin are trapezoidal (:func:`truckdyn.run.loop.run_steps`), so braking to a stop and pulling
away agree with a 0.25 ms run too."""
STATUS = {
    loop.RUNNING: "success",
    loop.STOPPED: "success",
    loop.DIVERGED: "diverged",
    loop.LIFTED: "rollover",
    loop.AIRBORNE: "airborne",
}


@dataclass(frozen=True)
class ControlView:
    """What a controller sees at its call: time [s], the tree's q and v, the struts' outputs
    (ns, 4: compression [m], rate [m/s], force [N], shared compression) and names."""

    t: float
    q: np.ndarray
    v: np.ndarray
    struts: np.ndarray
    vehicle: VehicleModel

    def strut(self, name: str) -> np.ndarray:
        """One strut's outputs (compression, rate, force, shared compression)."""
        return self.struts[self.vehicle.strut_names.index(name)]

    def roll(self, unit: str) -> tuple[float, float]:
        """(roll angle [rad], roll rate [rad/s]) of the unit's first chassis body."""
        body = _unit(self.vehicle, unit).chassis.names[0]
        k = forward_kinematics(self.vehicle.tree, self.q, self.v)
        i = self.vehicle.tree.body_index(body)
        R = k.R[i]
        return math.atan2(R[2, 1], R[2, 2]), float(R[:, 0] @ k.angular_velocity[i])


def _unit(vm: VehicleModel, name: str):
    for u in vm.units:
        if u.name == name:
            return u
    raise ValueError(f"no unit {name!r}; units: {', '.join(u.name for u in vm.units)}")


def prepare(vehicle: str | Path | Combination, chassis: str | None = None) -> VehicleModel:
    """A vehicle file (or combination) assembled, every unit's chassis switched to
    ``chassis`` ('rigid', 'lumped', 'beam') if given."""
    c = vehicle if isinstance(vehicle, Combination) else load_vehicle(vehicle)
    if chassis is not None:
        if chassis not in ("rigid", "lumped", "beam"):
            raise SpecError(f"chassis: expected rigid, lumped or beam, got {chassis!r}")
        c = with_chassis(c, {u.name: chassis for u in c.units})
    return build_vehicle(c)


def wheelbase(unit, steer_axle) -> float:
    """m, from ``steer_axle`` to the mean station of ``unit``'s unsteered axles (its
    Ackermann wheelbase: a tandem's centre); a unit steered on every axle has none."""
    fixed = [a.x for a in unit.axles if a.steering is None]
    if not fixed:
        raise SpecError(
            f"{unit.name}: every axle is steered; Ackermann steering needs an "
            "unsteered axle for its wheelbase"
        )
    return abs(sum(fixed) / len(fixed) - steer_axle.x)


def input_arrays(vm: VehicleModel, dt: float) -> tuple[InputArrays, int]:
    """The actuator tables of a vehicle (see :mod:`.inputs`) and the pedal history length."""
    m = vm.tree
    units = {u.name: u for u in vm.combination.units}
    nt = len(vm.tyre_names)
    gain, limit, ackermann, cot = np.zeros(nt), np.zeros(nt), np.zeros(nt), np.zeros(nt)
    brake_axle, brake_iv, brake_iq, brake_gain, lag = [], [], [], [], []
    for a in vm.axles:
        spec = next(x for x in units[a.unit].axles if x.name == a.axle)
        if spec.steering is not None:
            st = spec.steering
            kingpins = spec.track if st.kingpin_track is None else st.kingpin_track
            half = 0.5 * kingpins / wheelbase(units[a.unit], spec) if st.ackermann else 0.0
            for t in a.left + a.right:
                gain[t] = 1.0 / st.ratio
                limit[t] = math.radians(st.max_angle_deg)
                ackermann[t] = st.ackermann
                cot[t] = -half if t in a.left else half
        if spec.brake is not None:
            for side in ("left", "right"):
                brake_axle.append(len(lag))
                j = m.joint_index(f"{a.unit}.{a.axle}.{side}.wheel")
                brake_iv.append(m.arrays.iv[j])
                brake_iq.append(m.arrays.iq[j])
                brake_gain.append(0.5 * spec.brake.gain)
            lag.append((round(spec.brake.dead_time / dt), spec.brake.time_constant))
    motor = next((u for u in vm.combination.units if u.driveline is not None), None)
    drive_iv, drive_iq, drive_axle, engine, crank = [], [], [], [-1, 0], [0, 0]
    speed, throttle, torque, ratios, drive = (
        np.array([0.0, 1.0]),
        np.array([0.0, 1.0]),
        np.zeros((2, 2)),
        np.array([1.0]),
        np.array([1.0, 0.0, 1.0, 0.0]),
    )
    if motor is not None:
        dl = motor.driveline
        for name in dl.driven_axles:
            drive_axle.append(m.body_index(f"{motor.name}.{name}"))
            for s in ("left", "right"):
                j = m.joint_index(f"{motor.name}.{name}.{s}.wheel")
                drive_iv.append(m.arrays.iv[j])
                drive_iq.append(m.arrays.iq[j])
        j = m.joint_index(f"{motor.name}.crank")
        crank = [m.arrays.iq[j], m.arrays.iv[j]]
        info = _unit(vm, motor.name)
        engine = [
            m.body_index(f"{motor.name}.engine"),
            m.body_index(info.chassis.body_at(dl.mount[0])),
        ]
        speed, throttle = np.array(dl.torque.speed), np.array(dl.torque.throttle)
        torque = np.array(dl.torque.torque, dtype=float)
        if dl.gearbox.kind != "gears":
            raise SpecError(
                f"{vm.combination.source}: {motor.name}.driveline.gearbox: kind "
                f"{dl.gearbox.kind} is not modelled in a run yet (give kind: gears)"
            )
        ratios, shift = np.array(dl.gearbox.ratios), dl.gearbox.shift_time
        drive = np.array([dl.final_drive, shift, dl.shaft_stiffness, dl.shaft_damping])
    aero_body, aero = [], []
    for u in vm.combination.units:
        if u.aerodynamics is not None:
            body = _unit(vm, u.name).chassis.names[0]
            aero_body.append(m.body_index(body))
            point = vm.local(body, u.name, 0.0, 0.0, u.aerodynamics.height)
            aero.append((0.5 * u.aerodynamics.air_density * u.aerodynamics.drag_area, *point))

    def ints(x):
        return np.array(x, dtype=np.int64).reshape(-1)

    ia = InputArrays(
        steer_gain=gain, steer_max=limit, steer_ackermann=ackermann, steer_cot=cot,
        drive_iv=ints(drive_iv), drive_iq=ints(drive_iq),
        crank=ints(crank), drive_axle=ints(drive_axle),
        engine=ints(engine), map_speed=speed, map_throttle=throttle,
        map_torque=np.ascontiguousarray(torque), ratios=ratios, drive=drive,
        brake_axle=ints(brake_axle), brake_iv=ints(brake_iv), brake_iq=ints(brake_iq),
        brake_gain=np.array(brake_gain, dtype=float),
        brake_lag=np.array(lag, dtype=float).reshape(-1, 2), aero_body=ints(aero_body),
        aero=np.array(aero, dtype=float).reshape(-1, 4),
    )  # fmt: skip
    return ia, int(max([0] + [round(x[0]) for x in lag]))


@dataclass(frozen=True)
class _Sensor:
    name: str  # channel prefix
    body: str
    point: np.ndarray


def _sensors(vm: VehicleModel) -> list[_Sensor]:
    out = []
    for u in vm.combination.units:
        info = _unit(vm, u.name)
        cg = mass_properties(u).cg
        body = info.chassis.body_at(cg[0])
        out.append(_Sensor(f"{u.name}.chassis.cg", body, vm.local(body, u.name, *cg)))
        if u.cabin is not None:
            out.append(_Sensor(f"{u.name}.cabin.front_centre", f"{u.name}.cabin", np.zeros(3)))
        for a in u.axles:
            body = f"{u.name}.{a.name}"
            out.append(_Sensor(body, body, vm.local(body, u.name, a.x, 0.0, a.z)))
    return out


def _start(vm: VehicleModel, eq, speed: float, road) -> tuple[np.ndarray, np.ndarray, float]:
    """The flat-road equilibrium moved so the front axle is at x = 0 and turned onto the
    road's grade and crossfall there (about the front axle's ground point), rolling at
    ``speed``; on a slope the tyres and brakes take up the downhill load in the first
    moments of the run."""
    m = vm.tree
    q, v = eq.q.copy(), np.zeros(vm.dof)
    first = vm.combination.units[0]
    root = m.q_slice(m.joint_names[0])
    q[root.start] += first.axles[0].x
    z0, slope_x, slope_y, _ = road_point(road, 0.0, 0.0)
    if slope_x or slope_y or z0:
        pitch, roll = -math.atan(slope_x), math.atan(slope_y)
        turn = Rotation.from_euler("xy", [roll, pitch])  # roll about x, then pitch about y
        p = q[root.start : root.start + 3]
        q[root.start : root.start + 3] = turn.apply(p) + np.array([0.0, 0.0, z0])
        w, x, y, z = q[root.start + 3 : root.stop]
        turned = turn * Rotation.from_quat([x, y, z, w])
        x, y, z, w = turned.as_quat()
        q[root.start + 3 : root.stop] = w, x, y, z
    v[m.v_slice(m.joint_names[0]).start] = speed
    for a in vm.axles:
        for side, tyres in (("left", a.left), ("right", a.right)):  # free rolling: no slip
            re = eq.work.tyres[tyres[0], TY_RE]  # at the equilibrium's load, at rest
            v[m.v_slice(f"{a.unit}.{a.axle}.{side}.wheel").start] = speed / re
    return q, v, first.axles[0].x


def _engage(vm: VehicleModel, ia: InputArrays, drv, dstate: np.ndarray, istate: np.ndarray,
            v: np.ndarray, speed: float) -> None:  # fmt: skip
    """The starting gear (the driver's, or for automatic the lowest that keeps the engine
    below 85 % of its map's top speed) and the engine turning with the wheels, within its
    map's speeds (idle in neutral)."""
    if ia.drive_iv.size == 0:
        return
    cmd = np.zeros(5)
    driver_step(drv, dstate.copy(), 0.0, 0.0, 0.0, 0.0, 0.0, speed, 0.0, cmd)
    wheel = float(np.mean(v[ia.drive_iv]))
    gear = int(cmd[GEAR])
    if gear == 0:
        v[ia.crank[1]] = ia.map_speed[0]
        return
    if gear < 0:
        fits = [
            g
            for g, r in enumerate(ia.ratios, 1)
            if wheel * r * ia.drive[0] <= 0.85 * ia.map_speed[-1]
        ]
        gear = fits[0] if fits else len(ia.ratios)
    gear = max(1, min(gear, len(ia.ratios)))
    istate[S_GEAR] = gear
    v[ia.crank[1]] = min(
        max(ia.map_speed[0], wheel * ia.ratios[gear - 1] * ia.drive[0]), ia.map_speed[-1]
    )


def _hash(vm: VehicleModel, man: Manoeuvre) -> dict[str, str]:
    """Content hashes of the resolved inputs (includes and tyre files followed)."""
    vehicle = vm.input_hashes()
    return {
        "vehicle": vehicle["vehicle"],
        "manoeuvre": hashlib.sha256(man.model_dump_json().encode()).hexdigest(),
    } | vehicle


def _given(**texts: str) -> dict[str, str]:
    """The non-empty ones of ``texts``."""
    return {k: v for k, v in texts.items() if v}


def controller_rate(
    man: Manoeuvre, controller: Controller | None, rate_hz: float | None = None
) -> float:
    """How often [Hz] ``controller`` is called: ``rate_hz``, else the manoeuvre's
    ``controller_rate_hz``, else 100 Hz. A manoeuvre's ``controller_rate_hz`` with no
    controller to call is a :class:`SpecError` (it would change nothing)."""
    if controller is None and man.controller_rate_hz is not None:
        raise SpecError(
            f"manoeuvre {man.name}: controller_rate_hz: sets how often a Python "
            f"controller passed to simulate is called, and this run has none"
        )
    return rate_hz or man.controller_rate_hz or 100.0


@dataclass
class Run:
    """A run's compiled arrays and states, ready to step (made by :func:`start_run`):
    :meth:`advance` steps it, :meth:`state` lists the arrays a step changes (to keep and
    restore them), :meth:`finish` makes its :class:`Result`."""

    vm: VehicleModel
    man: Manoeuvre
    dt: float
    every: int
    n_steps: int
    ia: InputArrays
    drv: DriverArrays
    dstate: np.ndarray
    istate: np.ndarray
    limits: np.ndarray
    pr: loop.Probes
    q: np.ndarray
    v: np.ndarray
    x: Work
    qdd: np.ndarray
    cmd: np.ndarray
    d: Data
    rec: loop.Record
    sensors: list[_Sensor]
    counts0: np.ndarray

    def advance(self, step0: int, n: int, dt: float | None = None,
                every: int | None = None) -> tuple:  # fmt: skip
        """``n`` steps of ``dt`` (default the run's) from step ``step0`` (time step0·dt),
        recording the steps that ``every`` divides: (status, last step, lifted unit)."""
        m = self.vm.tree
        return loop.run_steps(
            m.arrays,
            self.vm.elements,
            self.vm.beams,
            self.ia,
            self.d,
            self.drv,
            self.dstate,
            self.istate,
            self.limits,
            self.pr,
            self.q,
            self.v,
            self.x,
            self.qdd,
            self.cmd,
            step0,
            n,
            self.dt if dt is None else dt,
            self.every if every is None else every,
            self.rec,
        )

    def state(self) -> list[np.ndarray]:
        """The arrays a step changes (q, v, the last accelerations, commands, driver and
        actuator states, the force elements' and the beam chassis')."""
        return [
            self.q,
            self.v,
            self.qdd,
            self.cmd,
            self.dstate,
            self.istate,
            *self.x[:-2],
            *self.x.beam,
            self.pr.airborne,
        ]

    def finish(self, status: int, step: int, lifted: int, solver: dict) -> Result:
        """The :class:`Result` of the samples up to ``step`` (the next step not taken), with
        the run's status and ``solver`` settings added to the beam counts."""
        vm, man, dt, every = self.vm, self.man, self.dt, self.every
        rows = self.n_steps // every + 1
        kept = min(rows, (step - 1) // every + 1) if step > 0 else 1
        counts = self.x.beam.counts - self.counts0
        unit = vm.combination.units[lifted].name if lifted >= 0 else ""
        message = {
            loop.RUNNING: f"reached the end, {man.duration:g} s",
            loop.STOPPED: f"stop condition of the manoeuvre reached at {step * dt:.3f} s",
            loop.DIVERGED: f"the state diverged at {step * dt:.3f} s (not finite or beyond "
            f"{loop.RUNAWAY:g} m/s); the samples up to then are kept",
            loop.LIFTED: f"{unit} rolled over at {step * dt:.3f} s (its CG past its tyres, "
            "still rolling); the samples up to then are kept",
            loop.AIRBORNE: f"every tyre of {unit} was off the ground for more than "
            f"{loop.AIRBORNE_TIME:g} s (longer than a wheel hop or a drop lasts) at "
            f"{step * dt:.3f} s; the samples up to then are kept",
        }[status]
        info = RunInfo(
            status=STATUS[status],
            message=message,
            inputs=_hash(vm, man),
            names=_given(vehicle=vm.combination.name, manoeuvre=man.name, road=man.road.name),
            descriptions=_given(
                vehicle=vm.combination.description,
                manoeuvre=man.description,
                road=man.road.description,
            ),
            solver=solver
            | {
                "output_every": every,
                "chassis": {u.name: u.chassis.kind for u in vm.units},
                "beam_steps": int(counts[0]),
                "beam_resolves": int(counts[1]),
                "beam_iterations": int(counts[2]),
            },
        )
        return recorded_result(vm, man, self.rec, kept, self.sensors, info)


def _manoeuvre_fits(c: Combination, man: Manoeuvre) -> None:
    """A :class:`SpecError` naming the manoeuvre file and key where the manoeuvre asks what
    the vehicle cannot do: a gear above its gearbox's top gear, a PBS turn tighter than its
    steer axle can run; and the vehicle file and key of a brake whose dead time is not
    shorter than a run that brakes."""
    first = c.units[0]
    problems = []
    box = first.driveline.gearbox if first.driveline is not None else None
    if box is not None and box.kind == "gears" and man.driver.gear != "auto":
        for i, (_, gear) in enumerate(man.driver.gear):
            if gear > len(box.ratios):
                problems.append(
                    f"driver.gear[{i}]: gear {gear:g} is above the top gear "
                    f"{len(box.ratios)} of {c.source}"
                )
    path = getattr(man.driver.steering, "path", None)
    if path is not None and path.kind == "pbs_turn_90":
        steer = next((a for a in first.axles if a.steering is not None), first.axles[0])
        tightest = math.hypot(first.axles[-1].x - first.axles[0].x, 0.5 * steer.track)
        if path.outer_wheel_radius <= tightest:
            problems.append(
                f"driver.steering.path.outer_wheel_radius: {path.outer_wheel_radius:g} m is not "
                f"above {tightest:.3f} m, the tightest the outer steer wheel of {first.name} can "
                "run (hypot(wheelbase, half the steer track))"
            )
    pedals = man.driver.pedals
    brakes = pedals.kind == "speed_controller" or any(b for _, b in pedals.brake)
    late = [
        f"{c.source}: units[{i}].axles[{j}].brake.dead_time ({u.name}.{a.name}): "
        f"{a.brake.dead_time:g} s is not shorter than the run ({man.duration:g} s of "
        f"{man.source}), which brakes: the brake would never act (check dead_time, "
        "docs/file-formats.md, Plausibility)"
        for i, u in enumerate(c.units)
        for j, a in enumerate(u.axles)
        if brakes and a.brake is not None and a.brake.dead_time >= man.duration
    ]
    if allowed("dead_time"):
        late = []
    if problems or late:
        raise SpecError("\n".join([*(f"{man.source}: {p}" for p in problems), *late]))


def start_run(vm: VehicleModel, man: Manoeuvre, dt: float | None = None,
              output_rate_hz: float | None = None) -> Run:  # fmt: skip
    """The run of ``man`` on ``vm`` at its first step (see :func:`simulate` for the step)."""
    dt = DEFAULT_DT if dt is None else dt
    if not (dt > 0.0 and math.isfinite(dt)):
        raise ValueError(f"dt: expected a positive step [s], got {dt!r}")
    _manoeuvre_fits(vm.combination, man)
    eq = vm.equilibrium()
    first = vm.combination.units[0]
    steer_axle = next((a for a in first.axles if a.steering is not None), first.axles[0])
    wheelbase = first.axles[-1].x - first.axles[0].x
    ratio = steer_axle.steering.ratio if steer_axle.steering is not None else 1.0
    rate = output_rate_hz or man.output_rate_hz or DEFAULT_OUTPUT_HZ
    every = math.ceil(1.0 / (rate * dt) - 1e-9)  # the samples fall on steps exactly:
    dt = 1.0 / (rate * every)  # the step is the largest ≤ dt dividing the output period
    ia, ring = input_arrays(vm, dt)
    top = float(ia.ratios.min() * ia.drive[0]) if ia.ratios.size else 0.0
    drv, dstate = build_driver(man.driver, ratio, wheelbase, steer_axle.track, top)
    road = build_road(man.road)
    istate = new_input_state(ia, ring)
    x = copy_work(eq.work, road)
    b = x.beam  # the run starts at rest, on the equilibrium's solve: nothing to extrapolate
    for loads, shape in ((b.solved, b.shape), (b.older, b.older_shape)):
        loads[:, :], shape[:, :] = b.expected, b.deformation
    b.solved_at[:] = b.counts[0] - 1, b.counts[0]
    b.couple_last[:] = b.couple
    q, v, _ = _start(vm, eq, man.initial_speed, road)
    _engage(vm, ia, drv, dstate, istate, v, man.initial_speed)
    n_steps = round(man.duration / dt)
    rows = n_steps // every + 1
    m = vm.tree
    sensors = _sensors(vm)
    unit_index = {u.name: k for k, u in enumerate(vm.combination.units)}
    tyre_unit = np.zeros(len(vm.tyre_names), dtype=np.int64)
    for a in vm.axles:
        tyre_unit[list(a.left + a.right)] = unit_index[a.unit]
    fa = f"{first.name}.{first.axles[0].name}"
    pr = loop.Probes(
        sensor_body=np.array([m.body_index(s.body) for s in sensors], dtype=np.int64),
        sensor_point=np.array([s.point for s in sensors]).reshape(-1, 3),
        sensor_path=np.array([s.name == s.body for s in sensors], dtype=np.int64),
        reference=np.array([m.body_index(fa), int(m.arrays.parent[m.body_index(fa)])],
                           dtype=np.int64),
        tyre_unit=tyre_unit, n_units=len(vm.combination.units),
        override=np.zeros(5), mask=np.zeros(5), wrench=np.zeros((m.nb, 6)),
        unit_sensor=np.array([next(k for k, s in enumerate(sensors)
                                   if s.name == f"{u.name}.chassis.cg")
                              for u in vm.combination.units], dtype=np.int64),
        airborne=np.zeros(len(vm.combination.units)),
    )  # fmt: skip
    nf = vm.beams.body.shape[0]
    rec = loop.Record(
        np.zeros(rows),
        np.zeros((rows, m.nq)),
        np.zeros((rows, m.nv)),
        np.zeros((rows, 5)),
        np.zeros((rows, 3)),
        np.zeros((rows, len(vm.tyre_names), 3)),
        np.zeros((rows, len(vm.strut_names), 2)),
        np.zeros((rows, len(sensors), len(loop.SENSOR_COLUMNS))),
        np.zeros((rows, nf, 3)),
        np.zeros((rows, vm.beams.s.size, 3)),
    )
    return Run(
        vm,
        man,
        dt,
        every,
        n_steps,
        ia,
        drv,
        dstate,
        istate,
        stop_limits(man.stop),
        pr,
        q,
        v,
        x,
        np.zeros(m.nv),
        np.zeros(5),
        m.new_data(),
        rec,
        sensors,
        x.beam.counts.copy(),
    )


def simulate(vehicle: str | Path | Combination | VehicleModel, manoeuvre: str | Path | Manoeuvre,
             *, chassis: str | None = None, dt: float | None = None,
             output_rate_hz: float | None = None, controller: Controller | None = None,
             controller_rate_hz: float | None = None,
             progress: Callable[[float], None] | None = None) -> Result:  # fmt: skip
    """Runs ``vehicle`` through ``manoeuvre`` (see the module docstring). The step is the
    largest not above ``dt`` [s] (default :data:`DEFAULT_DT`) that divides the output period
    (``output_rate_hz``, else the manoeuvre's, else 250 Hz), so every sample is a step's;
    ``info.solver["dt"]`` is the step used. ``progress`` is called with the simulated time
    after each chunk of steps."""
    vm = vehicle if isinstance(vehicle, VehicleModel) else prepare(vehicle, chassis)
    man = manoeuvre if isinstance(manoeuvre, Manoeuvre) else load_manoeuvre(manoeuvre)
    crate = controller_rate(man, controller, controller_rate_hz)
    run = start_run(vm, man, dt, output_rate_hz)
    dt, n_steps = run.dt, run.n_steps
    chunk = (
        max(1, round(1.0 / (crate * dt)))
        if controller
        else max(run.every, round(1.0 / dt))
        if progress
        else n_steps + 1
    )
    step, status, lifted = 0, loop.RUNNING, -1
    while step < n_steps + 1 and status == loop.RUNNING:
        if controller is not None:
            view = ControlView(step * dt, run.q.copy(), run.v.copy(), run.x.struts.copy(), vm)
            _control(controller, view, vm, run.pr, run.x)
        status, last, lifted = run.advance(step, min(chunk, n_steps + 1 - step))
        step = last + 1
        if progress is not None:
            progress(min(step, n_steps) * dt)
    return run.finish(status, step, lifted, {"method": "leapfrog", "dt": dt})


def _control(controller: Controller, view: ControlView, vm: VehicleModel, pr: loop.Probes,
             x) -> None:  # fmt: skip
    set_commands(controller(view) or {}, vm, pr, x, "controller")


COMMANDS = ("steering_wheel_angle", "throttle", "brake", "gear", "clutch")
"""The driver commands a controller or a co-simulation host may set (rad, then 0..1, gear
(-1 automatic, 0 neutral), 0..1)."""
LOADS = ("strut_forces", "body_wrenches")


def set_commands(wanted: dict, vm: VehicleModel, pr: loop.Probes, x, who: str) -> None:
    """Holds ``wanted``'s commands (:data:`COMMANDS`, replacing the driver's), strut forces
    ``{strut: N}`` and body wrenches ``{body: (fx, fy, fz, mx, my, mz)}`` [N, N m] for the
    next steps; a ValueError naming ``who`` and the key on an unknown key, name or a value not
    finite (and then nothing is set)."""
    unknown = set(wanted) - set(COMMANDS) - set(LOADS)
    if unknown:
        raise ValueError(
            f"{who} returned unknown key(s) {sorted(unknown)}; "
            f"known: {', '.join((*COMMANDS, *LOADS))}"
        )
    commands = {k: float(wanted[key]) for k, key in enumerate(COMMANDS) if key in wanted}
    for k, value in commands.items():
        if not math.isfinite(value):
            raise ValueError(f"{who}: {COMMANDS[k]}: expected a finite number, got {value!r}")
    forces = {}
    for name, force in (wanted.get("strut_forces") or {}).items():
        if name not in vm.strut_names:
            raise ValueError(f"{who}: no strut {name!r}; struts: {', '.join(vm.strut_names)}")
        if not math.isfinite(float(force)):
            raise ValueError(f"{who}: strut_forces[{name!r}]: expected a finite force [N]")
        forces[vm.strut_names.index(name)] = float(force)
    names = vm.tree.body_names
    wrenches = {}
    for name, wrench in (wanted.get("body_wrenches") or {}).items():
        if name not in names:
            raise ValueError(f"{who}: no body {name!r}; bodies: {', '.join(names)}")
        w = np.asarray(wrench, dtype=float)
        if w.shape != (6,) or not np.all(np.isfinite(w)):
            raise ValueError(
                f"{who}: body_wrenches[{name!r}]: expected 6 finite numbers "
                f"(fx, fy, fz [N], mx, my, mz [N m]), got {wrench!r}"
            )
        wrenches[names.index(name)] = w
    for k, value in commands.items():
        pr.override[k], pr.mask[k] = value, 1.0
    for e, force in forces.items():
        x.active[e] = force
    for i, w in wrenches.items():
        pr.wrench[i] = w


def recorded_result(vm: VehicleModel, man: Manoeuvre, rec: loop.Record, n: int,
            sensors: list[_Sensor], info: RunInfo) -> Result:  # fmt: skip
    """The first ``n`` rows of a run's record as a :class:`Result`: every channel in SI units,
    the view's poses and beam stations, ``info`` with the geometry (a run's end and the
    co-simulation's samples both build theirs here)."""
    m = vm.tree
    ch: dict[str, np.ndarray] = {}
    units: dict[str, str] = {}

    def put(name: str, values, unit: str) -> None:
        ch[name] = np.asarray(values, dtype=float)
        units[name] = unit

    cols = {name: c for c, name in enumerate(loop.SENSOR_COLUMNS)}
    for s, sensor in enumerate(sensors):
        values = rec.sensors[:n, s]
        if sensor.name == sensor.body:  # an axle centre: its path
            put(f"{sensor.name}.x", values[:, cols["x"]], "m")
            put(f"{sensor.name}.y", values[:, cols["y"]], "m")
            continue
        if sensor.name.endswith("chassis.cg"):
            for name in ("x", "y", "z"):
                put(f"{sensor.name}.{name}", values[:, cols[name]], "m")
            for name in ("vx", "vy"):
                put(f"{sensor.name}.{name}", values[:, cols[name]], "m/s")
            for name in ("roll", "pitch"):
                put(f"{sensor.name}.{name}", values[:, cols[name]], "rad")
            put(f"{sensor.name}.yaw", np.unwrap(values[:, cols["yaw"]]), "rad")
            prefix = sensor.name
        else:
            prefix = sensor.name.removesuffix(".front_centre")
        for name in ("roll_rate", "pitch_rate", "yaw_rate"):
            put(f"{prefix}.{name}", values[:, cols[name]], "rad/s")
        for name in ("ax", "ay", "az"):
            put(f"{sensor.name}.{name}", values[:, cols[name]], "m/s^2")
    for a in vm.axles:
        total = {}
        for side, tyres in (("left", a.left), ("right", a.right)):
            for c, name in enumerate(("fx", "fy", "fz")):
                put(
                    f"{a.unit}.{a.axle}.{side}.{name}",
                    rec.tyres[:n, list(tyres), c].sum(axis=1),
                    "N",
                )
            total[side] = ch[f"{a.unit}.{a.axle}.{side}.fz"]
            k = vm.strut_names.index(f"{a.unit}.{a.axle}.{side}.spring")
            put(f"{a.unit}.{a.axle}.{side}.suspension", rec.struts[:n, k, 0], "m")
        load = total["left"] + total["right"]
        put(
            f"{a.unit}.{a.axle}.ltr",
            np.divide(
                total["right"] - total["left"], load, out=np.zeros_like(load), where=load > 0
            ),
            "1",
        )
    for k, name in enumerate(vm.strut_names):
        parts = name.split(".")
        if parts[1] == "cabin" and len(parts) == 3:
            put(f"{name}.suspension", rec.struts[:n, k, 0], "m")
    for u in vm.combination.units:
        if u.cabin is not None:
            sl = m.q_slice(f"{u.name}.cabin")
            w, x, y, z = rec.q[:n, sl.start + 3 : sl.stop].T
            w = np.where(w * w + x * x + y * y + z * z > 0.0, w, 1.0)  # rows never recorded
            yaw, pitch, roll = (
                Rotation.from_quat(np.stack([x, y, z, w], axis=1)).as_euler("ZYX").T
                if n
                else np.zeros((3, 0))
            )
            for name, angle in (("roll", roll), ("pitch", pitch), ("yaw", yaw)):
                put(f"{u.name}.cabin.{name}", angle, "rad")
    for cp in vm.combination.couplings:
        joint = {
            "fifth_wheel": f"{cp.towed}.kingpin",
            "drawbar": f"{cp.towed}.drawbar_eye",
            "turntable": _unit(vm, cp.towed).chassis.names[0],
        }[cp.kind]
        sl = m.q_slice(joint)
        put(f"{cp.towed}.articulation", rec.q[:n, sl.stop - 1], "rad")
    for c, name in enumerate(COMMANDS):
        put(f"driver.{name}", rec.cmd[:n, c], "rad" if c == 0 else "1")
    motor = next((u for u in vm.combination.units if u.driveline is not None), None)
    if motor is not None:
        put(f"{motor.name}.engine.speed", rec.engine[:n, 0], "rad/s")
        put(f"{motor.name}.engine.torque", rec.engine[:n, 1], "N m")
        put(f"{motor.name}.gearbox.gear", rec.engine[:n, 2], "1")
    beams = [u for u in vm.combination.units if u.chassis.kind == "beam"]
    for f, u in enumerate(beams):
        front, rear = rec.beam[:n, f, 0], rec.beam[:n, f, 1]
        put(f"{u.name}.frame.twist", front - rear, "rad")
        put(f"{u.name}.frame.front_roll", ch[f"{u.name}.chassis.cg.roll"] + front, "rad")
        put(f"{u.name}.frame.rear_roll", ch[f"{u.name}.chassis.cg.roll"] + rear, "rad")
        put(f"{u.name}.frame.deflection", rec.beam[:n, f, 2], "m")
    for u in vm.combination.units:
        if u.chassis.kind == "lumped":
            front, rear = _lumped_end_rolls(vm, rec, n, u, ch[f"{u.name}.chassis.cg.roll"])
            put(f"{u.name}.frame.twist", front - rear, "rad")
            put(f"{u.name}.frame.front_roll", front, "rad")
            put(f"{u.name}.frame.rear_roll", rear, "rad")
    for unit, f, stations in scene.beam_stations(vm):
        values = scene.station_values(vm, f, stations, rec.deformation[:n])
        for k in range(stations.size):
            for c, name in enumerate(STATION):
                put(f"{unit}.frame.station{k}.{name}", values[:, k, c], "rad" if c == 2 else "m")
    poses = scene.body_poses(vm, rec.q[:n])
    for b, body in enumerate(m.body_names):
        for c, name in enumerate(POSE):
            put(f"{body}.pose.{name}", poses[:, b, c], "m" if c < 3 else "1")
    xs = [ch[f"{a.unit}.{a.axle}.x"] for a in vm.axles]
    x_range = (float(min(x.min() for x in xs)), float(max(x.max() for x in xs)))
    info = replace(info, geometry=scene.geometry(vm, man, x_range))
    return Result(rec.t[:n], ch, units, info)


def _lumped_end_rolls(vm: VehicleModel, rec: loop.Record, n: int, u, cg_roll: np.ndarray):
    """Roll [rad] of a lumped chassis' first and last body (each its span's mean section):
    the CG sensor's body's roll less or plus the torsion joints' angles between (each joint
    turns its rear body about the front one's x axis, so the ZYX rolls add exactly)."""
    info = _unit(vm, u.name).chassis
    names = info.names
    k = names.index(info.body_at(mass_properties(u).cg[0]))
    angle = [rec.q[:n, vm.tree.q_slice(name).start] for name in names[1:]]
    return cg_roll - sum(angle[:k], np.zeros(n)), cg_roll + sum(angle[k:], np.zeros(n))
