"""Steady-state turning of a whole combination: the static vehicle model
(docs/physics.md, steady-state turning).

The model is the static laden state of the vehicle file (every spring at its design
position, tyre and spring loads those of :func:`truckdyn.assemble.statics.static_axle_loads`,
equal shares within axle groups) plus the increments a steady lateral acceleration ``a_y``
(m/s², ISO y: positive = left turn, the vehicle rolls right side down) causes. Small angles;
SI units; roll positive right side down (docs/physics.md conventions).

Per unit, one chassis of the kind its file gives:

- ``rigid``: one body (heave, pitch, roll);
- ``lumped``: rigid in bending, bodies split at ``chassis.lumped`` stations, joined by torsion
  springs ``1 / ∫ dx/GJ`` over the frame between the spans' midpoints
  (:func:`~truckdyn.assemble.statics.lumped_joint_stiffness`, the time simulation's joints);
- ``beam``: the beam of :mod:`truckdyn.chassis.beam`, condensed onto its mount stations
  (axles, couplings): the reactions on rigid mounts are affine in the mount displacements,
  so unit base displacements give the exact stiffness, roll feedback included (solved as a
  linear system, :class:`_Beam`).

Per axle: heave and roll of a rigid beam axle on its tyres (the vertical law of the ``.tir``
file, no tension: lift-off), two springs at ``±spring_spacing/2`` (linear or table, with the
bump and rebound stops) and the anti-roll stiffness between chassis and axle roll. Air
springs (with levelling) of an axle group share their load side by side, as the time
simulation's interconnected springs do: each member's spring law acts on the mean
compression of the group's springs on that side, its preload and stops on its own.

Lateral forces: each unit's lateral inertia is carried by its axles and couplings as the
vertical load is (force and yaw balance, equal shares within groups; every coupling passes a
lateral force, none a yaw moment). The force from an axle acts on the chassis at the axle's
roll centre, a coupling's at its height. Roll feedback (docs/physics.md): every chassis —
rigid or lumped body, or beam section — rolls about the neutral axis, where the lumped
torsion joints are and the beam twists (as in the time simulation): a mass at height z adds
``m g (z − z_na) φ``, the load an axle's roll centre (height h) carries into the chassis
``−W (h − z_na) φ``, a coupling's load likewise at its height; the load a pivot carries
adds ``W h φ_axle`` to its axle. (For one rigid body this is the roll about the line
through its roll centres and coupling.) The feedback is linear and enters the system as a
negative stiffness (a beam's between its mounts through an exact linear solve, see
:class:`_Beam`). Couplings: vertical link (and pitch for a turntable) as a stiff penalty; roll
through the fifth wheel's stiffness with its lash (free within ±``lash_deg``), a turntable
rigid in roll, a drawbar free in roll unless it has a ``roll_stiffness``.

Solution: the model has a potential energy (the stiffness matrices are symmetric, the
laws integrable); its stable equilibrium is found by Newton's method on the gradient, with
the step limited to :data:`MAX_STEP` and backtracked on the energy, and with the magnitude of
the curvature where the tangent stiffness is not positive definite (a top-heavy unit in its
coupling's lash). An equilibrium is accepted only where the tangent stiffness is positive
definite: none means the combination rolls over.

Suspended modules (:func:`modules`): the cabin and the drive-line are rigid bodies on their
own mounts, as in the time simulation — 6 DOFs each relative to the chassis body at the
mount (small displacements and rotations about the mount point, chassis axes): the cabin's
corner springs with their bump stops and preloads, its front pivots (y and x), rear lateral
links (y) and roll stiffness; the drive-line's linear bushings. Their loads reach the
chassis as if the module were rigid at its displaced CG: its weight on the rolled chassis
adds ``m g φ δy`` (δy the CG's lateral shift on the mounts), its own rotation the feedback
``m g (z_cg − z_springs)``. On the reference tractor the cabin (1.3 t, CG 1 m above its
mounts) rolls 0.2° per 0.1 g on them (mostly held by its anti-roll tube), which lowers the
combination's SRT by 0.0003 g. On
a beam chassis the module's chassis roll is the nearest mount station's.

Not modelled: the articulation angle (a large-radius turn: axles square to the chassis),
tyre slip (the lateral forces are shared as the loads are, not by the axles' slip angles:
in a turn a tridem's rear axle carries more than its front one, see
``tests/steady/test_steady_vs_dynamic.py``), tyre friction limits, tyre lateral compliance,
and spring geometry beyond the roll centre.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from truckdyn.assemble.statics import (
    StaticLoads,
    axle_supports,
    bodies,
    item_length,
    lumped_joint_stiffness,
    lumped_splits,
    static_axle_loads,
)
from truckdyn.chassis import kernel
from truckdyn.chassis.beam import BeamChassis
from truckdyn.chassis.values import PointLoad, Support, UniformLoad
from truckdyn.constants import G
from truckdyn.describe.files import SpecError
from truckdyn.describe.vehicle import Axle, Combination, Unit
from truckdyn.tables import Piecewise
from truckdyn.tyres import load_tyre, radii, vertical_force

PENALTY = 1.0e12
"""N/m, N m/rad: the stiffness that stands for a rigid link in a coupling."""


class SteadyStateError(RuntimeError):
    """No stable equilibrium at the requested lateral acceleration (the vehicle rolls over,
    or the Newton iteration could not settle); the message says which."""


# ------------------------------------------------------------------------------ laws


@dataclass(frozen=True)
class Law:
    """A piecewise-linear force law, extrapolated with its end slopes: ``force`` at
    ``compression`` (m or rad); total force, static preload included."""

    comp: np.ndarray
    force: np.ndarray

    def __call__(self, delta: float) -> tuple[float, float]:
        """(force, slope) at ``delta``."""
        f, k = kernel.spring_force(self.comp, self.force, float(delta))
        return float(f), float(k)

    def __post_init__(self) -> None:
        c, f = self.comp, self.force
        cum = np.concatenate(([0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(c))))
        object.__setattr__(self, "_cum", cum)
        object.__setattr__(self, "_zero", self._integral(0.0))

    def energy(self, delta: float) -> float:
        """∫ force from 0 to ``delta`` (J): the element's potential energy."""
        return self._integral(delta) - self._zero

    def _integral(self, delta: float) -> float:
        c, f = self.comp, self.force
        j = int(kernel.spring_branch(c, float(delta)))
        slope = (f[j + 1] - f[j]) / (c[j + 1] - c[j])
        d = delta - c[j]
        return float(self._cum[j] + f[j] * d + 0.5 * slope * d * d)


