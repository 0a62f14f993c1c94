"""Plausibility bounds of spec values: generous enough for any real heavy vehicle, tight
enough that nothing absurd reaches the solvers (a 1e30 kg mass, a 1e9 m road, a run of 1e9
samples). Each bound is documented in docs/file-formats.md (Plausibility) with why it is
generous; a value outside is a validation error naming the file, the key and the bound.

A user who really needs an odd value turns a named check off (:func:`allowing`, the command
line's ``--allow NAME``): the names are the keys of :data:`BOUNDS` and of :data:`CHECKS`."""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from typing import Annotated, NamedTuple

from pydantic import AfterValidator


class Bound(NamedTuple):
    """The plausible range [low, high] of a kind of value, its unit and what it is."""

    low: float
    high: float
    unit: str
    what: str


BOUNDS: dict[str, Bound] = {
    "mass": Bound(0.0, 1.0e6, "kg", "a mass (a unit, an item, a payload)"),
    "length": Bound(0.0, 100.0, "m", "a length or a station along a unit"),
    "position": Bound(-100.0, 100.0, "m", "a coordinate in a unit frame"),
    "height": Bound(0.0, 10.0, "m", "a height above the ground"),
    "half_width": Bound(0.0, 3.0, "m", "a lateral offset from a unit's centre line"),
    "track": Bound(0.5, 3.5, "m", "a track or a lateral spacing across an axle"),
    "twin_spacing": Bound(0.0, 1.0, "m", "the spacing of twin tyres"),
    "inertia": Bound(0.0, 1.0e8, "kg m²", "a moment of inertia"),
    "stiffness": Bound(1.0e3, 1.0e13, "N/m", "a translational stiffness"),
    "rotational_stiffness": Bound(0.0, 1.0e15, "N m/rad", "a rotational stiffness"),
    "damping": Bound(0.0, 1.0e8, "N s/m", "a damping rate"),
    "force": Bound(-1.0e8, 1.0e8, "N", "a force (a table's force column, a load)"),
    "moment": Bound(-1.0e8, 1.0e8, "N m", "a moment or a torque"),
    "flexural_rigidity": Bound(0.0, 1.0e17, "N m²", "a bending or torsional rigidity"),
    "mass_per_length": Bound(0.0, 1.0e4, "kg/m", "a frame's mass per length"),
    "time_constant": Bound(0.0, 10.0, "s", "a dead time, a build-up or a shift time"),
    "levelling_time": Bound(0.0, 1.0e3, "s", "a levelling valve's time constant"),
    "lash_deg": Bound(0.0, 10.0, "deg", "a coupling's roll lash"),
    "duration": Bound(0.0, 3600.0, "s", "a manoeuvre's duration"),
    "rate_hz": Bound(0.0, 1.0e7, "Hz", "an output, controller or filter rate"),
    "speed": Bound(0.0, 100.0, "m/s", "a speed"),
    "road_length": Bound(-1.0e5, 1.0e5, "m", "a road's length or a station along it"),
    "road_spacing": Bound(1.0e-3, 10.0, "m", "a road profile's sampling interval"),
    "profile_height": Bound(-5.0, 5.0, "m", "a road profile's height"),
    "friction": Bound(0.0, 5.0, "-", "a friction scale"),
    "gear_ratio": Bound(0.0, 100.0, "-", "a gear, drive or steering ratio"),
    "acceleration": Bound(-30.0, 30.0, "m/s²", "an acceleration (about 3 g)"),
    "gravity": Bound(0.0, 30.0, "m/s²", "the gravity of a chassis case"),
    "angle": Bound(-3.15, 3.15, "rad", "an angle (within ±π)"),
    "count": Bound(1, 1000, "", "a count of segments or bodies"),
}

