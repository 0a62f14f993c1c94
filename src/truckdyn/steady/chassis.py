"""A unit's chassis in the steady vehicle: rigid or lumped bodies, or the beam condensed onto
its mounts (docs/physics.md, steady-state turning)."""

from __future__ import annotations

import numpy as np

from truckdyn.assemble.statics import lumped_joint_stiffness, lumped_splits
from truckdyn.chassis.beam import BeamChassis
from truckdyn.chassis.values import PointLoad, Support, UniformLoad
from truckdyn.constants import G
from truckdyn.describe.files import SpecError
from truckdyn.describe.vehicle import Unit

from .loads import ChassisLoad


class SteadyChassis:
    """One unit's chassis in the steady vehicle: its ``n`` DOFs from ``start`` in q, the rows
    mapping them to vertical displacement and roll at a station, its stiffness (``K_el``
    elastic, ``K_geo`` roll feedback at G) and generalized loads (``F_grav`` at G, ``F_lat``
    per m/s² of a_y with gravity G, ``F_lat_g`` the part of it the roll feedback adds)."""

    def __init__(
        self,
        unit: Unit,
        mounts: np.ndarray,
        grav: list[ChassisLoad],
        lat: list[ChassisLoad],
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
        self.n_total = 0  # set by the vehicle once every DOF is counted

    def embed(self, local: np.ndarray) -> np.ndarray:
        """A row over this chassis's DOFs as a row over the vehicle's q."""
        out = np.zeros(self.n_total)
        out[self.start : self.start + self.n] = local
        return out


class BodyChassis(SteadyChassis):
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


class CondensedBeam(SteadyChassis):
    """Beam chassis condensed onto its mounts: DOFs (w, φ) at each mount station.

    Its sections twist about the neutral axis. The roll feedback of every weight (a couple
    ``−(z − z_na) f_z φ(x)`` at the centre of its piece, pieces no longer than
    :data:`~truckdyn.steady.loads.PIECE`) is solved exactly: the twist each feedback couple
    causes between the rigid mounts is an influence matrix A, and the couples c of a load
    case solve (I − diag(k) A) c = diag(k) φ₀ (φ₀ the twist without feedback), a linear
    system with no iteration to diverge. The loads the axles' roll centres carry add their feedback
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
        fixed = self._beam(np.zeros(self.n))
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

    def _beam(self, u: np.ndarray) -> BeamChassis:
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
                out.append(beam_load(it, it.fz * gravity, 0.0, it.z))
        for it in self.lat:
            if lateral:
                out.append(beam_load(it, 0.0, it.fy * lateral, it.z))
        return out

    def _feedback(self, u, gravity: float, lateral: float):
        """The solve without feedback and the feedback couples c [N m] at ``fb_x``."""
        d = self._beam(u).solve(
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
        d = self._beam(u).solve(
            self.loads(gv / G, ay) + couples, roll_feedback=False, stations=stations
        )
        return {"vertical": d.vertical_deflection, "roll": d.twist}


def beam_load(it: ChassisLoad, fz: float, fy: float, z: float):
    span = it.x1 - it.x0
    if span > 0.0:
        return UniformLoad(it.x0, it.x1, qz=fz / span, qy=fy / span, y=it.y, z=z)
    return PointLoad(it.x, fz=fz, fy=fy, y=it.y, z=z)