def _suspension_law(axle: Axle, preload: float) -> Law:
    """One side's spring: ``preload`` plus the spring law (linear or table) plus the stops."""
    return _spring_law(axle.suspension.spring, axle.suspension.bump_stops, preload)


def _spring_law(
    spring, stops, preload: float, *, spring_part: float = 1.0, stop_part: float = 1.0
) -> Law:
    """``preload`` (N) plus a spec spring law (linear or table, N against compression m) plus
    its bump stops: the force of an axle's or a cabin corner's spring. ``spring_part`` and
    ``stop_part`` scale the two (a load-sharing group's spring: its members' springs on
    their mean compression, the stops on each member's own)."""
    pts = {-stops.rebound - 1.0, -stops.rebound, 0.0, stops.bump, stops.bump + 1.0}
    if spring.kind == "table":
        table = np.array(spring.table)
        pts |= set(table[:, 0].tolist())
    d = np.array(sorted(pts))
    if spring.kind == "linear":
        f = spring.rate * d
    else:
        f, _ = np.array([kernel.spring_force(table[:, 0], table[:, 1], v) for v in d]).T
    f = (
        preload
        + spring_part * f
        + stop_part
        * stops.rate
        * (np.maximum(d - stops.bump, 0.0) + np.minimum(d + stops.rebound, 0.0))
    )
    return Law(d, f)


def _tyre_law(axle: Axle, load: float, cache: dict) -> Law:
    """A tyre's vertical force against its compression from the static load ``load`` (N):
    the ``.tir`` file's law, zero once the tyre leaves the ground."""
    path = axle.tyre.path
    if path not in cache:
        cache[path] = load_tyre(path)
    tyre = cache[path]
    rho0 = float(radii(tyre, load)["rho"][0])
    rho = rho0 * np.linspace(0.0, 3.0, 31)
    f = vertical_force(tyre, rho)
    d = np.concatenate(([-rho0 - 1.0], rho - rho0))
    return Law(d, np.concatenate(([0.0], f)))


def _lash_law(stiffness: float, lash: float) -> Law:
    """Roll moment through a coupling free within ±``lash`` (rad; docs/vehicle-data.md quotes
    the fifth wheel's lash as ±0.5°)."""
    h = lash
    if h == 0.0:
        return Law(np.array([-1.0, 1.0]), np.array([-stiffness, stiffness]))
    return Law(np.array([-h - 1.0, -h, h, h + 1.0]), np.array([-stiffness, 0.0, 0.0, stiffness]))


# ------------------------------------------------------------------- suspended modules


@dataclass(frozen=True)
class MountSpring:
    """One spring of a module's mounts: at ``at`` = (X, y, z) m from the mount point (X
    forward, chassis axes), along ``axis`` (0, 1, 2: x, y, z); vertical ones carry the static
    ``preload`` (N, pushing the module up) and follow ``law`` (with its stops) if given,
    else the linear ``rate`` (N/m)."""

    at: tuple[float, float, float]
    axis: int
    rate: float = 0.0
    preload: float = 0.0
    law: Law | None = None


@dataclass(frozen=True)
class Module:
    """A rigid body of a unit on its own mounts (the cabin, the drive-line), as the time
    simulation builds it (:mod:`truckdyn.assemble.modules`): ``mass`` (kg) with its CG at
    ``cg`` = (X, y, z) m from the mount point at ``station`` (m from the chassis front,
    height ``z``), its ``springs`` and a roll stiffness (N m/rad) about the mount point."""

    name: str
    station: float
    z: float
    mass: float
    cg: tuple[float, float, float]
    springs: tuple[MountSpring, ...]
    roll_stiffness: float = 0.0


def _vertical_shares(mass: float, cg_x: float, x_front: float, x_rear: float) -> tuple:
    """Static load (N) of the front and the rear pair of mounts (stations relative to the
    mount point) under ``mass`` at ``cg_x``: the moment balance."""
    front = (x_rear - cg_x) / (x_rear - x_front)
    return front * mass * G, (1.0 - front) * mass * G


def _mount_points(part, front, rear):
    """Each of a part's four mounts (the ``front`` and ``rear`` pairs, left then right): the
    pair, its point in the part's mount axes [m] and half its pair's share of the weight [N]."""
    shares = _vertical_shares(part.mass, part.cg[0], front.x, rear.x)
    for pair, share in zip((front, rear), shares, strict=True):
        for sgn in (1.0, -1.0):
            yield pair, (-pair.x, sgn * pair.y, pair.z), 0.5 * share


def _module(name: str, part, springs: list[MountSpring], roll_stiffness: float = 0.0) -> Module:
    mx, _, mz = part.mount
    return Module(
        name,
        mx,
        mz,
        part.mass,
        (-part.cg[0], part.cg[1], part.cg[2]),
        tuple(springs),
        roll_stiffness,
    )


def modules(unit: Unit) -> list[Module]:
    """The unit's cabin and drive-line as suspended bodies (see :class:`Module`): the cabin
    on its four corners (spring laws with bump stops, preloaded by its weight), its front
    pivots in y and x, its rear lateral links in y and its roll stiffness; the drive-line on
    its four bushings (linear in x, y, z; in the simulation their sag under the weight is
    part of the static state, here the design pose is, with the same loads on the
    bushings)."""
    out = []
    cab = unit.cabin
    if cab is not None:
        springs = []
        for corner, at, load in _mount_points(cab, cab.front, cab.rear):
            springs.append(
                MountSpring(
                    at, 2, preload=load, law=_spring_law(corner.spring, corner.bump_stops, load)
                )
            )
            if corner is cab.front:
                springs += [
                    MountSpring(at, 1, rate=cab.front_pivots.lateral),
                    MountSpring(at, 0, rate=cab.front_pivots.longitudinal),
                ]
            elif cab.rear_lateral.rate > 0.0:
                springs.append(MountSpring(at, 1, rate=cab.rear_lateral.rate))
        out.append(_module("cabin", cab, springs, cab.roll_stiffness))
    dl = unit.driveline
    if dl is not None:
        springs = []
        for pair, at, load in _mount_points(dl, dl.front_mounts, dl.rear_mounts):
            springs += [
                MountSpring(at, 0, rate=pair.longitudinal),
                MountSpring(at, 1, rate=pair.lateral),
                MountSpring(at, 2, rate=pair.vertical, preload=load),
            ]
        out.append(_module("driveline", dl, springs))
    return out


