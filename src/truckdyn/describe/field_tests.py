"""Field-test files (``schema_version: 1``): a chassis bending or torsion test (the schema;
:func:`truckdyn.chassis.field_tests.identify_file` identifies EI or GJ from one).

Stations ``x`` are in m from the chassis front end rearward, as in chassis case files.
ISO 8855 signs (x forward, y left, z up): loads ``fz`` in N, negative downward;
``deflection`` in m, the z displacement a gauge reads, negative where the chassis sags;
roll angles positive left side up, in rad (``roll``) or degrees (``roll_deg``).

A bending test::

    schema_version: 1
    test: bending
    chassis_length: 13.6          # m
    supports: [1.6, 9.23]         # m, the two suspension centres it rests on, front first
    sections: [0.0, 2.0]          # m, x_from of each section of constant EI (default [0.0])
    load_cases:
      - name: mid-span            # optional
        loads: [{x: 5.0, fz: -50000.0}]
        gauges:                   # a gauge at a suspension centre sets the reference line;
          - {x: 1.6, deflection: 0.0}         # a centre without one is taken as not moving
          - {x: 5.0, deflection: -0.00489}

A torsion test (shim under one wheel at one support, load cells under that wheel pair)::

    schema_version: 1
    test: torsion
    chassis_length: 13.6          # m
    supports: [1.6, 9.23]         # m, the two stations held in roll, front first
    track: 2.065                  # m, lateral spacing of the wheels (load cells, shim)
    shim_height: 0.08             # m
    load_cell_change: 3401.0      # N, rise of the force under the shimmed wheel
    inclinometers:                # optional: roll angles along the chassis
      - {x: 1.6, roll_deg: 0.0}
    shim_at: rear                 # with inclinometers: front or rear, the shimmed support
    shim_side: left               # with inclinometers: left or right
    sections: [0.0, 3.5]          # m, x_from of each section of constant GJ (default [0.0])
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Literal

from pydantic import AfterValidator, Field, model_validator

from truckdyn.describe.files import SchemaVersion, SpecError, StrictModel, read_yaml, validate
from truckdyn.describe.plausible import MAX_ITEMS, plausible

Number = float | int
Station = plausible(Number, "position")
Pair = list[Station]


def _a_metre(length: float) -> float:
    if length < 1.0:
        raise ValueError(f"{length:g} m: a chassis is at least 1 m long")
    return length


def _a_rise(change: float) -> float:
    if change <= 0.0:
        raise ValueError(
            f"{change:g} N; the force under the shimmed wheel must rise (give the rise, "
            "positive, in N)"
        )
    return change


class BendingLoadSpec(StrictModel):
    x: Station = Field(description="m from the front end")
    fz: plausible(Number, "force") = Field(description="N, ISO z: negative downward")


class GaugeSpec(StrictModel):
    x: Station = Field(description="m from the front end")
    deflection: plausible(Number, "profile_height") = Field(
        description="m, ISO z displacement: negative when sagging"
    )


class LoadCaseSpec(StrictModel):
    name: str = ""
    loads: list[BendingLoadSpec] = Field(min_length=1, max_length=MAX_ITEMS)
    gauges: list[GaugeSpec] = Field(min_length=1, max_length=MAX_ITEMS)


class _FieldTest(StrictModel):
    """What every field-test file has: the chassis, its two supports, its sections."""

    schema_version: SchemaVersion
    name: str = ""
    description: str = ""
    chassis_length: Annotated[plausible(Number, "length"), AfterValidator(_a_metre)] = Field(
        gt=0, description="m"
    )
    supports: Pair = Field(min_length=2, max_length=2, description="m, front then rear")
    sections: list[Station] = Field(
        [0.0], min_length=1, max_length=MAX_ITEMS, description="m, x_from of each"
    )


class BendingTest(_FieldTest):
    test: Literal["bending"]
    load_cases: list[LoadCaseSpec] = Field(min_length=1, max_length=MAX_ITEMS)


class InclinometerSpec(StrictModel):
    x: Station = Field(description="m from the front end")
    roll: plausible(Number, "angle") | None = Field(
        None, description="rad, ISO: positive left side up"
    )
    roll_deg: plausible(Number, "angle_deg") | None = Field(
        None, description="degrees, the same angle"
    )

    @model_validator(mode="after")
    def _one_angle(self) -> InclinometerSpec:
        if (self.roll is None) == (self.roll_deg is None):
            raise ValueError("give the angle once: roll (rad) or roll_deg (degrees)")
        return self

    @property
    def radians(self) -> float:
        return float(self.roll) if self.roll is not None else math.radians(self.roll_deg)


class TorsionTest(_FieldTest):
    test: Literal["torsion"]
    track: plausible(Number, "track") = Field(gt=0, description="m, lateral spacing of the wheels")
    shim_at: Literal["front", "rear"] | None = None
    shim_side: Literal["left", "right"] | None = None
    shim_height: plausible(Number, "height") = Field(gt=0, description="m")
    load_cell_change: Annotated[plausible(Number, "force"), AfterValidator(_a_rise)] = Field(
        description="N, rise under the shimmed wheel"
    )
    inclinometers: list[InclinometerSpec] = Field(default_factory=list, max_length=MAX_ITEMS)

    @model_validator(mode="after")
    def _shim_place_with_inclinometers(self) -> TorsionTest:
        """Where the shim is sets only which way the chassis rolls along it: the
        inclinometers need it, the whole-span GJ does not."""
        for key in ("shim_at", "shim_side"):
            given = getattr(self, key) is not None
            if self.inclinometers and not given:
                raise ValueError(
                    f"{key}: needed with inclinometers (the shim's place sets "
                    f"which way the chassis rolls between the supports)"
                )
            if given and not self.inclinometers:
                raise ValueError(
                    f"{key}: has no effect without inclinometers (the "
                    f"whole-span GJ = T L / θ takes the load-cell change, the "
                    f"track and the shim height only)"
                )
        return self


_TESTS: dict[str, type[BendingTest | TorsionTest]] = {
    "bending": BendingTest,
    "torsion": TorsionTest,
}


def read_field_test(path: str | Path) -> BendingTest | TorsionTest:
    """Read and validate a field-test file (its ``test`` key picks the schema); errors are
    :class:`SpecError` naming the file and the key path."""
    data = read_yaml(path)
    if not isinstance(data, dict):
        raise SpecError(f"{path}: expected a mapping of keys at the top level")
    kind = data.get("test")
    if not isinstance(kind, str) or kind not in _TESTS:
        raise SpecError(
            f"{path}: test: "
            + ("required key is missing" if kind is None else f"unknown test {kind!r}")
            + " (expected bending or torsion)"
        )
    return validate(_TESTS[kind], data, path)
