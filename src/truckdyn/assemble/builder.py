"""The vehicle builder: a multibody tree plus the vehicle's force elements, placed in unit
coordinates.

Design pose: the combination stands straight on flat ground (z = 0), every joint at zero. A
unit's point (station s rearward from its chassis front, y left, z above ground) lies at the
world point (X_u − s, y, z), X_u the world x of the unit's front end (0 for the first unit;
each coupling point coincides on both units). Every body keeps the world position of its
frame origin in the design pose, and all body frames are parallel there, so a body-frame
point is the world point minus that origin.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from truckdyn.constants import G
from truckdyn.multibody.model import TreeBuilder
from truckdyn.tyres.model import flags_for, tables_of, two_sided_slip_range

from .elements import ElementArrays

AXES = {"x": 0, "y": 1, "z": 2}


def law_table(law) -> list[tuple[float, float]]:
    """A spec force law (linear or table) as table rows (x, force), extrapolated linearly."""
    if law.kind == "linear":
        return [(-1.0, -law.rate), (1.0, law.rate)]
    return [(float(x), float(f)) for x, f in law.table]


def law_rate(law) -> float:
    """The law's slope at x = 0 [N/m or N s/m]."""
    rows = law_table(law)
    xs = np.array([r[0] for r in rows])
    k = int(np.clip(np.searchsorted(xs, 0.0) - 1, 0, len(rows) - 2))
    return (rows[k + 1][1] - rows[k][1]) / (rows[k + 1][0] - rows[k][0])


@dataclass
class _Strut:
    name: str
    a: int
    b: int
    pa: np.ndarray
    pb: np.ndarray
    axis: int
    sign: float
    preload: float
    spring: list
    damper: list
    stops: tuple[float, float, float]
    share: int
    level: float
    rate0: float
    valve: int


@dataclass
class _Tyre:
    name: str
    body: int
    axle: int
    centre: np.ndarray
    model: object
    side: str