def _point_rows(at: tuple[float, float, float], first: int, n: int) -> np.ndarray:
    """(3, n): the displacement (x, y, z) of a module's point ``at`` (X, y, z from the mount)
    per DOF of q, the module's (ux, uy, uz, θx, θy, θz) from ``first``: small rotations
    about the mount point, δ = u + θ × at."""
    X, y, z = at
    out = np.zeros((3, n))
    out[:, first : first + 6] = [
        [1.0, 0.0, 0.0, 0.0, z, -y],
        [0.0, 1.0, 0.0, -z, 0.0, X],
        [0.0, 0.0, 1.0, y, -X, 0.0],
    ]
    return out


# ----------------------------------------------------------------------------- loads


@dataclass(frozen=True)
class Item:
    """A load on a chassis: ``fz`` (N, +z) at (``x``, ``y``, ``z``) and ``fy`` (N) at height
    ``z``, at station ``x``, or spread uniformly over [``x0``, ``x1``]. Its roll feedback acts
    about the neutral axis: arm ``z − z_na``."""

    x0: float
    x1: float
    y: float
    z: float
    fz: float = 0.0
    fy: float = 0.0

    @property
    def x(self) -> float:
        return 0.5 * (self.x0 + self.x1)


def lateral_shares(c: Combination) -> tuple[list[np.ndarray], np.ndarray]:
    """Tyre lateral force of every axle (per unit, N, +y) and each coupling's lateral force
    on its towed unit, for a_y = 1 m/s²: force and yaw balance of each unit with its whole
    mass, equal shares within axle groups, every coupling passing a force and no moment."""
    order = {u.name: i for i, u in enumerate(c.units)}
    n_eq = 2 * len(c.units)
    cols, rhs, supports = [], np.zeros(n_eq), []
    for i, u in enumerate(c.units):
        for b in bodies(u):
            rhs[2 * i] += b.mass
            rhs[2 * i + 1] += b.mass * b.at[0]
        for group in axle_supports(u):
            col = np.zeros(n_eq)
            col[2 * i] = 1.0
            col[2 * i + 1] = float(np.mean([u.axles[k].x for k in group]))
            cols.append(col)
            supports.append((i, group))
    for cp in c.couplings:
        a, b = order[cp.towing], order[cp.towed]
        col = np.zeros(n_eq)
        col[[2 * b, 2 * b + 1, 2 * a, 2 * a + 1]] = (1.0, cp.x_towed, -1.0, -cp.x_towing)
        cols.append(col)
    matrix = np.array(cols).T
    if len(cols) != n_eq or np.linalg.matrix_rank(matrix) < n_eq:
        raise SpecError(
            f"{c.source}: the lateral load shares of the steady turn are not "
            f"determined ({len(cols)} axle groups and couplings for {n_eq} "
            "balance equations): group the axles that share load"
        )
    sol = np.linalg.solve(matrix, rhs)
    per_axle = [np.zeros(len(u.axles)) for u in c.units]
    for s, (i, group) in enumerate(supports):
        per_axle[i][group] = sol[s] / len(group)
    return per_axle, sol[len(supports) :]


# --------------------------------------------------------------------------- chassis


class _Chassis:
    """One unit's chassis in the model: its ``n`` DOFs from ``start`` in q, the rows mapping
    them to vertical displacement and roll at a station, its stiffness (``K_el`` elastic,
    ``K_geo`` roll feedback at G) and generalized loads (``F_grav`` at G, ``F_lat`` per m/s²
    of a_y with gravity G, ``F_lat_g`` the part of it the roll feedback adds)."""

    def __init__(
        self,
        unit: Unit,
        mounts: np.ndarray,
        grav: list[Item],
        lat: list[Item],
        mount_preload: np.ndarray,
        start: int,
    ):
        self.unit = unit
        self.mounts = mounts
        self.start = start
        self.length = unit.chassis.length
        self.z_na = unit.chassis.neutral_axis_height
        self.grav, self.lat = grav, lat
        self.mount_preload = mount_preload
        self.n_total = 0  # set by the model once every DOF is counted

    def embed(self, local: np.ndarray) -> np.ndarray:
        """A row over this chassis's DOFs as a row over the model's q."""
        out = np.zeros(self.n_total)
        out[self.start : self.start + self.n] = local
        return out


class _Bodies(_Chassis):
    """Rigid (one body) or lumped (bodies split in roll) chassis: heave and pitch of the
    whole unit, one roll angle per body."""

    def __init__(self, unit, mounts, grav, lat, mount_preload, start, pivots=()):
        super().__init__(unit, mounts, grav, lat, mount_preload, start)
        c = unit.chassis
        self.splits = lumped_splits(unit)
        nb = len(self.splits) + 1
        self.x_ref = 0.5 * c.length
        self.n = 2 + nb
        K_el = np.zeros((self.n, self.n))
        for j, k in enumerate(lumped_joint_stiffness(unit) if nb > 1 else ()):
            K_el[np.ix_([2 + j, 3 + j], [2 + j, 3 + j])] += k * np.array([[1, -1], [-1, 1]])
        self.K_el = K_el
        self.K_geo = np.zeros((self.n, self.n))
        self.F_grav = np.zeros(self.n)
        self.F_lat = np.zeros(self.n)
        self.F_lat_g = np.zeros(self.n)
        for items, F, geo in ((grav, self.F_grav, True), (lat, self.F_lat, False)):
            for it in items:
                b = self.body(it.x)
                F[0] += it.fz
                F[1] += it.fz * (it.x - self.x_ref)
                F[2 + b] += it.y * it.fz - (it.z - self.z_na) * it.fy
                if geo:  # the weight, and the loads the joints pass, on the neutral axis
                    self.K_geo[2 + b, 2 + b] += (it.z - self.z_na) * it.fz
        for x, h, f in pivots:  # what the axles' roll centres carry, at their heights
            self.K_geo[2 + self.body(x), 2 + self.body(x)] += (h - self.z_na) * f

    def body(self, x: float) -> int:
        return int(np.searchsorted(self.splits, x, side="right"))

    def rows(self, x: float) -> tuple[np.ndarray, np.ndarray]:
        w, phi = np.zeros(self.n), np.zeros(self.n)
        w[0], w[1] = 1.0, x - self.x_ref
        phi[2 + self.body(x)] = 1.0
        return w, phi

    def slope_row(self) -> np.ndarray:
        r = np.zeros(self.n)
        r[1] = 1.0
        return r

    def fields(self, q: np.ndarray, stations: np.ndarray, gv: float, ay: float) -> dict:
        qc = q[self.start : self.start + self.n]
        w = qc[0] + qc[1] * (stations - self.x_ref)
        roll = qc[2 + np.searchsorted(self.splits, stations, side="right")]
        return {"vertical": w, "roll": roll}


