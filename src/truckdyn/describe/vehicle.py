"""Vehicle files (``schema_version: 1``): a combination of units, their modules and couplings.

A combination is an ordered list of units (the towing unit first) and the couplings between
them. Every quantity is SI; an angle is in degrees only under a key ending ``_deg``.

Positions in a unit are in the *unit frame*: ``x`` is the station in m rearward from the
front end of the unit's chassis (as in chassis case files and the beam solver), ``y`` is to
the left, ``z`` is the height above flat ground in the static laden state. A module placed
by a ``mount: [x, y, z]`` (cabin, drive-line) gives its own positions relative to that point,
in the same axes, so it can be moved or swapped without touching its contents.

Any mapping may be ``include: PATH`` (relative to the file that says it) plus keys that
override the included file's top-level keys: ``{name: steer, x: 1.44, include:
modules/steer_axle.yaml}``. An included file carries its own ``schema_version: 1``. A tyre
is referred to by ``tyre: {file: NAME.tir}``: found next to the file that names it, else
among the tyres shipped in ``truckdyn/data/tyres``. Every error names the file the key was
written in and its key path.
"""

from __future__ import annotations

from collections.abc import Mapping
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import (
    AfterValidator,
    Field,
    PrivateAttr,
    model_validator,
)

from truckdyn.describe.files import Property, SchemaVersion, SpecError, StrictModel, key_path
from truckdyn.describe.plausible import (
    BOUNDS,
    MAX_AXLES,
    MAX_UNITS,
    OVERHANG,
    out_of_bounds,
    plausible,
    table_in,
    triangle,
)
from truckdyn.describe.tree import Sources, Spec, kinds, read_tree

Number = float  # strict: an int is taken, a bool or a string is not
Positive = Annotated[Number, Field(gt=0)]
NonNegative = Annotated[Number, Field(ge=0)]
Fraction = Annotated[Number, Field(ge=0, le=1)]
AngleDeg = Annotated[Number, Field(ge=1, le=90)]
Vec3 = plausible(Annotated[list[Number], Field(min_length=3, max_length=3)], "position")
PositiveVec3 = Annotated[list[Positive], Field(min_length=3, max_length=3)]
Mass = plausible(Positive, "mass")
Length = plausible(Positive, "length")
Station = plausible(Number, "position")
Height = plausible(Positive, "height")
Track = plausible(Positive, "track")
Stiffness = plausible(Positive, "stiffness")
RotationalStiffness = plausible(NonNegative, "rotational_stiffness")
Damping = plausible(NonNegative, "damping")
Time = plausible(NonNegative, "time_constant")
Ratio = plausible(Positive, "gear_ratio")
Inertia = plausible(Positive, "inertia")
Inertias = Annotated[plausible(PositiveVec3, "inertia"), AfterValidator(triangle)]
Name = Annotated[str, Field(pattern=r"^[A-Za-z][A-Za-z0-9_]*$")]


def _strictly_increasing(values: list[float], what: str) -> None:
    for i in range(1, len(values)):
        if values[i] <= values[i - 1]:
            raise ValueError(
                f"{what} must increase strictly; entry {i} ({values[i]:g}) is not above "
                f"entry {i - 1} ({values[i - 1]:g})"
            )


def _increasing_list(values: list[float]) -> list[float]:
    _strictly_increasing(values, "the values")
    return values


def _force_table(rows: list[list[float]]) -> list[list[float]]:
    _strictly_increasing([r[0] for r in rows], "the first column")
    table_in(rows, "law_input", "force")
    forces = [r[1] for r in rows]
    for i in range(1, len(forces)):
        if forces[i] < forces[i - 1]:
            raise ValueError(f"the force column must not decrease; row {i} is below row {i - 1}")
    return rows


Increasing = Annotated[list[Number], Field(min_length=1), AfterValidator(_increasing_list)]
Row = Annotated[list[Number], Field(min_length=2, max_length=2)]
ForceTable = Annotated[list[Row], Field(min_length=2), AfterValidator(_force_table)]


# ------------------------------------------------------------------ force elements


class LinearLaw(Spec):
    """Linear spring (N/m) or damper (N s/m) about the static design position."""

    kind: Literal["linear"]
    rate: Positive


class TableLaw(Spec):
    """Spring ``[[compression m, force N], ...]`` or damper ``[[velocity m/s, force N],
    ...]`` (compression positive, from the static design position, the force added to the
    static preload); the first column increases strictly, the force never decreases."""

    kind: Literal["table"]
    table: ForceTable


FORCE_LAWS, ForceLaw = kinds(LinearLaw, TableLaw)


