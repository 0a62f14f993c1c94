"""Reference trees for tests and benchmarks: the 44-DOF tractor + 3-axle semi-trailer of
docs/physics.md, modular vehicle and random trees of any size."""

from __future__ import annotations

import numpy as np

from truckdyn.constants import G

from .dynamics import forward_kinematics
from .joints import JOINT_KINDS
from .model import Model, TreeBuilder


def _box(mass: float, lx: float, ly: float, lz: float) -> np.ndarray:
    """Principal moments of a uniform box [kg·m²]."""
    return mass / 12.0 * np.array([ly**2 + lz**2, lx**2 + lz**2, lx**2 + ly**2])


def _wheel(mass: float, radius: float, width: float) -> np.ndarray:
    """Principal moments of a wheel spinning about y [kg·m²]."""
    spin = 0.5 * mass * radius**2
    tilt = mass * (3.0 * radius**2 + width**2) / 12.0
    return np.array([tilt, spin, tilt])


def tractor_semitrailer(springs: bool = True) -> Model:
    """The reference 4x2 tractor with a 3-axle semi-trailer as a 44-DOF tree
    (docs/physics.md).

    Tractor: front frame on a free joint (6), rear frame on a torsion joint (1), cabin (6) and
    engine/gearbox (6) on free joints, steer and drive axles on bounce + roll (2 + 2), two steer
    and two drive wheel spins (drive twins paired). Fifth wheel: the coupler plate on pitch + yaw
    (2) and the trailer's front frame on a roll joint (1: the fifth wheel's roll stiffness).
    Trailer: three frame masses joined by two torsion joints (2), three axles on bounce + roll (6),
    six wheel spins, and two payload blocks fixed to the frame. 25 bodies, nq = 47, nv = 44.

    With ``springs``, every joint carries a spring/damper (stand-ins for the suspension, mount and
    coupling force elements; wheel spins only a bearing damper) and every wheel centre is held to
    the world by a bushing, relaxed at the design pose (a stand-in for the tyre's vertical,
    longitudinal and lateral rates). The design pose has the tractor frame's origin 1 m high.
    """
    b = TreeBuilder()

    def sd(k: float, c: float) -> dict:
        return {"stiffness": k, "damping": c} if springs else {}

    def box(mass: float, lx: float, ly: float, lz: float) -> dict:
        return {"mass": mass, "inertia": _box(mass, lx, ly, lz)}

    mount6 = sd(np.array([2e5, 2e5, 4e5, 3e5, 3e5, 2e5]), np.array([4e3] * 3 + [3e3] * 3))
    roll = (1.0, 0.0, 0.0)
    b.add_body(
        "tractor_front",
        "world",
        "free",
        **box(3500.0, 3.0, 1.0, 0.4),
        com=(0.0, 0.0, 0.05),
        translation=(0.0, 0.0, 1.0),
    )
    b.add_body(
        "tractor_rear",
        "tractor_front",
        "revolute",
        axis=roll,
        **box(2500.0, 3.0, 1.0, 0.4),
        com=(-1.5, 0.0, 0.05),
        translation=(-1.5, 0.0, 0.0),
        **sd(2.0e6, 2.0e4),
    )
    b.add_body(
        "cabin",
        "tractor_front",
        "free",
        **box(1400.0, 2.0, 2.4, 2.2),
        com=(0.0, 0.0, 0.8),
        translation=(0.9, 0.0, 0.5),
        **mount6,
    )
    b.add_body(
        "engine",
        "tractor_front",
        "free",
        **box(1200.0, 1.6, 0.9, 1.0),
        translation=(0.3, 0.0, -0.1),
        **mount6,
    )
    b.add_body(
        "steer_axle",
        "tractor_front",
        "bounce_roll",
        **box(900.0, 0.3, 2.0, 0.3),
        translation=(1.0, 0.0, -0.5),
        **sd(np.array([6e5, 4e5]), np.array([2e4, 1e4])),
    )
    b.add_body(
        "drive_axle",
        "tractor_rear",
        "bounce_roll",
        **box(1100.0, 0.3, 2.0, 0.3),
        translation=(-1.5, 0.0, -0.5),
        **sd(np.array([9e5, 6e5]), np.array([3e4, 1.5e4])),
    )
    b.add_body(
        "coupler",
        "tractor_rear",
        "pitch_yaw",
        **box(150.0, 1.2, 1.2, 0.2),
        translation=(-1.0, 0.0, 0.3),
        **sd(np.array([2e4, 5e3]), np.array([2e3, 5e2])),
    )
    b.add_body(
        "trailer_front",
        "coupler",
        "revolute",
        axis=roll,
        **box(4000.0, 5.0, 2.5, 0.6),
        com=(-2.5, 0.0, 0.3),
        translation=(0.0, 0.0, 0.1),
        **sd(3e6, 3e4),
    )
    b.add_body(
        "trailer_mid",
        "trailer_front",
        "revolute",
        axis=roll,
        **box(3500.0, 4.0, 2.5, 0.6),
        com=(-2.0, 0.0, 0.3),
        translation=(-5.0, 0.0, 0.0),
        **sd(2.5e6, 2.5e4),
    )
    b.add_body(
        "trailer_rear",
        "trailer_mid",
        "revolute",
        axis=roll,
        **box(3000.0, 4.0, 2.5, 0.6),
        com=(-2.0, 0.0, 0.3),
        translation=(-4.0, 0.0, 0.0),
        **sd(2.5e6, 2.5e4),
    )
    b.add_body(
        "payload_front",
        "trailer_front",
        "fixed",
        **box(6000.0, 2.0, 2.4, 1.5),
        translation=(-3.0, 0.0, 1.2),
    )
    b.add_body(
        "payload_rear",
        "trailer_rear",
        "fixed",
        **box(5000.0, 2.0, 2.4, 1.5),
        translation=(-2.0, 0.0, 1.2),
    )
    for k, x in ((1, -0.2), (2, -1.5), (3, -2.8)):
        b.add_body(
            f"trailer_axle_{k}",
            "trailer_rear",
            "bounce_roll",
            **box(700.0, 0.3, 2.0, 0.3),
            translation=(x, 0.0, -0.6),
            **sd(np.array([6e5, 4e5]), np.array([2e4, 1e4])),
        )
    wheels = []
    for axle, tag, mass in [("steer_axle", "steer", 60.0), ("drive_axle", "drive", 120.0)] + [
        (f"trailer_axle_{k}", f"trailer_{k}", 60.0) for k in (1, 2, 3)
    ]:
        for side, y in (("left", 0.95), ("right", -0.95)):
            wheels.append(
                (
                    b.add_body(
                        f"wheel_{tag}_{side}",
                        axle,
                        "revolute",
                        axis=(0.0, 1.0, 0.0),
                        mass=mass,
                        inertia=_wheel(mass, 0.5, 0.3),
                        translation=(0.0, y, 0.0),
                        **sd(0.0, 5.0),
                    ),
                    mass / 60.0,
                )
            )
    if not springs:
        return b.build()
    design = b.build()
    centres = forward_kinematics(design, design.rest_q()).position
    for name, twin in wheels:  # a twin pair (the drive wheels) counts as two tyres
        b.add_bushing(
            f"tyre_{name.removeprefix('wheel_')}",
            "world",
            centres[design.body_index(name)],
            name,
            (0.0, 0.0, 0.0),
            twin * np.array([3e5, 2e5, 9e5]),
            twin * np.array([3e3, 2e3, 2e3]),
        )
    return b.build()


