"""Chassis case files (``schema_version: 1``): a beam chassis, its supports and a load case.

The schema only; :func:`truckdyn.chassis.case.load_case` builds the chassis and its loads.

Keys and units: ``docs/file-formats.md`` (chassis case files): stations ``x`` in m from the
front end rearward, ISO 8855 forces and moments (N, N m), stiffnesses N/m or N m/rad, a
stiffness may be the word ``rigid`` or a ``[[compression, force], ...]`` table.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

from pydantic import AfterValidator, BeforeValidator, Field, model_validator

from truckdyn.describe.files import (
    Number,
    Property,
    SchemaVersion,
    StrictModel,
    finite_number,
    load,
    pairs_table,
)
from truckdyn.describe.plausible import MAX_ITEMS, check, plausible, property_in, table_in


def _stiffness(value: object) -> float | str | list[list[float]]:
    if value == "rigid":
        return value
    v = finite_number(value)
    if v is not None:
        return v
    return pairs_table(
        value, "a finite number, the word rigid, or a table [[compression, force], ...]"
    )


def _bounded(linear: str, compression: str, force: str):
    """A stiffness's plausibility: a positive number within ``linear``, a table's columns
    within ``compression`` and ``force`` (one not positive is the chassis builder's error)."""

    def validate(value: float | str | list[list[float]]) -> float | str | list[list[float]]:
        if isinstance(value, list):
            table_in(value, compression, force)
        elif not isinstance(value, str) and value > 0:
            check(value, linear)
        return value

    return AfterValidator(validate)


def _property(name: str, positive: bool = False):
    """A property's plausibility: its values within ``name`` (if ``positive``, only those
    above 0: one not positive is the chassis builder's error)."""

    def validate(value: float | list[list[float]]) -> float | list[list[float]]:
        rows = value if isinstance(value, list) else [[0.0, value]]
        property_in([r for r in rows if not positive or r[1] > 0], name)
        return value

    return AfterValidator(validate)


_Stiffness = Annotated[float | str | list[list[float]], BeforeValidator(_stiffness)]
Stiffness = Annotated[_Stiffness, _bounded("stiffness", "position", "force")]
RollStiffness = Annotated[_Stiffness, _bounded("rotational_stiffness", "angle", "moment")]
Rigidity = Annotated[Property, _property("flexural_rigidity", positive=True)]
Station = plausible(Number, "position")
Force = plausible(Number, "force")
Moment = plausible(Number, "moment")


class ChassisSpec(StrictModel):
    length: plausible(Number, "length") = Field(gt=0, description="m")
    segments: (
        plausible(Annotated[int, Field(ge=1)], "count")
        | Annotated[list[plausible(Number, "length")], Field(max_length=1000)]
    ) = Field(description="a count (equal lengths) or lengths, m")
    EI_vertical: Rigidity = Field(description="N m², number or [[x_from, value], ...]")
    EI_lateral: Rigidity = Field(description="N m²")
    GJ: Rigidity = Field(description="N m²/rad")
    mass_per_length: Annotated[Property, _property("mass_per_length")] = Field(
        0.0, description="kg/m"
    )
    neutral_axis_height: Station = Field(0.0, description="m, unit frame")
    cg_height: Annotated[Property, _property("position")] | None = Field(
        None, description="m, unit frame: height of the chassis mass (default: neutral axis)"
    )
    cg_y: Annotated[Property, _property("position")] = Field(
        0.0, description="m, unit frame: lateral offset of the chassis mass"
    )


_POINT_KEYS = {"kind", "x", "fz", "fy", "mx", "my", "mz", "y", "z"}
_UNIFORM_KEYS = {"kind", "x_start", "x_end", "qz", "qy", "tx", "y", "z"}


class LoadSpec(StrictModel):
    """A point load (fz, fy in N; mx, my, mz in N m) or a uniform load (qz, qy in N/m;
    tx in N m/m); ``y``, ``z`` place it in the unit frame (default: on the neutral axis)."""

    kind: Literal["point", "uniform"]
    x: Station | None = None
    x_start: Station | None = None
    x_end: Station | None = None
    fz: Force = 0.0
    fy: Force = 0.0
    mx: Moment = 0.0
    my: Moment = 0.0
    mz: Moment = 0.0
    qz: Force = 0.0
    qy: Force = 0.0
    tx: Moment = 0.0
    y: Station = 0.0
    z: Station | None = None

    @model_validator(mode="after")
    def _keys_of_kind(self) -> LoadSpec:
        allowed = _POINT_KEYS if self.kind == "point" else _UNIFORM_KEYS
        wrong = sorted(set(self.model_fields_set) - allowed)
        if wrong:
            raise ValueError(
                f"a {self.kind} load does not take {', '.join(wrong)} "
                f"(it takes {', '.join(sorted(allowed - {'kind'}))})"
            )
        needed = ("x",) if self.kind == "point" else ("x_start", "x_end")
        missing = [k for k in needed if getattr(self, k) is None]
        if missing:
            raise ValueError(f"a {self.kind} load needs {', '.join(missing)}")
        return self


class SupportSpec(StrictModel):
    """A support; each stiffness a number, ``rigid``, a table, or omitted (free)."""

    x: Station
    kz: Stiffness | None = None
    ky: Stiffness | None = None
    k_roll: RollStiffness | None = None
    psi: plausible(Number, "angle") = Field(
        0.0, description="rad, articulation angle of the support's axis"
    )
    base_z: plausible(Number, "position") = 0.0
    base_y: plausible(Number, "position") = 0.0
    base_roll: plausible(Number, "angle") = 0.0


class ChassisCase(StrictModel):
    schema_version: SchemaVersion
    name: str = ""
    description: str = ""
    chassis: ChassisSpec
    gravity: plausible(Number, "gravity") = Field(
        0.0, description="m/s², weight of the chassis mass"
    )
    lateral_acceleration: plausible(Number, "acceleration") = Field(
        0.0, description="m/s², inertia of the chassis mass"
    )
    segment_load: Literal["uniform", "point"] = "uniform"
    roll_feedback: bool = True
    loads: list[LoadSpec] = Field(default_factory=list, max_length=MAX_ITEMS)
    supports: list[SupportSpec] = Field(max_length=MAX_ITEMS)


def read_case(path: str | Path) -> ChassisCase:
    """Read and validate a chassis case file; errors name the file and key path."""
    return load(ChassisCase, path)