class _Beam(_Chassis):
    """Beam chassis condensed onto its mounts: DOFs (w, φ) at each mount station.

    Its sections twist about the neutral axis. The roll feedback of every weight (a couple
    ``−(z − z_na) f_z φ(x)`` at the centre of its piece, pieces no longer than
    :data:`PIECE`) is solved exactly: the twist each feedback couple causes between the
    rigid mounts is an influence matrix A, and the couples c of a load case solve
    (I − diag(k) A) c = diag(k) φ₀ (φ₀ the twist without feedback), a linear system with no
    iteration to diverge. The loads the axles' roll centres carry add their feedback
    ``W (h − z_na)`` on the mount's roll DOF, as on a rigid body."""

    def __init__(self, unit, mounts, grav, lat, mount_preload, start, pivots=()):
        super().__init__(unit, mounts, grav, lat, mount_preload, start)
        if len(mounts) < 2:
            raise SpecError(
                f"unit {unit.name}: a beam chassis needs axles or couplings at two "
                "stations at least"
            )
        self.n = 2 * len(mounts)
        fb = [
            (it.x, -(it.z - self.z_na) * it.fz) for it in grav if (it.z - self.z_na) * it.fz != 0.0
        ]
        self.fb_x = np.array([x for x, _ in fb])
        self.fb_k = np.array([k for _, k in fb])  # N m/rad at G
        fixed = self._chassis(np.zeros(self.n))
        n_fb = len(fb)
        self.fb_twist = np.zeros((n_fb, n_fb))  # A[i, j]: φ(x_i) of a unit couple at x_j
        self.fb_reactions = np.zeros((self.n, n_fb))
        for j, x in enumerate(self.fb_x):
            d = fixed.solve([PointLoad(float(x), mx=1.0)], roll_feedback=False, stations=self.fb_x)
            self.fb_twist[:, j] = d.twist
            self.fb_reactions[:, j] = self._reaction_vector(d)
        self.pivot = np.zeros(self.n)  # what the roll centres carry: W (h − z_na) at G
        for x, h, f in pivots:
            self.pivot[2 * int(np.argmin(np.abs(self.mounts - x))) + 1] += (h - self.z_na) * f
        r0_g = self._reactions(np.zeros(self.n), gravity=1.0)
        r0_0 = self._reactions(np.zeros(self.n), gravity=0.0)
        K_full = np.zeros((self.n, self.n))
        self.K_el = np.zeros((self.n, self.n))
        for j in range(self.n):
            e = np.zeros(self.n)
            e[j] = 1.0
            K_full[:, j] = self._reactions(e, gravity=1.0) - r0_g
            self.K_el[:, j] = self._reactions(e, gravity=0.0) - r0_0
        self.K_geo = K_full - self.K_el
        # statically determinate vertical mount forces of the design state, the beam's own
        # roll reactions (asymmetric loads) and the lateral case
        self.F_grav = -r0_g
        self.F_grav[0::2] = -mount_preload
        # the lateral case under gravity: the weights' feedback amplifies the twist the
        # lateral loads cause between the mounts
        self.F_lat = r0_g - self._reactions(np.zeros(self.n), gravity=1.0, lateral=1.0)
        self.F_lat_g = self.F_lat + self._reactions(np.zeros(self.n), gravity=0.0, lateral=1.0)

    def _chassis(self, u: np.ndarray) -> BeamChassis:
        c = self.unit.chassis
        supports = [
            Support.of(
                x, kz="rigid", ky="rigid", k_roll="rigid", base_z=u[2 * m], base_roll=u[2 * m + 1]
            )
            for m, x in enumerate(self.mounts)
        ]
        return BeamChassis.from_properties(
            c.length,
            c.beam.segments,
            c.EI_vertical,
            c.EI_lateral,
            c.GJ,
            supports,
            neutral_axis_height=c.neutral_axis_height,
        )

    def loads(self, gravity: float, lateral: float) -> list:
        out = []
        for it in self.grav:
            if gravity:
                out.append(_beam_load(it, it.fz * gravity, 0.0, it.z))
        for it in self.lat:
            if lateral:
                out.append(_beam_load(it, 0.0, it.fy * lateral, it.z))
        return out

    def _feedback(self, u, gravity: float, lateral: float):
        """The solve without feedback and the feedback couples c [N m] at ``fb_x``."""
        d = self._chassis(u).solve(
            self.loads(gravity, lateral),
            roll_feedback=False,
            stations=self.fb_x if self.fb_x.size else None,
        )
        if not gravity or self.fb_x.size == 0:
            return d, np.zeros(self.fb_x.size)
        k = gravity * self.fb_k
        system = np.eye(k.size) - k[:, None] * self.fb_twist
        return d, np.linalg.solve(system, k * d.twist)

    @staticmethod
    def _reaction_vector(d) -> np.ndarray:
        out = np.empty(2 * len(d.support_reactions))
        out[0::2] = [r.fz for r in d.support_reactions]
        out[1::2] = [r.mx for r in d.support_reactions]
        return out

    def _reactions(self, u, gravity: float, lateral: float = 0.0) -> np.ndarray:
        """The mounts' reactions on the beam displaced by ``u`` on them, feedback included
        (the roll centres' loads: on the mounts' roll)."""
        d, c = self._feedback(u, gravity, lateral)
        return self._reaction_vector(d) + self.fb_reactions @ c + gravity * self.pivot * u

    def rows(self, x: float) -> tuple[np.ndarray, np.ndarray]:
        """Rows of the mount at station ``x`` (a beam has DOFs at its mounts only)."""
        m = int(np.argmin(np.abs(self.mounts - x)))
        w, phi = np.zeros(self.n), np.zeros(self.n)
        w[2 * m], phi[2 * m + 1] = 1.0, 1.0
        return w, phi

    def slope_row(self) -> np.ndarray:
        r = np.zeros(self.n)
        span = self.mounts[-1] - self.mounts[0]
        r[0], r[-2] = -1.0 / span, 1.0 / span
        return r

    def fields(self, q: np.ndarray, stations: np.ndarray, gv: float, ay: float) -> dict:
        u = q[self.start : self.start + self.n]
        _, c = self._feedback(u, gv / G, ay)
        couples = [PointLoad(float(x), mx=float(v)) for x, v in zip(self.fb_x, c, strict=True)]
        d = self._chassis(u).solve(
            self.loads(gv / G, ay) + couples, roll_feedback=False, stations=stations
        )
        return {"vertical": d.vertical_deflection, "roll": d.twist}


