"""Kinematics and dynamics against Pinocchio (the oracle), on random trees and on the truck."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from pinocchio_twin import PinTwin

from truckdyn.multibody import (
    aba,
    bias_forces,
    energy,
    forward_kinematics,
    inverse_dynamics,
    mass_matrix,
    momentum,
)
from truckdyn.multibody.examples import random_state, random_tree, tractor_semitrailer
from truckdyn.multibody.joints import JOINT_KINDS

pytestmark = pytest.mark.oracle
RTOL = 1e-9


def rel_err(ours: np.ndarray, ref: np.ndarray) -> float:
    """Relative error; absolute when the reference is exactly zero (a body fixed to the world)."""
    num, den = np.linalg.norm(ours - ref), np.linalg.norm(ref)
    return float(num / den if den > 0 else num)


def compare(model, rng, n_states: int = 2) -> dict[str, float]:
    """Worst relative errors of every quantity over a few random states."""
    tw = PinTwin(model)
    worst: dict[str, float] = {}

    def note(key: str, err: float) -> None:
        worst[key] = max(worst.get(key, 0.0), err)

    for _ in range(n_states):
        q, v, a = random_state(model, rng)
        tau = rng.normal(size=model.nv)
        fext = rng.normal(size=(model.nb, 6))
        qp, vp, ap = tw.q(q), tw.v(v), tw.v(a)
        Mp = pin.crba(tw.pm, tw.pd, qp)
        Mp = np.triu(Mp) + np.triu(Mp, 1).T
        note("M", rel_err(mass_matrix(model, q), tw.M_back(Mp)))
        nle = pin.nonLinearEffects(tw.pm, tw.pd, qp, vp)
        note("bias", rel_err(bias_forces(model, q, v), tw.v_back(nle)))
        fe = tw.set_fext(q, fext)
        note(
            "rnea",
            rel_err(
                inverse_dynamics(model, q, v, a, fext),
                tw.v_back(pin.rnea(tw.pm, tw.pd, qp, vp, ap, fe)),
            ),
        )
        note(
            "aba",
            rel_err(
                aba(model, q, v, tau, fext), tw.v_back(pin.aba(tw.pm, tw.pd, qp, vp, tw.v(tau), fe))
            ),
        )
        kinetic, _ = energy(model, q, v)
        note("kinetic energy", rel_err(kinetic, pin.computeKineticEnergy(tw.pm, tw.pd, qp, vp)))
        linear, angular = momentum(model, q, v)
        h = pin.computeCentroidalMomentum(tw.pm, tw.pd, qp, vp)  # angular about the CoM
        com = pin.centerOfMass(tw.pm, tw.pd, qp)
        note("linear momentum", rel_err(linear, h.linear))
        note("angular momentum", rel_err(angular, h.angular + np.cross(com, h.linear)))
        kin = forward_kinematics(model, q, v, a)
        pin.forwardKinematics(tw.pm, tw.pd, qp, vp, ap)
        for i in range(model.nb):
            pose = tw.body_pose(i)
            note("R", rel_err(kin.R[i], pose.rotation))
            point = rng.normal(size=3)
            p, vel, acc = kin.point(model.body_names[i], point)
            jid = int(tw.joint_of[i])
            # point in Pinocchio's joint frame
            local = tw.offset[i].act(point)
            vj, aj = tw.pd.v[jid], tw.pd.a[jid]
            oMi = tw.pd.oMi[jid]
            v_loc = vj.linear + np.cross(vj.angular, local)
            a_loc = aj.linear + np.cross(aj.angular, local) + np.cross(vj.angular, v_loc)
            note("point position", rel_err(p, oMi.act(local)))
            note("point velocity", rel_err(vel, oMi.rotation @ v_loc))
            note("point acceleration", rel_err(acc, oMi.rotation @ a_loc))
    return worst


def test_random_trees_match_pinocchio() -> None:
    rng = np.random.default_rng(20261213)
    worst: dict[str, float] = {}
    seen: set[str] = set()
    roots = 0
    for t in range(60):
        n = 40 if t % 10 == 0 else int(rng.integers(1, 41))
        model = random_tree(n, rng)
        seen.update(model.joint_kinds)
        roots += int(np.sum(model.arrays.parent < 0) > 1)
        for key, err in compare(model, rng).items():
            worst[key] = max(worst.get(key, 0.0), err)
    assert seen == set(JOINT_KINDS)
    assert roots > 3  # trees with several roots (vehicles) were among them
    assert len(worst) == 11
    assert np.all(np.array(list(worst.values())) <= RTOL), worst  # NaN fails too


def test_tractor_semitrailer_matches_pinocchio() -> None:
    model = tractor_semitrailer()
    assert model.nv == 44
    worst = compare(model, np.random.default_rng(7), n_states=5)
    assert np.all(np.array(list(worst.values())) <= RTOL), worst  # NaN fails too


def test_gravity_potential_matches_pinocchio() -> None:
    model = tractor_semitrailer(springs=False)  # no springs or bushings: gravity only
    tw = PinTwin(model)
    rng = np.random.default_rng(8)
    for _ in range(3):
        q, v, _ = random_state(model, rng)
        ours = energy(model, q, v)[1]
        ref = pin.computePotentialEnergy(tw.pm, tw.pd, tw.q(q))
        assert abs(ours - ref) <= RTOL * abs(ref)