def _spring_and_damper(spring: LinearLaw | TableLaw, damper: LinearLaw | TableLaw) -> None:
    """A ValueError if a linear spring or damper rate is implausible (a spring too soft to
    carry any load, a rate beyond any rubber or steel part)."""
    for key, law, bound in (("spring", spring, "stiffness"), ("damper", damper, "damping")):
        if law.kind == "linear" and (reason := out_of_bounds(law.rate, bound)):
            raise ValueError(f"{key}.rate: {reason}")


class BumpStops(Spec):
    """Clearances (m) from the design position to the stops, and the stop rate (N/m)."""

    bump: Length
    rebound: Length
    rate: Stiffness


class Levelling(Spec):
    """Air-spring levelling valve: restores the design ride height with this time constant."""

    time_constant: plausible(Positive, "levelling_time") = Field(description="s")


class TyreRef(Spec):
    """A tyre property file (``.tir``): next to the file that names it, else a shipped tyre.

    ``rolling_resistance`` (optional): a rolling-resistance coefficient C_rr [-] (the EU
    label's kg/t ÷ 1000) that replaces the file's rolling-resistance moment, so that a
    free-rolling tyre carries Fx = −C_rr·Fz (:func:`truckdyn.tyres.with_rolling_resistance`).
    """

    file: str
    rolling_resistance: Annotated[Number, Field(ge=0, lt=0.1)] | None = None
    _path: Path | None = PrivateAttr(None)

    @property
    def path(self) -> Path:
        """The ``.tir`` file found when the vehicle file was loaded."""
        if self._path is None:
            raise SpecError(f"tyre {self.file!r}: not resolved (load the vehicle file)")
        return self._path


# ------------------------------------------------------------------------- modules


class Suspension(Spec):
    """One axle's suspension: per-side spring and damper, bump stops, roll properties."""

    spring: ForceLaw = Field(description="per side")
    spring_spacing: Track = Field(description="m, lateral distance between the springs")
    damper: ForceLaw = Field(description="per side")
    damper_spacing: Track = Field(description="m")
    bump_stops: BumpStops
    anti_roll_stiffness: RotationalStiffness = Field(
        0.0, description="N m/rad, auxiliary roll stiffness (bar, bushings) beyond the springs"
    )
    roll_centre_height: plausible(NonNegative, "height") = Field(description="m above ground")
    levelling: Levelling | None = None

    @model_validator(mode="after")
    def _plausible_rates(self) -> Suspension:
        _spring_and_damper(self.spring, self.damper)
        return self


class Steering(Spec):
    """Reference road-wheel angle = steering-wheel angle / ratio; each wheel's angle from it
    by ``ackermann`` 0 (parallel steer) to 1 (full Ackermann geometry on ``kingpin_track``
    and the unit's wheelbase), a linear blend between (:mod:`truckdyn.run.inputs`)."""

    ratio: Ratio
    ackermann: Fraction = 0.0
    kingpin_track: Track | None = Field(
        None, description="m, between the kingpin axes at the ground (default: the track)"
    )
    max_angle_deg: AngleDeg = Field(description="largest road-wheel angle (inner wheel)")

    @model_validator(mode="after")
    def _kingpin_track_needs_ackermann(self) -> Steering:
        if self.kingpin_track is not None and self.ackermann == 0.0:
            raise ValueError(
                "kingpin_track: has no effect with ackermann 0 (parallel steer); "
                "give ackermann > 0 or leave it out"
            )
        return self


class Brake(Spec):
    """Brake torque on the axle = gain × pedal (0..1), after a pneumatic dead time and a
    first-order build-up (zero: immediate)."""

    gain: plausible(Positive, "moment") = Field(description="N m on the whole axle at full pedal")
    dead_time: Time = Field(0.0, description="s")
    time_constant: Time = Field(0.0, description="s")


class Axle(Spec):
    """A rigid beam axle: bounce and roll on its suspension, one or two tyres per side.

    ``kind``: ``steer``, ``drive`` or ``trailer`` (neither steered nor driven: a trailer
    axle, or a tag axle on a motor unit)."""

    name: Name
    kind: Literal["steer", "drive", "trailer"]
    x: Station = Field(description="m, station of the axle centre")
    z: Height = Field(description="m, axle-centre height (static loaded radius)")
    track: Track = Field(description="m, between wheel centres (twin: pair centres)")
    tyres: Literal["single", "twin"] = "single"
    twin_spacing: plausible(Positive, "twin_spacing") | None = Field(
        None, description="m, twin tyres centre to centre"
    )
    tyre: TyreRef
    unsprung_mass: Mass = Field(description="kg, beam, hubs, brakes and wheels")
    roll_inertia: Inertia = Field(description="kg m², unsprung mass about its roll axis")
    wheel_spin_inertia: Inertia = Field(description="kg m², per tyre and rim")
    suspension: Suspension
    steering: Steering | None = None
    brake: Brake | None = None


