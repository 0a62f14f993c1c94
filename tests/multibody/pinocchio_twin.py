"""Pinocchio (test-only oracle) twin of a truckdyn multibody Model, with the conventions mapped
explicitly:

- joints: free → JointModelFreeFlyer (same v: linear then angular velocity in child axes; q
  quaternion reordered from our (w, x, y, z) to Pinocchio's (x, y, z, w)); revolute/prismatic →
  the Unaligned joints with the same axis; bounce_roll → composite (PZ, RX); pitch_yaw → composite
  (RY, RZ); fixed → the body is appended to its parent's joint with the composed placement
  (Pinocchio merges it), and so are its children's placements.
- joints are added depth-first (each subtree contiguous), as Pinocchio's CRBA requires; the index
  maps below translate q, v and bodies.
- external wrenches: ours are world-axes force at the body origin and world-axes moment; Pinocchio
  takes per joint a force and a moment about the joint origin in joint axes.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from truckdyn.multibody import Model


class PinTwin:
    """Pinocchio model of a truckdyn Model, plus index maps."""

    def __init__(self, model: Model) -> None:
        self.model = model
        a = model.arrays
        nb = model.nb
        children: list[list[int]] = [[] for _ in range(nb + 1)]  # index nb: the world
        for i in range(nb):
            children[a.parent[i] if a.parent[i] >= 0 else nb].append(i)
        pm = pin.Model()
        pm.gravity = pin.Motion(np.asarray(a.gravity), np.zeros(3))
        self.joint_of = np.zeros(nb, dtype=int)  # pin joint carrying our body
        self.offset = [pin.SE3.Identity() for _ in range(nb)]  # our body frame in that joint
        q_map, v_map = [], []  # pin q/v index → ours (pin order)

        def placement(i: int) -> pin.SE3:
            return pin.SE3(np.array(a.plac_rot[i]), np.array(a.plac_t[i]))

        def visit(i: int) -> None:
            p = a.parent[i]
            pj = 0 if p < 0 else self.joint_of[p]
            base = pin.SE3.Identity() if p < 0 else self.offset[p]
            kind = model.joint_kinds[i]
            inertia = pin.Inertia(float(a.mass[i]), np.array(a.com[i]), np.array(a.inertia[i]))
            if kind == "fixed":
                self.joint_of[i] = pj
                self.offset[i] = base * placement(i)
                pm.appendBodyToJoint(int(pj), inertia, self.offset[i])
            else:
                if kind == "free":
                    jm = pin.JointModelFreeFlyer()
                    iq = a.iq[i]
                    q_map.extend([iq, iq + 1, iq + 2, iq + 4, iq + 5, iq + 6, iq + 3])
                else:
                    if kind == "revolute":
                        jm = pin.JointModelRevoluteUnaligned(np.array(a.axis[i]))
                    elif kind == "prismatic":
                        jm = pin.JointModelPrismaticUnaligned(np.array(a.axis[i]))
                    else:
                        jm = pin.JointModelComposite()
                        first, second = {
                            "bounce_roll": (pin.JointModelPZ, pin.JointModelRX),
                            "pitch_yaw": (pin.JointModelRY, pin.JointModelRZ),
                        }[kind]
                        jm.addJoint(first())
                        jm.addJoint(second())
                    q_map.extend(range(a.iq[i], a.iq[i + 1]))
                v_map.extend(range(a.iv[i], a.iv[i + 1]))
                jid = pm.addJoint(int(pj), jm, base * placement(i), model.joint_names[i])
                self.joint_of[i] = jid
                self.offset[i] = pin.SE3.Identity()
                pm.appendBodyToJoint(jid, inertia, pin.SE3.Identity())
            for c in children[i]:
                visit(c)

        for r in children[nb]:
            visit(r)
        self.pm = pm
        self.pd = pm.createData()
        self.q_map = np.array(q_map, dtype=int)
        self.v_map = np.array(v_map, dtype=int)
        assert pm.nq == model.nq and pm.nv == model.nv
        self.fext = pin.StdVec_Force()
        for _ in range(pm.njoints):
            self.fext.append(pin.Force.Zero())

    def q(self, q: np.ndarray) -> np.ndarray:
        return np.asarray(q)[self.q_map]

    def v(self, v: np.ndarray) -> np.ndarray:
        return np.asarray(v)[self.v_map]

    def v_back(self, x: np.ndarray) -> np.ndarray:
        out = np.empty_like(x)
        out[self.v_map] = x
        return out

    def M_back(self, M: np.ndarray) -> np.ndarray:
        out = np.empty_like(M)
        out[np.ix_(self.v_map, self.v_map)] = M
        return out

    def set_fext(self, q: np.ndarray, fext: np.ndarray) -> pin.StdVec_Force:
        """Our world wrenches → Pinocchio's joint-frame wrenches (updated in place)."""
        pin.forwardKinematics(self.pm, self.pd, self.q(q))
        acc = np.zeros((self.pm.njoints, 6))
        for i in range(self.model.nb):
            jid = int(self.joint_of[i])
            oMi = self.pd.oMi[jid]
            body = oMi * self.offset[i]
            F, Mo = fext[i, :3], fext[i, 3:]
            # moment about the joint origin: M + (body origin − joint origin) × F
            m_joint = Mo + np.cross(body.translation - oMi.translation, F)
            acc[jid, :3] += oMi.rotation.T @ F
            acc[jid, 3:] += oMi.rotation.T @ m_joint
        for jid in range(self.pm.njoints):
            self.fext[jid].linear = acc[jid, :3]
            self.fext[jid].angular = acc[jid, 3:]
        return self.fext

    def body_pose(self, i: int) -> pin.SE3:
        return self.pd.oMi[int(self.joint_of[i])] * self.offset[i]