def _beam_load(it: Item, fz: float, fy: float, z: float):
    span = it.x1 - it.x0
    if span > 0.0:
        return UniformLoad(it.x0, it.x1, qz=fz / span, qy=fy / span, y=it.y, z=z)
    return PointLoad(it.x, fz=fz, fy=fy, y=it.y, z=z)


# ------------------------------------------------------------------------------ model


@dataclass(frozen=True)
class Element:
    """A non-linear element: compression δ = a·q, force law f(δ); generalized force −a f."""

    a: np.ndarray
    law: Law


@dataclass
class AxleRef:
    """Where an axle's DOFs, tyres and springs are in the model."""

    unit: int
    axle: Axle
    roll_dof: int
    tyres: list[int]  # element indices
    tyre_y: np.ndarray


class SteadyModel:
    """The assembled static model of a combination (see the module docstring).

    ``solve(ay, gv)`` returns the equilibrium DOFs; ``gv`` is the vertical gravity (m/s²,
    G for a steady turn, G cos θ on a tilt table). ``suspended_modules``: the cabin and the
    drive-line on their own mounts (:func:`modules`, as the time simulation has them); False:
    rigid on the chassis."""

    def __init__(self, c: Combination, suspended_modules: bool = True):
        self.combination = c
        self.static: StaticLoads = static_axle_loads(c)
        self.lat_axles, self.lat_couplings = lateral_shares(c)
        order = {u.name: i for i, u in enumerate(c.units)}
        static_axles = {(a.unit, a.axle): a for a in self.static.axles}
        cuts_at: list[list[float]] = [[a.x for a in u.axles] for u in c.units]
        for cp in c.couplings:
            cuts_at[order[cp.towed]].append(cp.x_towed)
        grav: list[list[Item]] = [[] for _ in c.units]
        lat: list[list[Item]] = [[] for _ in c.units]
        for i, u in enumerate(c.units):
            cuts = np.concatenate((cuts_at[i], lumped_splits(u)))
            for x0, x1, m, y, z in _sprung_masses(u, cuts):
                grav[i].append(Item(x0, x1, y, z, fz=-m * G))
                lat[i].append(Item(x0, x1, y, z, fy=-m))
            for k, a in enumerate(u.axles):
                s = self.lat_axles[i][k] - a.unsprung_mass
                lat[i].append(Item(a.x, a.x, 0.0, a.suspension.roll_centre_height, fy=s))
        for j, cp in enumerate(c.couplings):
            a, b = order[cp.towing], order[cp.towed]
            wc, sc = self.static.couplings[j], self.lat_couplings[j]
            xa, xb = cp.x_towing, cp.x_towed
            grav[a].append(Item(xa, xa, 0.0, cp.height, fz=-wc))
            grav[b].append(Item(xb, xb, 0.0, cp.height, fz=wc))
            lat[a].append(Item(xa, xa, 0.0, cp.height, fy=-sc))
            lat[b].append(Item(xb, xb, 0.0, cp.height, fy=sc))
        # chassis DOFs
        self.chassis: list[_Chassis] = []
        start = 0
        for i, u in enumerate(c.units):
            xs = [a.x for a in u.axles]
            xs += [cp.x_towing for cp in c.couplings if cp.towing == u.name]
            xs += [cp.x_towed for cp in c.couplings if cp.towed == u.name]
            mounts = np.unique(np.round(np.array(xs), 12))
            pre = np.zeros(len(mounts))
            for a in u.axles:
                sa = static_axles[(u.name, a.name)]
                m = int(np.argmin(np.abs(mounts - a.x)))
                pre[m] += sa.fz_left + sa.fz_right - a.unsprung_mass * G
            pivots = [
                (
                    a.x,
                    a.suspension.roll_centre_height,
                    2.0 * static_axles[(u.name, a.name)].fz_left - a.unsprung_mass * G,
                )
                for a in u.axles
            ]
            kind = _Beam if u.chassis.kind == "beam" else _Bodies
            ch = kind(u, mounts, grav[i], lat[i], pre, start, pivots)
            self.chassis.append(ch)
            start += ch.n
        # axle DOFs and elements
        self.axles: list[AxleRef] = []
        self.elements: list[Element] = []
        n_axle = sum(len(u.axles) for u in c.units)
        self.modules = [
            (i, m) for i, u in enumerate(c.units) for m in modules(u) if suspended_modules
        ]
        self.n = start + 2 * n_axle + 6 * len(self.modules)
        n = self.n
        for ch in self.chassis:
            ch.n_total = n
        K_el = np.zeros((n, n))
        K_geo = np.zeros((n, n))
        F_grav = np.zeros(n)
        F_lat = np.zeros(n)
        F_lat_g = np.zeros(n)
        for ch in self.chassis:
            sl = slice(ch.start, ch.start + ch.n)
            K_el[sl, sl] += ch.K_el
            K_geo[sl, sl] += ch.K_geo
            F_grav[sl] += ch.F_grav
            F_lat[sl] += ch.F_lat
            F_lat_g[sl] += ch.F_lat_g
        tyre_cache: dict = {}
        dof = start
        shared: dict[tuple, list] = {}
        for i, u in enumerate(c.units):
            ch = self.chassis[i]
            group_of = {n: g.name for g in u.axle_groups for n in g.axles}
            for k, a in enumerate(u.axles):
                zd, rd = dof, dof + 1
                dof += 2
                sa = static_axles[(u.name, a.name)]
                w_row, phi_row = self._rows(ch, a.x)
                ref = AxleRef(i, a, rd, [], np.zeros(0))
                # tyres
                ys = [0.5 * a.track, -0.5 * a.track]
                if a.tyres == "twin":
                    d = 0.5 * a.twin_spacing
                    ys = [
                        0.5 * a.track + d,
                        0.5 * a.track - d,
                        -0.5 * a.track + d,
                        -0.5 * a.track - d,
                    ]
                per_tyre = sa.fz_left / (len(ys) // 2)
                for y in ys:
                    e = np.zeros(n)
                    e[zd], e[rd] = -1.0, -y
                    ref.tyres.append(len(self.elements))
                    self.elements.append(Element(e, _tyre_law(a, per_tyre, tyre_cache)))
                ref.tyre_y = np.array(ys)
                # springs (in a load-sharing group: the preload and the stops on each
                # member's own compression, the spring law on the group side's mean)
                preload = sa.fz_left - 0.5 * a.unsprung_mass * G
                sp = a.suspension
                group = group_of.get(a.name) if sp.levelling is not None else None
                for side, y in (
                    ("left", 0.5 * sp.spring_spacing),
                    ("right", -0.5 * sp.spring_spacing),
                ):
                    e = -(w_row + y * phi_row)
                    e[zd] += 1.0
                    e[rd] += y
                    if group is None:
                        self.elements.append(Element(e, _suspension_law(a, preload)))
                        continue
                    self.elements.append(
                        Element(e, _spring_law(sp.spring, sp.bump_stops, preload, spring_part=0.0))
                    )
                    shared.setdefault((i, group, side), []).append((e, a))
                # anti-roll stiffness between chassis and axle roll
                e = phi_row.copy()
                e[rd] -= 1.0
                K_el += a.suspension.anti_roll_stiffness * np.outer(e, e)
                # the axle's own loads and the feedback of what it carries
                h = a.suspension.roll_centre_height
                F_grav[zd] += -a.unsprung_mass * G
                F_lat[rd] += (self.lat_axles[i][k] - a.unsprung_mass) * h + a.unsprung_mass * a.z
                K_geo[rd, rd] -= (
                    2.0 * sa.fz_left - a.unsprung_mass * G
                ) * h + a.unsprung_mass * G * a.z
                self.axles.append(ref)
        for members in shared.values():  # each member's spring law on the mean compression
            laws = [
                _spring_law(a.suspension.spring, a.suspension.bump_stops, 0.0, stop_part=0.0)
                for _, a in members
            ]
            d = np.unique(np.concatenate([w.comp for w in laws]))
            f = np.array([sum(w(x)[0] for w in laws) for x in d])
            rows = np.array([e for e, _ in members])
            self.elements.append(Element(rows.mean(axis=0), Law(d, f)))
        for cp in c.couplings:
            ca, cb = self.chassis[order[cp.towing]], self.chassis[order[cp.towed]]
            wa, pa = self._rows(ca, cp.x_towing)
            wb, pb = self._rows(cb, cp.x_towed)
            dw, dphi = wb - wa, pb - pa
            if cp.kind != "drawbar" or not cp.hinged_at_towed:
                K_el += PENALTY * np.outer(dw, dw)
            if cp.kind == "turntable":
                ds = self._slope(cb) - self._slope(ca)
                K_el += PENALTY * np.outer(ds, ds)
                K_el += PENALTY * np.outer(dphi, dphi)
            elif cp.kind == "fifth_wheel":
                self.elements.append(
                    Element(dphi, _lash_law(cp.roll_stiffness, math.radians(cp.lash_deg)))
                )
            elif cp.roll_stiffness is not None:
                K_el += cp.roll_stiffness * np.outer(dphi, dphi)
        # suspended modules: 6 DOFs each after the axles' (displacement and small rotation
        # relative to the chassis body at the mount, about the mount point, chassis axes)
        self.module_dofs = []
        for j, (i, mod) in enumerate(self.modules):
            r0 = start + 2 * n_axle + 6 * j
            self.module_dofs.append(r0)
            arm = mod.mass * G * mod.cg[2]  # roll feedback of the module on its mounts
            for sp in mod.springs:
                row = _point_rows(sp.at, r0, n)[sp.axis]
                if sp.law is not None:  # compression: the module moving down at the spring
                    self.elements.append(Element(-row, sp.law))
                else:
                    K_el += sp.rate * np.outer(row, row)
                    F_grav += sp.preload * row
                arm -= sp.preload * sp.at[2]
            K_el[r0 + 3, r0 + 3] += mod.roll_stiffness
            d = _point_rows(mod.cg, r0, n)
            F_grav += -mod.mass * G * d[2]
            F_lat += -mod.mass * d[1]
            # its weight on the rolled chassis (m g φ δy) and its own rotation (pitch too)
            _, phi_row = self._rows(self.chassis[i], mod.station)
            K_geo += mod.mass * G * (np.outer(phi_row, d[1]) + np.outer(d[1], phi_row))
            K_geo[r0 + 3, r0 + 3] -= arm
            K_geo[r0 + 4, r0 + 4] -= arm
        # symmetric (reciprocity; the feedback is conservative): the model has an energy
        self.K_el, self.K_geo = 0.5 * (K_el + K_el.T), 0.5 * (K_geo + K_geo.T)
        self.F_grav, self.F_lat, self.F_lat_g = F_grav, F_lat, F_lat_g
        self.A = np.array([e.a for e in self.elements])
        self.weight = self.static.weight

    def _rows(self, ch: _Chassis, x: float) -> tuple[np.ndarray, np.ndarray]:
        w, phi = ch.rows(x)
        return ch.embed(w), ch.embed(phi)

    def _slope(self, ch: _Chassis) -> np.ndarray:
        return ch.embed(ch.slope_row())

    # -- solving

    def system(self, ay: float, gv: float = G) -> tuple[np.ndarray, np.ndarray]:
        """Stiffness and loads at lateral acceleration ``ay`` and vertical gravity ``gv``
        (m/s²). The feedback inside a beam is taken linear in ``gv``: exact at G (a turn),
        first order on a tilt table."""
        K = self.K_el + (gv / G) * self.K_geo
        F = (gv / G) * self.F_grav + ay * (self.F_lat + (gv / G - 1.0) * self.F_lat_g)
        return K, F

    def forces(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Element forces and slopes at q."""
        delta = self.A @ q
        out = np.array([e.law(d) for e, d in zip(self.elements, delta, strict=True)])
        return out[:, 0], out[:, 1]

    def solve(
        self, ay: float, gv: float = G, q0: np.ndarray | None = None, max_iter: int = 300
    ) -> np.ndarray:
        """The stable equilibrium at lateral acceleration ``ay`` (m/s²) and vertical gravity
        ``gv`` (m/s²), by Newton's method from ``q0`` (None: the static state, which is
        returned as it is at a_y = 0); :class:`SteadyStateError` if there is none
        (rollover) or the iteration does not settle."""
        K, F = self.system(ay, gv)
        tol = 1e-9 * self.weight
        if (
            q0 is None
            and ay == 0.0
            and gv == G
            and np.max(np.abs(F - self.A.T @ self.forces(np.zeros(self.n))[0])) <= tol
        ):
            # the design state itself (a top-heavy unit in coupling lash may hold it only
            # as an unstable equilibrium, leaning either way at the slightest a_y)
            return np.zeros(self.n)
        q = np.zeros(self.n) if q0 is None else q0.copy()
        for _ in range(max_iter):
            f, k = self.forces(q)
            r = F - K @ q - self.A.T @ f
            J = K + self.A.T @ (k[:, None] * self.A)
            L = np.empty_like(J)
            if cholesky(J, L):
                if np.max(np.abs(r)) <= tol:
                    return q
                dq = cholesky_solve(L, r)
            else:  # not convex here: descend the energy with the curvature's magnitude
                lam, V = np.linalg.eigh(J)
                dq = V @ ((V.T @ r) / np.maximum(np.abs(lam), 1.0))
            dq *= min(1.0, MAX_STEP / max(np.max(np.abs(dq)), 1e-300))
            q = self._descend(q, dq, r, ay, gv)
            if not np.all(np.isfinite(q)) or np.max(np.abs(q)) > 1.0:
                break
        raise SteadyStateError(
            f"no stable equilibrium at a_y = {ay / G:.4f} g (g_z = {gv:.3f} m/s²): "
            "the combination rolls over (its roll stiffness is exhausted)"
        )

    def energy(self, q: np.ndarray, ay: float, gv: float = G) -> float:
        """Total potential (J) whose minimum is the stable equilibrium: −r is its gradient."""
        K, F = self.system(ay, gv)
        delta = self.A @ q
        springs = sum(e.law.energy(d) for e, d in zip(self.elements, delta, strict=True))
        return float(0.5 * q @ K @ q - F @ q + springs)

    def _descend(self, q, dq, r, ay, gv):
        """Backtrack along ``dq`` until the energy falls enough (Armijo)."""
        e0 = self.energy(q, ay, gv)
        slope = -float(r @ dq)
        t = 1.0
        for _ in range(30):
            qn = q + t * dq
            if self.energy(qn, ay, gv) <= e0 + 1e-4 * t * slope:
                return qn
            t *= 0.5
        return q + t * dq


@njit(cache=True)
def cholesky(J, L):
    """L Lᵀ = J in ``L`` (lower); False if J is not positive definite. Compiled: LAPACK
    through NumPy costs more than the whole factorisation at these sizes."""
    n = J.shape[0]
    L[:, :] = 0.0
    for j in range(n):
        d = J[j, j]
        for k in range(j):
            d -= L[j, k] * L[j, k]
        if not d > 0.0:
            return False
        L[j, j] = np.sqrt(d)
        for i in range(j + 1, n):
            v = J[i, j]
            for k in range(j):
                v -= L[i, k] * L[j, k]
            L[i, j] = v / L[j, j]
    return True


@njit(cache=True)
def cholesky_solve(L, b):
    """x with L Lᵀ x = b."""
    n = b.shape[0]
    y = np.empty(n)
    for i in range(n):
        v = b[i]
        for k in range(i):
            v -= L[i, k] * y[k]
        y[i] = v / L[i, i]
    x = np.empty(n)
    for i in range(n - 1, -1, -1):
        v = y[i]
        for k in range(i + 1, n):
            v -= L[k, i] * x[k]
        x[i] = v / L[i, i]
    return x


MAX_STEP = 0.01
"""m or rad: the largest change of any DOF in one Newton step (a trust region: the lash of
a coupling or a lifted wheel can make the tangent system nearly singular)."""


PIECE = 0.5
"""m, the longest piece a distributed mass is cut into (its roll-axis arm is taken at the
piece's centre)."""


def _pieces(x0: float, x1: float, cuts: np.ndarray) -> np.ndarray:
    """Edges cutting [x0, x1] at ``cuts`` and into pieces no longer than :data:`PIECE`."""
    inner = cuts[(cuts > x0) & (cuts < x1)]
    edges = np.unique(np.concatenate(([x0, x1], inner)))
    out = [edges[:1]]
    for a, b in itertools.pairwise(edges):
        out.append(np.linspace(a, b, math.ceil((b - a) / PIECE) + 1)[1:])
    return np.concatenate(out)


def _sprung_masses(u: Unit, cuts: np.ndarray) -> list[tuple[float, float, float, float, float]]:
    """The sprung mass of a unit as (x0, x1, kg, y, z): the frame's line mass, and every
    mass item of :func:`bodies` after the frame rows (equipment, payload, cabin, drive-line).
    An equipment or payload item is spread uniformly over :func:`item_length` about its CG
    (a box over its length; one given by its inertia over the bar of its second moment
    along x), as the time simulation shares it between lumped bodies
    (:func:`~truckdyn.assemble.statics.split_item`); pieces beyond the chassis ends keep
    their mass at the end. The cabin and the drive-line are points (they load the chassis
    through their mounts)."""
    c = u.chassis
    out = []
    n_frame = 0
    for x0, x1, q in Piecewise.of(c.mass_per_length).spans(0.0, c.length):
        if q * (x1 - x0) > 0.0:
            n_frame += 1
            e = _pieces(x0, x1, cuts)
            out += [
                (a, b, q * (b - a), 0.0, c.neutral_axis_height) for a, b in itertools.pairwise(e)
            ]
    items = [i.name for i in (*u.masses, *u.payload) if i.mass > 0.0]
    for k, b in enumerate(bodies(u)[n_frame:]):
        if not b.sprung:
            continue
        x, y, z = b.at
        half = 0.5 * item_length(b) if k < len(items) else 0.0
        if half <= 0.0:
            out.append((x, x, b.mass, y, z))
            continue
        e = _pieces(x - half, x + half, cuts)
        out += [
            (
                min(max(a, 0.0), c.length),
                min(max(bb, 0.0), c.length),
                b.mass * (bb - a) / (2 * half),
                y,
                z,
            )
            for a, bb in itertools.pairwise(e)
        ]
    return out


# ---------------------------------------------------------------------------- results


@dataclass
class UnitResult:
    """Roll (rad) and vertical displacement (m, from the static laden state for rigid and
    lumped chassis; the beam's deflection on its mounts) at ``stations`` (m from the
    chassis front end)."""

    name: str
    kind: str
    stations: np.ndarray
    roll: np.ndarray
    vertical: np.ndarray
    suspension_x: np.ndarray
    suspension_roll: np.ndarray  # chassis roll at each axle (rad)
    axle_roll: np.ndarray  # each axle's roll on its tyres (rad)
    modules: dict[str, np.ndarray] = field(default_factory=dict)
    """Each suspended module's (ux, uy, uz, θx, θy, θz) relative to the chassis at its mount
    (m, rad; chassis axes, x forward, about the mount point): θx its roll on its mounts."""

    @property
    def twist(self) -> float:
        """Front roll − rear roll (rad)."""
        return float(self.roll[0] - self.roll[-1])


@dataclass
class AxleResult:
    unit: str
    axle: str
    fz_left: float
    fz_right: float

    @property
    def ltr(self) -> float:
        """Load transfer ratio (right − left) / (right + left) (docs/standards.md)."""
        return (self.fz_right - self.fz_left) / (self.fz_right + self.fz_left)


@dataclass
class SteadyResult:
    """The equilibrium of a steady turn: per unit roll along its chassis, per axle the tyre
    loads. ``roll(unit, stations)`` and ``axle_loads()`` give plain arrays (for comparing
    with other solvers)."""

    ay: float
    gv: float
    units: list[UnitResult]
    axles: list[AxleResult]
    q: np.ndarray = field(repr=False)
    model: SteadyModel = field(repr=False)

    def unit(self, name: str) -> UnitResult:
        for u in self.units:
            if u.name == name:
                return u
        raise KeyError(f"unknown unit {name!r}; units are: {', '.join(u.name for u in self.units)}")

    def roll(self, unit: str, stations) -> np.ndarray:
        """Roll (rad) of ``unit``'s chassis at ``stations`` (m from its front end)."""
        i = [u.name for u in self.units].index(self.unit(unit).name)
        ch = self.model.chassis[i]
        st = np.asarray(stations, dtype=float)
        return np.asarray(ch.fields(self.q, st, self.gv, self.ay)["roll"], dtype=float)

    def axle_loads(self) -> np.ndarray:
        """(n_axles, 2) array of [fz_left, fz_right] (N), axles in unit order, front to rear."""
        return np.array([[a.fz_left, a.fz_right] for a in self.axles])

    def ltr(self) -> np.ndarray:
        return np.array([a.ltr for a in self.axles])

    def to_dict(self) -> dict:
        """The JSON form of ``truckdyn steady``."""
        return {
            "ay_g": self.ay / G,
            "units": [
                {
                    "name": u.name,
                    "stations": u.stations.tolist(),
                    "roll_deg": np.degrees(u.roll).tolist(),
                    "twist_deg": math.degrees(u.twist),
                }
                for u in self.units
            ],
            "axles": [
                {
                    "unit": a.unit,
                    "axle": a.axle,
                    "fz_left": a.fz_left,
                    "fz_right": a.fz_right,
                    "ltr": a.ltr,
                }
                for a in self.axles
            ],
        }


def stations_of(unit: Unit, step: float = 0.5) -> np.ndarray:
    """Report stations: every ``step`` m from the front end to the rear end, inclusive."""
    n = max(2, math.ceil(unit.chassis.length / step) + 1)
    return np.linspace(0.0, unit.chassis.length, n)


def result_of(
    model: SteadyModel, q: np.ndarray, ay: float, gv: float = G, fields: bool = True
) -> SteadyResult:
    """The equilibrium ``q`` in engineering terms (``fields``: roll along every chassis)."""
    f, _ = model.forces(q)
    axles = []
    for ref in model.axles:
        ft = f[ref.tyres]
        u = model.combination.units[ref.unit]
        axles.append(
            AxleResult(
                u.name,
                ref.axle.name,
                float(ft[ref.tyre_y > 0].sum()),
                float(ft[ref.tyre_y < 0].sum()),
            )
        )
    units = []
    for i, (u, ch) in enumerate(zip(model.combination.units, model.chassis, strict=True)):
        st = stations_of(u) if fields else np.array([0.0, u.chassis.length])
        fl = ch.fields(q, st, gv, ay)
        refs = [r for r in model.axles if r.unit == i]
        xs = np.array([r.axle.x for r in refs])
        units.append(
            UnitResult(
                u.name,
                u.chassis.kind,
                st,
                np.asarray(fl["roll"], float),
                np.asarray(fl["vertical"], float),
                xs,
                np.asarray(ch.fields(q, xs, gv, ay)["roll"], float),
                np.array([q[r.roll_dof] for r in refs]),
                {
                    mod.name: q[r0 : r0 + 6].copy()
                    for (j, mod), r0 in zip(model.modules, model.module_dofs, strict=True)
                    if j == i
                },
            )
        )
    return SteadyResult(ay, gv, units, axles, q, model)


def steady_state(
    c: Combination,
    ay: float | None = None,
    *,
    radius: float | None = None,
    speed: float | None = None,
    model: SteadyModel | None = None,
) -> SteadyResult:
    """Equilibrium of ``c`` in a steady turn at lateral acceleration ``ay`` (m/s², positive
    left), or at ``speed`` (m/s) on ``radius`` (m, positive left): a_y = v²/R."""
    if (ay is None) == (radius is None or speed is None):
        raise ValueError("give either ay, or radius and speed")
    if ay is None:
        if radius == 0.0:
            raise ValueError("radius: must not be zero")
        ay = speed**2 / radius
    if not math.isfinite(ay):
        raise ValueError(f"ay: must be finite, got {ay}")
    model = model or SteadyModel(c)
    return result_of(model, ramp(model, ay), ay)


RAMP_STEP = 0.05 * G
"""m/s², the a_y step of the continuation that reaches a steady state from the static one."""


def ramp(model: SteadyModel, ay: float, gv: float = G) -> np.ndarray:
    """The equilibrium at ``ay``, reached from the static state in steps of
    :data:`RAMP_STEP` (each Newton solve starts from the last equilibrium)."""
    q = None
    n = max(1, math.ceil(abs(ay) / RAMP_STEP))
    for a in np.linspace(0.0, ay, n + 1)[1:]:
        q = model.solve(float(a), gv, q)
    return q
