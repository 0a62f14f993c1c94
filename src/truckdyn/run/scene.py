"""What a 3-D view of a run needs besides its channels (docs/channels.md, "for a view"):

* every body's pose at the output rate, from the recorded joint coordinates after the run
  (:func:`body_poses`: no work in the compiled loop);
* each beam chassis' deformation at stations at most :data:`STATION_SPACING` apart
  (:func:`beam_stations`, :func:`station_values`, from the nodes recorded at the output rate);
* the geometry (:func:`geometry`, ``RunInfo.geometry``): the bodies of the tree and the shapes
  the vehicle file gives on them (frame, cab, axles, tyres at their size, payload and
  equipment boxes, couplings) in each body's own axes, the beam stations, the road's heights
  where it is not flat and the manoeuvre's course (path, lane-change cones).

Shapes the file does not size are drawn at sizes stated here (:data:`CAB_WIDTH`,
:data:`RAIL_SECTION`, :data:`FIFTH_WHEEL_RADIUS`).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from truckdyn.assemble import VehicleModel
from truckdyn.describe.manoeuvre import Manoeuvre
from truckdyn.driver import path_of
from truckdyn.driver.paths import iso3888_1_lanes, iso3888_2_lanes
from truckdyn.io.result import GEOMETRY_FORMAT
from truckdyn.multibody.dynamics import kinematics
from truckdyn.road import build_road, road_point
from truckdyn.tyres.params import P

STATION_SPACING = 1.0
"""m, the largest spacing of the recorded beam stations (evenly spaced, both ends included)."""
CAB_WIDTH = 2.45
"""m, the cab's drawn width (the file gives the cab's mounts and CG, not its outline)."""
RAIL_SECTION = (0.27, 0.08)
"""m, height and width of a drawn frame rail (a C 270 × 80 section)."""
FIFTH_WHEEL_RADIUS = 0.45
"""m, the drawn coupling plate."""
ROAD_DX, ROAD_Y = 0.2, np.arange(-4.0, 4.01, 0.25)
"""m, the road's sampled height grid (only where the road is not flat)."""
CONE_SPACING = 3.0
"""m, the largest spacing of the cones drawn along a lane edge."""


@njit(cache=True, error_model="numpy")
def _quaternion(R: np.ndarray, out: np.ndarray) -> None:
    """The unit quaternion (w, x, y, z) of the rotation matrix ``R`` into ``out``, from the
    largest of its four components (Shepperd's method: no division by a small number)."""
    t = R[0, 0] + R[1, 1] + R[2, 2]
    if t > 0.0:
        s = 2.0 * math.sqrt(1.0 + t)
        w, x, y, z = (
            0.25 * s,
            (R[2, 1] - R[1, 2]) / s,
            (R[0, 2] - R[2, 0]) / s,
            (R[1, 0] - R[0, 1]) / s,
        )
    elif R[0, 0] > R[1, 1] and R[0, 0] > R[2, 2]:
        s = 2.0 * math.sqrt(1.0 + R[0, 0] - R[1, 1] - R[2, 2])
        w, x, y, z = (
            (R[2, 1] - R[1, 2]) / s,
            0.25 * s,
            (R[0, 1] + R[1, 0]) / s,
            (R[0, 2] + R[2, 0]) / s,
        )
    elif R[1, 1] > R[2, 2]:
        s = 2.0 * math.sqrt(1.0 + R[1, 1] - R[0, 0] - R[2, 2])
        w, x, y, z = (
            (R[0, 2] - R[2, 0]) / s,
            (R[0, 1] + R[1, 0]) / s,
            0.25 * s,
            (R[1, 2] + R[2, 1]) / s,
        )
    else:
        s = 2.0 * math.sqrt(1.0 + R[2, 2] - R[0, 0] - R[1, 1])
        w, x, y, z = (
            (R[1, 0] - R[0, 1]) / s,
            (R[0, 2] + R[2, 0]) / s,
            (R[1, 2] + R[2, 1]) / s,
            0.25 * s,
        )
    norm = math.sqrt(w * w + x * x + y * y + z * z)
    out[0], out[1], out[2], out[3] = w / norm, x / norm, y / norm, z / norm


