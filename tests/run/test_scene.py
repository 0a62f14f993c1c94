"""The bodies' poses of a run (:func:`truckdyn.run.scene.body_poses`) are the multibody
kinematics of each recorded row, bit for bit, and a row never recorded is the design pose."""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from truckdyn.multibody import forward_kinematics
from truckdyn.run.scene import _quaternion, body_poses
from truckdyn.run.simulation import prepare


def test_body_poses_are_each_rows_kinematics():
    vm = prepare("tractor_semitrailer_4x2", chassis="rigid")
    m = vm.tree
    rest = m.rest_q()
    rng = np.random.default_rng(3)
    q = rest + rng.normal(0.0, 0.05, (4, rest.size))
    q[2] = 0.0  # never recorded
    poses = body_poses(vm, q)
    assert poses.shape == (4, m.nb, 7)
    for k, row in enumerate([q[0], q[1], rest, q[3]]):
        kin = forward_kinematics(m, row)
        np.testing.assert_array_equal(poses[k, :, :3], kin.position)
        xyzw = Rotation.from_matrix(kin.R).as_quat()
        same = np.abs(np.sum(poses[k, :, 3:] * xyzw[:, [3, 0, 1, 2]], axis=1))
        np.testing.assert_allclose(same, 1.0, rtol=0, atol=1e-12)  # q and −q alike


def test_the_quaternion_of_any_rotation_is_scipys_up_to_sign():
    """Every branch of the compiled conversion (random rotations, half turns about each axis
    where the trace is −1), against SciPy's."""
    turns = Rotation.random(400, random_state=5)
    half = Rotation.from_rotvec(np.pi * np.eye(3))
    matrices = np.concatenate([turns.as_matrix(), half.as_matrix()])
    expected = Rotation.from_matrix(matrices).as_quat()[:, [3, 0, 1, 2]]
    out = np.empty(4)
    for R, want in zip(matrices, expected, strict=True):
        _quaternion(np.ascontiguousarray(R), out)
        assert abs(abs(out @ want) - 1.0) < 1e-12
        assert abs(np.linalg.norm(out) - 1.0) < 1e-15
