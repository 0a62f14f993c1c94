"""The beam chassis rebuilt as a PyNite 3-D frame: the independent model of the oracle test
and of the benchmark (``benchmarks/bench_beam.py``).

Axes and signs, stated once here:

* PyNite's global axes are the unit's ISO 8855 axes: X forward, Y left, Z up.
* A station ``x`` (m from the chassis front end, rearward) sits at global ``X = −x``.
* Each member runs from its rear node (i) to its front node (j), so its local x axis is
  global +X and, by PyNite's rule for horizontal members (local y = global Y, local
  z = local x × local y), its local axes are the global ones. Hence ``Iz`` (bending in the
  local x–y plane) carries ``EI_lateral``, ``Iy`` carries ``EI_vertical`` and ``J`` carries
  ``GJ``; member loads are given in global directions (upper-case) and a load at station
  ``x`` on the member from node i (station ``x_i``) sits at local ``x_i − x``.
* Results: vertical deflection = ``DZ``, lateral deflection = ``DY``, twist = ``RX``
  (right-hand about forward X), vertical slope dw/dx_station = ``RY`` (a rigid rotation
  θ about +Y moves a point at X by DZ = −θ X, so dDZ/dx_station = +θ); lateral slope
  dv/dx_station = −``RZ``. Support reactions ``RxnFZ``, ``RxnFY``, ``RxnMX`` are what the
  spring support exerts on the structure (PyNite adds −k·D), as in truckdyn.

PyNite's members are Euler–Bernoulli (its ``_ke_unc`` has no shear-deformation terms) and
geometrically linear, so the frame matches a truckdyn chassis without roll feedback: loads
above the neutral axis are rejected unless they carry no vertical force. Supports must be
linear springs (no rigid or tabulated ones) at ``psi = 0``; PyNite gets a node at every
truckdyn node and at every support station, and one node is held axially (global X) so
that the frame is not free along its length. ``A`` is large (1 m²) and no load is axial.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from Pynite import FEModel3D

from truckdyn.chassis.beam import BeamChassis
from truckdyn.chassis.values import Load, PointLoad, Spring, UniformLoad

E_STEEL = 2.1e11  # Pa; only E·I and G·J matter
G_STEEL = 8.1e10  # Pa
AREA = 1.0  # m², axially rigid compared with bending


@dataclass
class PyniteChassis:
    """A PyNite frame of a chassis: the model, its node stations and support node names."""

    model: FEModel3D
    stations: np.ndarray  # m from the front end, one per PyNite node (sorted)
    support_nodes: list[str]  # node name of each chassis support, in chassis order

    def analyze(self) -> None:
        self.model.analyze(check_stability=False)

    def deflections(self) -> dict[str, np.ndarray]:
        """Vertical and lateral deflection (m), twist and vertical slope (rad) at the nodes."""
        nodes = [self.model.nodes[_node_name(k)] for k in range(self.stations.size)]
        combo = "Combo 1"
        return {
            "vertical_deflection": np.array([n.DZ[combo] for n in nodes]),
            "lateral_deflection": np.array([n.DY[combo] for n in nodes]),
            "twist": np.array([n.RX[combo] for n in nodes]),
            "vertical_slope": np.array([n.RY[combo] for n in nodes]),
        }

    def deflections_between_nodes(self, stations: np.ndarray) -> dict[str, np.ndarray]:
        """Vertical and lateral deflection (m) anywhere, from PyNite's member deflection
        (exact within an Euler–Bernoulli member); the member's local x is ``x_i − x``."""
        k = np.clip(np.searchsorted(self.stations, stations) - 1, 0, self.stations.size - 2)
        members = [self.model.members[_member_name(int(j))] for j in k]
        local = self.stations[k + 1] - stations
        return {
            "vertical_deflection": np.array(
                [m.deflection("dz", float(a)) for m, a in zip(members, local, strict=True)]
            ),
            "lateral_deflection": np.array(
                [m.deflection("dy", float(a)) for m, a in zip(members, local, strict=True)]
            ),
        }

    def reactions(self) -> np.ndarray:
        """[fz, fy, mx] (N, N, N m) each support exerts on the chassis, in chassis order."""
        combo = "Combo 1"
        return np.array(
            [
                [n.RxnFZ[combo], n.RxnFY[combo], n.RxnMX[combo]]
                for n in (self.model.nodes[name] for name in self.support_nodes)
            ]
        )


def _node_name(k: int) -> str:
    return f"N{k}"