class AxleGroup(Spec):
    """Axles that share load (a tandem or tridem): equal static loads within the group."""

    name: Name
    axles: list[Name] = Field(min_length=2)


class MassItem(Spec):
    """A rigid mass fixed to the chassis (equipment, a body, a payload block): CG in the
    unit frame; inertia about its own CG, or a uniform ``box`` [lx, ly, lz] it fills."""

    name: Name
    mass: Mass = Field(description="kg")
    cg: Vec3
    inertia: Inertias | None = Field(None, description="kg m², [ixx, iyy, izz]")
    box: plausible(PositiveVec3, "length") | None = Field(
        None, description="m, [length, width, height]"
    )

    @model_validator(mode="after")
    def _one_inertia(self) -> MassItem:
        if (self.inertia is None) == (self.box is None):
            raise ValueError("give exactly one of inertia [ixx, iyy, izz] or box [lx, ly, lz]")
        return self


class CornerPair(Spec):
    """A pair of vertical spring/damper corners at ±y (relative to the module's mount)."""

    x: Station
    y: plausible(Positive, "half_width") = Field(description="m, half the lateral spacing")
    z: Station = 0.0
    spring: ForceLaw
    damper: ForceLaw
    bump_stops: BumpStops

    @model_validator(mode="after")
    def _plausible_rates(self) -> CornerPair:
        _spring_and_damper(self.spring, self.damper)
        return self


class LateralLink(Spec):
    """Lateral spring/damper, per side."""

    rate: plausible(NonNegative, "stiffness") = Field(description="N/m")
    damping: Damping = Field(description="N s/m")


class CabPivots(Spec):
    """The cab's front pivots, one at each front corner: the bushed hinge (or the arms of
    the front anti-roll tube) that locates the cab on the frame. Stiff along x and y at the
    corner, so the cab can neither slide nor yaw on the frame; free in the cab's pitch
    about the line through them; the front corners' vertical travel is their springs'."""

    longitudinal: Stiffness = Field(description="N/m, per pivot, along x")
    lateral: Stiffness = Field(description="N/m, per pivot, along y")
    damping: Damping = Field(description="N s/m, per pivot, along x and along y")


class Cabin(Spec):
    """The cabin: a rigid body on four vertical corners (spring, damper, bump stops), held
    at the front by ``front_pivots``, at the rear laterally by ``rear_lateral`` (the lateral
    links, or a Panhard rod as its rate split between the two sides, along y at the rear
    corners) and in roll by ``roll_stiffness`` (the front anti-roll tube); positions
    relative to ``mount``, the centre of the front corner pair."""

    mount: Vec3
    mass: Mass
    cg: Vec3
    inertia: Inertias = Field(description="kg m², [ixx, iyy, izz] about the CG")
    front: CornerPair
    rear: CornerPair
    front_pivots: CabPivots
    rear_lateral: LateralLink
    roll_stiffness: RotationalStiffness = Field(0.0, description="N m/rad, anti-roll bar")
    levelling: Levelling | None = None


class BushingPair(Spec):
    """A pair of rubber bushings at ±y (relative to the module's mount)."""

    x: Station
    y: plausible(Positive, "half_width")
    z: Station = 0.0
    vertical: Stiffness = Field(description="N/m, per bushing")
    lateral: Stiffness
    longitudinal: Stiffness
    damping: Damping = Field(description="N s/m, per bushing")


class TorqueMap(Spec):
    """Engine torque (N m) over engine speed (rad/s) and throttle (0..1): one row of
    ``torque`` per throttle value, one column per speed; throttle 0 is the drag curve."""

    speed: Increasing
    throttle: Annotated[list[Fraction], Field(min_length=2), AfterValidator(_increasing_list)]
    torque: list[list[plausible(Number, "moment")]]

    @model_validator(mode="after")
    def _shape(self) -> TorqueMap:
        if len(self.torque) != len(self.throttle) or any(
            len(row) != len(self.speed) for row in self.torque
        ):
            raise ValueError(
                f"the torque table needs {len(self.throttle)} rows (one per throttle value) of "
                f"{len(self.speed)} values (one per speed)"
            )
        return self


class Gears(Spec):
    """A gearbox: ratios from first to top gear, each strictly below the one before."""

    kind: Literal["gears"]
    ratios: plausible(Annotated[list[Positive], Field(min_length=1, max_length=40)], "gear_ratio")
    shift_time: Time = Field(0.0, description="s, traction interruption per shift")

    @model_validator(mode="after")
    def _descending(self) -> Gears:
        for i in range(1, len(self.ratios)):
            if self.ratios[i] >= self.ratios[i - 1]:
                raise ValueError(
                    f"ratios: gear {i + 1} ({self.ratios[i]:g}) is not below "
                    f"gear {i} ({self.ratios[i - 1]:g}); list first gear first"
                )
        return self


