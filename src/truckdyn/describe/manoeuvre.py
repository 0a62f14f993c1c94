"""Manoeuvre files (``schema_version: 1``): what a run does to a vehicle — duration, initial
speed, the road and the driver, optional stop conditions and rates.

SI units (speeds in m/s: a comment may give km/h); angles in degrees only under keys ending
``_deg``. The vehicle starts with its reference point (the tractor's front-axle centre) at the
world origin, heading +x, at ``initial_speed``. ``road`` and ``driver`` (or any mapping inside
them) may be ``include: FILE`` (relative to the file that says it, carrying its own
``schema_version: 1``) plus keys that override the included ones. Every error names the file
the key was written in and its key path.
"""

from __future__ import annotations

from collections.abc import Mapping
from importlib import resources
from pathlib import Path
from typing import Annotated, Any

import numpy as np
from pydantic import Field, PrivateAttr, model_validator

from truckdyn.describe.driver import Driver
from truckdyn.describe.files import SchemaVersion, SpecError
from truckdyn.describe.plausible import MAX_SAMPLES, allowed, plausible
from truckdyn.describe.road import NonNegative, Number, Positive, Road
from truckdyn.describe.tree import Spec, validate_tree

DEFAULT_OUTPUT_HZ = 250.0  # Hz: one sample per default step (4 ms)


class Stop(Spec):
    """End the run early, once ``min_time`` [s] has passed, when the forward speed falls below
    ``speed_below`` or rises above ``speed_above`` [m/s], or the reference point passes
    ``x_above`` [m]."""

    min_time: NonNegative = 0.0
    speed_below: Positive | None = None
    speed_above: Positive | None = None
    x_above: Number | None = None

    @model_validator(mode="after")
    def _some_condition(self) -> Stop:
        if self.speed_below is None and self.speed_above is None and self.x_above is None:
            raise ValueError("give at least one of speed_below, speed_above, x_above")
        return self


class Manoeuvre(Spec):
    """A manoeuvre file (see the module docstring)."""

    schema_version: SchemaVersion
    name: Annotated[str, Field(min_length=1)]
    description: str = ""
    duration: plausible(Positive, "duration") = Field(description="s")
    initial_speed: plausible(NonNegative, "speed") = Field(description="m/s")
    road: Road = Road()
    driver: Driver = Driver()
    stop: Stop | None = None
    output_rate_hz: plausible(Positive, "rate_hz") | None = None  # Hz; the step divides it
    controller_rate_hz: plausible(Positive, "rate_hz") | None = None
    _source: Path | None = PrivateAttr(None)

    @property
    def source(self) -> str:
        """The file this manoeuvre was loaded from (for messages)."""
        return str(self._source) if self._source is not None else "(manoeuvre)"

    @model_validator(mode="after")
    def _samples_fit(self) -> Manoeuvre:
        samples = self.duration * (self.output_rate_hz or DEFAULT_OUTPUT_HZ)
        if samples > MAX_SAMPLES and not allowed("samples"):
            raise ValueError(
                f"duration × output_rate_hz is {samples:.3g} samples, above the {MAX_SAMPLES:g} "
                "a run may record (docs/file-formats.md, Plausibility): shorten the run or "
                "lower output_rate_hz"
            )
        return self


def load_manoeuvre(name_or_path: str | Path, edits: Mapping[str, Any] | None = None) -> Manoeuvre:
    """Read and validate a manoeuvre file (a path, or a shipped manoeuvre's name) with its
    includes; ``edits`` ``{key path: value}`` replace values before validation
    (:mod:`truckdyn.describe.keypaths`). A :class:`SpecError` names the file and key of every
    problem."""
    path = find_manoeuvre(name_or_path)
    man = validate_tree(Manoeuvre, path, edits)
    man._source = path
    return man


def stop_limits(stop: Stop | None) -> np.ndarray:
    """The array ``truckdyn.driver.stop_reached`` reads: [min_time, speed_below, speed_above,
    x_above], unset conditions as ∓inf (never reached)."""
    if stop is None:
        return np.array([np.inf, -np.inf, np.inf, np.inf])
    return np.array(
        [
            stop.min_time,
            -np.inf if stop.speed_below is None else stop.speed_below,
            np.inf if stop.speed_above is None else stop.speed_above,
            np.inf if stop.x_above is None else stop.x_above,
        ]
    )


def manoeuvres_dir() -> Path:
    """The folder of the manoeuvre files shipped with truckdyn."""
    return Path(str(resources.files("truckdyn") / "data" / "manoeuvres"))


def shipped_manoeuvres() -> list[str]:
    """Names of the shipped manoeuvres."""
    return sorted(p.stem for p in manoeuvres_dir().glob("*.yaml"))


def shipped_manoeuvre(name: str) -> Path:
    """Path of a shipped manoeuvre file (``data/manoeuvres/NAME.yaml``); the error lists the
    names."""
    path = manoeuvres_dir() / f"{name}.yaml"
    if not path.is_file():
        raise SpecError(
            f"unknown manoeuvre {name!r}; shipped manoeuvres are: {', '.join(shipped_manoeuvres())}"
        )
    return path


def find_manoeuvre(name_or_path: str | Path) -> Path:
    """A manoeuvre file given as a path, else as a shipped manoeuvre's name."""
    path = Path(name_or_path)
    return (
        path
        if path.suffix in (".yaml", ".yml") or path.is_file()
        else shipped_manoeuvre(str(name_or_path))
    )