#: the most samples a run may record (duration × output rate): at about 10 kB a sample for
#: a three-unit combination, 1e6 samples hold some 10 GB at most
MAX_SAMPLES = 1.0e6
#: the most points a random road may have (length / spacing), 8 MB a track
MAX_ROAD_POINTS = 1.0e6
#: how far a mass item's box may reach beyond either end of its unit's chassis (a long load's
#: overhang: the legal rear overhang of a load is 1 to 3 m in Europe and North America)
OVERHANG = 5.0
#: the slack allowed on the triangle inequality of principal moments of inertia (a flat
#: plate meets it with equality; rounding in the file must not fail it)
TRIANGLE_SLACK = 1e-6
#: the most a suspension spring may sag from its free length under its static load (load
#: over rate at the design position): the sprung mass then bounces at √(g / sag) / 2π =
#: 0.5 Hz; truck suspensions are 1–3 Hz (air springs 1–1.5 Hz, 0.1–0.25 m of sag)
MAX_STATIC_SAG = 1.0

CHECKS: dict[str, str] = {
    "samples": "a run records at most MAX_SAMPLES samples (duration × output rate)",
    "road_points": "a random road has at most MAX_ROAD_POINTS points (length / spacing)",
    "triangle": "principal moments of inertia satisfy the triangle inequality",
    "suspension_load": "a suspension spring carries its static load with at most "
    "MAX_STATIC_SAG of sag",
    "dead_time": "a brake's dead time is shorter than the run",
}
"""The named checks that are not a single range of :data:`BOUNDS` and can be turned off."""

_allowed: set[str] = set()


def check_names() -> list[str]:
    """Every check that :func:`allowing` can turn off: the bounds and :data:`CHECKS`."""
    return [*BOUNDS, *CHECKS]


def allowed(name: str) -> bool:
    """Whether the named check is turned off (:func:`allowing`)."""
    return name in _allowed


@contextmanager
def allowing(names: Iterable[str]) -> Iterator[None]:
    """Within the block the named checks are off (values they would refuse are accepted);
    a ValueError for a name that is not a check."""
    names = set(names)
    unknown = sorted(names - set(check_names()))
    if unknown:
        raise ValueError(
            f"--allow: no plausibility check {', '.join(map(repr, unknown))}; the checks are "
            f"{', '.join(check_names())} (docs/file-formats.md, Plausibility)"
        )
    before = set(_allowed)
    _allowed.update(names)
    try:
        yield
    finally:
        _allowed.clear()
        _allowed.update(before)


def out_of_bounds(value: float, name: str) -> str | None:
    """Why ``value`` is implausible as a ``name`` (a key of :data:`BOUNDS`), else None (also
    when the check is turned off)."""
    b = BOUNDS[name]
    if b.low <= value <= b.high or name in _allowed:
        return None
    unit = f" {b.unit}" if b.unit and b.unit != "-" else ""
    return (
        f"{value:g}{unit} is outside the plausible range [{b.low:g}, {b.high:g}]{unit} "
        f"of {b.what} (docs/file-formats.md, Plausibility)"
    )


def check(value: float, name: str) -> None:
    """A ValueError if ``value`` is implausible as a ``name``."""
    reason = out_of_bounds(value, name)
    if reason is not None:
        raise ValueError(reason)


def _validator(name: str):
    def validate(value):
        for v in value if isinstance(value, list) else [value]:
            if v is not None:
                check(v, name)
        return value

    return AfterValidator(validate)


def plausible(t, name: str):
    """``t`` whose value (each value, for a list) must lie in ``BOUNDS[name]``."""
    return Annotated[t, _validator(name)]


def table_in(rows: list[list[float]], x: str | None, y: str | None) -> None:
    """A ValueError if a column of ``rows`` ([[x, y], ...]) is implausible."""
    for i, row in enumerate(rows):
        for col, name in ((0, x), (1, y)):
            reason = None if name is None else out_of_bounds(row[col], name)
            if reason is not None:
                raise ValueError(f"row {i}: {reason}")


def triangle(inertia: list[float]) -> list[float]:
    """``inertia``; a ValueError unless the principal moments [ixx, iyy, izz] satisfy the triangle
    inequality (each at most the sum of the other two), as every rigid body's do."""
    for k in range(3 if "triangle" not in _allowed else 0):
        others = sum(inertia) - inertia[k]
        if inertia[k] > others * (1 + TRIANGLE_SLACK):
            axis = "xyz"[k]
            raise ValueError(
                f"i{axis}{axis} {inertia[k]:g} kg m² exceeds the sum of the other two "
                f"({others:g}): no rigid body has these principal moments (triangle "
                "inequality)"
            )
    return inertia
