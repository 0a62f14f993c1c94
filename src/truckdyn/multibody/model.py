"""Tree builder → immutable :class:`Model` of flat arrays, its :class:`Data` workspace, and
:class:`State`.

Frames: every body has its own frame; the world frame is ISO 8855 (x forward, y left, z up).
A body's joint is placed in its parent's frame (``translation`` [m], ``rotation`` parent ← joint),
and the body's frame is the joint's moving frame. Mass properties are given in the body frame:
``com`` [m] and the inertia tensor about the centre of mass [kg·m²].
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from truckdyn.constants import G

from .joints import FREE, JOINT_KINDS

WORLD = "world"


class ModelArrays(NamedTuple):
    """The numbers the kernels read (all read-only). nb bodies, ne bushings; ``iq``/``iv`` hold
    nb + 1 offsets so that body i owns ``q[iq[i]:iq[i+1]]`` and ``v[iv[i]:iv[i+1]]``."""

    parent: np.ndarray  # int64[nb], -1 for the world; parent[i] < i
    jtype: np.ndarray  # int64[nb], codes of joints.JOINT_KINDS
    axis: np.ndarray  # float64[nb, 3], unit axis (revolute, prismatic) in the placement frame
    plac_rot: np.ndarray  # float64[nb, 3, 3], joint placement rotation, parent ← placement
    plac_t: np.ndarray  # float64[nb, 3], joint placement origin in the parent frame [m]
    mass: np.ndarray  # float64[nb] [kg]
    com: np.ndarray  # float64[nb, 3], centre of mass in the body frame [m]
    inertia: np.ndarray  # float64[nb, 3, 3], about the centre of mass, body axes [kg·m²]
    iq: np.ndarray  # int64[nb + 1]
    iv: np.ndarray  # int64[nb + 1]
    q_rest: np.ndarray  # float64[nq], coordinates where the joint springs are relaxed
    stiffness: np.ndarray  # float64[nv], joint spring rates per velocity coordinate
    damping: np.ndarray  # float64[nv], joint damper rates per velocity coordinate
    gravity: np.ndarray  # float64[3] [m/s²], world frame
    bu_a: np.ndarray  # int64[ne], body carrying the bushing's frame (-1: world)
    bu_b: np.ndarray  # int64[ne], the other body
    bu_pa: np.ndarray  # float64[ne, 3], mount point on a, a's frame [m]
    bu_pb: np.ndarray  # float64[ne, 3], mount point on b, b's frame [m]
    bu_k: np.ndarray  # float64[ne, 3], rates along a's axes [N/m]
    bu_c: np.ndarray  # float64[ne, 3], damping along a's axes [N·s/m]


class Data(NamedTuple):
    """Per-call workspace of the kernels (spatial vectors: world axes, at the floating origin
    ``origin``, linear part first). Create with :meth:`Model.new_data`; never shared between
    threads."""

    origin: np.ndarray  # float64[3], world position of body 0's origin at the last kinematics
    R: np.ndarray  # float64[nb, 3, 3], body → world
    r: np.ndarray  # float64[nb, 3], body origin relative to ``origin``
    S: np.ndarray  # float64[nb, 6, 6], motion subspace columns (first nv_j used)
    vel: np.ndarray  # float64[nb, 6], spatial velocities
    cb: np.ndarray  # float64[nb, 6], velocity-product accelerations Ṡ q̇
    cm: np.ndarray  # float64[nb, 6], two-axis joints: the part of cb before the second axis
    IA: np.ndarray  # float64[nb + 2, 6, 6], body / articulated / composite inertias (+ 2 slots)
    pa: np.ndarray  # float64[nb + 2, 6], bias forces (+ 2 scratch slots)
    UD: np.ndarray  # float64[nb, 6, 6], U D⁻¹ of the articulated-body algorithm
    ud: np.ndarray  # float64[nb, 6], D⁻¹ u
    acc: np.ndarray  # float64[nb, 6], spatial accelerations
    tau: np.ndarray  # float64[nv], generalised-force buffer
    fext: np.ndarray  # float64[nb, 6], wrench buffer
    qdd: np.ndarray  # float64[nv], acceleration buffer
    W: np.ndarray  # float64[6, 6], scratch
    u6: np.ndarray  # float64[6], scratch
    armature: np.ndarray  # float64[nv], added to the articulated-body D of 1- and 2-axis
    #                       joints (zero: the plain dynamics; an implicit joint damper c over
    #                       a step h enters as c·h/2)


@dataclass(frozen=True, eq=False)
class Model:
    """Immutable tree: names, sizes and the kernel arrays (:class:`ModelArrays`)."""

    body_names: tuple[str, ...]
    joint_names: tuple[str, ...]
    joint_kinds: tuple[str, ...]
    bushing_names: tuple[str, ...]
    arrays: ModelArrays
    _body_index: dict[str, int] = field(repr=False)
    _joint_index: dict[str, int] = field(repr=False)

    @property
    def nb(self) -> int:
        """Number of bodies."""
        return len(self.body_names)

    @property
    def nq(self) -> int:
        """Number of coordinates."""
        return int(self.arrays.iq[-1])

    @property
    def nv(self) -> int:
        """Number of velocities (degrees of freedom)."""
        return int(self.arrays.iv[-1])

    @property
    def q_names(self) -> tuple[str, ...]:
        """``joint.coordinate`` for every entry of q."""
        return tuple(f"{j}.{c}" for j, k in zip(self.joint_names, self.joint_kinds, strict=True)
                     for c in JOINT_KINDS[k].q_names)  # fmt: skip

    @property
    def v_names(self) -> tuple[str, ...]:
        """``joint.velocity`` for every entry of v."""
        return tuple(f"{j}.{c}" for j, k in zip(self.joint_names, self.joint_kinds, strict=True)
                     for c in JOINT_KINDS[k].v_names)  # fmt: skip

    def body_index(self, name: str) -> int:
        """Index of a body; ``"world"`` is -1."""
        if name == WORLD:
            return -1
        try:
            return self._body_index[name]
        except KeyError:
            raise ValueError(
                f"unknown body {name!r}; known bodies: {', '.join(self.body_names)}"
            ) from None

    def joint_index(self, name: str) -> int:
        """Index of a joint (= index of the body it carries)."""
        try:
            return self._joint_index[name]
        except KeyError:
            raise ValueError(
                f"unknown joint {name!r}; known joints: {', '.join(self.joint_names)}"
            ) from None

    def q_slice(self, joint: str) -> slice:
        """Where a joint's coordinates sit in q."""
        i = self.joint_index(joint)
        return slice(int(self.arrays.iq[i]), int(self.arrays.iq[i + 1]))

    def v_slice(self, joint: str) -> slice:
        """Where a joint's velocities sit in v."""
        i = self.joint_index(joint)
        return slice(int(self.arrays.iv[i]), int(self.arrays.iv[i + 1]))

    def rest_q(self) -> np.ndarray:
        """Coordinates at which every joint spring is relaxed (identity quaternions by default)."""
        return self.arrays.q_rest.copy()

    def check_vector(self, x: object, size: int, what: str) -> np.ndarray:
        """``x`` as a contiguous float64 vector of ``size`` entries, or a ValueError."""
        a = np.ascontiguousarray(x, dtype=np.float64)
        if a.ndim != 1 or a.shape[0] != size:
            got = a.shape[0] if a.ndim == 1 else f"an array of shape {a.shape}"
            raise ValueError(f"expected {size} {what}, got {got}")
        if not np.isfinite(a).all():
            raise ValueError(f"{what} contain non-finite values")
        return a

    def check_q(self, q: object) -> np.ndarray:
        """Validated coordinates (nq)."""
        return self.check_vector(q, self.nq, "coordinates")

    def check_v(self, v: object) -> np.ndarray:
        """Validated velocities (nv)."""
        return self.check_vector(v, self.nv, "velocities")

    def check_tau(self, tau: object | None) -> np.ndarray:
        """Validated generalised forces (nv); None means zero."""
        if tau is None:
            return np.zeros(self.nv)
        return self.check_vector(tau, self.nv, "generalised forces")

    def check_fext(self, fext: object | None) -> np.ndarray:
        """Validated external wrenches, shape (nb, 6): world-axes force [N] applied at the body's
        origin, then world-axes moment [N·m]; None means zero."""
        if fext is None:
            return np.zeros((self.nb, 6))
        a = np.ascontiguousarray(fext, dtype=np.float64)
        if a.shape != (self.nb, 6):
            raise ValueError(f"expected external wrenches of shape ({self.nb}, 6), got {a.shape}")
        if not np.isfinite(a).all():
            raise ValueError("external wrenches contain non-finite values")
        return a

    def new_data(self) -> Data:
        """A fresh workspace for the kernels."""
        nb, nv = self.nb, self.nv
        return Data(
            origin=np.zeros(3), R=np.zeros((nb, 3, 3)), r=np.zeros((nb, 3)),
            S=np.zeros((nb, 6, 6)), vel=np.zeros((nb, 6)), cb=np.zeros((nb, 6)),
            cm=np.zeros((nb, 6)),
            IA=np.zeros((nb + 2, 6, 6)), pa=np.zeros((nb + 2, 6)), UD=np.zeros((nb, 6, 6)),
            ud=np.zeros((nb, 6)), acc=np.zeros((nb, 6)), tau=np.zeros(nv),
            fext=np.zeros((nb, 6)), qdd=np.zeros(nv), W=np.zeros((6, 6)),
            u6=np.zeros(6), armature=np.zeros(nv),
        )  # fmt: skip

    def state(self, q: object | None = None, v: object | None = None) -> State:
        """A :class:`State` (rest coordinates and zero velocities unless given)."""
        return State(self, self.rest_q() if q is None else self.check_q(q).copy(),
                     np.zeros(self.nv) if v is None else self.check_v(v).copy())  # fmt: skip