@dataclass
class VehicleBuilder:
    """Collects bodies (through a :class:`TreeBuilder`), struts, lash springs and tyres."""

    tree: TreeBuilder = field(default_factory=lambda: TreeBuilder(gravity=(0.0, 0.0, -G)))
    unit_x: dict[str, float] = field(default_factory=dict)
    origin: dict[str, np.ndarray] = field(default_factory=dict)
    body_unit: dict[str, str] = field(default_factory=dict)
    bodies: list[str] = field(default_factory=list)
    struts: list[_Strut] = field(default_factory=list)
    lash: list[tuple[str, float, float, float]] = field(default_factory=list)
    tyres: list[_Tyre] = field(default_factory=list)
    shares: list[str] = field(default_factory=list)
    valves: list[str] = field(default_factory=list)

    def world(self, unit: str, s: float, y: float, z: float) -> np.ndarray:
        """World point (design pose) of the unit point (s, y, z)."""
        return np.array([self.unit_x[unit] - s, y, z])

    def local(self, body: str, point: np.ndarray) -> np.ndarray:
        """Body-frame coordinates of a world point of the design pose (world: itself)."""
        return point - self.origin[body] if body != "world" else point

    def add_body(self, name: str, parent: str, joint: str, at: np.ndarray, *, mass: float,
                 cg: np.ndarray, inertia, unit: str, **joint_options) -> str:  # fmt: skip
        """A body whose frame origin is the world point ``at`` and whose CG is the world
        point ``cg`` (design pose), on a ``joint`` placed at ``at``."""
        self.tree.add_body(
            name,
            parent,
            joint,
            mass=mass,
            inertia=inertia,
            com=cg - at,
            translation=self.local(parent, at),
            **joint_options,
        )
        self.origin[name] = np.asarray(at, dtype=float)
        self.body_unit[name] = unit
        self.bodies.append(name)
        return name

    def index(self, body: str) -> int:
        """Index of a body in the tree (the order of :meth:`add_body`)."""
        return self.bodies.index(body)

    def add_strut(self, name: str, a: str, b: str, at: np.ndarray, axis: str, sign: float, *,
                  preload: float = 0.0, spring=None, damper=None, stops=None,
                  levelling: float = 0.0, share: str | None = None,
                  valve: str | None = None) -> None:  # fmt: skip
        """A strut between bodies a and b at the world point ``at`` (see :mod:`.elements`);
        ``spring``/``damper`` are spec laws or None, ``stops`` a spec BumpStops or None;
        struts given the same ``share`` name share their load (interconnected air springs),
        levelled ones with the same ``valve`` name one levelling valve."""
        for label, known in ((share, self.shares), (valve, self.valves)):
            if label is not None and label not in known:
                known.append(label)
        self.struts.append(_Strut(
            name, self.index(a), self.index(b), self.local(a, at), self.local(b, at),
            AXES[axis], float(sign), float(preload),
            law_table(spring) if spring is not None else [],
            law_table(damper) if damper is not None else [],
            (stops.bump, stops.rebound, stops.rate) if stops is not None else (0.0, 0.0, 0.0),
            self.shares.index(share) if share is not None else -1, float(levelling),
            law_rate(spring) if spring is not None else 0.0,
            self.valves.index(valve) if levelling > 0.0 and valve is not None else -1,
        ))  # fmt: skip

    def add_lash(self, joint: str, stiffness: float, damping: float, lash: float) -> None:
        """A lash spring on the first coordinate of ``joint`` (see :mod:`.elements`)."""
        self.lash.append((joint, float(stiffness), float(damping), float(lash)))

    def add_tyre(self, name: str, wheel: str, axle: str, centre: np.ndarray, model,
                 side: str) -> None:  # fmt: skip
        """A tyre on ``wheel`` (its centre in the wheel's frame) steering about ``axle``'s z."""
        self.tyres.append(
            _Tyre(
                name,
                self.index(wheel),
                self.index(axle),
                np.asarray(centre, dtype=float),
                model,
                side,
            )
        )

    def build(self):
        """The tree and the element arrays."""
        model = self.tree.build()
        st = self.struts
        rows: list[tuple[float, float]] = []

        def place(table: list) -> tuple[int, int]:
            first = len(rows)
            rows.extend(table)
            return first, len(table)

        spring = [place(s.spring) for s in st]
        damper = [place(s.damper) for s in st]
        tab = np.array(rows, dtype=float).T if rows else np.zeros((2, 0))
        ls_iq = [model.arrays.iq[model.joint_index(j)] for j, *_ in self.lash]
        ls_iv = [model.arrays.iv[model.joint_index(j)] for j, *_ in self.lash]
        tables, counts = tables_of([t.model for t in self.tyres])

        def arr(values, shape, dtype=np.float64):
            return np.ascontiguousarray(np.array(values, dtype=dtype).reshape(shape))

        ns, nt = len(st), len(self.tyres)
        ea = ElementArrays(
            st_a=arr([s.a for s in st], (ns,), np.int64),
            st_b=arr([s.b for s in st], (ns,), np.int64),
            st_pa=arr([s.pa for s in st], (ns, 3)),
            st_pb=arr([s.pb for s in st], (ns, 3)),
            st_axis=arr([s.axis for s in st], (ns,), np.int64),
            st_sign=arr([s.sign for s in st], (ns,)),
            st_preload=arr([s.preload for s in st], (ns,)),
            st_spring=arr(spring, (ns, 2), np.int64),
            st_damper=arr(damper, (ns, 2), np.int64),
            st_stops=arr([s.stops for s in st], (ns, 3)),
            st_share=arr([s.share for s in st], (ns,), np.int64),
            st_level=arr([s.level for s in st], (ns,)),
            st_valve=arr([s.valve for s in st], (ns,), np.int64),
            st_rate0=arr([s.rate0 for s in st], (ns,)),
            tab=np.ascontiguousarray(tab),
            ls_iq=arr(ls_iq, (-1,), np.int64),
            ls_iv=arr(ls_iv, (-1,), np.int64),
            ls_k=arr([k for _, k, _, _ in self.lash], (-1,)),
            ls_c=arr([c for _, _, c, _ in self.lash], (-1,)),
            ls_lash=arr([g for *_, g in self.lash], (-1,)),
            ty_body=arr([t.body for t in self.tyres], (nt,), np.int64),
            ty_axle=arr([t.axle for t in self.tyres], (nt,), np.int64),
            ty_centre=arr([t.centre for t in self.tyres], (nt, 3)),
            ty_params=np.ascontiguousarray(
                np.stack([two_sided_slip_range(t.model.params) for t in self.tyres])
            ),
            ty_kind=arr([t.model.kind for t in self.tyres], (nt,), np.int64),
            ty_version=arr([t.model.version for t in self.tyres], (nt,), np.int64),
            ty_flags=arr([flags_for(t.model, side=t.side) for t in self.tyres], (nt,), np.int64),
            ty_tables=np.ascontiguousarray(tables),
            ty_counts=np.ascontiguousarray(counts),
        )
        for a in ea:
            a.flags.writeable = False
        return model, ea
