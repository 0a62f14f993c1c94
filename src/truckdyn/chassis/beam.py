"""The deformable chassis as a beam of N segments (docs/physics.md): the user-facing API.

Stations ``x`` run from the chassis front end (0) rearward to its rear end (``length``).
Forces, moments, deflections and twist are in the unit's ISO 8855 axes (x forward, y left,
z up): deflections positive along +y / +z, twist and ``mx`` positive by the right-hand rule
about forward x (right side down). Heights ``z`` are in the unit frame, in which the neutral
axis lies at ``neutral_axis_height``.

Output sign conventions (see :class:`Deformation`): ``vertical_slope`` = dw/dx along the
station (rear up = nose down = positive pitch about +y); ``bending_moment_vertical`` is
positive sagging (EI w'' = M); ``torque`` is the torsional moment about forward x of all
loads ahead of the station, so that dφ/dx = −T/GJ.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np

from truckdyn.chassis import kernel
from truckdyn.chassis.layout import ItemBuilder, LoadLayout, influence, locate
from truckdyn.chassis.values import (
    BeamInputError,
    BeamSolveError,
    Deformation,
    Load,
    PointLoad,
    ResolveCheck,
    Support,
    SupportReaction,
    UniformLoad,
    _finite,
)
from truckdyn.tables import Piecewise

# --------------------------------------------------------------------------- chassis


class BeamChassis:
    """A chassis beam: N segments, their stiffness and mass, and its supports.

    Parameters (arrays of one value per segment): ``lengths`` (m), ``EI_vertical`` and
    ``EI_lateral`` (N m²), ``GJ`` (N m²/rad), ``mass`` (kg, default 0), ``cg_y`` and
    ``cg_z`` (m, unit frame; default on the neutral axis). Geometry-only work (the support
    influence matrix) is done once here; each :meth:`solve` is one O(N) pass per plane.
    """

    def __init__(
        self,
        lengths: Sequence[float] | np.ndarray,
        EI_vertical: Sequence[float] | np.ndarray | float,
        EI_lateral: Sequence[float] | np.ndarray | float,
        GJ: Sequence[float] | np.ndarray | float,
        supports: Sequence[Support],
        mass: Sequence[float] | np.ndarray | float = 0.0,
        cg_y: Sequence[float] | np.ndarray | float = 0.0,
        cg_z: Sequence[float] | np.ndarray | float | None = None,
        neutral_axis_height: float = 0.0,
    ) -> None:
        lengths = np.asarray(lengths, dtype=float).ravel()
        n = lengths.size
        if n < 1:
            raise BeamInputError("segments: need at least one segment")
        if not np.all(np.isfinite(lengths)) or np.any(lengths <= 0.0):
            raise BeamInputError("segments: every segment length must be positive and finite")
        self.neutral_axis_height = _finite(neutral_axis_height, "neutral_axis_height")

        def per_segment(value, name: str, rule: str) -> np.ndarray:
            arr = np.asarray(value, dtype=float)
            arr = np.full(n, float(arr)) if arr.ndim == 0 else arr.ravel()
            if arr.size != n:
                raise BeamInputError(
                    f"{name}: expected {n} values (one per segment), got {arr.size}"
                )
            if not np.all(np.isfinite(arr)):
                raise BeamInputError(f"{name}: values must be finite numbers")
            if rule == "positive" and np.any(arr <= 0.0):
                raise BeamInputError(f"{name}: must be positive, got {arr.min():g}")
            if rule == "nonnegative" and np.any(arr < 0.0):
                raise BeamInputError(f"{name}: must not be negative, got {arr.min():g}")
            return arr

        self.lengths = lengths
        self.x_nodes = np.concatenate(([0.0], np.cumsum(lengths)))
        self.length = float(self.x_nodes[-1])
        self.EI_vertical = per_segment(EI_vertical, "EI_vertical", "positive")
        self.EI_lateral = per_segment(EI_lateral, "EI_lateral", "positive")
        self.GJ = per_segment(GJ, "GJ", "positive")
        self.mass = per_segment(mass, "mass", "nonnegative")
        self.cg_y = per_segment(cg_y, "cg_y", "any")
        self.cg_z = per_segment(self.neutral_axis_height if cg_z is None else cg_z, "cg_z", "any")
        self.supports = tuple(supports)
        self._check_supports()
        self._inv = (1.0 / self.EI_vertical, 1.0 / self.EI_lateral, 1.0 / self.GJ)
        self._layout_supports()

    # -- construction helpers

    @classmethod
    def from_properties(
        cls,
        length: float,
        segments: int | Sequence[float],
        EI_vertical: float | Sequence[Sequence[float]],
        EI_lateral: float | Sequence[Sequence[float]],
        GJ: float | Sequence[Sequence[float]],
        supports: Sequence[Support],
        mass_per_length: float | Sequence[Sequence[float]] = 0.0,
        neutral_axis_height: float = 0.0,
        cg_height: float | Sequence[Sequence[float]] | None = None,
        cg_y: float | Sequence[Sequence[float]] = 0.0,
    ) -> BeamChassis:
        """Chassis from properties along it: each a number or a piecewise-constant table
        ``[[x_from, value], ...]`` (``cg_height``, ``cg_y``: where the chassis mass sits in
        the unit frame, m; default on the neutral axis). ``segments`` is a count (equal
        lengths) or the list of lengths; a node is added at every table breakpoint that does
        not fall on one, so that each segment has one value and the answer stays exact."""
        length = _finite(length, "length")
        if length <= 0.0:
            raise BeamInputError(f"length: must be positive, got {length}")
        if isinstance(segments, int | np.integer):
            if segments < 1:
                raise BeamInputError(f"segments: need at least one, got {segments}")
            nodes = np.linspace(0.0, length, int(segments) + 1)
        else:
            seg = np.asarray(segments, dtype=float)
            if seg.ndim != 1 or seg.size < 1 or np.any(seg <= 0.0):
                raise BeamInputError("segments: lengths must be a list of positive numbers")
            if abs(seg.sum() - length) > 1e-9 * length:
                raise BeamInputError(
                    f"segments: lengths add up to {seg.sum():g} m, not length {length:g} m"
                )
            nodes = np.concatenate(([0.0], np.cumsum(seg)))
            nodes[-1] = length
        tables = {
            "EI_vertical": EI_vertical,
            "EI_lateral": EI_lateral,
            "GJ": GJ,
            "mass_per_length": mass_per_length,
            "cg_height": neutral_axis_height if cg_height is None else cg_height,
            "cg_y": cg_y,
        }
        breaks = []
        parsed = {}
        for name, value in tables.items():
            parsed[name] = Piecewise(*_property_table(value, name, length))
            breaks.extend(parsed[name].breaks)
        for b in breaks:
            if np.min(np.abs(nodes - b)) > 1e-12 * length:
                nodes = np.sort(np.append(nodes, b))
        mids = 0.5 * (nodes[:-1] + nodes[1:])
        lengths = np.diff(nodes)

        def value_at(name: str) -> np.ndarray:
            return parsed[name].at(mids)

        return cls(
            lengths,
            value_at("EI_vertical"),
            value_at("EI_lateral"),
            value_at("GJ"),
            supports,
            mass=value_at("mass_per_length") * lengths,
            cg_y=value_at("cg_y"),
            cg_z=value_at("cg_height"),
            neutral_axis_height=neutral_axis_height,
        )

    def _check_supports(self) -> None:
        if not self.supports:
            raise BeamInputError("supports: at least two are needed")
        for i, s in enumerate(self.supports):
            if not 0.0 <= s.x <= self.length:
                raise BeamInputError(
                    f"supports[{i}].x: {s.x} m is outside the chassis [0, {self.length:g}] m"
                )
        for d, name, need in ((0, "kz", 2), (1, "ky", 2), (2, "k_roll", 1)):
            xs = [s.x for s in self.supports if s.springs()[d] is not None]
            if len(set(xs)) < need:
                raise BeamInputError(
                    f"supports: {name} is given at {len(set(xs))} distinct station(s); "
                    f"the chassis needs at least {need} to be held "
                    + ("in that bending plane" if need == 2 else "in roll")
                )

    def _layout_supports(self) -> None:
        """Unknown layout, support items and the geometry-only matrices B and E."""
        sup = self.supports
        K = len(sup)
        idx: list[list[int | None]] = [[None, None, None] for _ in range(K)]
        n = 0
        consts = {}
        for d, const_names in ((0, ("w0", "theta0")), (1, ("v0", "lambda0")), (2, ("phi0",))):
            for k, s in enumerate(sup):
                if s.springs()[d] is not None:
                    idx[k][d] = n
                    n += 1
            for c in const_names:
                consts[c] = n
                n += 1
        self._n_unknowns = n
        self._u_index = idx
        self._i_const = np.array(
            [consts["w0"], consts["theta0"], consts["v0"], consts["lambda0"], consts["phi0"]],
            dtype=np.int64,
        )
        order = np.argsort([s.x for s in sup], kind="stable")
        self._sup_query = locate(self.x_nodes, np.array([sup[k].x for k in order]))
        rank = np.empty(K, dtype=np.int64)
        rank[order] = np.arange(K)
        # support items: (plane, station, kind, u index, coefficient)
        items = []
        for k, s in enumerate(sup):
            cos_psi, sin_psi = math.cos(s.psi), math.sin(s.psi)
            if idx[k][0] is not None:
                items.append((0, s.x, kernel.FORCE, idx[k][0], 1.0))
            if idx[k][1] is not None:
                items.append((1, s.x, kernel.FORCE, idx[k][1], 1.0))
            if idx[k][2] is not None:
                items.append((2, s.x, kernel.COUPLE, idx[k][2], cos_psi))
                if sin_psi != 0.0:  # roll moment about a yawed axis bends the chassis
                    items.append((0, s.x, kernel.COUPLE, idx[k][2], -sin_psi))
        self._support_items = items
        rows = [(k, d) for k in range(K) for d in range(3) if idx[k][d] is not None]
        self._rows = rows
        self._row_query = np.array([rank[k] for k, _ in rows], dtype=np.int64)
        self._row_kind = np.array([d for _, d in rows], dtype=np.int64)
        self._row_cos = np.array([math.cos(sup[k].psi) for k, _ in rows])
        self._row_sin = np.array([math.sin(sup[k].psi) for k, _ in rows])
        self._row_dir = np.array([3 * k + d for k, d in rows], dtype=np.int64)
        self._row_u = np.array([idx[k][d] for k, d in rows], dtype=np.int64)
        ptr = [0]
        comp: list[float] = []
        force: list[float] = []
        rigid = np.zeros(3 * K, dtype=np.bool_)
        base = np.zeros(3 * K)
        for k, s in enumerate(sup):
            for d, spring in enumerate(s.springs()):
                base[3 * k + d] = (s.base_z, s.base_y, s.base_roll)[d]
                if spring is None or spring.rigid:
                    rigid[3 * k + d] = spring is not None
                    comp += [-1.0, 1.0]
                    force += [-1.0, 1.0]
                else:
                    comp += list(spring.compression)
                    force += list(spring.force)
                ptr.append(len(comp))
        self._tab_ptr = np.array(ptr, dtype=np.int64)
        self._tab_comp = np.array(comp)
        self._tab_force = np.array(force)
        self._rigid = rigid
        self._base = base
        # B (station values at supports) and E (rear-end totals), column by column
        layout = LoadLayout.empty().with_supports(items, self.x_nodes)
        n_c = len(rows)
        B = np.zeros((n_c, n))
        E = np.zeros((5, n))
        q = self._sup_query
        for j in range(n):
            u = np.zeros(n)
            u[j] = 1.0
            out_v, out_l, out_t, totals = self._deform(layout, u, q)
            E[:, j] = totals
            B[:, j] = self._station_values(out_v, out_l, out_t)
        self._B = B
        self._E = E

    def _station_values(self, out_v, out_l, out_t) -> np.ndarray:
        rq, kind = self._row_query, self._row_kind
        w = out_v[rq, 3]
        v = out_l[rq, 3]
        phi_eff = self._row_cos * out_t[rq, 1] + self._row_sin * out_v[rq, 2]
        return np.where(kind == 0, w, np.where(kind == 1, v, phi_eff))

    def _resultant(self, totals: np.ndarray) -> tuple[float, float]:
        """|ΣF| (N) and |ΣM| about the front end (N m) from the rear-end totals of a pass
        (the shears are the force sums; M_front = V L − M(L) per bending plane)."""
        Vv, Mv, Vl, Ml, T = totals
        L = self.length
        return math.hypot(Vv, Vl), math.hypot(T, Mv - Vv * L, Ml - Vl * L)

    def _deform(self, layout: LoadLayout, u: np.ndarray, queries):
        """States at sorted stations (or at (segment, offset) pairs) for the solution u."""
        if not isinstance(queries, tuple):
            queries = locate(self.x_nodes, queries)
        nq = queries[0].size
        out_v = np.empty((nq, 4))
        out_l = np.empty((nq, 4))
        out_t = np.empty((nq, 2))
        totals = kernel.deform(
            self.lengths,
            *self._inv,
            *layout.arrays(),
            *layout.support_arrays(),
            u,
            self._i_const,
            queries,
            out_v,
            out_l,
            out_t,
        )
        return out_v, out_l, out_t, np.array(totals)

    # -- loads

    def items(
        self,
        loads: Sequence[Load],
        gravity: float = 0.0,
        lateral_acceleration: float = 0.0,
        segment_load: str = "uniform",
        roll_feedback: bool = True,
    ) -> LoadLayout:
        """The load items of one load case (applied loads, segment weights, supports)."""
        if segment_load not in ("uniform", "point"):
            raise BeamInputError(
                f"segment_load: expected 'uniform' or 'point', got {segment_load!r}"
            )
        with np.errstate(over="ignore", invalid="ignore"):  # checked once at the end
            return self._items(
                loads,
                _finite(gravity, "gravity"),
                _finite(lateral_acceleration, "lateral_acceleration"),
                segment_load,
                roll_feedback,
            )

    def _items(self, loads, g, ay, segment_load, roll_feedback) -> LoadLayout:
        z_na = self.neutral_axis_height
        b = ItemBuilder()
        L = self.length
        for i, load in enumerate(loads):
            name = f"loads[{i}]"
            h = 0.0 if load.z is None else _finite(load.z, f"{name}.z") - z_na
            y = _finite(load.y, f"{name}.y")
            if isinstance(load, PointLoad):
                x = _finite(load.x, f"{name}.x")
                if not 0.0 <= x <= L:
                    raise BeamInputError(f"{name}.x: {x} m is outside the chassis [0, {L:g}] m")
                fz, fy, mx, my, mz = (
                    _finite(getattr(load, k), f"{name}.{k}") for k in ("fz", "fy", "mx", "my", "mz")
                )
                b.point(x, fz, fy, mx - h * fy + y * fz, my, mz)
                if roll_feedback and h != 0.0 and fz != 0.0:
                    b.feedback_couple(x, -h * fz)
            elif isinstance(load, UniformLoad):
                xs = _finite(load.x_start, f"{name}.x_start")
                xe = _finite(load.x_end, f"{name}.x_end")
                if not 0.0 <= xs < xe <= L:
                    raise BeamInputError(
                        f"{name}: [x_start, x_end] = [{xs}, {xe}] m must satisfy "
                        f"0 <= x_start < x_end <= {L:g} m"
                    )
                qz, qy, tx = (_finite(getattr(load, k), f"{name}.{k}") for k in ("qz", "qy", "tx"))
                b.uniform(xs, xe, qz, qy, tx - h * qy + y * qz)
                if roll_feedback and h != 0.0 and qz != 0.0:
                    inner = self.x_nodes[(self.x_nodes > xs) & (self.x_nodes < xe)]
                    edges = np.concatenate(([xs], inner, [xe]))
                    b.feedback_pieces(edges, -h * qz)
            else:
                raise BeamInputError(f"{name}: not a PointLoad or UniformLoad: {load!r}")
        if (g != 0.0 or ay != 0.0) and np.any(self.mass > 0.0):
            fz = -self.mass * g
            fy = -self.mass * ay
            h = self.cg_z - z_na
            tx = self.cg_y * fz - h * fy
            if segment_load == "point":
                mids = 0.5 * (self.x_nodes[:-1] + self.x_nodes[1:])
                b.points(mids, fz, fy, tx)
                if roll_feedback and g != 0.0 and np.any(h != 0.0):
                    sel = (h != 0.0) & (fz != 0.0)
                    for x, c in zip(mids[sel], (-h * fz)[sel], strict=True):
                        b.feedback_couple(float(x), float(c))
            else:
                b.segment_steps(
                    self.x_nodes, fz / self.lengths, fy / self.lengths, tx / self.lengths
                )
                if roll_feedback and g != 0.0 and np.any(h != 0.0):
                    for i in np.nonzero((h != 0.0) & (fz != 0.0))[0]:
                        coef = float(-h[i] * fz[i] / self.lengths[i])
                        b.feedback_pieces(self.x_nodes[i : i + 2], coef)
        layout = b.build().with_supports(self._support_items, self.x_nodes)
        if not all(np.all(np.isfinite(a)) for a in (*layout.amp, layout.fb_coef)):
            raise BeamInputError(
                "loads: the loads overflow double precision (mass × gravity or a load too "
                "large); check the units"
            )
        return layout

    # -- solving

    def load_case(
        self,
        loads: Sequence[Load] = (),
        *,
        gravity: float = 0.0,
        lateral_acceleration: float = 0.0,
        segment_load: str = "uniform",
        roll_feedback: bool = True,
        tol: float = 1e-12,
        max_newton: int = 50,
        max_feedback: int = 1000,
    ) -> BeamLoadCase:
        """The loads laid out for repeated compiled solves (see :class:`BeamLoadCase`)."""
        layout = self.items(loads, gravity, lateral_acceleration, segment_load, roll_feedback)
        return BeamLoadCase(self, layout, tol, max_newton, max_feedback)

    def solve(
        self,
        loads: Sequence[Load] = (),
        *,
        gravity: float = 0.0,
        lateral_acceleration: float = 0.0,
        stations: Iterable[float] | None = None,
        segment_load: str = "uniform",
        roll_feedback: bool = True,
        tol: float = 1e-12,
        max_newton: int = 50,
        max_feedback: int = 1000,
    ) -> Deformation:
        """Solve the chassis under ``loads`` plus its own weight (``gravity``, m/s²) and
        lateral inertia (``lateral_acceleration``, m/s², d'Alembert load −m a_y).

        ``segment_load``: the segments' mass loads as a uniform load over each segment, or
        as a point load at its centre. ``stations``: where to report (default: all nodes).
        """
        problem = self.load_case(
            loads,
            gravity=gravity,
            lateral_acceleration=lateral_acceleration,
            segment_load=segment_load,
            roll_feedback=roll_feedback,
            tol=tol,
            max_newton=max_newton,
            max_feedback=max_feedback,
        )
        problem.solve()
        q = self.x_nodes if stations is None else np.asarray(list(stations), dtype=float)
        return problem.deformation(q)

    def check_resolve(
        self,
        deformation: Deformation,
        loads: Sequence[Load] = (),
        *,
        gravity: float = 0.0,
        lateral_acceleration: float = 0.0,
        force_tol: float,
        moment_tol: float,
        mismatch_tol: float = math.inf,
        segment_load: str = "uniform",
        roll_feedback: bool = True,
    ) -> ResolveCheck:
        """Error estimate (docs/physics.md): keep ``deformation`` under new loads, or re-solve?

        The kept reactions and twist are put against the new loads: the force (N) and
        moment (N m, about the front end) they leave unbalanced, and how far the supports
        are off their spring laws (m or rad). ``needs_resolve`` when any exceeds its tolerance.
        """
        old = deformation._problem
        if old.chassis is not self:
            raise BeamInputError("deformation: was solved for another chassis")
        layout = self.items(loads, gravity, lateral_acceleration, segment_load, roll_feedback)
        problem = BeamLoadCase(self, layout, old.tol, old.max_newton, old.max_feedback)
        problem.u[:] = old.u
        problem.set_feedback_from(old)
        force, moment, mismatch = problem.residuals()
        return ResolveCheck(
            force,
            moment,
            mismatch,
            bool(force > force_tol or moment > moment_tol or mismatch > mismatch_tol),
        )


def check_carried(chassis: BeamChassis, d: Deformation) -> None:
    """A :class:`BeamSolveError` naming each support whose spring cannot carry its share of
    the load: the reaction lies beyond the forces its law spans (a table's last row, a
    linear spring's ±1 m or ±1 rad), so the solution extrapolates it to a compression no
    spring has (springs too weak for the load). The roll spring of a support at an angle ψ
    is not checked (its moment is split between torsion and bending)."""
    problems = []
    for i, (s, r) in enumerate(zip(chassis.supports, d.support_reactions, strict=True)):
        for name, spring, force, unit in (("kz", s.kz, r.fz, "m"), ("ky", s.ky, r.fy, "m"),
                                          ("k_roll", s.k_roll if s.psi == 0.0 else None,
                                           r.mx, "rad")):  # fmt: skip
            if spring is None or spring.rigid:
                continue
            c, f = np.array(spring.compression), np.array(spring.force)
            end = -1 if force > f[-1] else 0 if force < f[0] else None
            if end is None:
                continue
            k = end - 1 if end == -1 else 1
            slope = (f[end] - f[k]) / (c[end] - c[k])
            reach = c[end] + (force - f[end]) / slope if slope > 0.0 else math.inf
            problems.append(
                f"supports[{i}] (x = {s.x:g} m) {name}: its spring gives {f[end]:.4g} at the "
                f"end of its law ({c[end]:g} {unit}) and the load needs {force:.4g}, which "
                f"the law reaches only at a compression of {reach:.4g} {unit}: the spring is "
                "too weak for the load (extend its table to the bump stop, or stiffen it)"
            )
    if problems:
        raise BeamSolveError("\n".join(problems))


def solve(chassis: BeamChassis, loads: Sequence[Load] = (), **options) -> Deformation:
    """Solve ``chassis`` under ``loads``; see :meth:`BeamChassis.solve` for the options."""
    return chassis.solve(loads, **options)


def _property_table(value, name: str, length: float) -> tuple[np.ndarray, np.ndarray]:
    """(x_from, value) arrays of a number or a piecewise-constant table."""
    if np.ndim(value) == 0:
        v = _finite(value, name)
        return np.array([0.0]), np.array([v])
    arr = np.asarray(value, dtype=float)
    if arr.ndim != 2 or arr.shape[1] != 2 or arr.shape[0] < 1:
        raise BeamInputError(f"{name}: expected a number or a table [[x_from, value], ...]")
    if not np.all(np.isfinite(arr)):
        raise BeamInputError(f"{name}: table values must be finite numbers")
    if arr[0, 0] != 0.0:
        raise BeamInputError(f"{name}: the table must start at x_from = 0, not {arr[0, 0]:g}")
    if np.any(np.diff(arr[:, 0]) <= 0.0) or arr[-1, 0] >= length:
        raise BeamInputError(
            f"{name}: x_from must increase strictly and stay below length {length:g} m"
        )
    return arr[:, 0], arr[:, 1]


_STATUS_WORDS = {
    kernel.NEWTON_NOT_CONVERGED: (
        "the non-linear supports did not converge; check that every spring table rises "
        "with compression and covers the loads (raise max_newton if it is close)"
    ),
    kernel.SINGULAR: (
        "the support system is singular: two rigid supports at one station, or a plane "
        "held only by springs on flat branches of their tables"
    ),
    kernel.ROLL_FEEDBACK_DIVERGED: (
        "the roll feedback diverged: the weight above the neutral axis overturns the chassis "
        "faster than its roll supports restore it (the chassis is unstable in roll)"
    ),
}


class BeamLoadCase:
    """One load case on one chassis, laid out for the compiled kernels.

    :meth:`solve` is the re-solve a time simulation repeats (one compiled call: one pass
    per plane for the applied loads and the small support system); :meth:`deformation`
    evaluates the solution at any stations. Update load amplitudes in place between solves
    through ``layout.amp`` (positions fixed), as a simulation does."""

    def __init__(self, chassis: BeamChassis, layout: LoadLayout, tol, max_newton, max_feedback):
        self.chassis = chassis
        self.layout = layout
        self.tol = tol
        self.max_newton = max_newton
        self.max_feedback = max_feedback
        self.u = np.zeros(chassis._n_unknowns)
        # support compressions: Newton starts from the last solve's (warm start in time)
        self.delta = np.zeros(len(chassis._rows))
        n = chassis._n_unknowns
        n_c = len(chassis._rows)
        n_fq = layout.fb_query_pos.size
        # the factorised support system, kept while no spring changes table piece, and the
        # kernel's scratch arrays: a re-solve allocates nothing
        factors = (
            np.zeros((n, n)),
            np.zeros(n),
            np.zeros(n),
            np.zeros(n, dtype=np.int64),
            np.full(n_c + 1, -2),
        )
        work = (
            np.zeros(n_c + 5),
            np.zeros(n_c + 5),
            np.zeros(n),
            np.zeros(n_c, dtype=np.int64),
            np.zeros((n_fq, 2)),
            np.zeros(n_fq),
        )
        self.iterations = {"newton": 0, "roll_feedback": 0}
        c = chassis
        lay = layout
        #: the arguments of ``core.beam.solve_supports``, built once: a compiled loop (a
        #: time simulation) calls the kernel with them directly
        self.kernel_args = (
            c.lengths,
            c._inv[2],
            *lay.arrays(),
            *(np.ascontiguousarray(G.T) for G in influence(c, lay)),
            c._B,
            c._E,
            c._row_dir,
            c._row_u,
            *lay.support_arrays(),
            c._tab_ptr,
            c._tab_comp,
            c._tab_force,
            c._base,
            c._rigid,
            self.delta,
            lay.fb_item,
            lay.fb_coef,
            lay.fb_query,
            lay.fb_query_idx,
            int(c._i_const[4]),
            *factors,
            work,
            float(tol),
            int(max_newton),
            int(max_feedback),
            self.u,
        )

    def solve(self) -> None:
        """Solve for the support reactions and rigid-motion constants (``self.u``)."""
        status, newton, feedback = kernel.solve_supports(*self.kernel_args)
        if status != kernel.OK:
            raise BeamSolveError(_STATUS_WORDS[status])
        if not np.all(np.isfinite(self.u)):
            raise BeamSolveError(
                "the solution is not finite: loads or stiffnesses are too large or too small "
                "for double precision (check their units)"
            )
        self.iterations = {"newton": int(newton), "roll_feedback": int(feedback)}

    def set_feedback_from(self, other: BeamLoadCase) -> None:
        """Roll-feedback torques of this load set at the twist of another solution."""
        lay = self.layout
        if lay.fb_item.size == 0:
            return
        _, _, out_t, _ = other.chassis._deform(other.layout, other.u, lay.fb_query)
        lay.amp[2][lay.fb_item] = lay.fb_coef * out_t[lay.fb_query_idx, 1]

    def residuals(self) -> tuple[float, float, float]:
        """|ΣF| (N), |ΣM| about the front end (N m), worst support-law mismatch."""
        c = self.chassis
        out_v, out_l, out_t, totals = c._deform(self.layout, self.u, c._sup_query)
        force, moment = c._resultant(totals)
        s = c._station_values(out_v, out_l, out_t)
        mismatch = 0.0
        for i, d in enumerate(c._row_dir):
            base = c._base[d]
            if c._rigid[d]:
                mismatch = max(mismatch, abs(s[i] - base))
                continue
            lo, hi = c._tab_ptr[d], c._tab_ptr[d + 1]
            f, k_t = kernel.spring_force(c._tab_comp[lo:hi], c._tab_force[lo:hi], base - s[i])
            R = self.u[c._row_u[i]]
            mismatch = max(mismatch, abs(R - f) / k_t if k_t > 0 else (math.inf if R != f else 0.0))
        return force, moment, mismatch

    def deformation(self, stations: np.ndarray) -> Deformation:
        c = self.chassis
        st = np.asarray(stations, dtype=float).ravel()
        if not np.all(np.isfinite(st)) or st.size == 0:
            raise BeamInputError("stations: expected finite numbers")
        if st.min() < 0.0 or st.max() > c.length:
            raise BeamInputError(f"stations: must lie on the chassis [0, {c.length:g}] m")
        if np.all(np.diff(st) >= 0.0):
            out_v, out_l, out_t, totals = c._deform(self.layout, self.u, st)
        else:
            order = np.argsort(st, kind="stable")
            out_v, out_l, out_t, totals = c._deform(self.layout, self.u, st[order])
            inv = np.empty_like(order)
            inv[order] = np.arange(order.size)
            out_v, out_l, out_t = out_v[inv], out_l[inv], out_t[inv]
        if not all(np.all(np.isfinite(a)) for a in (out_v, out_l, out_t, totals)):
            raise BeamSolveError(
                "the deformation is not finite: loads, stiffnesses or heights are too large "
                "for double precision (check their units)"
            )
        force, moment = c._resultant(totals)
        reactions = []
        for k, s in enumerate(c.supports):
            iz, iy, ir = c._u_index[k]
            m_roll = 0.0 if ir is None else self.u[ir]
            reactions.append(
                SupportReaction(
                    s.x,
                    0.0 if iz is None else float(self.u[iz]),
                    0.0 if iy is None else float(self.u[iy]),
                    float(m_roll * math.cos(s.psi)),
                    float(m_roll * math.sin(s.psi)),
                )
            )
        return Deformation(
            stations=st,
            vertical_deflection=out_v[:, 3],
            lateral_deflection=out_l[:, 3],
            twist=out_t[:, 1],
            vertical_slope=out_v[:, 2],
            lateral_slope=out_l[:, 2],
            bending_moment_vertical=out_v[:, 1],
            bending_moment_lateral=out_l[:, 1],
            shear_vertical=out_v[:, 0],
            shear_lateral=out_l[:, 0],
            torque=out_t[:, 0],
            support_reactions=reactions,
            residuals={"force": force, "moment": moment},
            iterations=dict(self.iterations),
            _problem=self,
        )
