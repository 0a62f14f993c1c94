"""A vehicle file assembled into one compiled model: the tree, its force elements, and the
names that say what is what; its static equilibrium and natural frequencies.

    vm = build_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    eq = vm.equilibrium()                    # preloaded start: q, element states, tyre loads
    info = vehicle_info(vm)                  # dof, masses, static axle loads, modes
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from truckdyn.assemble.statics import StaticLoads, static_axle_loads
from truckdyn.constants import G
from truckdyn.describe.files import SolveError, SpecError
from truckdyn.describe.vehicle import Combination, load_vehicle
from truckdyn.multibody import Model, modes, static_equilibrium
from truckdyn.multibody.model import Data
from truckdyn.road import Road, build_road
from truckdyn.tyres import radii
from truckdyn.tyres.model import TyreModel

from . import kernel
from .beam_build import build_beam_arrays
from .beam_kernel import BeamArrays, beam_step
from .builder import VehicleBuilder
from .chassis import ChassisBodies, add_chassis
from .couplings import add_towed, removed_masses
from .elements import TY_FZ, ElementArrays
from .modules import add_axle, add_cabin, add_driveline, check_tyres, unsprung_check

FLAT = build_road(Road())
"""A flat road at z = 0 with friction 1, where equilibria are found."""


@dataclass(frozen=True)
class AxleTyres:
    """Which tyres (indices into the model's tyres) stand under an axle's left and right."""

    unit: str
    axle: str
    left: tuple[int, ...]
    right: tuple[int, ...]


@dataclass(frozen=True)
class UnitInfo:
    """A unit's name, whole mass [kg] (axles and modules included), chassis kind and bodies."""

    name: str
    mass: float
    chassis: ChassisBodies


@dataclass(frozen=True, eq=False)
class VehicleModel:
    """The compiled vehicle: ``tree`` (the multibody tree), ``elements`` (force-element arrays),
    element and tyre names, the units and axles, and the hand-calculated static loads."""

    combination: Combination
    tree: Model
    elements: ElementArrays
    beams: BeamArrays
    strut_names: tuple[str, ...]
    tyre_names: tuple[str, ...]
    tyre_models: tuple[TyreModel, ...]  # per tyre, as read from its file
    units: tuple[UnitInfo, ...]
    axles: tuple[AxleTyres, ...]
    static_loads: StaticLoads
    origins: dict[str, np.ndarray]
    unit_x: dict[str, float]
    _memo: dict = field(default_factory=dict, repr=False)  # equilibria, input hashes

    def local(self, body: str, unit: str, s: float, y: float, z: float) -> np.ndarray:
        """The unit point (station s, y, z) in ``body``'s frame (design pose)."""
        return np.array([self.unit_x[unit] - s, y, z]) - self.origins[body]

    @property
    def dof(self) -> int:
        """Degrees of freedom."""
        return self.tree.nv

    @property
    def total_mass(self) -> float:
        """kg."""
        return float(self.tree.arrays.mass.sum())

    def new_work(self) -> kernel.Work:
        """Fresh force-element states and inputs (levelling offsets, tyre deflections 0), on
        a flat road."""
        return kernel.new_work(
            self.tree.nb,
            self.tree.nv,
            len(self.strut_names),
            len(self.tyre_names),
            self.beams,
            FLAT,
        )

    def system(self, work: kernel.Work | None = None) -> VehicleDynamics:
        """The vehicle as a :class:`truckdyn.multibody.Dynamics` (for equilibrium, modes)."""
        return VehicleDynamics(self, self.new_work() if work is None else work)

    def start_pose(self) -> np.ndarray:
        """The design pose with every axle where its tyres carry their static loads: an
        axle whose file height ``z`` is not its tyres' loaded radius there starts moved by
        the difference (the equilibrium then lifts the chassis to meet it)."""
        q = self.tree.rest_q()
        by_axle = {(a.unit, a.axle): a for a in self.static_loads.axles}
        units = {u.name: u for u in self.combination.units}
        for a in self.axles:
            spec = next(x for x in units[a.unit].axles if x.name == a.axle)
            per_tyre = by_axle[(a.unit, a.axle)].fz_left / len(a.left)
            rl = float(radii(self.tyre_models[a.left[0]], per_tyre)["rl"][0])
            q[self.tree.q_slice(f"{a.unit}.{a.axle}").start] = rl - spec.z
        return q

    def equilibrium(self, tol: float = 1e-9, max_rounds: int = 30) -> Equilibrium:
        """The static equilibrium from :meth:`start_pose`, with the tyre loads there. With
        beam chassis: alternately the tree's equilibrium on the deformed chassis and the
        beam's deformation under its loads, until the mounts move less than 1e-9 m.
        Worked out once per model and tolerance and kept: copy its arrays before changing
        them (``kernel.copy_work``), as a run does."""
        key = (tol, max_rounds)
        if key not in self._memo:
            self._memo[key] = self._equilibrium(tol, max_rounds)
        return self._memo[key]

    def input_hashes(self) -> dict[str, str]:
        """SHA-256 of the resolved vehicle (includes followed) and of each tyre file, worked
        out once."""
        if "hashes" not in self._memo:
            c = self.combination
            out = {"vehicle": hashlib.sha256(c.model_dump_json().encode()).hexdigest()}
            for path in sorted({str(a.tyre.path) for u in c.units for a in u.axles}):
                out[path] = hashlib.sha256(Path(path).read_bytes()).hexdigest()
            self._memo["hashes"] = out
        return self._memo["hashes"]

    def _equilibrium(self, tol: float, max_rounds: int) -> Equilibrium:
        system = self.system()
        q = self.start_pose()
        zero, qdd = np.zeros(self.dof), np.zeros(self.dof)
        mount = system.work.beam.mount
        for _ in range(max_rounds):
            try:
                eq = static_equilibrium(self.tree, q, tol=tol, system=system)
            except RuntimeError as err:
                raise SolveError(f"{self.combination.source}: {err}") from None
            q = eq.q
            system.accelerations(q, zero, np.empty(self.dof))
            before = mount.copy()
            system.beam_step(q, zero, qdd, force=True)
            if np.abs(mount - before).max(initial=0.0) < 1e-9:
                system.accelerations(q, zero, np.empty(self.dof))
                return Equilibrium(q, system.work, eq.max_acceleration, eq.iterations)
        raise SolveError(
            f"{self.combination.source}: the beam chassis' deformation does not settle at "
            f"rest after {max_rounds} rounds (mounts still move "
            f"{np.abs(mount - before).max():.3g} m); check EI and GJ"
        )


@dataclass(frozen=True, eq=False)
class Equilibrium:
    """Static equilibrium: coordinates ``q``, force-element ``work`` evaluated there (tyre
    loads in ``work.tyres[:, TY_FZ]``), the largest joint acceleration left and iterations."""

    q: np.ndarray
    work: kernel.Work
    max_acceleration: float
    iterations: int

    def tyre_loads(self) -> np.ndarray:
        """Vertical tyre forces [N], in the model's tyre order."""
        return self.work.tyres[:, TY_FZ].copy()


class VehicleDynamics:
    """The compiled vehicle as accelerations and static imbalance of the tree's q, v."""

    def __init__(self, vm: VehicleModel, work: kernel.Work) -> None:
        self.model = vm.tree
        self.vehicle = vm
        self.work = work
        self._m, self._ea = vm.tree.arrays, vm.elements
        self._d: Data = vm.tree.new_data()

    def accelerations(self, q: np.ndarray, v: np.ndarray, out: np.ndarray) -> None:
        kernel.accelerations(self._m, self._ea, self._d, q, v, self.work, out)

    def residual(self, q: np.ndarray, out: np.ndarray) -> None:
        kernel.static_residual(self._m, self._ea, self._d, q, self.work, out)

    def beam_step(self, q: np.ndarray, v: np.ndarray, qdd: np.ndarray, force: bool) -> bool:
        """The beam chassis' step after :meth:`accelerations` at (q, v) (see
        :mod:`.beam_kernel`)."""
        x = self.work
        return beam_step(
            self._m,
            self.vehicle.beams,
            self._ea,
            self._d,
            q,
            v,
            qdd,
            x.strut_points,
            x.strut_force,
            self._d.fext,
            x.beam,
            force,
        )


def build_vehicle(source: str | Path | Combination) -> VehicleModel:
    """Assembles a vehicle file (or a loaded :class:`Combination`) into a :class:`VehicleModel`.
    Raises :class:`SpecError` naming the file and the key when it cannot be built."""
    c = source if isinstance(source, Combination) else load_vehicle(source)
    check_tyres(c)
    loads = static_axle_loads(c)
    by_axle = {(a.unit, a.axle): a for a in loads.axles}
    units = {u.name: u for u in c.units}
    removed: dict[str, list] = {u.name: [] for u in c.units}
    for cp in c.couplings:
        for name, bodies in removed_masses(cp, units[cp.towing], units[cp.towed]).items():
            removed[name].extend(bodies)
    towed_by = {cp.towed: cp for cp in c.couplings}
    vb = VehicleBuilder()
    chassis: dict[str, ChassisBodies] = {}
    axles = []
    for u in c.units:
        if u.name in towed_by:
            cp = towed_by[u.name]
            chassis[u.name] = add_towed(vb, cp, chassis[cp.towing], u, removed[u.name])
        else:
            vb.unit_x[u.name] = 0.0
            at = vb.world(u.name, 0.0, 0.0, u.chassis.neutral_axis_height)
            chassis[u.name] = add_chassis(vb, u, "world", "free", at, removed[u.name])
        ch = chassis[u.name]
        if u.cabin is not None:
            add_cabin(vb, u.name, u.cabin, ch.body_at(u.cabin.mount[0]))
        if u.driveline is not None:
            add_driveline(vb, u.name, u.driveline, ch.body_at(u.driveline.mount[0]))
        group_of = {n: g.name for g in u.axle_groups for n in g.axles}
        for a in u.axles:
            load = by_axle[(u.name, a.name)]
            unsprung_check(a, load, u.name)
            first = len(vb.tyres)
            add_axle(vb, u.name, a, ch.body_at(a.x), load, group_of.get(a.name))
            sides = [t.side for t in vb.tyres[first:]]
            axles.append(
                AxleTyres(
                    u.name,
                    a.name,
                    tuple(first + i for i, s in enumerate(sides) if s == "left"),
                    tuple(first + i for i, s in enumerate(sides) if s == "right"),
                )
            )
    model, ea = vb.build()
    beams = build_beam_arrays(vb, model, ea, c, chassis, removed)
    masses = model.arrays.mass
    unit_mass = {u.name: 0.0 for u in c.units}
    for i, b in enumerate(vb.bodies):
        unit_mass[vb.body_unit[b]] += masses[i]
    weight = float(masses.sum()) * G
    if abs(weight - loads.weight) > 1e-9 * loads.weight:
        raise SpecError(
            f"{c.source}: assembled weight {weight:.6g} N differs from the file's "
            f"{loads.weight:.6g} N (an assembly defect)"
        )
    return VehicleModel(
        combination=c, tree=model, elements=ea, beams=beams,
        strut_names=tuple(s.name for s in vb.struts),
        tyre_names=tuple(t.name for t in vb.tyres),
        tyre_models=tuple(t.model for t in vb.tyres),
        units=tuple(UnitInfo(u.name, unit_mass[u.name], chassis[u.name]) for u in c.units),
        axles=tuple(axles), static_loads=loads, origins=dict(vb.origin), unit_x=dict(vb.unit_x),
    )  # fmt: skip


MIN_MODE_HZ = 0.01
"""Hz: slower 'modes' are rigid-body motions the linearisation resolves as tiny numbers."""


def vehicle_info(vm: VehicleModel, eq: Equilibrium | None = None) -> dict:
    """DOF, masses, static axle loads (tyre forces at the equilibrium, N) and the natural
    frequencies about it above :data:`MIN_MODE_HZ`, lowest first (the keys of ``truckdyn
    vehicle info --json``). At rest the tyres pass no horizontal stiffness, so the
    vehicle's motions in the road plane are free (no modes); the rest are ride, roll,
    pitch, cabin, engine, axle and chassis-torsion modes."""
    eq = vm.equilibrium() if eq is None else eq
    fz = eq.tyre_loads()
    res = modes(vm.tree, eq.q, system=vm.system(eq.work))
    return {
        "dof": vm.dof,
        "total_mass": vm.total_mass,
        "units": [{"name": u.name, "mass": u.mass, "chassis": u.chassis.kind} for u in vm.units],
        "static_axle_loads": [
            {"unit": a.unit, "axle": a.axle, "fz_left": float(fz[list(a.left)].sum()),
             "fz_right": float(fz[list(a.right)].sum())} for a in vm.axles],
        "modes": [
            {"frequency_hz": float(f), "damping_ratio": float(z), "label": label}
            for f, z, label in zip(res.frequencies_hz, res.damping_ratios, res.labels,
                                   strict=True) if f > MIN_MODE_HZ],
    }  # fmt: skip
