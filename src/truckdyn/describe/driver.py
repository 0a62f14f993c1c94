"""Driver specs (the ``driver:`` key of a manoeuvre file): steering, pedals, gear and clutch.

Time tables are ``[[t, value], ...]`` with t in s from the start of the run, linear between
rows (the gear stepwise), the end rows' values held outside. World frame ISO 8855: a positive
steering-wheel angle turns left; paths are (x, y) in m, y to the left.

* ``steering``: ``table`` (``angle_deg``: steering-wheel angle in degrees over time) or
  ``path_follower`` (closed loop on a ``path``, see :mod:`truckdyn.driver.kernel`).
* ``steering_cutoff_hz``: the first-order low-pass on the steering-wheel angle.
* ``pedals``: ``tables`` (throttle and brake 0..1 over time) or ``speed_controller`` (PI on
  the forward speed, a target-speed table in m/s).
* ``gear``: ``auto`` (the drive-line chooses; the driver writes -1) or a table of gears
  (0 = neutral, 1 = first …). ``clutch``: 0..1 over time, 1 = engaged.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import AfterValidator, BeforeValidator, Field, model_validator

from truckdyn.constants import G
from truckdyn.describe.plausible import plausible, table_in
from truckdyn.describe.road import NonNegative, Number, Positive, Table, step_table
from truckdyn.describe.tree import Spec, kinds

Direction = Literal["left", "right"]
Alignment = Literal["centre_lines", "right_edges", "left_edges"]


def _times(rows: list[list[float]], values: str | None = None) -> list[list[float]]:
    """``rows`` of a driver's time table, a ValueError if a time (or a value, as ``values``)
    is implausible."""
    table_in(rows, "time", values)
    return rows


def _fractions(rows: list[list[float]]) -> list[list[float]]:
    _times(rows)
    for i, (_, v) in enumerate(rows):
        if not 0.0 <= v <= 1.0:
            raise ValueError(f"values must be within 0..1; row {i} has {v:g}")
    return rows


def _gears(rows: list[list[float]]) -> list[list[float]]:
    _times(rows)
    for i, (_, v) in enumerate(rows):
        if v < 0 or v != int(v):
            raise ValueError(f"gears are whole numbers from 0 (neutral); row {i} has {v:g}")
    return rows


def _speeds(rows: list[list[float]]) -> list[list[float]]:
    for i, (_, v) in enumerate(rows):
        if v < 0:
            raise ValueError(f"speeds must not be negative; row {i} has {v:g}")
    return _times(rows, "speed")


def _gear(value: object) -> object:
    if value == "auto":
        return value
    if isinstance(value, str):
        raise ValueError("expected auto or a table [[t, gear], ...]")
    return _gears(step_table(value))


FractionTable = Annotated[Table, AfterValidator(_fractions)]
Gear = Annotated[Literal["auto"] | list[list[float]], BeforeValidator(_gear)]
"""``auto`` or [[t, gear], ...]: the gear of the last row at or before t."""
SpeedTable = Annotated[Table, AfterValidator(_speeds)]
AngleTable = Annotated[Table, AfterValidator(lambda rows: _times(rows, "steering_wheel_deg"))]
Distance = plausible(Number, "road_length")
Gain = plausible(Positive, "controller_gain")


# ----------------------------------------------------------------------------- paths


class Polyline(Spec):
    """A path through ``points`` [[x, y], ...] (m), straight between them."""

    kind: Literal["polyline"]
    points: Annotated[
        list[Annotated[list[Distance], Field(min_length=2, max_length=2)]], Field(min_length=2)
    ]

    @model_validator(mode="after")
    def _distinct(self) -> Polyline:
        for i in range(1, len(self.points)):
            if self.points[i] == self.points[i - 1]:
                raise ValueError(f"points: point {i} repeats point {i - 1}")
        return self


class _LaneChange(Spec):
    x_start: Distance = Field(50.0, description="m, where the entry lane begins")
    direction: Direction = "left"
    vehicle_width: plausible(Positive, "width") = Field(2.55, description="m, b in the lanes")


class ISO3888_1(_LaneChange):  # noqa: N801
    """ISO 3888-1 double lane change: lanes A 15 m (1.1 b + 0.25 wide), gap 30 m, B 25 m
    (1.2 b + 0.25) offset by ``offset`` towards ``direction``, gap 25 m, C 15 m (1.3 b + 0.25).
    ``offset_between``: what the offset is measured between (public implementations differ),
    the lanes' centre lines or their right (left) edges, for a lane change to the left.
    ``exit_aligned_on``: how C lines up with A (assumed right edges; not checked against the
    standard's text)."""

    kind: Literal["iso3888_1"]
    offset: plausible(Positive, "length") = Field(3.5, description="m")
    offset_between: Alignment
    exit_aligned_on: Alignment = "right_edges"


class ISO3888_2(_LaneChange):  # noqa: N801
    """ISO 3888-2 obstacle avoidance: A 12 m (1.1 b + 0.25 wide), gap 13.5 m, B 11 m (b + 1
    wide, its right edge 1 m left of A's left edge), gap 12.5 m, C 12 m (``exit_width``)
    lined up with A on ``exit_aligned_on`` (assumed right edges; not checked against the
    standard's text). Sides for a lane change to the left."""

    kind: Literal["iso3888_2"]
    exit_width: plausible(Positive, "width") = Field(3.0, description="m")
    exit_aligned_on: Alignment = "right_edges"


class SAEJ2179(Spec):
    """SAE J2179 single lane change: the lateral acceleration of a point moving at ``speed``
    is one period of a sine (``frequency``, ``amplitude``), giving a lateral offset of
    amplitude / (2π frequency²) over speed / frequency metres from ``x_start``."""

    kind: Literal["sae_j2179"]
    x_start: Distance = Field(50.0, description="m")
    speed: plausible(Positive, "speed") = Field(88.0 / 3.6, description="m/s")
    frequency: plausible(Positive, "path_frequency") = Field(0.4, description="Hz")
    amplitude: plausible(Positive, "acceleration") = Field(0.15 * G, description="m/s²")
    direction: Direction = "left"


class Circle(Spec):
    """A straight ``entry_length`` along x from the origin, then ``laps`` turns of a circle of
    ``radius`` (m) towards ``direction``."""

    kind: Literal["circle"]
    radius: plausible(Positive, "turn_radius")
    direction: Direction = "left"
    entry_length: plausible(NonNegative, "road_length") = 30.0
    laps: Annotated[Positive, Field(le=100)] = 3.0


class PBSTurn90(Spec):
    """PBS low-speed 90° turn: a straight ``entry_length``, a 90° arc on which the outer wheel
    of the steer axle runs at ``outer_wheel_radius``, a straight ``exit_length`` (m). The path
    is the steer-axle centre's in kinematic steady turning, so it needs the wheelbase and the
    steer axle's track (given to ``build_driver``). Defaults: 12.5 m (PBS), 60 ft and 105 ft
    straights (US studies)."""

    kind: Literal["pbs_turn_90"]
    outer_wheel_radius: plausible(Positive, "road_length") = 12.5
    entry_length: plausible(Positive, "road_length") = 18.288
    exit_length: plausible(Positive, "road_length") = 32.004
    direction: Direction = "left"


PATHS, Path = kinds(Polyline, ISO3888_1, ISO3888_2, SAEJ2179, Circle, PBSTurn90)


# -------------------------------------------------------------------------- steering


class SteeringTable(Spec):
    """Open loop: steering-wheel angle [deg] over time [s]."""

    kind: Literal["table"]
    angle_deg: AngleTable


class PathFollower(Spec):
    """Closed loop on ``path`` (shifted ``lateral_offset`` m to its left), looking ahead
    max(``preview_min``, ``preview_time`` × speed) along it; ``gain`` 1 is the geometric law."""

    kind: Literal["path_follower"]
    path: Path
    lateral_offset: plausible(Number, "position") = 0.0
    preview_time: plausible(Positive, "time_constant") = Field(1.0, description="s")
    preview_min: plausible(Positive, "length") = Field(5.0, description="m")
    gain: Gain = 1.0


STEERING, Steering = kinds(SteeringTable, PathFollower)


# ---------------------------------------------------------------------------- pedals


class PedalTables(Spec):
    """Open loop: throttle and brake pedal (0..1) over time."""

    kind: Literal["tables"]
    throttle: FractionTable = Field(default_factory=lambda: [[0.0, 0.0]])
    brake: FractionTable = Field(default_factory=lambda: [[0.0, 0.0]])


class SpeedController(Spec):
    """PI on the forward speed: u = kp e + ki ∫e dt with e = target − speed [m/s], kp the
    top gear's (in a lower gear kp · i_top / i: the same tractive force per m/s of error);
    throttle = u, brake = −brake_gain · u (each clipped to 0..1); the integral is held while
    the pedal it drives is saturated in the direction of e (anti-windup). ``brake_gain`` < 1
    because a truck's brakes are many times stronger than its engine's drive force."""

    kind: Literal["speed_controller"]
    speed: SpeedTable = Field(description="[[t s, target m/s], ...]")
    kp: Gain = Field(1.0, description="1/(m/s)")
    ki: plausible(NonNegative, "controller_gain") = Field(0.2, description="1/m")
    brake_gain: Gain = 0.1


PEDALS, Pedals = kinds(PedalTables, SpeedController)


class Driver(Spec):
    """The driver of a manoeuvre (see the module docstring)."""

    steering: Steering = SteeringTable(kind="table", angle_deg=[[0.0, 0.0]])
    steering_cutoff_hz: plausible(Positive, "rate_hz") = 20.0
    pedals: Pedals = PedalTables(kind="tables")
    gear: Gear = "auto"
    clutch: FractionTable = Field(default_factory=lambda: [[0.0, 1.0]])