@njit(cache=True, error_model="numpy")
def _row_poses(m, d, q, v, pose) -> None:
    """Every body's pose (n, nb, 7: position [m], then the quaternion w, x, y, z) for each
    row of ``q`` (n, nq), through the run's own kinematics (``v`` is zero); consecutive rows'
    quaternions keep one sign (q and −q are one rotation), so the animation does not flip."""
    for k in range(q.shape[0]):
        kinematics(m, d, q[k], v)
        for i in range(d.r.shape[0]):
            for c in range(3):
                pose[k, i, c] = d.origin[c] + d.r[i, c]
            _quaternion(d.R[i], pose[k, i, 3:])
            if k > 0:
                dot = 0.0
                for c in range(3, 7):
                    dot += pose[k, i, c] * pose[k - 1, i, c]
                if dot < 0.0:
                    for c in range(3, 7):
                        pose[k, i, c] = -pose[k, i, c]


def body_poses(vm: VehicleModel, q: np.ndarray) -> np.ndarray:
    """(n, nb, 7) the poses (:data:`truckdyn.io.result.POSE`) of every body for the rows of
    ``q`` (n, nq); a row never recorded (all zero: a run stopped before its first step) is
    drawn at the design pose."""
    m = vm.tree
    d, v = m.new_data(), np.zeros(m.nv)
    q = np.where(q.any(axis=1, keepdims=True), q, m.rest_q()[None, :])
    pose = np.empty((q.shape[0], m.nb, 7))
    _row_poses(m.arrays, d, np.ascontiguousarray(q), v, pose)
    return pose


def beam_stations(vm: VehicleModel) -> list[tuple[str, int, np.ndarray]]:
    """(unit, frame index, stations [m from the chassis front]) of each beam chassis."""
    beams = [u for u in vm.combination.units if u.chassis.kind == "beam"]
    out = []
    for f, u in enumerate(beams):
        length = u.chassis.length
        out.append((u.name, f, np.linspace(0.0, length, math.ceil(length / STATION_SPACING) + 1)))
    return out


def station_values(vm: VehicleModel, f: int, stations: np.ndarray,
                   deformation: np.ndarray) -> np.ndarray:  # fmt: skip
    """(n, len(stations), 3) the deformation (:data:`truckdyn.io.result.STATION`) of frame
    ``f`` at the stations, linear between its nodes, from the recorded nodal deformation
    (n, nn, 3)."""
    ba = vm.beams
    nodes = ba.s[ba.ptr[f] : ba.ptr[f + 1]]
    values = deformation[:, ba.ptr[f] : ba.ptr[f + 1]]
    i = np.clip(np.searchsorted(nodes, stations, side="right") - 1, 0, nodes.size - 2)
    span = nodes[i + 1] - nodes[i]
    w = np.clip(np.divide(stations - nodes[i], span, out=np.zeros_like(span), where=span > 0), 0, 1)
    return values[:, i] * (1.0 - w)[None, :, None] + values[:, i + 1] * w[None, :, None]


def _box(vm, body, unit, s0, s1, y, z, size_yz, role) -> dict:
    """A box over stations s0..s1 centred at (y, z) [m], in ``body``'s axes."""
    return {
        "body": body,
        "shape": "box",
        "role": role,
        "centre": vm.local(body, unit, 0.5 * (s0 + s1), y, z).tolist(),
        "size": [s1 - s0, *size_yz],
    }


def _split_box(vm, chassis, unit, centre, size, role) -> list[dict]:
    """A box of the unit (centre station, y, z; size along x, y, z) cut where the chassis
    bodies end, each piece on its body."""
    s, y, z = centre
    lo, hi = s - 0.5 * size[0], s + 0.5 * size[0]
    out, start = [], 0.0
    for name, end in zip(chassis.names, chassis.ends, strict=True):
        last = name == chassis.names[-1]
        a, b = max(lo, start), hi if last else min(hi, end)
        if b > a:
            out.append(_box(vm, name, unit, a, b, y, z, size[1:], role))
        start = end
    return out


