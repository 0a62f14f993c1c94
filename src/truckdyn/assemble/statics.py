"""Rigid-body mass properties of a unit, and static axle loads of a combination standing on
a flat road, every body rigid.

The hand calculation of docs/vehicle-data.md §4, done for any combination: each unit balances
its weight items, the coupling loads and its supports in vertical force and pitch moment.
A support is an axle group (tandem, tridem: equal shares, so it acts at the group's mean
station) or an axle of its own. A coupling passes a vertical force where its joint is not
free in pitch at both ends (fifth wheel, turntable, a drawbar rigid on the towed unit), and
a pitch moment where it is locked in pitch (turntable). Two equations per unit; the system
must be square and regular, else the combination does not stand (too few supports) or is
statically indeterminate (group the axles). Loads are symmetric left/right.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from truckdyn.constants import G
from truckdyn.describe.files import SpecError
from truckdyn.describe.plausible import MAX_STATIC_SAG, allowed
from truckdyn.describe.vehicle import Combination, Coupling, Unit
from truckdyn.tables import Piecewise

PASSES: dict[str, Callable[[Coupling], tuple[bool, bool]]] = {
    "fifth_wheel": lambda c: (True, False),
    "turntable": lambda c: (True, True),
    "drawbar": lambda c: (not c.hinged_at_towed, False),
}
"""Per coupling kind: (passes a vertical force, passes a pitch moment) in statics."""


@dataclass(frozen=True)
class AxleLoad:
    """Static tyre load of one axle, per side (N, upward on the axle)."""

    unit: str
    axle: str
    fz_left: float
    fz_right: float

    @property
    def kg(self) -> float:
        """The axle load as a mass (kg), as axle loads are usually quoted."""
        return (self.fz_left + self.fz_right) / G


@dataclass(frozen=True)
class StaticLoads:
    """Axle loads in unit order, front to rear; coupling vertical loads (N, on the towed
    unit, upward); the combination's weight (N)."""

    axles: tuple[AxleLoad, ...]
    couplings: tuple[float, ...]
    weight: float


@dataclass(frozen=True)
class Body:
    """A rigid mass of a unit: kg, position in the unit frame (station, y, z), inertia
    (ixx, iyy, izz) about its own CG; ``sprung`` unless it is an axle."""

    mass: float
    at: tuple[float, float, float]
    inertia: tuple[float, float, float]
    sprung: bool = True


def _box(mass: float, size: list[float]) -> tuple[float, float, float]:
    lx, ly, lz = size
    return mass / 12 * (ly**2 + lz**2), mass / 12 * (lx**2 + lz**2), mass / 12 * (lx**2 + ly**2)


def lumped_splits(unit: Unit) -> np.ndarray:
    """Stations (m) where a lumped chassis is split into bodies: ``lumped.split_stations``
    or ``lumped.bodies`` equal spans (none for the other kinds)."""
    c = unit.chassis
    if c.kind != "lumped":
        return np.zeros(0)
    if c.lumped.split_stations is not None:
        return np.array(c.lumped.split_stations, dtype=float)
    return np.linspace(0.0, c.length, c.lumped.bodies + 1)[1:-1]


def lumped_joint_stiffness(unit: Unit) -> np.ndarray:
    """Stiffness (N m/rad) of each torsion joint of a lumped chassis, front to rear (docs/physics.md
    §3: GJ over each span). A body stands for its span of frame and its roll for the mean
    roll of that span's sections — the roll at the span's midpoint when the frame twists
    uniformly — so the joint between spans i and i+1 is the frame between their midpoints,
    k = 1 / ∫ dx / GJ(x) over [c_i, c_{i+1}]. A property of the frame and its split alone
    (not of where the axles and couplings sit); both the time simulation
    (:mod:`truckdyn.assemble.chassis`) and the steady model use it."""
    edges = np.concatenate(([0.0], lumped_splits(unit), [unit.chassis.length]))
    centres = 0.5 * (edges[:-1] + edges[1:])
    return np.array(
        [1.0 / torsion_compliance(unit.chassis.GJ, a, b) for a, b in itertools.pairwise(centres)]
    )


def split_item(item: Body, cuts: list[float]) -> list[Body]:
    """An item as pieces cut at ``cuts``: its mass spread along x as a uniform bar of
    :func:`item_length` (the length that has its second moment along x), the moments across
    x shared by mass. The pieces' combined mass, CG and inertia are the item's."""
    m, (s, y, z), (ixx, iyy, izz) = item.mass, item.at, item.inertia
    syy, szz = 0.5 * (ixx + izz - iyy), 0.5 * (ixx + iyy - izz)
    half = 0.5 * item_length(item)
    edges = [s - half, *[c for c in cuts if s - half < c < s + half], s + half]
    if len(edges) == 2:
        return [item]
    out = []
    for a, b in itertools.pairwise(edges):
        f = (b - a) / (2.0 * half)
        bar = f * m * (b - a) ** 2 / 12.0
        out.append(
            Body(f * m, (0.5 * (a + b), y, z), (f * (syy + szz), f * szz + bar, f * syy + bar))
        )
    return out


