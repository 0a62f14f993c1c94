"""``build_fmu``: a vehicle as an FMI 2.0 co-simulation FMU made with pythonfmu (the ``fmu``
extra), its tyres and road inside; :mod:`.slave` is its Python side.

Inputs (``inputs``, by name): ``steering_wheel_angle`` or ``road_wheel_angle`` [rad],
``throttle``, ``brake``, ``clutch`` [1], ``gear`` [1] (rounded; -1 automatic, 0 neutral),
``STRUT.force`` (an active force [N] added to a strut, compression positive: a name of
``VehicleModel.strut_names``), ``WHEEL.road_height`` [m] and ``WHEEL.friction`` [1] (WHEEL:
``UNIT.AXLE.left|right``). The commands not among them come from an internal driver: straight
ahead, and, unless ``throttle`` or ``brake`` is an input, a speed controller holding the initial
speed. Outputs: any channel of :func:`truckdyn.simulate` (``truckdyn channels`` lists them).
"""

from __future__ import annotations

import pickle
import re
import tempfile
from pathlib import Path

from pydantic import BaseModel

from truckdyn.assemble import VehicleModel
from truckdyn.describe.driver import Driver
from truckdyn.describe.files import SpecError
from truckdyn.describe.road import Road, load_road
from truckdyn.describe.vehicle import Combination, TyreRef, load_vehicle, with_chassis
from truckdyn.io.files import write_atomic

from .step import Cosim

COMMAND_INPUTS = {
    "steering_wheel_angle": ("rad", "steering-wheel angle, positive to the left"),
    "road_wheel_angle": ("rad", "steer axle's reference road-wheel angle, positive left"),
    "throttle": ("1", "throttle pedal, 0 released .. 1 floored"),
    "brake": ("1", "brake pedal, 0 released .. 1 full"),
    "clutch": ("1", "clutch, 0 open .. 1 closed"),
    "gear": ("1", "gear: -1 automatic, 0 neutral, 1.. a gear (rounded)"),
}
INPUT_START = {"clutch": 1.0, "gear": -1.0}
WHEEL_INPUTS = {
    "road_height": ("m", "road height added under the wheel (no slope)", 0.0),
    "friction": ("1", "friction scale under the wheel", 1.0),
}
DEFAULT_INPUTS = ("steering_wheel_angle",)
SCRIPT = '''"""A truckdyn vehicle FMU (FMI 2.0 co-simulation, pythonfmu): needs truckdyn."""

import ctypes

from truckdyn.cosim import slave

# pythonfmu's loader runs this file again at each instantiation to find the class, and then
# releases a reference to this module's namespace that it never took: take one each time,
# so the namespace outlives every instance (without it a second instance finds garbage).
ctypes.pythonapi.Py_IncRef(ctypes.py_object(globals()))


class {cls}(slave.Base):
    """{description}"""
'''


MEANING = {
    "x": "world x position",
    "y": "world y position",
    "z": "world z position",
    "vx": "forward velocity (body axes)",
    "vy": "lateral velocity (body axes)",
    "roll": "roll angle (ZYX), positive right side down",
    "pitch": "pitch angle (ZYX), positive nose down",
    "yaw": "yaw angle (ZYX), positive to the left",
    "roll_rate": "roll rate (body axes)",
    "pitch_rate": "pitch rate (body axes)",
    "yaw_rate": "yaw rate (body axes), positive to the left",
    "ax": "longitudinal accelerometer (body axes, gravity included)",
    "ay": "lateral accelerometer (body axes, gravity included)",
    "az": "vertical accelerometer (body axes, gravity included: 1 g at rest)",
    "fx": "tyre longitudinal force (ISO-W, twins summed)",
    "fy": "tyre lateral force (ISO-W, twins summed)",
    "fz": "tyre vertical load (twins summed)",
    "suspension": "spring compression",
    "ltr": "load transfer ratio (right - left) / (right + left)",
    "articulation": "articulation angle, yaw of the unit less the towing unit's",
    "speed": "engine speed",
    "torque": "engine torque",
    "gear": "gear engaged",
    "twist": "frame twist, front end less rear end",
    "front_roll": "roll of the frame's front end",
    "rear_roll": "roll of the frame's rear end",
    "deflection": "largest vertical deflection of the frame",
}
"""What a channel's last name part means (docs/channels.md)."""


def describe_channel(name: str) -> str:
    """A channel's description for the model description."""
    *owner, what = name.split(".")
    meaning = MEANING.get(what, what.replace("_", " "))
    return f"{'.'.join(owner)}: {meaning}" if owner else meaning