def _unit_shapes(vm: VehicleModel, unit, chassis) -> list[dict]:
    shapes = []
    c = unit.chassis
    rail_y = min(a.suspension.spring_spacing for a in unit.axles) / 2.0
    h, w = RAIL_SECTION
    if c.kind != "beam":  # a beam frame is drawn from its stations, deformed
        for y in (rail_y, -rail_y):
            shapes += _split_box(
                vm, chassis, unit.name, (0.5 * c.length, y, c.neutral_axis_height),
                (c.length, w, h), "frame"
            )  # fmt: skip
    for item in unit.masses:
        if item.box is not None:
            shapes += _split_box(vm, chassis, unit.name, item.cg, item.box, "equipment")
    for item in unit.payload:
        if item.box is not None:
            shapes += _split_box(vm, chassis, unit.name, item.cg, item.box, "payload")
    if unit.cabin is not None:
        cab, (ms, my, mz) = unit.cabin, unit.cabin.mount
        body = f"{unit.name}.cabin"
        top = mz + 2.0 * cab.cg[2]
        s0, s1 = ms + cab.front.x - 0.25, ms + cab.rear.x + 0.35
        shapes.append(
            _box(vm, body, unit.name, s0, s1, my, 0.5 * (mz - 0.1 + top),
                 (CAB_WIDTH, top - mz + 0.1), "cab")
        )  # fmt: skip
    for a in unit.axles:
        body = f"{unit.name}.{a.name}"
        shapes.append(
            {
                "body": body,
                "shape": "axle",
                "role": "axle",
                "centre": vm.local(body, unit.name, a.x, 0.0, a.z).tolist(),
                "length": a.track,
            }
        )
    return shapes


def _tyre_size(vm: VehicleModel, tyre: str) -> tuple[float, float]:
    model = vm.tyre_models[vm.tyre_names.index(tyre)]
    return float(model.params[P.UNLOADED_RADIUS]), float(model.params[P.WIDTH])


def _wheels(vm: VehicleModel) -> list[dict]:
    out = []
    specs = {(u.name, a.name): a for u in vm.combination.units for a in u.axles}
    for at in vm.axles:
        a = specs[(at.unit, at.axle)]
        for side, tyres in (("left", at.left), ("right", at.right)):
            radius, width = _tyre_size(vm, vm.tyre_names[tyres[0]])
            spacing = a.twin_spacing if a.tyres == "twin" else 0.0
            offsets = [0.5 * spacing, -0.5 * spacing] if a.tyres == "twin" else [0.0]
            steer = a.steering
            out.append(
                {
                    "body": f"{at.unit}.{at.axle}.{side}.wheel",
                    "fz": f"{at.unit}.{at.axle}.{side}.fz",
                    "radius": radius,
                    "width": width,
                    "offsets": offsets,
                    "steer_gain": 1.0 / steer.ratio if steer is not None else 0.0,
                    "steer_max": math.radians(steer.max_angle_deg) if steer is not None else 0.0,
                }
            )
    return out


def _couplings(vm: VehicleModel) -> list[dict]:
    out = []
    chassis = {u.name: u.chassis for u in vm.units}
    for cp in vm.combination.couplings:
        x = getattr(cp, "x_towing", None)
        height = getattr(cp, "height", None)
        if x is None or height is None:
            continue
        body = chassis[cp.towing].body_at(x)
        out.append(
            {
                "body": body,
                "shape": "disc",
                "role": cp.kind,
                "centre": vm.local(body, cp.towing, x, 0.0, height - 0.03).tolist(),
                "radius": FIFTH_WHEEL_RADIUS,
                "thickness": 0.06,
            }
        )
    return out


def _kind(name: str, chassis: set[str], axles: set[str]) -> str:
    """What a body is: chassis, axle, wheel, cabin, engine, crank, or coupling."""
    if name in chassis:
        return "chassis"
    if name in axles:
        return "axle"
    last = name.rsplit(".", 1)[-1]
    kinds = {"wheel": "wheel", "cabin": "cabin", "engine": "engine", "crank": "crank"}
    return kinds.get(last, "coupling")


