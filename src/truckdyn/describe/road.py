"""Road specs: a straight road along world x with per-track height profiles, grade, crossfall
and friction (the ``road:`` key of a manoeuvre file, or a road file of its own).

World frame ISO 8855 (x forward along the road, y left, z up). Two tracks run at
y = +track_y (left) and y = -track_y (right). Every quantity is SI; grade and crossfall are
fractions (0.10 is a 10 % grade), not percent.

* ``grade`` = dz/dx: positive means the road rises in +x (uphill when driving forward).
* ``crossfall`` = dz/dy: positive means the left side is higher (the vehicle on it rolls
  right side down, positive ISO roll).
* ``profiles``: heights added to the tracks, each ``table``, ``trapezium`` or ``iso8608``,
  under ``side`` left, right or both.
* ``friction``: the friction scale under each track, a number or a table [[x, mu], ...]
  over x (linear between rows; a repeated x makes a step). It multiplies the tyre model's
  friction (1.0 = the surface the tyre file describes).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

from pydantic import AfterValidator, BeforeValidator, Field, model_validator

from truckdyn.describe.files import SchemaVersion, finite_number, pairs_table
from truckdyn.describe.plausible import MAX_ROAD_POINTS, allowed, plausible, table_in
from truckdyn.describe.tree import Spec, kinds, validate_tree

Number = float  # strict: an int is taken, a bool or a string is not
Positive = Annotated[Number, Field(gt=0)]
NonNegative = Annotated[Number, Field(ge=0)]
Side = Literal["left", "right", "both"]


#: Gd(n0) of the ISO 8608 road classes [m³] at n0 = 0.1 cycles/m: the geometric mean of each
#: class's band (A: 16e-6 … H: 262144e-6, a factor of 4 from one class to the next).
ISO8608_CLASSES = {c: 16e-6 * 4.0**i for i, c in enumerate("ABCDEFGH")}


def _ordered(rows: list[list[float]], strict: bool) -> list[list[float]]:
    for i in range(1, len(rows)):
        a, b = rows[i - 1][0], rows[i][0]
        if b < a or (strict and b == a):
            rule = "increase strictly" if strict else "not decrease"
            raise ValueError(
                f"the first column must {rule}; row {i} ({b:g}) follows row {i - 1} ({a:g})"
            )
    return rows


def _table(value: object) -> list[list[float]]:
    return pairs_table(value, "a table [[x, value], ...] of finite numbers")


Table = Annotated[
    list[list[float]],
    BeforeValidator(_table),
    AfterValidator(lambda rows: _ordered(rows, strict=True)),
]
"""[[a, b], ...]: one or more rows of two finite numbers, the first column strictly
increasing; linear between rows, the end rows' values held outside."""


def step_table(value: object) -> list[list[float]]:
    """``value`` as a table like :data:`Table` in which a repeated first-column value is
    allowed (a step there); a ValueError if it is not one."""
    return _ordered(_table(value), strict=False)


def _number_or_step_table(value: object) -> list[list[float]]:
    v = finite_number(value)
    return [[0.0, v]] if v is not None else step_table(value)


def _positive_values(rows: list[list[float]]) -> list[list[float]]:
    for i, (_, mu) in enumerate(rows):
        if mu <= 0:
            raise ValueError(f"friction must be positive; row {i} has {mu:g}")
    table_in(rows, "road_length", "friction")
    return rows


MuTrack = Annotated[
    list[list[float]], BeforeValidator(_number_or_step_table), AfterValidator(_positive_values)
]


class TableProfile(Spec):
    """Heights ``points: [[x, z], ...]`` (m, m) along the road, linear between points, the end
    heights held beyond the ends."""

    kind: Literal["table"]
    side: Side
    points: Annotated[
        Table, AfterValidator(lambda rows: table_in(rows, "road_length", "profile_height") or rows)
    ]

    def heights(self) -> list[list[float]]:
        """The profile as a height table [[x, z], ...]."""
        return self.points


class Trapezium(Spec):
    """A trapezium bump (``height`` > 0) or dip (< 0): from ``x_start`` it rises over
    ``ramp_up`` to ``height``, stays over ``plateau``, returns to zero over ``ramp_down``
    (all m)."""

    kind: Literal["trapezium"]
    side: Side
    x_start: plausible(Number, "road_length")
    ramp_up: plausible(Positive, "road_length")
    plateau: plausible(NonNegative, "road_length")
    ramp_down: plausible(Positive, "road_length")
    height: plausible(Number, "profile_height")

    def heights(self) -> list[list[float]]:
        """The bump as a height table [[x, z], ...]."""
        x1 = self.x_start + self.ramp_up
        x2 = x1 + self.plateau
        x3 = x2 + self.ramp_down
        rows = [[self.x_start, 0.0], [x1, self.height], [x2, self.height], [x3, 0.0]]
        return [r for i, r in enumerate(rows) if i == 0 or r[0] > rows[i - 1][0]]