def default_outputs(vm: VehicleModel) -> list[str]:
    """Position, speed and heading of the first unit; lateral acceleration, yaw rate and roll
    of every unit; articulation of every towed one."""
    first = vm.combination.units[0].name
    out = [f"{first}.chassis.cg.{c}" for c in ("x", "y", "vx", "yaw")]
    for k, u in enumerate(vm.combination.units):
        out += [f"{u.name}.chassis.cg.{c}" for c in ("ay", "yaw_rate", "roll", "roll_rate")]
        if k:
            out.append(f"{u.name}.articulation")
    return out


def _inputs(vm: VehicleModel, names: list[str]) -> list[dict]:
    wheels = [f"{a.unit}.{a.axle}.{s}" for a in vm.axles for s in ("left", "right")]
    out = []
    for name in names:
        if name in COMMAND_INPUTS:
            unit, text = COMMAND_INPUTS[name]
            out.append(
                dict(
                    name=name,
                    input=name,
                    item=None,
                    unit=unit,
                    description=text,
                    start=INPUT_START.get(name, 0.0),
                )
            )
            continue
        head, _, tail = name.rpartition(".")
        if tail == "force" and head in vm.strut_names:
            out.append(
                dict(
                    name=name,
                    input="strut_forces",
                    item=head,
                    unit="N",
                    start=0.0,
                    description=f"active force added to strut {head}",
                )
            )
        elif tail in WHEEL_INPUTS and head in wheels:
            unit, text, start = WHEEL_INPUTS[tail]
            out.append(
                dict(
                    name=name,
                    input=tail,
                    item=head,
                    unit=unit,
                    start=start,
                    description=f"{text} {head}",
                )
            )
        else:
            raise SpecError(
                f"--inputs: {name!r} is not an input; inputs are {', '.join(COMMAND_INPUTS)}, "
                f"STRUT.force (struts: {', '.join(vm.strut_names)}), WHEEL.road_height and "
                f"WHEEL.friction (wheels: {', '.join(wheels)})"
            )
    if "steering_wheel_angle" in names and "road_wheel_angle" in names:
        raise SpecError("--inputs: give steering_wheel_angle or road_wheel_angle, not both")
    return out


def _tyre_refs(node) -> list[TyreRef]:
    """Every tyre reference in a combination."""
    if isinstance(node, TyreRef):
        return [node]
    if isinstance(node, BaseModel):
        return [t for k in type(node).model_fields for t in _tyre_refs(getattr(node, k))]
    if isinstance(node, list | tuple):
        return [t for x in node for t in _tyre_refs(x)]
    if isinstance(node, dict):
        return [t for x in node.values() for t in _tyre_refs(x)]
    return []


def _payload(c: Combination) -> tuple[float, float]:
    """kg, m: the payload's mass and the height of its CG (0, 0 without payload)."""
    items = [p for u in c.units for p in u.payload]
    mass = sum(p.mass for p in items)
    return mass, (sum(p.mass * p.cg[2] for p in items) / mass if mass else 0.0)


def with_payload(c: Combination, mass: float, cg_height: float) -> Combination:
    """The combination with every payload item's mass scaled so their sum is ``mass`` [kg]
    and every item moved up by the same height so their CG is at ``cg_height`` [m] (the unit
    frame's z)."""
    now, height = _payload(c)
    if not now:
        return c
    if not (mass > 0.0):
        raise SpecError(f"payload_mass: expected a positive mass [kg], got {mass!r}")
    scale, lift = mass / now, cg_height - height
    units = []
    for u in c.units:
        payload = [
            p.model_copy(update={"mass": p.mass * scale, "cg": (*p.cg[:2], p.cg[2] + lift)})
            for p in u.payload
        ]
        units.append(u.model_copy(update={"payload": payload}))
    out = c.model_copy(update={"units": units})
    out._source = c._source
    return out


