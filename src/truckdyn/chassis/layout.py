"""Load layout of a beam chassis: its load items bucketed into segments, and their
influence at the supports (docs/physics.md, bending: the response to each unit load, precomputed per
geometry, so that a re-solve is one pass over the loads and a small solve).

Planes: 0 vertical bending, 1 lateral bending, 2 torsion. Item kinds and stations as in
:mod:`truckdyn.chassis.kernel`.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from truckdyn.chassis import kernel

if TYPE_CHECKING:
    from truckdyn.chassis.beam import BeamChassis


@dataclass
class LoadLayout:
    """Sorted load items of the three planes, with the support and feedback item slots."""

    pos: tuple[np.ndarray, np.ndarray, np.ndarray]
    kind: tuple[np.ndarray, np.ndarray, np.ndarray]
    amp: tuple[np.ndarray, np.ndarray, np.ndarray]
    sup_plane: np.ndarray
    sup_item: np.ndarray
    sup_u: np.ndarray
    sup_coef: np.ndarray
    fb_item: np.ndarray  # torsion item indices
    fb_coef: np.ndarray
    fb_query_pos: np.ndarray  # sorted stations where the feedback reads φ
    fb_query_idx: np.ndarray
    # per plane (segment pointer, offset in segment), set once the supports are merged in
    buckets: tuple = ()
    fb_query: tuple = ()

    @classmethod
    def empty(cls) -> LoadLayout:
        e = np.zeros(0)
        ei = np.zeros(0, dtype=np.int64)
        return cls((e, e, e), (ei, ei, ei), (e, e, e), ei, ei, ei, e, ei, e, e, ei)

    def arrays(self):
        """The kernels' item tuples (ptr, off, kind, amp) of the three planes."""
        return tuple((*self.buckets[p], self.kind[p], self.amp[p]) for p in range(3))

    def support_arrays(self):
        return self.sup_plane, self.sup_item, self.sup_u, self.sup_coef

    def with_supports(self, support_items, x_nodes: np.ndarray) -> LoadLayout:
        """A copy with the support items merged in (amplitudes set from the unknowns) and
        every item bucketed into the segments between ``x_nodes``."""
        pos = [list(p) for p in self.pos]
        kind = [list(k) for k in self.kind]
        tags = [[("load", i) for i in range(len(p))] for p in self.pos]
        for s, (plane, x, knd, _, _) in enumerate(support_items):
            pos[plane].append(x)
            kind[plane].append(knd)
            tags[plane].append(("support", s))
        new_pos, new_kind, new_amp = [], [], []
        where = {}
        for plane in range(3):
            p = np.array(pos[plane], dtype=float)
            order = np.argsort(p, kind="stable")
            new_pos.append(p[order])
            new_kind.append(np.array(kind[plane], dtype=np.int64)[order])
            extra = len(pos[plane]) - len(self.amp[plane])
            amp = np.concatenate((self.amp[plane], np.zeros(extra)))
            new_amp.append(amp[order])
            for new_i, old_i in enumerate(order):
                where[(plane, *tags[plane][old_i])] = new_i
        sup_item = np.array(
            [where[(plane, "support", s)] for s, (plane, *_r) in enumerate(support_items)],
            dtype=np.int64,
        )
        fb_item = np.array([where[(2, "load", int(i))] for i in self.fb_item], dtype=np.int64)
        return LoadLayout(
            tuple(new_pos),
            tuple(new_kind),
            tuple(new_amp),
            np.array([it[0] for it in support_items], dtype=np.int64),
            sup_item,
            np.array([it[3] for it in support_items], dtype=np.int64),
            np.array([it[4] for it in support_items], dtype=float),
            fb_item,
            self.fb_coef,
            self.fb_query_pos,
            self.fb_query_idx,
            tuple(_bucket(x_nodes, p) for p in new_pos),
            locate(x_nodes, self.fb_query_pos),
        )


