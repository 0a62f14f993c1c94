"""Tree builder, Model and State: named access, immutability and bad-input errors."""

from __future__ import annotations

import numpy as np
import pytest

from truckdyn.multibody import (
    TreeBuilder,
    aba,
    forward_dynamics,
    mass_matrix,
    point_wrench,
    simulate,
    static_equilibrium,
)
from truckdyn.multibody.examples import tractor_semitrailer


def builder() -> TreeBuilder:
    b = TreeBuilder()
    b.add_body("chassis", "world", "free", mass=1000.0, inertia=(500.0, 2000.0, 2200.0))
    return b


@pytest.fixture(scope="module")
def truck():
    return tractor_semitrailer()


def test_sizes_names_and_slices(truck) -> None:
    assert (truck.nb, truck.nq, truck.nv) == (25, 47, 44)
    assert len(truck.q_names) == truck.nq and len(truck.v_names) == truck.nv
    assert truck.q_names[truck.q_slice("cabin")][3] == "cabin.qw"
    assert truck.v_names[truck.v_slice("steer_axle")] == ("steer_axle.vz", "steer_axle.roll_rate")
    assert truck.body_index("world") == -1
    assert truck.body_names[truck.body_index("engine")] == "engine"
    state = truck.state()
    state.joint_v("cabin")[2] = 0.5  # a writable view into state.v
    assert state.v[truck.v_slice("cabin")][2] == 0.5
    assert state.joint_q("cabin")[3] == 1.0  # identity quaternion at rest


def test_model_is_immutable(truck) -> None:
    with pytest.raises(ValueError, match="read-only"):
        truck.arrays.mass[0] = 1.0
    with pytest.raises(AttributeError):
        truck.body_names = ()


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"parent": "foo"}, r"unknown parent 'foo'; known bodies: world, chassis"),
        ({"name": "chassis"}, r"body 'chassis' already exists"),
        ({"name": "world"}, r"non-empty string other than 'world'"),
        ({"joint": "ball"}, r"unknown joint type 'ball'; known types: free, revolute"),
        ({"mass": 0.0}, r"mass of body 'axle' must be positive"),
        ({"mass": float("nan")}, r"mass of body 'axle' must be positive"),
        ({"inertia": (0.0, 0.0, 0.0)}, r"inertia of body 'axle' is not positive definite"),
        ({"inertia": [[1, 2, 0], [2, 1, 0], [0, 0, 1]]}, r"is not positive definite"),
        ({"inertia": [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]}, r"is not symmetric"),
        ({"inertia": (1.0, 1.0, 3.0)}, r"violates the triangle inequality"),
        ({"inertia": (1.0, 2.0)}, r"3 principal moments or a 3x3 matrix"),
        ({"joint": "revolute", "axis": None}, r"joint 'axle' \(revolute\) needs an axis"),
        ({"joint": "revolute", "axis": (0, 1, 1)}, r"must be a unit vector, got norm 1.41"),
        ({"joint": "bounce_roll", "axis": (0, 1, 0)}, r"takes no axis"),
        ({"rotation": np.diag([1.0, 1.0, -1.0])}, r"is not a proper rotation matrix"),
        ({"translation": (0.0, 1.0)}, r"translation of joint 'axle' must be 3 finite numbers"),
        ({"stiffness": [1.0, 2.0, 3.0]}, r"stiffness of joint 'axle': expected a number or 2"),
        ({"damping": -1.0}, r"damping of joint 'axle' must be finite and non-negative"),
        ({"q_rest": (0.0,)}, r"q_rest of joint 'axle': expected 2 finite values"),
    ],
)
def test_add_body_rejects_bad_input(kwargs: dict, message: str) -> None:
    args = {"name": "axle", "parent": "chassis", "joint": "bounce_roll", "mass": 500.0,
            "inertia": (200.0, 10.0, 200.0)}  # fmt: skip
    args.update(kwargs)
    b = builder()
    name, parent, joint = args.pop("name"), args.pop("parent"), args.pop("joint")
    with pytest.raises(ValueError, match=message):
        b.add_body(name, parent, joint, **args)


def test_free_joint_rest_quaternion_must_be_unit() -> None:
    b = TreeBuilder()
    with pytest.raises(ValueError, match="quaternion is not of unit norm"):
        b.add_body("c", "world", "free", mass=1.0, inertia=(1, 1, 1), q_rest=(0, 0, 0, 2, 0, 0, 0))