def _member_name(k: int) -> str:
    """The member between nodes k (front) and k + 1 (rear)."""
    return f"M{k}"


def _stiffness(spring: Spring | None, name: str) -> float | None:
    if spring is None:
        return None
    if not spring.rigid and len(spring.compression) == 2:
        (c0, c1), (f0, f1) = spring.compression, spring.force
        k = (f1 - f0) / (c1 - c0)
        if math.isclose(f0, k * c0, rel_tol=1e-12):  # through the origin: no preload
            return k
    raise ValueError(f"{name}: the PyNite frame takes linear springs without preload only")


def build_pynite_chassis(
    chassis: BeamChassis, loads: Sequence[Load] = (), gravity: float = 0.0
) -> PyniteChassis:
    """The PyNite frame of ``chassis`` under ``loads`` and the weight of its segment masses
    (``gravity`` in m/s², each segment's weight uniform over it, on the neutral axis)."""
    if np.any(chassis.cg_y != 0.0) or np.any(chassis.cg_z != chassis.neutral_axis_height):
        raise ValueError("the PyNite frame takes segment masses on the neutral axis only")
    stations = np.unique(np.concatenate((chassis.x_nodes, [s.x for s in chassis.supports])))
    model = FEModel3D()
    model.add_material("steel", E_STEEL, G_STEEL, 0.3, 7850.0)
    for k, x in enumerate(stations):
        model.add_node(_node_name(k), -float(x), 0.0, 0.0)
    model.def_support(_node_name(0), support_DX=True)

    members = []  # (name, station of node i = rear end, station of node j = front end)
    for k in range(stations.size - 1):
        front, rear = float(stations[k]), float(stations[k + 1])
        seg = min(
            int(np.searchsorted(chassis.x_nodes, 0.5 * (front + rear))) - 1,
            chassis.lengths.size - 1,
        )
        name = _member_name(k)
        model.add_section(
            name,
            AREA,
            chassis.EI_vertical[seg] / E_STEEL,
            chassis.EI_lateral[seg] / E_STEEL,
            chassis.GJ[seg] / G_STEEL,
        )
        model.add_member(name, _node_name(k + 1), _node_name(k), "steel", name)
        members.append((name, rear, front))
        weight_per_length = chassis.mass[seg] / chassis.lengths[seg] * gravity
        if weight_per_length != 0.0:
            model.add_member_dist_load(name, "FZ", -weight_per_length, -weight_per_length)

    support_nodes = []
    for i, s in enumerate(chassis.supports):
        if s.psi != 0.0:
            raise ValueError(f"supports[{i}]: the PyNite frame takes psi = 0 only")
        node = _node_name(int(np.searchsorted(stations, s.x)))
        support_nodes.append(node)
        for dof, spring in zip(("DZ", "DY", "RX"), s.springs(), strict=True):
            k = _stiffness(spring, f"supports[{i}].{dof}")
            if k is not None:
                model.def_support_spring(node, dof, k)

    for i, load in enumerate(loads):
        if isinstance(load, PointLoad):
            h = 0.0 if load.z is None else load.z - chassis.neutral_axis_height
            if h != 0.0 and load.fz != 0.0:
                raise ValueError(f"loads[{i}]: a vertical force above the axis rolls (feedback)")
            force = np.array([0.0, load.fy, load.fz])
            moment = np.array([load.mx, load.my, load.mz]) + np.cross([0.0, load.y, h], force)
            name, rear, _ = next(m for m in members if m[2] <= load.x <= m[1])
            for direction, value in zip(
                ("FY", "FZ", "MX", "MY", "MZ"), (*force[1:], *moment), strict=True
            ):
                if value != 0.0:
                    model.add_member_pt_load(name, direction, float(value), rear - load.x)
        elif isinstance(load, UniformLoad):
            if load.tx != 0.0 or load.y != 0.0 or load.z is not None:
                raise ValueError(f"loads[{i}]: PyNite members take no distributed torque")
            for name, rear, front in members:
                lo, hi = max(front, load.x_start), min(rear, load.x_end)
                if hi <= lo:
                    continue
                for direction, q in (("FZ", load.qz), ("FY", load.qy)):
                    if q != 0.0:
                        model.add_member_dist_load(name, direction, q, q, rear - hi, rear - lo)
        else:
            raise ValueError(f"loads[{i}]: not a PointLoad or UniformLoad")
    return PyniteChassis(model, stations, support_nodes)