def influence(chassis: BeamChassis, layout: LoadLayout) -> tuple[np.ndarray, ...]:
    """Influence of a unit amplitude of each item on the support station values and the
    five rear-end totals: (Gv, Gl, Gt), one row per item of each plane.

    Marching from the free front end is the response of a beam clamped there, so a unit
    item at a acts at a station s > a through integrals I_n = ∫_a^s ξ^n c dξ of the
    compliance c = 1/EI (or 1/GJ): for a force w = ∫(ξ−a)(s−ξ)c, θ = ∫(ξ−a)c; for a couple
    w = ∫(s−ξ)c, θ = ∫c; for a load step w = ∫(ξ−a)²(s−ξ)c/2, θ = ∫(ξ−a)²c/2; in torsion
    φ = −∫c for a torque and −∫(ξ−a)c for a torque step. Each I_n comes from cumulative
    integrals over the nodes, exact for piecewise-constant c (origin at mid-length).
    """
    c = chassis
    n_c = len(c._rows)
    x0 = 0.5 * c.length
    xn = c.x_nodes - x0
    s = np.array([c.supports[k].x for k, _ in c._rows]) - x0
    kind = c._row_kind
    cos_r, sin_r = c._row_cos, c._row_sin

    def integrals(comp: np.ndarray, a: np.ndarray) -> list[np.ndarray]:
        out = []
        for n in range(4):
            piece = comp * (xn[1:] ** (n + 1) - xn[:-1] ** (n + 1)) / (n + 1)
            nodes = np.concatenate(([0.0], np.cumsum(piece)))

            def at(x, nodes=nodes, n=n):
                seg, _ = locate(c.x_nodes, x + x0)
                return nodes[seg] + comp[seg] * (x ** (n + 1) - xn[seg] ** (n + 1)) / (n + 1)

            out.append(np.where(a[:, None] < s[None, :], at(s)[None, :] - at(a)[:, None], 0.0))
        return out

    def bending(plane: int, comp: np.ndarray, w_kind: int, total: int) -> np.ndarray:
        pos = layout.pos[plane]
        a = pos - x0
        k = layout.kind[plane][:, None]
        A = a[:, None]
        I0, I1, I2, I3 = integrals(comp, a)
        w = np.where(
            k == kernel.FORCE,
            -I2 + (A + s) * I1 - A * s * I0,
            np.where(
                k == kernel.COUPLE,
                s * I0 - I1,
                0.5 * (-I3 + (s + 2 * A) * I2 - (2 * A * s + A * A) * I1 + A * A * s * I0),
            ),
        )
        theta = np.where(
            k == kernel.FORCE,
            I1 - A * I0,
            np.where(k == kernel.COUPLE, I0, 0.5 * (I2 - 2 * A * I1 + A * A * I0)),
        )
        G = np.zeros((pos.size, n_c + 5))
        G[:, :n_c] = np.where(kind == w_kind, w, 0.0)
        if plane == 0:
            G[:, :n_c] += np.where(kind == 2, sin_r * theta, 0.0)
        rest = c.length - pos
        kk = layout.kind[plane]
        G[:, n_c + total] = np.where(
            kk == kernel.FORCE, 1.0, np.where(kk == kernel.COUPLE, 0.0, rest)
        )
        G[:, n_c + total + 1] = np.where(
            kk == kernel.FORCE, rest, np.where(kk == kernel.COUPLE, 1.0, 0.5 * rest**2)
        )
        return G

    Gv = bending(0, c._inv[0], 0, 0)
    Gl = bending(1, c._inv[1], 1, 2)
    pos = layout.pos[2]
    a = pos - x0
    J0, J1, _, _ = integrals(c._inv[2], a)
    k = layout.kind[2][:, None]
    phi = np.where(k == kernel.COUPLE, -J0, -(J1 - a[:, None] * J0))
    Gt = np.zeros((pos.size, n_c + 5))
    Gt[:, :n_c] = np.where(kind == 2, cos_r * phi, 0.0)
    Gt[:, n_c + 4] = np.where(layout.kind[2] == kernel.COUPLE, 1.0, c.length - pos)
    return Gv, Gl, Gt