def torsion_compliance(gj, a: float, b: float) -> float:
    """∫ dx / GJ [rad/(N m)] between stations a and b, GJ a number or a piecewise-constant
    table [[x_from, GJ], ...]: the twist per unit torque of that stretch of frame."""
    return Piecewise.of(gj).integral_of_inverse(a, b)


def item_length(item: Body) -> float:
    """Length (m) of the uniform bar along x that has the item's second moment of mass
    along x, Σ m x² = (Iyy + Izz − Ixx) / 2 (exact for a box): l = √(12 Σ m x² / m)."""
    ixx, iyy, izz = item.inertia
    return float(np.sqrt(12.0 * max(0.5 * (iyy + izz - ixx), 0.0) / item.mass))


def frame_bodies(unit: Unit, cuts: tuple[float, ...] = ()) -> list[Body]:
    """The frame's line mass on the neutral axis (one body per table row, cut again at the
    stations ``cuts``), the equipment and the payload: the masses fixed to the chassis."""
    c = unit.chassis
    line = Piecewise.of(c.mass_per_length)
    starts = sorted({*line.x_from.tolist()} | {x for x in cuts if 0.0 < x < c.length})
    ends = [*starts[1:], c.length]
    out = []
    for x0, end in zip(starts, ends, strict=True):
        q = float(line.at(x0))
        m, span = q * (end - x0), end - x0
        out.append(
            Body(
                m,
                (0.5 * (x0 + end), 0.0, c.neutral_axis_height),
                (0.0, m * span**2 / 12, m * span**2 / 12),
            )
        )
    for item in (*unit.masses, *unit.payload):
        own = item.inertia if item.inertia is not None else _box(item.mass, item.box)
        out.append(Body(item.mass, tuple(item.cg), tuple(own)))
    return [b for b in out if b.mass > 0.0]


def bodies(unit: Unit) -> list[Body]:
    """Every mass of a unit: :func:`frame_bodies`, cabin, drive-line, and the axles (an
    axle's own inertia: its roll inertia in roll and yaw, its wheels' spin inertia in
    pitch)."""
    out = frame_bodies(unit)
    for module in (unit.cabin, unit.driveline):
        if module is not None:
            at = tuple(p + q for p, q in zip(module.mount, module.cg, strict=True))
            out.append(Body(module.mass, at, tuple(module.inertia)))
    for a in unit.axles:
        spin = (4 if a.tyres == "twin" else 2) * a.wheel_spin_inertia
        out.append(
            Body(
                a.unsprung_mass,
                (a.x, 0.0, a.z),
                (a.roll_inertia, spin, a.roll_inertia),
                sprung=False,
            )
        )
    return out


@dataclass(frozen=True)
class MassProperties:
    """Mass (kg), CG (station, y, z) and inertia (ixx, iyy, izz) about the CG, unit axes."""

    mass: float
    cg: tuple[float, float, float]
    inertia: tuple[float, float, float]


def mass_properties(unit: Unit, sprung_only: bool = False) -> MassProperties:
    """The rigid-body mass properties of a unit (or of its sprung part: without axles)."""
    return combine([b for b in bodies(unit) if b.sprung or not sprung_only])


def combine(parts: list[Body]) -> MassProperties:
    """Mass, CG and inertia about the CG (unit axes) of rigidly joined bodies."""
    pos = np.array([b.at for b in parts])
    m = np.array([b.mass for b in parts])
    total = float(m.sum())
    cg = m @ pos / total
    d2 = (pos - cg) ** 2
    offsets = np.stack([d2[:, 1] + d2[:, 2], d2[:, 0] + d2[:, 2], d2[:, 0] + d2[:, 1]], axis=1)
    inertia = np.array([b.inertia for b in parts]).sum(axis=0) + m @ offsets
    return MassProperties(total, tuple(float(v) for v in cg), tuple(float(v) for v in inertia))


def axle_supports(unit: Unit) -> list[list[int]]:
    """Axle indices of each support: declared groups, then the axles of no group."""
    index = {a.name: i for i, a in enumerate(unit.axles)}
    groups = [[index[n] for n in g.axles] for g in unit.axle_groups]
    grouped = {i for g in groups for i in g}
    return groups + [[i] for i in range(len(unit.axles)) if i not in grouped]


