"""Building a vehicle's beam frames (:class:`~.beam_kernel.BeamArrays`) from its units: the
nodes, the lumped frame masses, the mounts (struts and joint rotations on a frame) and the
two precomputed responses of the compiled step, the mounts' compliance G and the error
estimate's influence weights (docs/physics.md, the beam in the time simulation)."""

from __future__ import annotations

import math

import numpy as np

from truckdyn.describe.files import SpecError
from truckdyn.multibody.dynamics import kinematics
from truckdyn.tables import Piecewise

from .beam_kernel import (
    JOINT_MOUNT,
    STRUT_MOUNT,
    BeamArrays,
    _balance,
    _locate,
    _measure,
    _mount_load,
    influence_weights,
    march,
    new_beam_work,
)


def frame_nodes(unit, extra: tuple[float, ...] = ()) -> np.ndarray:
    """The beam's node stations [m]: ``beam.segments`` equal segments or the given lengths,
    plus the stations ``extra`` (the reference stations)."""
    nodes = _segment_nodes(unit)
    new = [x for x in extra if np.abs(nodes - x).min() > 1e-9 * unit.chassis.length]
    return np.sort(np.concatenate([nodes, new]))


def _segment_nodes(unit) -> np.ndarray:
    c = unit.chassis
    seg = c.beam.segments
    if isinstance(seg, int):
        return np.linspace(0.0, c.length, seg + 1)
    if abs(sum(seg) - c.length) > 1e-9 * c.length:
        raise SpecError(
            f"{unit.name}.chassis.beam.segments: the lengths add up to "
            f"{sum(seg):g} m, not the chassis length {c.length:g} m"
        )
    return np.concatenate([[0.0], np.cumsum(seg)])


def _frame_rotations(model, frames: list[int], c: list[float]) -> dict[str, np.ndarray]:
    """The joint rotations about a beam frame's x axis (BeamArrays' ``jt_*``): those of the
    bodies the frame carries (through joints without such a rotation in between, as the
    fifth-wheel plate), sign +1, and the frame's own joint, sign −1; at the design pose."""

    ma = model.arrays
    d = model.new_data()
    kinematics(ma, d, model.rest_q(), np.zeros(model.nv))
    index = {b: f for f, b in enumerate(frames)}

    def x_rotations(i: int, axis: np.ndarray) -> list[tuple[int, float]]:
        cols = range(ma.iv[i + 1] - ma.iv[i])
        return [
            (int(ma.iv[i]) + k, float(d.S[i, 3:6, k] @ axis))
            for k in cols
            if abs(abs(d.S[i, 3:6, k] @ axis) - 1.0) < 1e-9
        ]

    rows = []
    for i in range(ma.parent.shape[0]):
        host = int(ma.parent[i])
        while host >= 0 and host not in index and not x_rotations(host, d.R[host][:, 0]):
            host = int(ma.parent[host])
        for b, sign in ((host, 1.0), (i, -1.0) if host >= 0 else (-1, 0.0)):
            if b in index:
                f = index[b]
                station = c[f] - float(d.R[b][:, 0] @ (d.r[i] - d.r[b]))
                rows += [(dof, f, station, sign * cos) for dof, cos in x_rotations(i, d.R[b][:, 0])]
    cols = list(zip(*rows, strict=True)) if rows else [(), (), (), ()]
    return {
        "jt_dof": np.array(cols[0], dtype=np.int64),
        "jt_frame": np.array(cols[1], dtype=np.int64),
        "jt_station": np.array(cols[2], dtype=float),
        "jt_sign": np.array(cols[3], dtype=float),
    }