def fmu_config(
    vehicle: str | Path | Combination,
    *,
    inputs: list[str] | None = None,
    outputs: list[str] | None = None,
    road: str | Path | Road | None = None,
    dt: float | None = None,
    initial_speed: float = 16.6667,
    chassis: str | None = None,
    name: str = "truckdyn_vehicle",
) -> tuple[dict, dict[str, Path]]:
    """What the FMU carries (its pickled configuration) and the tyre files to pack: the
    inputs and outputs checked against the vehicle (a :class:`SpecError` on a bad name), every
    unit's chassis switched to ``chassis`` if given."""
    c = vehicle if isinstance(vehicle, Combination) else load_vehicle(vehicle)
    if chassis is not None:
        c = with_chassis(c, {u.name: chassis for u in c.units})
    if road is not None and not isinstance(road, Road):
        road = load_road(road)
    cosim = Cosim(c, road=road, dt=dt)
    vm = cosim.vm
    channels = cosim.channels()
    outputs = list(outputs) if outputs else default_outputs(vm)
    unknown = [o for o in outputs if o not in channels]
    if unknown:
        raise SpecError(f"--outputs: no channel(s) {unknown}; `truckdyn channels` lists them")
    ins = _inputs(vm, list(inputs) if inputs is not None else list(DEFAULT_INPUTS))
    mass, height = _payload(c)
    parameters = [
        dict(
            name="initial_speed",
            unit="m/s",
            start=float(initial_speed),
            description="forward speed at the start [m/s]",
        ),
    ]
    if mass:
        parameters += [
            dict(
                name="payload_mass",
                unit="kg",
                start=mass,
                description="total payload mass, every payload item scaled alike [kg]",
            ),
            dict(
                name="payload_cg_height",
                unit="m",
                start=height,
                description="payload CG height above the ground, items moved alike [m]",
            ),
        ]
    files = list(dict.fromkeys(ref.path for ref in _tyre_refs(c)))  # each file once
    tyres = {f"tyre_{k}.tir": path for k, path in enumerate(files)}
    config = dict(
        model_name=name,
        description=f"truckdyn {c.name}: {c.description}".strip().rstrip(":"),
        combination=c,
        road=road,
        tyre_files=[f"tyre_{files.index(ref.path)}.tir" for ref in _tyre_refs(c)],
        dt=cosim.dt,
        steer_only="throttle" not in inputs_of(ins) and "brake" not in inputs_of(ins),
        parameters=parameters,
        inputs=ins,
        outputs=[
            dict(name=o, channel=o, unit=channels[o], description=describe_channel(o))
            for o in outputs
        ],
    )
    return config, tyres


def inputs_of(specs: list[dict]) -> set[str]:
    """The :meth:`Cosim.set_inputs` keywords the FMU's inputs set."""
    return {v["input"] for v in specs}


def start_cosim(config: dict, values: dict, resources: Path) -> Cosim:
    """The FMU's :class:`Cosim` at the parameters ``values`` (the tyres read from
    ``resources``)."""
    c = config["combination"]
    for ref, name in zip(_tyre_refs(c), config["tyre_files"], strict=True):
        ref._path = resources / name
    if "payload_mass" in values:
        c = with_payload(c, values["payload_mass"], values["payload_cg_height"])
    speed = float(values["initial_speed"])
    driver = None
    if config["steer_only"]:
        driver = Driver.model_validate(
            {"pedals": {"kind": "speed_controller", "speed": [[0.0, speed]]}}
        )
    return Cosim(c, road=config["road"], dt=config["dt"], initial_speed=speed, driver=driver)


def build_fmu(vehicle: str | Path | Combination, path: str | Path, **options) -> Path:
    """Writes the FMU of ``vehicle`` to ``path`` (``NAME.fmu``; ``options`` as for
    :func:`fmu_config`) and returns its path."""
    from pythonfmu import FmuBuilder

    path = Path(path)
    if path.suffix != ".fmu":
        raise SpecError(f"-o: {path}: an FMU's name ends in .fmu")
    name = re.sub(r"\W", "_", path.stem)
    if not re.match(r"[A-Za-z_]", name):
        name = f"truckdyn_{name}"
    config, tyres = fmu_config(vehicle, name=name, **options)
    with tempfile.TemporaryDirectory(prefix="truckdyn_fmu_") as tmp:
        folder = Path(tmp)
        script = folder / f"{name}.py"
        script.write_text(SCRIPT.format(cls=name, description=config["description"]))
        (folder / "slave_config").mkdir()
        files = [folder / "slave_config" / "truckdyn_fmu.pickle"]
        files[0].write_bytes(pickle.dumps(config))
        for arcname, source in tyres.items():
            files.append(folder / "slave_config" / arcname)
            files[-1].write_bytes(Path(source).read_bytes())
        staged = folder / "fmu"
        built = Path(FmuBuilder.build_FMU(script, dest=staged, project_files=files))
        return write_atomic(path, lambda tmp: tmp.write_bytes(built.read_bytes()))