@njit(cache=True)
def _heights(road, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """(x.size, y.size) the road's height [m] at each (x, y), in one compiled loop (a call
    per point from Python cost a quarter of a lane change's run)."""
    z = np.empty((x.size, y.size))
    for i in range(x.size):
        for j in range(y.size):
            z[i, j] = road_point(road, x[i], y[j])[0]
    return z


def _road(man: Manoeuvre, x_range: tuple[float, float]) -> dict | None:
    """The road's heights on a grid over ``x_range`` (m), or None where it is flat."""
    x = np.arange(x_range[0], x_range[1] + ROAD_DX, ROAD_DX)
    z = _heights(build_road(man.road), x, ROAD_Y)
    if not np.any(z):
        return None
    return {
        "x0": float(x[0]),
        "dx": ROAD_DX,
        "nx": int(x.size),
        "y": ROAD_Y.tolist(),
        "z": np.round(z, 4).ravel().tolist(),
    }


def _course(vm: VehicleModel, man: Manoeuvre) -> dict:
    """The follower's path (points 1 m apart) and, for the ISO 3888 lane changes, the lanes
    and the cones along their edges; empty for open-loop steering."""
    first = vm.combination.units[0]
    steer = next((a for a in first.axles if a.steering is not None), first.axles[0])
    path = path_of(man.driver, first.axles[-1].x - first.axles[0].x, steer.track)
    st = man.driver.steering
    kind = getattr(getattr(st, "path", None), "kind", None)
    lanes = {"iso3888_1": iso3888_1_lanes, "iso3888_2": iso3888_2_lanes}.get(kind)
    lanes = lanes(st.path) if lanes else []
    cones = []
    for lane in lanes:
        n = max(2, math.ceil((lane.x_end - lane.x_start) / CONE_SPACING) + 1)
        for x in np.linspace(lane.x_start, lane.x_end, n):
            cones += [[float(x), lane.y_left], [float(x), lane.y_right]]
    spacing = np.mean(np.hypot(*np.diff(path, axis=0).T)) if len(path) > 1 else 1.0
    step = max(1, round(1.0 / spacing))  # about 1 m apart
    return {
        "path": np.round(path[::step], 3).tolist(),
        "lanes": [
            {
                "name": n.name,
                "x_start": n.x_start,
                "x_end": n.x_end,
                "y_right": n.y_right,
                "y_left": n.y_left,
            }
            for n in lanes
        ],
        "cones": cones,
    }


def geometry(vm: VehicleModel, man: Manoeuvre, x_range: tuple[float, float]) -> dict:
    """``RunInfo.geometry`` of a run of ``man`` on ``vm`` whose vehicle covered ``x_range``
    [m] of the road (module docstring). Lengths in m, in each body's own axes (x forward, y
    left, z up; the design pose, origins where the model has them)."""
    m = vm.tree
    chassis = {n for u in vm.units for n in u.chassis.names}
    axles = {f"{a.unit}.{a.axle}" for a in vm.axles}
    parent = m.arrays.parent
    shapes = []
    for spec, info in zip(vm.combination.units, vm.units, strict=True):
        shapes += _unit_shapes(vm, spec, info.chassis)
    shapes += _couplings(vm)
    ba = vm.beams
    beams = [
        {
            "unit": unit,
            "body": m.body_names[int(ba.body[f])],
            "c": float(ba.c[f]),
            "z_na": float(ba.z_na[f]),
            "rail_y": min(a.suspension.spring_spacing for a in spec.axles) / 2.0,
            "rail_section": list(RAIL_SECTION),
            "stations": s.tolist(),
        }
        for (unit, f, s), spec in zip(
            beam_stations(vm),
            [u for u in vm.combination.units if u.chassis.kind == "beam"],
            strict=True,
        )
    ]
    return {
        "format": GEOMETRY_FORMAT,
        "bodies": [
            {"name": name, "parent": int(parent[i]), "kind": _kind(name, chassis, axles)}
            for i, name in enumerate(m.body_names)
        ],
        "units": [
            {"name": u.name, "kind": u.kind, "chassis": u.chassis.kind, "length": u.chassis.length}
            for u in vm.combination.units
        ],
        "shapes": shapes,
        "wheels": _wheels(vm),
        "beams": beams,
        "road": _road(man, (x_range[0] - 20.0, x_range[1] + 20.0)),
        "course": _course(vm, man),
    }