def build_beam_arrays(vb, model, elements, combination, chassis: dict,
                      removed: dict) -> BeamArrays:  # fmt: skip
    """The :class:`BeamArrays` of every ``beam`` unit of the assembled vehicle (``elements``
    its ElementArrays: the lash springs the weights leave out)."""
    from truckdyn.assemble.statics import Body, axle_supports, frame_bodies

    from .chassis import split_item

    frames = [u for u in combination.units if u.chassis.kind == "beam"]
    towed = {cp.towed: cp for cp in combination.couplings}
    nb = model.nb
    body, cs, zna, ptr, refs, tols = [], [], [], [0], [], []
    cols = {k: [] for k in ("s", "eiv", "eil", "gj", "m", "my", "mz", "j")}
    for u in frames:
        name = chassis[u.name].names[0]
        origin = vb.origin[name]
        body.append(model.body_index(name))
        cs.append(vb.unit_x[u.name] - origin[0])
        zna.append(u.chassis.neutral_axis_height - origin[2])
        supports = sorted(
            ([towed[u.name].x_towed] if u.name in towed else [])
            + [float(np.mean([u.axles[k].x for k in group])) for group in axle_supports(u)]
        )
        refs.append((supports[0], supports[-1]))
        s = frame_nodes(u, (supports[0], supports[-1]))
        mids = 0.5 * (s[:-1] + s[1:])
        for key, prop in (
            ("eiv", u.chassis.EI_vertical),
            ("eil", u.chassis.EI_lateral),
            ("gj", u.chassis.GJ),
        ):
            cols[key].extend([*(1.0 / Piecewise.of(prop).at(mids)), 0.0])
        lump = np.zeros((len(s), 4))
        parts = frame_bodies(u) + [Body(-b.mass, b.at, b.inertia) for b in removed[u.name]]
        for piece in (p for item in parts for p in split_item(item, list(s[1:-1]))):
            mass, (x, y, z), own = piece.mass, piece.at, piece.inertia
            dz = z - u.chassis.neutral_axis_height
            k = int(np.clip(np.searchsorted(s, x) - 1, 0, len(s) - 2))
            t = float(np.clip((x - s[k]) / (s[k + 1] - s[k]), 0.0, 1.0))
            values = np.array([mass, mass * y, mass * dz, own[0] + mass * (y * y + dz * dz)])
            lump[k] += (1.0 - t) * values
            lump[k + 1] += t * values
        for key, col in zip(("m", "my", "mz", "j"), lump.T, strict=True):
            cols[key].extend(col)
        cols["s"].extend(s)
        ptr.append(ptr[-1] + len(s))
        beam = u.chassis.beam
        tols.append((beam.deflection_tol, math.radians(beam.twist_tol_deg), beam.moment_tol))
    frame_index = {b: f for f, b in enumerate(body)}
    a_of = [s.a for s in vb.struts]
    parent = model.arrays.parent
    rotations = _frame_rotations(model, body, cs)
    lashed = {int(model.arrays.iv[model.joint_index(j)]) for j, *_ in vb.lash}
    sprung = [
        k
        for k, dof in enumerate(rotations["jt_dof"])
        if model.arrays.stiffness[dof] > 0.0 or int(dof) in lashed
    ]
    mounts = [
        [
            (STRUT_MOUNT, e, st.rate0)
            for e, st in enumerate(vb.struts)
            if st.a == b and st.axis in (1, 2) and st.rate0 > 0.0
        ]
        + [(JOINT_MOUNT, k, 0.0) for k in sprung if rotations["jt_frame"][k] == f]
        for f, b in enumerate(body)
    ]
    flat = [x for members in mounts for x in members]

    def placed(f: int, kind: int, ref: int) -> tuple[float, tuple[float, float, float]]:
        if kind == JOINT_MOUNT:
            return float(rotations["jt_station"][ref]), (0.0, 0.0, 1.0)
        st = vb.struts[ref]
        y, z = float(st.pa[1]), float(st.pa[2]) - zna[f]
        return cs[f] - float(st.pa[0]), (1.0, 0.0, y) if st.axis == 2 else (0.0, 1.0, -z)

    where = [placed(f, kind, ref) for f, members in enumerate(mounts) for kind, ref, _ in members]
    frame_of_mount = [f for f, members in enumerate(mounts) for _ in members]
    nodes = np.array(cols["s"])
    located = [
        _locate(nodes, ptr[f], ptr[f + 1], station)
        for f, (station, _) in zip(frame_of_mount, where, strict=True)
    ]

    def arr(values, dtype=np.float64, shape=(-1,)):
        return np.ascontiguousarray(np.array(values, dtype=dtype).reshape(shape))

    ba = BeamArrays(
        body=arr(body, np.int64), c=arr(cs), z_na=arr(zna), ptr=arr(ptr, np.int64),
        s=arr(cols["s"]), inv_eiv=arr(cols["eiv"]), inv_eil=arr(cols["eil"]),
        inv_gj=arr(cols["gj"]), m=arr(cols["m"]), my=arr(cols["my"]), mz=arr(cols["mz"]),
        j=arr(cols["j"]), ref=arr(refs, shape=(-1, 2)), tol=arr(tols, shape=(-1, 3)),
        weight=np.zeros((len(cols["s"]), 5)),
        strut_frame=arr([frame_index.get(a, -1) for a in a_of], np.int64),
        body_frame=arr([frame_index.get(int(parent[b]), -1) for b in range(nb)], np.int64),
        frame_of=arr([frame_index.get(b, -1) for b in range(nb)], np.int64),
        **rotations,
        mount_ptr=arr(np.cumsum([0] + [len(x) for x in mounts]), np.int64),
        mount_kind=arr([x[0] for x in flat], np.int64),
        mount_ref=arr([x[1] for x in flat], np.int64),
        mount_k=arr([x[2] for x in flat]),
        mount_node=arr([k for k, _ in located], np.int64), mount_t=arr([t for _, t in located]),
        mount_c=arr([w[1] for w in where], shape=(-1, 3)),
        g_ptr=arr(np.cumsum([0] + [len(x) ** 2 for x in mounts]), np.int64),
        g=np.zeros(sum(len(x) ** 2 for x in mounts)),
    )  # fmt: skip
    bw = new_beam_work(ba, len(vb.struts), model.nb, model.nv)
    for f, members in enumerate(mounts):
        lo, n = int(ba.mount_ptr[f]), len(members)
        block = ba.g[ba.g_ptr[f] : ba.g_ptr[f + 1]].reshape(n, n)
        for j in range(n):
            bw.loads[:, :] = 0.0
            _mount_load(ba, lo + j, 1.0, bw.loads)
            _balance(ba, f, bw)
            march(ba, f, bw.loads, bw.deformation)
            for i in range(n):
                block[i, j] = _measure(ba, lo + i, bw.deformation)
    if ba.body.shape[0] > 0:
        influence_weights(model.arrays, ba, elements, model.rest_q(), bw)
    return ba