class ISO8608Profile(Spec):
    """A random profile with the ISO 8608 displacement PSD Gd(n) = Gd(n0) (n / n0)^-w,
    n0 = 0.1 cycles/m, over ``band`` [n_min, n_max] (cycles/m), sampled every ``spacing`` m
    from ``x_start`` over ``length`` m. Give ``road_class`` (A–H) or ``gd_n0`` (m³). The same
    ``seed`` gives the same road; ``tracks``: the left and right profiles are drawn
    independently or are identical."""

    kind: Literal["iso8608"]
    side: Side = "both"
    road_class: Literal[tuple(ISO8608_CLASSES)] | None = None
    gd_n0: Positive | None = Field(None, description="m³")
    waviness: Positive = 2.0
    band: Annotated[list[Positive], Field(min_length=2, max_length=2)] = Field(
        default_factory=lambda: [0.011, 2.83], description="cycles/m"
    )
    spacing: plausible(Positive, "road_spacing") = 0.05
    x_start: plausible(Number, "road_length") = 0.0
    length: plausible(Positive, "road_length")
    seed: Annotated[int, Field(ge=0)]
    tracks: Literal["independent", "identical"] = "independent"

    @model_validator(mode="after")
    def _consistent(self) -> ISO8608Profile:
        if (self.road_class is None) == (self.gd_n0 is None):
            raise ValueError("give exactly one of road_class (A to H) or gd_n0 (m³)")
        n_min, n_max = self.band
        if n_min >= n_max:
            raise ValueError(f"band: n_min {n_min:g} must be below n_max {n_max:g} cycles/m")
        if n_max > 0.5 / self.spacing:
            raise ValueError(
                f"spacing {self.spacing:g} m cannot carry n_max {n_max:g} "
                f"cycles/m (at most 1 / (2 n_max) = {0.5 / n_max:g} m)"
            )
        if self.length / self.spacing > MAX_ROAD_POINTS and not allowed("road_points"):
            raise ValueError(
                f"length / spacing is {self.length / self.spacing:.3g} points, above "
                f"the {MAX_ROAD_POINTS:g} a road may have (docs/file-formats.md, "
                "Plausibility)"
            )
        if self.length * n_min < 1.0:
            raise ValueError(
                f"length {self.length:g} m is shorter than the longest wave "
                f"1 / n_min = {1 / n_min:g} m"
            )
        return self

    @property
    def psd_n0(self) -> float:
        """Gd(n0) [m³]."""
        return self.gd_n0 if self.gd_n0 is not None else ISO8608_CLASSES[self.road_class]


PROFILES, Profile = kinds(TableProfile, Trapezium, ISO8608Profile)


class Friction(Spec):
    """Friction scale per track: a number or a table [[x, mu], ...] each."""

    left: MuTrack
    right: MuTrack


def _friction(value: object) -> object:
    if finite_number(value) is not None:
        return {"left": value, "right": value}
    return value


class Road(Spec):
    """A straight road along world x (see the module docstring for signs and units)."""

    name: str = ""
    description: str = ""
    track_y: plausible(Positive, "half_width") = Field(
        1.0, description="m, lateral position of each track's centre"
    )
    grade: Annotated[Number, Field(ge=-1, le=1)] = Field(0.0, description="dz/dx, fraction")
    crossfall: Annotated[Number, Field(ge=-1, le=1)] = Field(0.0, description="dz/dy, fraction")
    profiles: list[Profile] = Field(default_factory=list)
    friction: Annotated[Friction, BeforeValidator(_friction)] = Friction(left=1.0, right=1.0)

    @model_validator(mode="after")
    def _one_random_profile(self) -> Road:
        random = [i for i, p in enumerate(self.profiles) if p.kind == "iso8608"]
        if len(random) > 1:
            raise ValueError(f"at most one iso8608 profile per road; profiles {random} are")
        return self


class RoadFile(Road):
    """A road in a file of its own."""

    schema_version: SchemaVersion


def load_road(path: str | Path) -> RoadFile:
    """Read and validate a road file (``schema_version: 1`` and the keys of :class:`Road`)."""
    return validate_tree(RoadFile, Path(path))