class CVT(Spec):
    """A continuously variable ratio between ``ratio_min`` and ``ratio_max``."""

    kind: Literal["cvt"]
    ratio_min: Ratio
    ratio_max: Ratio

    @model_validator(mode="after")
    def _ordered(self) -> CVT:
        if self.ratio_min >= self.ratio_max:
            raise ValueError("ratio_min must be below ratio_max")
        return self


GEARBOXES, Gearbox = kinds(Gears, CVT)


class Driveline(Spec):
    """Engine and gearbox as one mass on four bushings; torque map, gearbox, final drive."""

    mount: Vec3
    mass: Mass
    cg: Vec3
    inertia: Inertias
    front_mounts: BushingPair
    rear_mounts: BushingPair
    torque: TorqueMap
    gearbox: Gearbox
    final_drive: Ratio
    driven_axles: list[Name] = Field(min_length=1)
    engine_inertia: Inertia = Field(
        3.0,
        description="kg m², crankshaft, flywheel and clutch about the crank axis "
        "(default: a 13 l diesel, guess)",
    )
    shaft_stiffness: plausible(Positive, "rotational_stiffness") = Field(
        2.0e5,
        description="N m/rad, torsional stiffness of the drive-line (shafts, "
        "couplings) as seen at the driven wheels, all of them together (default: guess)",
    )
    shaft_damping: Damping = Field(
        2.0e3, description="N m s/rad, at the driven wheels, all together (default: guess)"
    )


class Aerodynamics(Spec):
    """Aerodynamic drag ½ ρ (Cd A) v², acting at ``height``."""

    drag_area: plausible(Positive, "length") = Field(description="m², Cd × frontal area")
    height: Height = Field(description="m, centre of pressure above ground")
    air_density: Positive = Field(1.225, description="kg/m³ (ISA sea level)")


# ------------------------------------------------------------------------- chassis


class LumpedOptions(Spec):
    """Rigid masses joined by torsion joints at ``split_stations`` (or ``bodies`` equal
    spans); each joint's stiffness follows from GJ over the spans."""

    bodies: plausible(int, "count") = Field(2, ge=2)
    split_stations: Increasing | None = None

    @model_validator(mode="after")
    def _consistent(self) -> LumpedOptions:
        if self.split_stations is not None:
            if "bodies" in self.model_fields_set and self.bodies != len(self.split_stations) + 1:
                raise ValueError(
                    f"bodies is {self.bodies} but {len(self.split_stations)} split_stations "
                    f"make {len(self.split_stations) + 1}; give one of the two"
                )
        return self


class BeamOptions(Spec):
    """The quasi-static beam: segments (a count or lengths), the deformation tolerances a
    run keeps it within (its coupling's convergence, the error estimate that decides a
    re-solve) and the roll feedback's couple tolerance (docs/physics.md, error estimate)."""

    segments: (
        plausible(Annotated[int, Field(ge=1)], "count")
        | Annotated[list[plausible(Positive, "length")], Field(min_length=1, max_length=1000)]
    ) = 50
    deflection_tol: Positive = Field(1.0e-4, description="m")
    twist_tol_deg: Positive = Field(0.01, description="deg")
    moment_tol: Positive = Field(50.0, description="N m")

    @model_validator(mode="before")
    @classmethod
    def _no_segment_load(cls, data: object) -> object:
        if isinstance(data, dict) and "segment_load" in data:
            raise ValueError(
                "segment_load: a vehicle's beam carries the frame's mass at its "
                "nodes; the choice exists in chassis case files only"
            )
        return data


CHASSIS_KINDS: dict[str, tuple[str, ...]] = {
    "rigid": (),
    "lumped": ("GJ",),
    "beam": ("EI_vertical", "EI_lateral", "GJ"),
}
"""The chassis kinds and the properties each needs (the others are optional for it)."""


class Chassis(Spec):
    """The frame: one ``kind`` key switches between rigid, lumped and beam; properties are
    numbers or piecewise-constant tables ``[[x_from, value], ...]`` along the stations."""

    kind: Literal[tuple(CHASSIS_KINDS)]
    length: Length = Field(description="m")
    EI_vertical: Property | None = Field(None, description="N m²")
    EI_lateral: Property | None = Field(None, description="N m²")
    GJ: Property | None = Field(None, description="N m²/rad")
    mass_per_length: Property = Field(0.0, description="kg/m, the frame's own mass")
    neutral_axis_height: plausible(Number, "height") = Field(0.0, description="m above ground")
    lumped: LumpedOptions = LumpedOptions()
    beam: BeamOptions = BeamOptions()

    @model_validator(mode="after")
    def _properties(self) -> Chassis:
        missing = [k for k in CHASSIS_KINDS[self.kind] if getattr(self, k) is None]
        if missing:
            raise ValueError(
                f"chassis kind {self.kind} needs {', '.join(missing)} "
                f"({self.kind} uses {', '.join(CHASSIS_KINDS[self.kind])})"
            )
        for key in ("EI_vertical", "EI_lateral", "GJ", "mass_per_length"):
            value = getattr(self, key)
            if value is not None:
                _check_property(key, value, self.length)
        return self