def random_tree(n_bodies: int, rng: np.random.Generator, kinds: tuple[str, ...] | None = None,
                gravity: tuple[float, float, float] = (0.0, 0.0, -G)) -> Model:  # fmt: skip
    """A random tree of ``n_bodies`` bodies: random parents (one in twenty on the world), joint
    types (all of :data:`JOINT_KINDS` unless ``kinds``; body 0 always free), placements, axes,
    masses, centres of mass and physically valid inertias, and random joint springs/dampers."""
    kinds = tuple(JOINT_KINDS) if kinds is None else kinds
    b = TreeBuilder(gravity=gravity)
    for i in range(n_bodies):
        kind = "free" if i == 0 else str(rng.choice(kinds))
        # mostly one tree; now and then another root (a second vehicle)
        parent = "world" if i == 0 or rng.random() < 0.05 else f"b{rng.integers(0, i)}"
        A = rng.normal(size=(3, 3))
        Q, _ = np.linalg.qr(A)
        Q *= np.sign(np.linalg.det(Q))
        # principal moments from a random box: always satisfy the triangle inequality
        mass = float(rng.uniform(0.5, 50.0))
        moments = _box(mass, *rng.uniform(0.1, 2.0, size=3))
        nv = JOINT_KINDS[kind].nv
        axis = None
        if JOINT_KINDS[kind].has_axis:
            axis = rng.normal(size=3)
            axis /= np.linalg.norm(axis)
        R0, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        R0 *= np.sign(np.linalg.det(R0))
        b.add_body(f"b{i}", parent, kind, mass=mass, com=rng.normal(scale=0.3, size=3),
                   inertia=Q @ np.diag(moments) @ Q.T, translation=rng.normal(scale=0.5, size=3),
                   rotation=R0, axis=axis, stiffness=rng.uniform(0.0, 100.0, size=nv),
                   damping=rng.uniform(0.0, 2.0, size=nv))  # fmt: skip
    return b.build()


def random_state(model: Model, rng: np.random.Generator, scale: float = 1.0) -> tuple:
    """Random coordinates (unit quaternions), velocities and accelerations of a model."""
    q = model.rest_q() + scale * rng.normal(size=model.nq)
    a = model.arrays
    for i, kind in enumerate(model.joint_kinds):
        if kind == "free":
            k = a.iq[i] + 3
            q[k : k + 4] /= np.linalg.norm(q[k : k + 4])
    return q, scale * rng.normal(size=model.nv), scale * rng.normal(size=model.nv)