@dataclass
class State:
    """Coordinates and velocities of a model, with access by joint name."""

    model: Model
    q: np.ndarray
    v: np.ndarray

    def joint_q(self, joint: str) -> np.ndarray:
        """View of a joint's coordinates (writable)."""
        return self.q[self.model.q_slice(joint)]

    def joint_v(self, joint: str) -> np.ndarray:
        """View of a joint's velocities (writable)."""
        return self.v[self.model.v_slice(joint)]


def _vec3(x: object, what: str) -> np.ndarray:
    a = np.asarray(x, dtype=np.float64)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ValueError(f"{what} must be 3 finite numbers, got {x!r}")
    return a


def _per_dof(x: object, n: int, what: str) -> np.ndarray:
    a = np.asarray(x, dtype=np.float64)
    if a.ndim == 0:
        a = np.full(n, float(a))
    if a.shape != (n,):
        raise ValueError(f"{what}: expected a number or {n} values, got shape {a.shape}")
    if not np.all(np.isfinite(a)) or np.any(a < 0.0):
        raise ValueError(f"{what} must be finite and non-negative, got {a.tolist()}")
    return a


def _inertia_tensor(inertia: object, body: str) -> np.ndarray:
    a = np.asarray(inertia, dtype=np.float64)
    if a.shape == (3,):
        a = np.diag(a)
    if a.shape != (3, 3) or not np.all(np.isfinite(a)):
        raise ValueError(f"inertia of body {body!r} must be 3 principal moments or a 3x3 matrix")
    if not np.allclose(a, a.T, rtol=0.0, atol=1e-12 * max(1.0, np.abs(a).max())):
        raise ValueError(f"inertia of body {body!r} is not symmetric")
    eig = np.linalg.eigvalsh(0.5 * (a + a.T))
    if eig[0] <= 1e-12 * max(eig[-1], 1e-300):
        raise ValueError(
            f"inertia of body {body!r} is not positive definite (principal moments {eig.tolist()})"
        )
    if eig[0] + eig[1] < eig[2] * (1.0 - 1e-9):
        raise ValueError(
            f"inertia of body {body!r} violates the triangle inequality (principal moments "
            f"{eig.tolist()}): no mass distribution has it"
        )
    return 0.5 * (a + a.T)


