"""The steady vehicle: a combination's static laden state and its stiffness, compiled from
the quantities :mod:`truckdyn.assemble.statics` gives the time simulation."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from truckdyn.assemble.statics import (
    LateralShares,
    StaticLoads,
    lateral_shares,
    spring_loads,
    static_axle_loads,
)
from truckdyn.constants import G
from truckdyn.describe.vehicle import Axle, Combination

from . import modules
from .chassis import BodyChassis, CondensedBeam, SteadyChassis
from .laws import Law, lash_law, spring_law, suspension_law, tyre_law
from .loads import chassis_loads
from .modules import point_rows

PENALTY = 1.0e12
"""N/m, N m/rad: the stiffness that stands for a rigid link in a coupling."""


@dataclass(frozen=True)
class Element:
    """A non-linear element: compression δ = a·q, force law f(δ); generalized force −a f."""

    a: np.ndarray
    law: Law


@dataclass
class AxleRef:
    """Where an axle's DOFs, tyres and springs are in the steady vehicle."""

    unit: int
    axle: Axle
    roll_dof: int
    tyres: list[int]  # element indices
    tyre_y: np.ndarray


class SteadyVehicle:
    """A combination compiled for steady states (docs/physics.md, steady-state turning).

    The static laden state of the vehicle file (every spring at its design position, tyre and
    spring loads those of :func:`~truckdyn.assemble.statics.static_axle_loads`, equal shares
    within axle groups) plus the increments a steady lateral acceleration ``a_y`` (m/s², ISO
    y: positive = left turn, the vehicle rolls right side down) causes. Small angles; SI
    units; roll positive right side down. Its DOFs ``q``: each unit's chassis
    (:mod:`.chassis`), heave and roll of every axle, 6 per suspended module
    (:mod:`.modules`).

    Per axle: a rigid beam axle on its tyres (the vertical law of the ``.tir`` file, no
    tension: lift-off), two springs at ``±spring_spacing/2`` (linear or table, with the bump
    and rebound stops) and the anti-roll stiffness between chassis and axle roll. Air
    springs (with levelling) of an axle group share their load side by side, as the time
    simulation's interconnected springs do: each member's spring law acts on the mean
    compression of the group's springs on that side, its preload and stops on its own.

    Lateral forces: each unit's lateral inertia is carried by its axles and couplings as the
    vertical load is (:func:`~truckdyn.assemble.statics.lateral_shares`). The force from an
    axle acts on the chassis at the axle's roll centre, a coupling's at its height. Roll
    feedback: every chassis rolls about the neutral axis, where the lumped torsion joints
    are and the beam twists: a mass at height z adds ``m g (z − z_na) φ``, the load an
    axle's roll centre (height h) carries into the chassis ``−W (h − z_na) φ``, a
    coupling's load likewise at its height; the load a pivot carries adds ``W h φ_axle`` to
    its axle. The feedback is linear and enters the system as a negative stiffness
    (``K_geo``). Couplings: vertical link (and pitch for a turntable) as a stiff penalty;
    roll through the fifth wheel's stiffness with its lash (free within ±``lash_deg``), a
    turntable rigid in roll, a drawbar free in roll unless it has a ``roll_stiffness``.

    Its potential energy (:meth:`energy`; the stiffness matrices are symmetric, the laws
    integrable) is minimal at the stable equilibrium :func:`~truckdyn.steady.solve.equilibrium`
    finds. ``suspended_modules``: the cabin and the drive-line on their own mounts (as the
    time simulation has them); False: rigid on the chassis.

    Not modelled: the articulation angle (a large-radius turn: axles square to the
    chassis), tyre slip (the lateral forces are shared as the loads are, not by the axles'
    slip angles: in a turn a tridem's rear axle carries more than its front one, see
    ``tests/steady/test_steady_vs_dynamic.py``), tyre friction limits, tyre lateral
    compliance, and spring geometry beyond the roll centre."""

    def __init__(self, c: Combination, suspended_modules: bool = True):
        self.combination = c
        self.static: StaticLoads = static_axle_loads(c)
        self.lateral: LateralShares = lateral_shares(c)
        order = {u.name: i for i, u in enumerate(c.units)}
        static_axles = {(a.unit, a.axle): a for a in self.static.axles}
        grav, lat = chassis_loads(c, self.static, self.lateral)
        # chassis DOFs
        self.chassis: list[SteadyChassis] = []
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
                pre[m] += sum(spring_loads(a, sa))
            pivots = [
                (
                    a.x,
                    a.suspension.roll_centre_height,
                    sum(spring_loads(a, static_axles[(u.name, a.name)])),
                )
                for a in u.axles
            ]
            kind = CondensedBeam if u.chassis.kind == "beam" else BodyChassis
            ch = kind(u, mounts, grav[i], lat[i], pre, start, pivots)
            self.chassis.append(ch)
            start += ch.n
        # axle DOFs and elements
        self.axles: list[AxleRef] = []
        self.elements: list[Element] = []
        n_axle = sum(len(u.axles) for u in c.units)
        self.modules = [
            (i, m)
            for i, u in enumerate(c.units)
            for m in modules.suspended_modules(u)
            if suspended_modules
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
                    self.elements.append(Element(e, tyre_law(a, per_tyre, tyre_cache)))
                ref.tyre_y = np.array(ys)
                # springs (in a load-sharing group: the preload and the stops on each
                # member's own compression, the spring law on the group side's mean)
                preload, _ = spring_loads(a, sa)  # symmetric: the left side's for both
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
                        self.elements.append(Element(e, suspension_law(a, preload)))
                        continue
                    self.elements.append(
                        Element(e, spring_law(sp.spring, sp.bump_stops, preload, spring_part=0.0))
                    )
                    shared.setdefault((i, group, side), []).append((e, a))
                # anti-roll stiffness between chassis and axle roll
                e = phi_row.copy()
                e[rd] -= 1.0
                K_el += a.suspension.anti_roll_stiffness * np.outer(e, e)
                # the axle's own loads and the feedback of what it carries
                h = a.suspension.roll_centre_height
                F_grav[zd] += -a.unsprung_mass * G
                F_lat[rd] += (
                    self.lateral.axles[i][k] - a.unsprung_mass
                ) * h + a.unsprung_mass * a.z
                K_geo[rd, rd] -= sum(spring_loads(a, sa)) * h + a.unsprung_mass * G * a.z
                self.axles.append(ref)
        for members in shared.values():  # each member's spring law on the mean compression
            laws = [
                spring_law(a.suspension.spring, a.suspension.bump_stops, 0.0, stop_part=0.0)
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
                    Element(dphi, lash_law(cp.roll_stiffness, math.radians(cp.lash_deg)))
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
                row = point_rows(sp.at, r0, n)[sp.axis]
                if sp.law is not None:  # compression: the module moving down at the spring
                    self.elements.append(Element(-row, sp.law))
                else:
                    K_el += sp.rate * np.outer(row, row)
                    F_grav += sp.preload * row
                arm -= sp.preload * sp.at[2]
            K_el[r0 + 3, r0 + 3] += mod.roll_stiffness
            d = point_rows(mod.cg, r0, n)
            F_grav += -mod.mass * G * d[2]
            F_lat += -mod.mass * d[1]
            # its weight on the rolled chassis (m g φ δy) and its own rotation (pitch too)
            _, phi_row = self._rows(self.chassis[i], mod.station)
            K_geo += mod.mass * G * (np.outer(phi_row, d[1]) + np.outer(d[1], phi_row))
            K_geo[r0 + 3, r0 + 3] -= arm
            K_geo[r0 + 4, r0 + 4] -= arm
        # symmetric (reciprocity; the feedback is conservative): the vehicle has an energy
        self.K_el, self.K_geo = 0.5 * (K_el + K_el.T), 0.5 * (K_geo + K_geo.T)
        self.F_grav, self.F_lat, self.F_lat_g = F_grav, F_lat, F_lat_g
        self.A = np.array([e.a for e in self.elements])
        self.weight = self.static.weight

    def _rows(self, ch: SteadyChassis, x: float) -> tuple[np.ndarray, np.ndarray]:
        w, phi = ch.rows(x)
        return ch.embed(w), ch.embed(phi)

    def _slope(self, ch: SteadyChassis) -> np.ndarray:
        return ch.embed(ch.slope_row())

    # -- its system, forces and energy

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

    def energy(self, q: np.ndarray, ay: float, gv: float = G) -> float:
        """Total potential (J) whose minimum is the stable equilibrium: −r is its gradient."""
        K, F = self.system(ay, gv)
        delta = self.A @ q
        springs = sum(e.law.energy(d) for e, d in zip(self.elements, delta, strict=True))
        return float(0.5 * q @ K @ q - F @ q + springs)