def locate(x_nodes: np.ndarray, stations: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(segment, offset from its front node) of each station; a station on a node belongs
    to the segment behind it, the rear end to the last segment."""
    seg = np.clip(np.searchsorted(x_nodes, stations, side="right") - 1, 0, x_nodes.size - 2)
    return seg.astype(np.int64), np.asarray(stations, dtype=float) - x_nodes[seg]


def _bucket(x_nodes: np.ndarray, pos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Segment pointer (items of segment j: ptr[j]:ptr[j+1]) and offsets of sorted items."""
    seg, off = locate(x_nodes, pos)
    ptr = np.searchsorted(seg, np.arange(x_nodes.size), side="left").astype(np.int64)
    return ptr, off


class ItemBuilder:
    """Collects items plane by plane (0 vertical, 1 lateral, 2 torsion)."""

    def __init__(self) -> None:
        self.pos: list[list[np.ndarray]] = [[], [], []]
        self.kind: list[list[np.ndarray]] = [[], [], []]
        self.amp: list[list[np.ndarray]] = [[], [], []]
        self.fb: list[tuple[int, float, float]] = []  # (torsion item, coefficient, station)

    def _add(self, plane: int, pos, kind: int, amp) -> None:
        pos = np.atleast_1d(np.asarray(pos, dtype=float))
        amp = np.broadcast_to(np.asarray(amp, dtype=float), pos.shape)
        keep = amp != 0.0
        self.pos[plane].append(pos[keep])
        self.kind[plane].append(np.full(int(keep.sum()), kind, dtype=np.int64))
        self.amp[plane].append(amp[keep])

    def point(self, x, fz, fy, tx, my, mz) -> None:
        self._add(0, x, kernel.FORCE, fz)
        self._add(0, x, kernel.COUPLE, -my)  # M = −(y-moment of the loads ahead)
        self._add(1, x, kernel.FORCE, fy)
        self._add(1, x, kernel.COUPLE, mz)
        self._add(2, x, kernel.COUPLE, tx)

    def points(self, xs, fz, fy, tx) -> None:
        self._add(0, xs, kernel.FORCE, fz)
        self._add(1, xs, kernel.FORCE, fy)
        self._add(2, xs, kernel.COUPLE, tx)

    def uniform(self, xs, xe, qz, qy, tx) -> None:
        for plane, q in ((0, qz), (1, qy), (2, tx)):
            self._add(plane, [xs, xe], kernel.STEP, [q, -q])

    def segment_steps(self, x_nodes, qz, qy, tx) -> None:
        """Per-segment uniform loads as one step per node (the jump of the load density)."""
        for plane, q in ((0, qz), (1, qy), (2, tx)):
            jumps = np.diff(np.concatenate(([0.0], q, [0.0])))
            # equal densities differ by round-off (m_i / l_i): no item where nothing changes
            jumps[np.abs(jumps) <= 1e-14 * np.max(np.abs(q), initial=0.0)] = 0.0
            self._add(plane, x_nodes, kernel.STEP, jumps)

    def _torsion_slot(self, x: float, kind: int) -> int:
        n = sum(len(p) for p in self.pos[2])
        self.pos[2].append(np.array([x]))
        self.kind[2].append(np.array([kind], dtype=np.int64))
        self.amp[2].append(np.zeros(1))
        return n

    def feedback_couple(self, x: float, coef: float) -> None:
        """A torque ``coef · φ(x)`` at ``x`` (roll feedback of a load above the axis)."""
        self.fb.append((self._torsion_slot(x, kernel.COUPLE), coef, x))

    def feedback_pieces(self, edges: np.ndarray, coef: float) -> None:
        """Distributed torque ``coef · φ(mid)`` over each piece between ``edges``."""
        for a, b in itertools.pairwise(edges):
            mid = 0.5 * (a + b)
            self.fb.append((self._torsion_slot(float(a), kernel.STEP), coef, mid))
            self.fb.append((self._torsion_slot(float(b), kernel.STEP), -coef, mid))

    def build(self) -> LoadLayout:
        pos, kind, amp = [], [], []
        for plane in range(3):
            pos.append(np.concatenate(self.pos[plane]) if self.pos[plane] else np.zeros(0))
            kind.append(
                np.concatenate(self.kind[plane])
                if self.kind[plane]
                else np.zeros(0, dtype=np.int64)
            )
            amp.append(np.concatenate(self.amp[plane]) if self.amp[plane] else np.zeros(0))
        fb_item = np.array([f[0] for f in self.fb], dtype=np.int64)
        fb_coef = np.array([f[1] for f in self.fb], dtype=float)
        stations = np.array([f[2] for f in self.fb], dtype=float)
        q_pos, q_idx = np.unique(stations, return_inverse=True)
        e = np.zeros(0)
        ei = np.zeros(0, dtype=np.int64)
        return LoadLayout(
            tuple(pos),
            tuple(kind),
            tuple(amp),
            ei,
            ei,
            ei,
            e,
            fb_item,
            fb_coef,
            q_pos,
            q_idx.astype(np.int64),
        )
