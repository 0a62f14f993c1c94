"""A chassis case file built into a :class:`BeamChassis`, its loads and the solve options
(the file's schema: :mod:`truckdyn.describe.chassis_case`)."""

from __future__ import annotations

from pathlib import Path

from truckdyn.chassis.beam import BeamChassis
from truckdyn.chassis.values import BeamInputError, Load, PointLoad, Support, UniformLoad
from truckdyn.describe.chassis_case import ChassisCase, LoadSpec, read_case
from truckdyn.describe.files import SpecError


def to_load(spec: LoadSpec) -> Load:
    """The beam solver's load of a load entry."""
    s = spec
    if s.kind == "point":
        return PointLoad(s.x, s.fz, s.fy, s.mx, s.my, s.mz, s.y, s.z)
    return UniformLoad(s.x_start, s.x_end, s.qz, s.qy, s.tx, s.y, s.z)


def build(case: ChassisCase) -> tuple[BeamChassis, list[Load], dict]:
    """The chassis, its loads and the solve options of a validated case."""
    supports = [
        Support.of(
            s.x,
            s.kz,
            s.ky,
            s.k_roll,
            s.psi,
            s.base_z,
            s.base_y,
            s.base_roll,
            name=f"supports[{i}]",
        )
        for i, s in enumerate(case.supports)
    ]
    c = case.chassis
    chassis = BeamChassis.from_properties(
        c.length,
        c.segments if isinstance(c.segments, int) else [float(v) for v in c.segments],
        c.EI_vertical,
        c.EI_lateral,
        c.GJ,
        supports,
        mass_per_length=c.mass_per_length,
        neutral_axis_height=c.neutral_axis_height,
        cg_height=c.cg_height,
        cg_y=c.cg_y,
    )
    options = {
        "gravity": float(case.gravity),
        "lateral_acceleration": float(case.lateral_acceleration),
        "segment_load": case.segment_load,
        "roll_feedback": case.roll_feedback,
    }
    return chassis, [to_load(ld) for ld in case.loads], options


def load_case(path: str | Path) -> tuple[BeamChassis, list[Load], dict]:
    """Read, validate and build a chassis case file; errors name the file and key path."""
    case = read_case(path)
    try:
        chassis, loads, options = build(case)
        # load positions are checked against the chassis here, not at the first solve
        chassis.items(loads, **options)
    except BeamInputError as err:
        raise SpecError(f"{path}: {_chassis_key(err)}") from None
    return chassis, loads, options


def _chassis_key(err: BeamInputError) -> str:
    """Chassis-property messages name their key under ``chassis.``."""
    text = str(err)
    head = text.split(":", 1)[0]
    if head == "mass":
        return f"chassis.mass_per_length{text[len(head) :]}"
    if head in {
        "length",
        "segments",
        "EI_vertical",
        "EI_lateral",
        "GJ",
        "mass_per_length",
        "neutral_axis_height",
        "cg_height",
        "cg_y",
    }:
        return f"chassis.{text}"
    return text