def _check_property(key: str, value: float | list[list[float]], length: float) -> None:
    rows = value if isinstance(value, list) else [[0.0, value]]  # as read: not yet checked
    xs = [r[0] for r in rows]
    if xs[0] != 0.0:
        raise ValueError(f"{key}: the table must start at x_from = 0, not {xs[0]:g}")
    _strictly_increasing(xs, f"{key}: x_from")
    if xs[-1] >= length:
        raise ValueError(f"{key}: x_from {xs[-1]:g} m is not below the length {length:g} m")
    low = min(r[1] for r in rows)
    if low < 0 or (low == 0 and key != "mass_per_length"):
        rule = "must not be negative" if key == "mass_per_length" else "must be positive"
        raise ValueError(f"{key}: {rule}, got {low:g}")
    bound = "mass_per_length" if key == "mass_per_length" else "flexural_rigidity"
    for _, v in rows:
        if reason := out_of_bounds(v, bound):
            raise ValueError(f"{key}: {reason}")


# --------------------------------------------------------------------------- units


class UnitKind(StrictModel):
    """What a unit kind may carry and how it may be towed."""

    motor: bool
    towed_by: tuple[str, ...]


UNIT_KINDS: dict[str, UnitKind] = {
    "tractor": UnitKind(motor=True, towed_by=()),
    "rigid_truck": UnitKind(motor=True, towed_by=()),
    "semitrailer": UnitKind(motor=False, towed_by=("fifth_wheel",)),
    "dolly": UnitKind(motor=False, towed_by=("drawbar",)),
    "full_trailer": UnitKind(motor=False, towed_by=("drawbar", "turntable")),
}


class Unit(Spec):
    """One unit of the combination: chassis, fixed masses, payload, axles and modules.

    The sprung body is the frame's line mass (``chassis.mass_per_length``) with ``masses``,
    ``payload``, the cabin and the drive-line; its mass, CG and inertia are derived from
    them (``truckdyn.assemble.statics.mass_properties``), never given twice. Each module is
    fixed at its own mount point (``mount``, an axle's ``x``)."""

    name: Name
    kind: Literal[tuple(UNIT_KINDS)]
    description: str = ""
    chassis: Chassis
    masses: list[MassItem] = Field(default_factory=list, description="fixed equipment, body")
    payload: list[MassItem] = Field(default_factory=list)
    cabin: Cabin | None = None
    driveline: Driveline | None = None
    axles: list[Axle] = Field(min_length=1, max_length=MAX_AXLES, description="front to rear")
    axle_groups: list[AxleGroup] = Field(default_factory=list)
    aerodynamics: Aerodynamics | None = None


# ----------------------------------------------------------------------- couplings


class _Coupling(Spec):
    towing: Name
    towed: Name
    x_towing: Station = Field(description="m, station of the coupling on the towing unit")
    x_towed: Station = Field(description="m, station of the coupling on the towed unit")
    height: Height = Field(description="m above ground")


class FifthWheel(_Coupling):
    """Kingpin on a fifth wheel: free in pitch and yaw, roll through lash and stiffness."""

    kind: Literal["fifth_wheel"]
    roll_stiffness: plausible(Positive, "rotational_stiffness") = Field(description="N m/rad")
    lash_deg: plausible(NonNegative, "lash_deg") = 0.0
    pitch_limit_deg: AngleDeg | None = None


class Turntable(_Coupling):
    """Ring turntable: free in yaw only (a drawbar trailer's body on its front axle unit)."""

    kind: Literal["turntable"]


class Drawbar(_Coupling):
    """Drawbar eye on a pintle hitch: free in yaw and pitch at the hitch. ``hinged_at_towed``:
    the drawbar is also hinged on the towed unit (turntable trailer), so it passes no
    vertical load; otherwise it is rigid on the towed unit (converter dolly, centre-axle
    trailer). Roll is free unless ``roll_stiffness`` is given."""

    kind: Literal["drawbar"]
    hinged_at_towed: bool
    roll_stiffness: plausible(Positive, "rotational_stiffness") | None = None