def _rotation(rotation: object | None, what: str) -> np.ndarray:
    if rotation is None:
        return np.eye(3)
    a = np.asarray(rotation, dtype=np.float64)
    if a.shape != (3, 3) or not np.all(np.isfinite(a)):
        raise ValueError(f"{what} must be a 3x3 rotation matrix")
    if not np.allclose(a @ a.T, np.eye(3), atol=1e-9) or np.linalg.det(a) < 0.0:
        raise ValueError(f"{what} is not a proper rotation matrix (orthonormal, det +1)")
    return a


@dataclass
class _Body:
    name: str
    parent: int
    kind: str
    joint_name: str
    axis: np.ndarray
    plac_rot: np.ndarray
    plac_t: np.ndarray
    mass: float
    com: np.ndarray
    inertia: np.ndarray
    q_rest: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray


@dataclass
class _Bushing:
    name: str
    a: int
    b: int
    pa: np.ndarray
    pb: np.ndarray
    k: np.ndarray
    c: np.ndarray


class TreeBuilder:
    """Builds a tree of rigid bodies, parents first; :meth:`build` freezes it into a Model."""

    def __init__(self, gravity: Sequence[float] = (0.0, 0.0, -G)) -> None:
        self._gravity = _vec3(gravity, "gravity")
        self._bodies: list[_Body] = []
        self._index: dict[str, int] = {}
        self._joints: set[str] = set()
        self._bushings: list[_Bushing] = []

    def _body(self, name: str, what: str, allow_world: bool) -> int:
        if allow_world and name == WORLD:
            return -1
        if name not in self._index:
            known = ([WORLD] if allow_world else []) + [b.name for b in self._bodies]
            raise ValueError(f"unknown {what} {name!r}; known bodies: {', '.join(known)}")
        return self._index[name]

    def add_body(
        self,
        name: str,
        parent: str,
        joint: str,
        *,
        mass: float,
        inertia: object,
        com: Sequence[float] = (0.0, 0.0, 0.0),
        translation: Sequence[float] = (0.0, 0.0, 0.0),
        rotation: object | None = None,
        axis: Sequence[float] | None = None,
        joint_name: str | None = None,
        stiffness: object = 0.0,
        damping: object = 0.0,
        q_rest: Sequence[float] | None = None,
    ) -> str:
        """Adds a body on a joint of type ``joint`` (see :mod:`.joints`) to ``parent`` (a body
        added before, or ``"world"``). The joint is placed at ``translation`` [m] / ``rotation``
        (parent ← joint) in the parent's frame; ``axis`` (unit, placement frame) for revolute and
        prismatic joints. ``stiffness``/``damping`` are joint spring/damper rates per velocity
        coordinate (a number or nv values), relaxed at ``q_rest`` (default: zero, identity
        quaternion); for a free joint the three translational rates act along the placement
        frame's axes and the rotational ones on the rotation vector from ``q_rest`` (see
        :func:`.joints.spring`). Mass [kg] > 0; ``inertia`` [kg·m²] about the centre of mass, body
        axes, as 3 principal moments or a 3x3 tensor (positive definite, physically valid).
        Returns the body's name."""
        if not isinstance(name, str) or not name or name == WORLD:
            raise ValueError(
                f"body name must be a non-empty string other than 'world', got {name!r}"
            )
        if name in self._index:
            raise ValueError(f"body {name!r} already exists")
        jname = name if joint_name is None else joint_name
        if not isinstance(jname, str) or not jname or jname in self._joints:
            raise ValueError(f"joint name {jname!r} is empty or already used")
        p = self._body(parent, "parent", allow_world=True)
        if joint not in JOINT_KINDS:
            raise ValueError(f"unknown joint type {joint!r}; known types: {', '.join(JOINT_KINDS)}")
        kind = JOINT_KINDS[joint]
        if kind.has_axis:
            if axis is None:
                raise ValueError(f"joint {jname!r} ({joint}) needs an axis")
            ax = _vec3(axis, f"axis of joint {jname!r}")
            if abs(np.linalg.norm(ax) - 1.0) > 1e-9:
                raise ValueError(
                    f"axis of joint {jname!r} must be a unit vector, got norm {np.linalg.norm(ax)}"
                )
        elif axis is not None:
            raise ValueError(f"joint {jname!r} of type {joint} takes no axis")
        else:
            ax = np.zeros(3)
        if not np.isfinite(mass) or mass <= 0.0:
            raise ValueError(f"mass of body {name!r} must be positive and finite, got {mass}")
        if q_rest is None:
            qr = np.zeros(kind.nq)
            if kind.code == FREE:
                qr[3] = 1.0
        else:
            qr = np.asarray(q_rest, dtype=np.float64)
            if qr.shape != (kind.nq,) or not np.all(np.isfinite(qr)):
                raise ValueError(f"q_rest of joint {jname!r}: expected {kind.nq} finite values")
            if kind.code == FREE and abs(np.linalg.norm(qr[3:]) - 1.0) > 1e-9:
                raise ValueError(f"q_rest of joint {jname!r}: quaternion is not of unit norm")
        self._bodies.append(
            _Body(
                name=name, parent=p, kind=joint, joint_name=jname, axis=ax,
                plac_rot=_rotation(rotation, f"rotation of joint {jname!r}"),
                plac_t=_vec3(translation, f"translation of joint {jname!r}"),
                mass=float(mass), com=_vec3(com, f"com of body {name!r}"),
                inertia=_inertia_tensor(inertia, name), q_rest=qr,
                stiffness=_per_dof(stiffness, kind.nv, f"stiffness of joint {jname!r}"),
                damping=_per_dof(damping, kind.nv, f"damping of joint {jname!r}"),
            )
        )  # fmt: skip
        self._index[name] = len(self._bodies) - 1
        self._joints.add(jname)
        return name

    def add_bushing(
        self,
        name: str,
        body_a: str,
        point_a: Sequence[float],
        body_b: str,
        point_b: Sequence[float],
        stiffness: object,
        damping: object = 0.0,
    ) -> str:
        """Adds a linear bushing between ``point_a`` on ``body_a`` (or the world) and ``point_b``
        on ``body_b`` [m, each in its body's frame]. It pulls b's point towards a's point with
        rates ``stiffness`` [N/m] and ``damping`` [N·s/m] along the axes of a's frame (a number or
        3 values); it is relaxed where the two points coincide."""
        if not isinstance(name, str) or not name or name in {b.name for b in self._bushings}:
            raise ValueError(f"bushing name {name!r} is empty or already used")
        a = self._body(body_a, "body", allow_world=True)
        b = self._body(body_b, "body", allow_world=False)
        if a == b:
            raise ValueError(f"bushing {name!r} connects body {body_b!r} to itself")
        self._bushings.append(
            _Bushing(name, a, b, _vec3(point_a, f"point_a of bushing {name!r}"),
                     _vec3(point_b, f"point_b of bushing {name!r}"),
                     _per_dof(stiffness, 3, f"stiffness of bushing {name!r}"),
                     _per_dof(damping, 3, f"damping of bushing {name!r}"))
        )  # fmt: skip
        return name

    def build(self) -> Model:
        """Freezes the tree into an immutable :class:`Model`."""
        if not self._bodies:
            raise ValueError("the tree has no bodies")
        bodies = self._bodies
        kinds = [JOINT_KINDS[b.kind] for b in bodies]
        iq = np.concatenate([[0], np.cumsum([k.nq for k in kinds])]).astype(np.int64)
        iv = np.concatenate([[0], np.cumsum([k.nv for k in kinds])]).astype(np.int64)
        bu = self._bushings

        def stack(values: list, shape: tuple, dtype: type = np.float64) -> np.ndarray:
            return np.array(values, dtype=dtype).reshape(shape)

        arrays = ModelArrays(
            parent=stack([b.parent for b in bodies], (-1,), np.int64),
            jtype=stack([k.code for k in kinds], (-1,), np.int64),
            axis=stack([b.axis for b in bodies], (-1, 3)),
            plac_rot=stack([b.plac_rot for b in bodies], (-1, 3, 3)),
            plac_t=stack([b.plac_t for b in bodies], (-1, 3)),
            mass=stack([b.mass for b in bodies], (-1,)),
            com=stack([b.com for b in bodies], (-1, 3)),
            inertia=stack([b.inertia for b in bodies], (-1, 3, 3)),
            iq=iq,
            iv=iv,
            q_rest=np.concatenate([b.q_rest for b in bodies]),
            stiffness=np.concatenate([b.stiffness for b in bodies]),
            damping=np.concatenate([b.damping for b in bodies]),
            gravity=self._gravity.copy(),
            bu_a=stack([e.a for e in bu], (-1,), np.int64),
            bu_b=stack([e.b for e in bu], (-1,), np.int64),
            bu_pa=stack([e.pa for e in bu], (-1, 3)),
            bu_pb=stack([e.pb for e in bu], (-1, 3)),
            bu_k=stack([e.k for e in bu], (-1, 3)),
            bu_c=stack([e.c for e in bu], (-1, 3)),
        )
        for a in arrays:
            a.flags.writeable = False
        return Model(
            body_names=tuple(b.name for b in bodies),
            joint_names=tuple(b.joint_name for b in bodies),
            joint_kinds=tuple(b.kind for b in bodies),
            bushing_names=tuple(e.name for e in bu),
            arrays=arrays,
            _body_index={b.name: i for i, b in enumerate(bodies)},
            _joint_index={b.joint_name: i for i, b in enumerate(bodies)},
        )
