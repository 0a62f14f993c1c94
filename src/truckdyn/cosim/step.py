"""The vehicle driven step by step from outside: a control tool's loop, an FMU's host.

``Cosim(vehicle, road=..., dt=...)`` starts where :func:`truckdyn.simulate` starts (static
equilibrium, rolling straight at ``initial_speed``, front-axle centre at the world origin) and
steps the same compiled loop (:func:`truckdyn.run.loop.run_steps`) in the host's
communication steps: :meth:`Cosim.set_inputs`, then :meth:`Cosim.step` ``(h)``, then
:meth:`Cosim.get`. An input holds until set again, exactly as a controller's return value does
in :func:`truckdyn.simulate`; so a host that sets the same inputs every ``h`` s reproduces,
bit for bit, ``simulate`` with a controller called every ``h`` s returning them.

The outputs after a step are the sample of its last internal step (time ``t − dt``, with the
state and forces the loop evaluated there; :attr:`Cosim.sample_time`): the loop evaluates the
forces at a step's start, with the inputs of that step, so the sample at ``t`` itself exists
only once the next step's inputs are known. :meth:`Cosim.evaluate` computes it with the inputs
held (one more internal step, taken and undone); a new instance starts with that sample.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from truckdyn.assemble import VehicleModel
from truckdyn.describe.driver import Driver
from truckdyn.describe.manoeuvre import Manoeuvre
from truckdyn.describe.road import Road, load_road
from truckdyn.describe.vehicle import Combination
from truckdyn.io.result import Result, RunInfo
from truckdyn.run import loop
from truckdyn.run.simulation import (
    COMMANDS,
    LOADS,
    STATUS,
    prepare,
    recorded_result,
    set_commands,
    start_run,
)

HOST_INPUTS = ("road_wheel_angle", "road_height", "friction")
"""What a host may set besides the commands and loads of :func:`truckdyn.simulate`'s
controllers: the steer axle's reference road-wheel angle [rad] (instead of the steering-wheel
angle: it is turned into one by the steering ratio), and per wheel ``{UNIT.AXLE.SIDE: value}``
the road height added under it [m] and the friction scale (both on every tyre of the wheel
position: twins alike)."""


_INFO = RunInfo(
    status="success",
    message="co-simulation sample",
    inputs={},
    names={},
    descriptions={},
    solver={"method": "leapfrog"},
)


def _readers(vm: VehicleModel, run) -> dict[str, tuple[np.ndarray, np.ndarray] | None]:
    """For each channel of a run's :class:`Result`, the record's entries (flat, in the order
    of :class:`truckdyn.run.loop.Record`'s arrays) and the whole-number weights it sums them
    with, or None where it is no such sum. Found by probing the result of a record of random
    rows, each the first one with one entry raised by 1: a channel is such a sum if the sum,
    added up as :meth:`Cosim.get` adds it, is the result's value in every row, bit for bit."""
    shapes = [a.shape[1:] for a in run.rec]
    size = sum(int(np.prod(shape)) for shape in shapes)
    rows = np.random.default_rng(0).uniform(-0.5, 0.5, size) + np.zeros((size + 1, size))
    rows[1:] += np.eye(size)
    rows[:, 0] = np.arange(size + 1)  # the time (the first entry) must increase; no channel
    arrays, at = [], 0
    for shape in shapes:
        n = int(np.prod(shape))
        arrays.append(rows[:, at : at + n].reshape(size + 1, *shape).copy())
        at += n
    probe = recorded_result(vm, run.man, loop.Record(*arrays), size + 1, run.sensors, _INFO)
    out = {}
    for name in probe.units:
        values = probe[name]
        change = values[1:] - values[0]
        weights = np.round(change)
        index = np.flatnonzero(weights)
        summed = np.zeros(size + 1)
        for i in index:  # in the order Cosim.get adds them
            summed += rows[:, i] * weights[i]
        out[name] = (index, weights[index]) if np.array_equal(summed, values) else None
    return out


class CosimError(ValueError):
    """A host's request the vehicle cannot take: an unknown input, a value not finite, a step
    that is not a whole number of internal steps, a step after the run ended."""


class Cosim:
    """A vehicle stepped by a host (see the module docstring).

    ``vehicle``: a shipped name, a file, a :class:`Combination` or an assembled
    :class:`VehicleModel`; ``road``: a :class:`Road`, a road file, or None (flat, friction 1);
    ``dt`` [s]: the internal step (default and rounding as in :func:`truckdyn.simulate`);
    ``driver``: the internal driver (a manoeuvre's ``driver``) giving the commands the host has
    not set (default: straight ahead, no pedals, automatic gear, clutch closed)."""

    def __init__(
        self,
        vehicle: str | Path | Combination | VehicleModel,
        *,
        road: Road | str | Path | None = None,
        dt: float | None = None,
        initial_speed: float = 0.0,
        driver: Driver | None = None,
        chassis: str | None = None,
    ) -> None:
        self.vm = vehicle if isinstance(vehicle, VehicleModel) else prepare(vehicle, chassis)
        if road is not None and not isinstance(road, Road):
            road = load_road(road)
        self._man = Manoeuvre(
            schema_version=1,
            name="cosim",
            description="driven by a co-simulation host",
            duration=1.0,
            initial_speed=initial_speed,
            road=road if road is not None else Road(),
            driver=driver if driver is not None else Driver(),
        )
        first = self.vm.combination.units[0]
        steer = next((a.steering for a in first.axles if a.steering is not None), None)
        self._ratio = steer.ratio if steer is not None else None
        self._wheels = {
            f"{a.unit}.{a.axle}.{side}": list(tyres)
            for a in self.vm.axles
            for side, tyres in (("left", a.left), ("right", a.right))
        }
        self._asked_dt = dt
        self._linear, self._read = None, {}
        self.reset()

    def reset(self) -> None:
        """Back to the start: static equilibrium, rolling at the initial speed, every input
        handed back to the internal driver."""
        self._run = start_run(self.vm, self._man, self._asked_dt)
        self.dt = self._run.dt
        r = self._run.rec
        self._run.rec = loop.Record(*(np.zeros((1, *a.shape[1:])) for a in r))
        self._step, self._status = 0, loop.RUNNING
        self.evaluate()

    @property
    def time(self) -> float:
        """s, the time reached (the next step starts here)."""
        return self._step * self.dt

    @property
    def sample_time(self) -> float:
        """s, the time of the sample :meth:`get` reads (the last internal step's)."""
        return float(self._run.rec.t[0])

    @property
    def status(self) -> str:
        """'running', or why the run ended ('diverged', 'rollover', 'airborne')."""
        return "running" if self._status == loop.RUNNING else STATUS[self._status]

    def set_inputs(self, **inputs) -> None:
        """Holds these inputs for the next steps: ``steering_wheel_angle`` [rad] or
        ``road_wheel_angle`` [rad], ``throttle``, ``brake``, ``clutch`` (0..1), ``gear`` (-1
        automatic, 0 neutral), ``strut_forces`` ``{strut: N}``, ``body_wrenches`` ``{body:
        (fx, fy, fz, mx, my, mz)}`` [N, N m], ``road_height`` ``{UNIT.AXLE.SIDE: m}``,
        ``friction`` ``{UNIT.AXLE.SIDE: scale}``. A :class:`CosimError` names a bad one (and
        nothing of that call is applied)."""
        run = self._run
        unknown = set(inputs) - set(COMMANDS) - set(LOADS) - set(HOST_INPUTS)
        if unknown:
            raise CosimError(
                f"unknown input(s) {sorted(unknown)}; known: "
                f"{', '.join((*COMMANDS, *LOADS, *HOST_INPUTS))}"
            )
        wanted = {k: v for k, v in inputs.items() if k not in HOST_INPUTS}
        if "road_wheel_angle" in inputs:
            if self._ratio is None:
                raise CosimError(f"road_wheel_angle: {self.vm.combination.name} has no steer axle")
            if "steering_wheel_angle" in inputs:
                raise CosimError("give steering_wheel_angle or road_wheel_angle, not both")
            wanted["steering_wheel_angle"] = float(inputs["road_wheel_angle"]) * self._ratio
        contact = {}
        for column, key in ((0, "road_height"), (1, "friction")):
            for wheel, value in (inputs.get(key) or {}).items():
                if wheel not in self._wheels:
                    raise CosimError(
                        f"{key}: no wheel {wheel!r}; wheels: {', '.join(self._wheels)}"
                    )
                value = float(value)
                if not math.isfinite(value) or (column == 1 and value < 0.0):
                    raise CosimError(f"{key}[{wheel!r}]: expected a finite number, got {value!r}")
                contact[column, wheel] = value
        try:
            set_commands(wanted, self.vm, run.pr, run.x, "set_inputs")
        except ValueError as e:
            raise CosimError(str(e)) from None
        for (column, wheel), value in contact.items():
            run.x.contact[self._wheels[wheel], column] = value

    def step(self, h: float) -> str:
        """Advances by ``h`` [s], a whole number of internal steps; returns :attr:`status`.
        A run that diverged, rolled over or flew takes no more steps (a :class:`CosimError`)."""
        n = round(h / self.dt) if math.isfinite(h) else 0
        if not (n >= 1 and abs(n * self.dt - h) <= 1e-9 * max(h, 1.0)):
            raise CosimError(
                f"step: h = {h!r} s is not a whole number of internal steps of {self.dt:g} s"
            )
        if self._status != loop.RUNNING:
            raise CosimError(f"step: the run ended at {self.time:.3f} s ({self.status})")
        self._status, last, _ = self._run.advance(self._step, n, every=1)
        self._step = last + 1
        return self.status

    def evaluate(self) -> None:
        """Makes the sample :meth:`get` reads the one at :attr:`time`, with the inputs now
        held (one internal step taken and undone): the outputs at the start, or at a step's
        end for a host that can pay one more step for them."""
        if self._status != loop.RUNNING:
            return
        saved = self.state()
        self.step(self.dt)
        sample = [a.copy() for a in self._run.rec]
        self.restore(saved)
        for a, b in zip(self._run.rec, sample, strict=True):
            np.copyto(a, b)

    def result(self) -> Result:
        """The last sample as a one-row :class:`Result` (every channel of ``simulate``)."""
        return recorded_result(self.vm, self._man, self._run.rec, 1, self._run.sensors, _INFO)

    def channels(self) -> dict[str, str]:
        """Every channel :meth:`get` reads, with its unit."""
        return dict(self.result().units)

    def get(self, names: list[str] | tuple[str, ...]) -> np.ndarray:
        """The channels ``names`` (dotted, as in :func:`truckdyn.simulate`'s results) at
        :attr:`sample_time`: those that are sums of recorded numbers (most: see
        :func:`_readers`) read directly, the others (load transfer ratios, cab angles, the
        bodies' poses) through the whole :meth:`result` (milliseconds)."""
        key = tuple(names)
        if key not in self._read:
            self._read[key] = self._reader(key)
        rows = [a[0].reshape(-1) for a in self._run.rec]  # views of the one recorded row
        out = np.empty(len(key))
        others = []
        for k, terms in enumerate(self._read[key]):
            if terms is None:
                others.append(k)
                continue
            value = 0.0
            for array, i, weight in terms:
                value += rows[array][i] * weight
            out[k] = value
        if others:
            res = self.result()
            for k in others:
                out[k] = res[key[k]][0]
        return out

    def _reader(self, names: tuple[str, ...]) -> list:
        """Per channel: the (record array, flat index, weight) it sums, or None."""
        if self._linear is None:
            self._linear = _readers(self.vm, self._run)
        missing = [n for n in names if n not in self._linear]
        if missing:
            raise CosimError(f"no channel(s) {missing}; `truckdyn channels` lists them")
        starts = np.cumsum([0] + [a[0].size for a in self._run.rec])
        plan = []
        for name in names:
            if self._linear[name] is None:
                plan.append(None)
                continue
            terms = []
            for i, weight in zip(*self._linear[name], strict=True):
                array = int(np.searchsorted(starts, i, side="right")) - 1
                terms.append((array, int(i - starts[array]), float(weight)))
            plan.append(terms)
        return plan

    def state(self) -> list[np.ndarray]:
        """A copy of everything a step changes or reads (for :meth:`restore`): a rollback."""
        run = self._run
        held = [run.pr.override, run.pr.mask, run.pr.wrench, *run.rec]
        clock = np.array([self._step, self._status], dtype=float)
        return [a.copy() for a in (*run.state(), *held, clock)]

    def restore(self, state: list[np.ndarray]) -> None:
        """Back to a :meth:`state` of this instance."""
        run = self._run
        arrays = [*run.state(), run.pr.override, run.pr.mask, run.pr.wrench, *run.rec]
        if len(state) != len(arrays) + 1:
            raise CosimError("restore: not a state of this co-simulation")
        for a, b in zip(arrays, state, strict=False):
            np.copyto(a, b)
        self._step, self._status = (int(c) for c in state[-1])