COUPLINGS, Coupling = kinds(FifthWheel, Turntable, Drawbar)


class Combination(Spec):
    """A vehicle file: units in order (the towing unit first) and the couplings."""

    schema_version: SchemaVersion
    name: str = ""
    description: str = ""
    units: list[Unit] = Field(min_length=1, max_length=MAX_UNITS)
    couplings: list[Coupling] = Field(default_factory=list)
    _source: Path | None = PrivateAttr(None)
    _sources: Sources | None = PrivateAttr(None)

    def error(self, problems: list[tuple[tuple, str]]) -> SpecError:
        """A :class:`SpecError` of ``(key path, reason)`` problems found after loading, each
        naming the file its key was written in (the vehicle file if not loaded from one)."""
        if self._sources is not None:
            return self._sources.error(problems)
        return SpecError("\n".join(f"{self.source}: {key_path(loc)}: {r}" for loc, r in problems))

    @property
    def source(self) -> str:
        """The file this combination was loaded from (for messages)."""
        return str(self._source) if self._source is not None else "(vehicle)"

    def unit(self, name: str) -> Unit:
        """The unit called ``name``; the error lists the names."""
        for u in self.units:
            if u.name == name:
                return u
        raise KeyError(f"unknown unit {name!r}; units are: {_names(self.units)}")


def _names(items) -> str:
    return ", ".join(i.name for i in items)


# -------------------------------------------------------------------------- files


def shipped_tyres() -> Path:
    """The folder of the tyre files shipped with truckdyn."""
    return Path(str(resources.files("truckdyn") / "data" / "tyres"))


def shipped_vehicle(name: str) -> Path:
    """Path of a vehicle file shipped with truckdyn (``data/vehicles/NAME.yaml``)."""
    return Path(str(resources.files("truckdyn") / "data" / "vehicles" / f"{name}.yaml"))


def shipped_vehicles() -> list[str]:
    """Names of the shipped vehicles."""
    return sorted(p.stem for p in shipped_vehicle("x").parent.glob("*.yaml"))


def find_vehicle(name_or_path: str | Path) -> Path:
    """A vehicle file given as a path, else as a shipped vehicle's name (the error lists the
    names)."""
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml") or path.is_file():
        return path
    if not shipped_vehicle(str(name_or_path)).is_file():
        raise SpecError(
            f"{name_or_path}: no such vehicle file, and no shipped vehicle of that "
            f"name; shipped vehicles are: {', '.join(shipped_vehicles())}"
        )
    return shipped_vehicle(str(name_or_path))


def with_chassis(c: Combination, kinds: dict[str, str]) -> Combination:
    """The combination with the chassis kind of some units replaced (``{unit: kind}``); a
    :class:`SpecError` names a unit whose chassis lacks what the kind needs."""
    for name, kind in kinds.items():
        c.unit(name)
        if kind not in CHASSIS_KINDS:
            raise SpecError(
                f"unit {name}: unknown chassis kind {kind!r}; kinds are: {', '.join(CHASSIS_KINDS)}"
            )
    units = [_with_kind(u, kinds[u.name]) if u.name in kinds else u for u in c.units]
    out = c.model_copy(update={"units": units})
    out._source = c._source
    return out


def _with_kind(unit: Unit, kind: str) -> Unit:
    missing = [k for k in CHASSIS_KINDS[kind] if getattr(unit.chassis, k) is None]
    if missing:
        raise SpecError(
            f"unit {unit.name}: chassis kind {kind} needs {', '.join(missing)} in its chassis"
        )
    return unit.model_copy(update={"chassis": unit.chassis.model_copy(update={"kind": kind})})


def load_vehicle(name_or_path: str | Path, edits: Mapping[str, Any] | None = None) -> Combination:
    """Read a vehicle file (a path, or a shipped vehicle's name) with its includes, validate
    it and check its topology; tyre references are resolved to files. ``edits`` ``{key path:
    value}`` replace values before validation (``{"units[trailer].chassis.GJ": 2e6}``,
    :mod:`truckdyn.describe.keypaths`). Errors are a :class:`SpecError` naming file and key."""
    path = find_vehicle(name_or_path)
    combination, sources = read_tree(Combination, path, edits)
    found = list(_topology(combination)) + list(_tyres(combination, sources))
    if found:
        raise sources.error(found)
    combination._source = path
    combination._sources = sources
    return combination


# ------------------------------------------------------------------ cross checks


def _inside(loc: tuple, x: float, unit: Unit, what: str) -> list[tuple[tuple, str]]:
    length = unit.chassis.length
    if 0.0 <= x <= length:
        return []
    return [(loc, f"{what} at {x:g} m is outside the chassis of {unit.name} [0, {length:g}] m")]