def static_axle_loads(c: Combination) -> StaticLoads:
    """Static axle loads of a validated combination (see the module docstring)."""
    order = {u.name: i for i, u in enumerate(c.units)}
    n_eq = 2 * len(c.units)
    columns: list[np.ndarray] = []
    rhs = np.zeros(n_eq)
    supports = []
    for i, u in enumerate(c.units):
        for b in bodies(u):
            rhs[2 * i] += b.mass * G
            rhs[2 * i + 1] += b.mass * G * b.at[0]
        for group in axle_supports(u):
            col = np.zeros(n_eq)
            col[2 * i] = 1.0
            col[2 * i + 1] = float(np.mean([u.axles[k].x for k in group]))
            columns.append(col)
            supports.append((u, group))
    force_columns = []
    for cp in c.couplings:
        a, b = order[cp.towing], order[cp.towed]
        force, moment = PASSES[cp.kind](cp)
        if force:
            col = np.zeros(n_eq)
            col[[2 * b, 2 * b + 1, 2 * a, 2 * a + 1]] = (1.0, cp.x_towed, -1.0, -cp.x_towing)
            force_columns.append(len(columns))
            columns.append(col)
        else:
            force_columns.append(None)
        if moment:
            col = np.zeros(n_eq)
            col[[2 * b + 1, 2 * a + 1]] = (1.0, -1.0)
            columns.append(col)
    matrix = np.array(columns).T
    if len(columns) != n_eq or np.linalg.matrix_rank(matrix) < n_eq:
        raise SpecError(_why_not(c, len(columns), n_eq))
    solution = np.linalg.solve(matrix, rhs)
    loads = []
    for s, (u, group) in enumerate(supports):
        for k in group:
            half = 0.5 * solution[s] / len(group)
            loads.append((order[u.name], k, AxleLoad(u.name, u.axles[k].name, half, half)))
    lifted = [a for *_, a in loads if a.fz_left <= 0.0]
    if lifted:
        raise SpecError(
            f"{c.source}: axles lift off in the static state: "
            + ", ".join(f"{a.unit}.{a.axle} ({2 * a.fz_left:.0f} N)" for a in lifted)
            + "; move mass or axles"
        )
    loads.sort(key=lambda t: t[:2])
    _springs_carry(c, [a for *_, a in loads])
    return StaticLoads(
        tuple(a for *_, a in loads),
        tuple(0.0 if j is None else float(solution[j]) for j in force_columns),
        float(rhs[0::2].sum()),
    )


def spring_rate(law) -> float:
    """N/m, a suspension spring law's rate at the design position (a table's slope there,
    its end slope beyond it)."""
    if law.kind == "linear":
        return law.rate
    c, f = np.array(law.table, dtype=float).T
    k = int(np.clip(np.searchsorted(c, 0.0, side="right") - 1, 0, len(c) - 2))
    return float((f[k + 1] - f[k]) / (c[k + 1] - c[k]))


def _springs_carry(c: Combination, loads: list[AxleLoad]) -> None:
    """A :class:`SpecError` naming the file and the axles whose springs cannot carry their
    static load: one that sags more than :data:`MAX_STATIC_SAG` from its free length under
    it (load over rate at the design position; check ``suspension_load``)."""
    if allowed("suspension_load"):
        return
    by_axle = {(a.unit, a.axle): a for a in loads}
    problems = []
    for i, u in enumerate(c.units):
        for j, a in enumerate(u.axles):
            carried = by_axle[(u.name, a.name)].fz_left - 0.5 * a.unsprung_mass * G
            rate = spring_rate(a.suspension.spring)
            sag = carried / rate if rate > 0.0 else math.inf
            if sag > MAX_STATIC_SAG:
                hz = math.sqrt(G / sag) / (2 * math.pi)
                problems.append(
                    f"{c.source}: units[{i}].axles[{j}].suspension.spring ({u.name}.{a.name}): "
                    f"a spring of {rate:g} N/m carries its static load of {carried:.0f} N per "
                    f"side by sagging {sag:.3g} m from its free length (the sprung mass would "
                    f"bounce at {hz:.2g} Hz); a suspension that carries its load sags at most "
                    f"{MAX_STATIC_SAG:g} m (0.5 Hz): stiffen the spring (check "
                    "suspension_load, docs/file-formats.md, Plausibility)"
                )
    if problems:
        raise SpecError("\n".join(problems))


def _why_not(c: Combination, unknowns: int, equations: int) -> str:
    if unknowns > equations:
        return (
            f"{c.source}: the static axle loads are indeterminate ({unknowns} supports and "
            f"coupling loads for {equations} balance equations): put axles that share load "
            "into axle_groups"
        )
    if unknowns == equations:
        return (
            f"{c.source}: the combination cannot stand: the supports of a unit do not hold it "
            "in pitch (two supports at the same station?)"
        )
    return (
        f"{c.source}: the combination cannot stand: {unknowns} supports and coupling loads "
        f"for {equations} balance equations; a unit with one axle group needs a coupling "
        "that passes load (a fifth wheel, a turntable, or a drawbar not hinged_at_towed)"
    )