def test_bushing_rejects_bad_input() -> None:
    b = builder()
    with pytest.raises(ValueError, match="unknown body 'cab'; known bodies: chassis"):
        b.add_bushing("m", "chassis", (0, 0, 0), "cab", (0, 0, 0), 1e5)
    with pytest.raises(ValueError, match="unknown body 'x'; known bodies: world, chassis"):
        b.add_bushing("m", "x", (0, 0, 0), "chassis", (0, 0, 0), 1e5)
    with pytest.raises(ValueError, match="connects body 'chassis' to itself"):
        b.add_bushing("m", "chassis", (0, 0, 0), "chassis", (0, 0, 0), 1e5)
    with pytest.raises(ValueError, match="stiffness of bushing 'm' must be finite and non-neg"):
        b.add_bushing("m", "world", (0, 0, 0), "chassis", (0, 0, 0), (1e5, -1.0, 1e5))
    b.add_bushing("m", "world", (0, 0, 0), "chassis", (0, 0, 0), 1e5)
    with pytest.raises(ValueError, match="bushing name 'm' is empty or already used"):
        b.add_bushing("m", "world", (0, 0, 0), "chassis", (0, 0, 0), 1e5)


def test_empty_tree_is_an_error() -> None:
    with pytest.raises(ValueError, match="the tree has no bodies"):
        TreeBuilder().build()


def test_state_sizes_are_checked(truck) -> None:
    q, v = truck.rest_q(), np.zeros(truck.nv)
    with pytest.raises(ValueError, match="expected 44 velocities, got 43"):
        aba(truck, q, v[:-1])
    with pytest.raises(ValueError, match="expected 47 coordinates, got 44"):
        forward_dynamics(truck, q[:44], v)
    with pytest.raises(ValueError, match="expected 47 coordinates, got an array of shape"):
        mass_matrix(truck, np.zeros((47, 1)))
    with pytest.raises(ValueError, match="expected 44 generalised forces, got 3"):
        aba(truck, q, v, tau=np.zeros(3))
    with pytest.raises(ValueError, match=r"expected external wrenches of shape \(25, 6\)"):
        aba(truck, q, v, fext=np.zeros((25, 3)))
    with pytest.raises(ValueError, match="velocities contain non-finite values"):
        aba(truck, q, np.full(truck.nv, np.nan))
    with pytest.raises(ValueError, match="unknown joint 'cab'; known joints: tractor_front"):
        truck.q_slice("cab")
    with pytest.raises(ValueError, match="unknown body 'cab'; known bodies: tractor_front"):
        point_wrench(truck, q, "cab", (0, 0, 0), (1, 0, 0))


def test_simulate_rejects_bad_input(truck) -> None:
    q, v = truck.rest_q(), np.zeros(truck.nv)
    with pytest.raises(ValueError, match="unknown method 'rk45'; known methods: rk4, euler"):
        simulate(truck, q, v, 1.0, 1e-3, method="rk45")
    with pytest.raises(ValueError, match="dt must be a positive time step"):
        simulate(truck, q, v, 1.0, 0.0)
    with pytest.raises(ValueError, match="is not a whole number of steps"):
        simulate(truck, q, v, 1.0005, 1e-2)
    with pytest.raises(ValueError, match="every must be a positive integer"):
        simulate(truck, q, v, 1.0, 1e-2, every=0)
    with pytest.raises(ValueError, match="100 steps are not a whole number of outputs every 3"):
        simulate(truck, q, v, 1.0, 1e-2, every=3)


def test_unstable_step_is_reported() -> None:
    b = TreeBuilder()
    b.add_body("mass", "world", "prismatic", axis=(0, 0, 1), mass=1.0, inertia=(1, 1, 1),
               stiffness=1e6)  # fmt: skip
    m = b.build()
    with pytest.raises(FloatingPointError, match=r"non-finite at t = .*the step is too large"):
        simulate(m, [0.1], [0.0], 100.0, 0.1, method="euler")


def test_equilibrium_failure_is_explained() -> None:
    b = TreeBuilder()
    b.add_body("falling", "world", "prismatic", axis=(0, 0, 1), mass=1.0, inertia=(1, 1, 1))
    with pytest.raises(RuntimeError, match=r"static equilibrium not found: .*force elements hold"):
        static_equilibrium(b.build(), max_iterations=5)