def _unit_problems(u: Unit, at: tuple) -> list[tuple[tuple, str]]:
    rules = UNIT_KINDS[u.kind]
    out: list[tuple[tuple, str]] = []
    names = [a.name for a in u.axles]
    for i, a in enumerate(u.axles):
        here = (*at, "axles", i)
        if a.name in names[:i]:
            out.append(((*here, "name"), f"axle name {a.name!r} is used twice in {u.name}"))
        out += _inside((*here, "x"), a.x, u, f"axle {a.name}")
        if i and a.x <= u.axles[i - 1].x:
            ahead = u.axles[i - 1]
            out.append(
                (
                    (*here, "x"),
                    f"axles are listed front to rear: {a.x:g} m is not "
                    f"behind axle {ahead.name} at {ahead.x:g} m",
                )
            )
        if (a.kind == "steer") != (a.steering is not None):
            need = "needs steering" if a.kind == "steer" else "takes no steering (not a steer axle)"
            out.append(((*here, "steering"), f"a {a.kind} axle {need}"))
        if (a.tyres == "twin") != (a.twin_spacing is not None):
            need = "needs twin_spacing" if a.tyres == "twin" else "takes no twin_spacing"
            out.append(((*here, "twin_spacing"), f"an axle with {a.tyres} tyres {need}"))
        if a.kind in ("steer", "drive") and not rules.motor:
            out.append(((*here, "kind"), f"a {u.kind} has no {a.kind} axle (use kind trailer)"))
        if a.kind == "drive" and (u.driveline is None or a.name not in u.driveline.driven_axles):
            out.append(
                (
                    here,
                    f"drive axle {a.name} is not among the driven_axles of a driveline on {u.name}",
                )
            )
    grouped: dict[str, str] = {}
    for g, group in enumerate(u.axle_groups):
        for k, name in enumerate(group.axles):
            here = (*at, "axle_groups", g, "axles", k)
            if name not in names:
                out.append(
                    (here, f"unknown axle {name!r}; axles of {u.name} are: {_names(u.axles)}")
                )
            elif name in grouped:
                out.append((here, f"axle {name} is already in group {grouped[name]}"))
            grouped[name] = group.name
    for key in ("cabin", "driveline"):
        module = getattr(u, key)
        if module is not None and not rules.motor:
            out.append(((*at, key), f"a {u.kind} carries no {key}"))
    if u.driveline is not None:
        d = u.driveline
        for k, name in enumerate(d.driven_axles):
            kinds_of = {a.name: a.kind for a in u.axles}
            if kinds_of.get(name) != "drive":
                drive = ", ".join(n for n, kd in kinds_of.items() if kd == "drive") or "none"
                out.append(
                    (
                        (*at, "driveline", "driven_axles", k),
                        f"{name!r} is not a drive axle of {u.name}; drive axles are: {drive}",
                    )
                )
        for key in ("front_mounts", "rear_mounts"):
            out += _inside(
                (*at, "driveline", key, "x"), d.mount[0] + getattr(d, key).x, u, f"driveline {key}"
            )
    if u.cabin is not None:
        for key in ("front", "rear"):
            out += _inside(
                (*at, "cabin", key, "x"),
                u.cabin.mount[0] + getattr(u.cabin, key).x,
                u,
                f"cabin {key} corners",
            )
    seen: set[str] = set()
    for key in ("masses", "payload"):
        for i, item in enumerate(getattr(u, key)):
            out += _inside((*at, key, i, "cg"), item.cg[0], u, f"the CG of {item.name}")
            if item.name in seen:
                out.append(
                    (
                        (*at, key, i, "name"),
                        f"the name {item.name!r} is used twice "
                        f"among the masses and payload of {u.name}",
                    )
                )
            seen.add(item.name)
            out += _envelope((*at, key, i), item, u)
    for key in ("cabin", "driveline"):
        module = getattr(u, key)
        if module is not None and module.mount[2] + module.cg[2] <= 0.0:
            out.append(
                (
                    (*at, key, "cg"),
                    f"the {key}'s CG is {module.mount[2] + module.cg[2]:g} "
                    "m above the ground (mount z + cg z): not above it",
                )
            )
    splits = u.chassis.lumped.split_stations or []
    for i, x in enumerate(splits):
        if not 0.0 < x < u.chassis.length:
            out.append(
                (
                    (*at, "chassis", "lumped", "split_stations", i),
                    f"split station {x:g} m is not inside the chassis (0, {u.chassis.length:g}) m",
                )
            )
    return out


def _envelope(loc: tuple, item: MassItem, u: Unit) -> list[tuple[tuple, str]]:
    """A mass item (its CG, or its box) above the ground, within the plausible half width of
    the centre line and, for a box, within the chassis' length and its overhang."""
    x, y, z = item.cg
    lx, ly, lz = item.box or (0.0, 0.0, 0.0)
    out = []
    if z - lz / 2 < 0.0 or z <= 0.0:
        what = f"its box's bottom at {z - lz / 2:g} m" if item.box else f"its CG at {z:g} m"
        out.append(((*loc, "cg"), f"{item.name} is not above the ground: {what}"))
    half = BOUNDS["half_width"].high
    if abs(y) + ly / 2 > half:
        out.append(
            (
                (*loc, "cg"),
                f"{item.name} reaches {abs(y) + ly / 2:g} m from the centre "
                f"line of {u.name}, beyond the plausible {half:g} m "
                "(docs/file-formats.md, Plausibility)",
            )
        )
    if item.box and (x - lx / 2 < -OVERHANG or x + lx / 2 > u.chassis.length + OVERHANG):
        out.append(
            (
                (*loc, "box"),
                f"the box of {item.name} spans {x - lx / 2:g} to "
                f"{x + lx / 2:g} m, beyond the chassis of {u.name} [0, "
                f"{u.chassis.length:g}] m and an overhang of {OVERHANG:g} m",
            )
        )
    return out


def _topology(c: Combination) -> list[tuple[tuple, str]]:
    out: list[tuple[tuple, str]] = []
    order: dict[str, int] = {}
    for i, u in enumerate(c.units):
        if u.name in order:
            out.append((("units", i, "name"), f"unit name {u.name!r} is used twice"))
        order.setdefault(u.name, i)
        if UNIT_KINDS[u.kind].motor and i:
            out.append((("units", i, "kind"), f"a {u.kind} must be the first unit"))
        if not i and not UNIT_KINDS[u.kind].motor:
            motors = ", ".join(k for k, r in UNIT_KINDS.items() if r.motor)
            out.append((("units", 0, "kind"), f"the first unit must be a motor unit ({motors})"))
        out += _unit_problems(u, ("units", i))
    towed_by: dict[str, int] = {}
    unknown = False
    for j, cp in enumerate(c.couplings):
        here = ("couplings", j)
        bad = [key for key in ("towing", "towed") if getattr(cp, key) not in order]
        for key in bad:
            out.append(
                ((*here, key), f"unknown unit {getattr(cp, key)!r}; units are: {_names(c.units)}")
            )
        if bad:
            unknown = True
            continue
        towing, towed = c.units[order[cp.towing]], c.units[order[cp.towed]]
        if order[cp.towed] <= order[cp.towing]:
            out.append(
                (
                    (*here, "towed"),
                    f"{towed.name} must come after {towing.name} in units "
                    "(a unit is towed by one before it)",
                )
            )
        allowed = UNIT_KINDS[towed.kind].towed_by
        if cp.kind not in allowed:
            choice = ", ".join(allowed) or "nothing: it is a motor unit"
            out.append(
                (
                    (*here, "kind"),
                    f"a {towed.kind} is not towed by a {cp.kind}; it is towed by: {choice}",
                )
            )
        if cp.towed in towed_by:
            out.append(
                (
                    (*here, "towed"),
                    f"{cp.towed} is already towed by couplings[{towed_by[cp.towed]}]",
                )
            )
        towed_by.setdefault(cp.towed, j)
        out += _inside((*here, "x_towing"), cp.x_towing, towing, f"the {cp.kind}")
        out += _inside((*here, "x_towed"), cp.x_towed, towed, f"the {cp.kind}")
    for i, u in enumerate(c.units[1:], start=1):
        if u.name not in towed_by and not unknown:
            out.append(
                (("units", i), f"unit {u.name} is not towed: add a coupling with towed: {u.name}")
            )
    return out


def _tyres(c: Combination, sources: Sources) -> list[tuple[tuple, str]]:
    out = []
    shipped = shipped_tyres()
    for i, u in enumerate(c.units):
        for j, a in enumerate(u.axles):
            loc = ("units", i, "axles", j, "tyre", "file")
            if not a.tyre.file.endswith(".tir"):
                out.append((loc, f"expected a .tir tyre file, got {a.tyre.file!r}"))
                continue
            here = sources.file_of(loc).parent / a.tyre.file
            candidates = [here, shipped / a.tyre.file]
            found = next((p for p in candidates if p.is_file()), None)
            if found is None:
                names = ", ".join(sorted(p.name for p in shipped.glob("*.tir")))
                out.append(
                    (
                        loc,
                        f"tyre file {a.tyre.file!r} not found next to "
                        f"{sources.file_of(loc).name} nor among the shipped tyres: "
                        f"{names}",
                    )
                )
            else:
                a.tyre._path = found.resolve()
    return out
