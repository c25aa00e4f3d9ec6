r"""Inverse kinematics of NAO's legs with Pinocchio: both ankle frames at once.

NAO's two hip yaw-pitch joints are one motor, so the unknowns are 11 angles (LHipYawPitch
shared, then roll, pitch, knee, ankle pitch and roll of each leg) for 12 task coordinates
(the 6D pose of each ankle in the torso frame). Damped least squares on the stacked, weighted local
errors :math:`e = W \log_6(M_{target}^{-1} M(q))`:

.. math::
    \delta q = -J^\top (J J^\top + \lambda^2 I)^{-1} e,

warm-started from the previous solution, joint limits clamped after each step.
"""
from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pinocchio as pin

from zenoqi.robot_sim.description.kinematic_model import pinocchio_model
from zenoqi.robot_sim.description.table import joint_map

LEG_UNKNOWNS: tuple[str, ...] = (
    "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll",
    "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll",
)


class LegIK:
    def __init__(self, damping: float = 1e-3, tolerance: float = 1e-5, max_iter: int = 20) -> None:
        if damping <= 0 or tolerance <= 0 or max_iter < 1:
            raise ValueError("LegIK needs damping > 0, tolerance > 0 and max_iter >= 1")
        self.model = pinocchio_model()
        self.data = self.model.createData()
        self.q = pin.neutral(self.model)
        self.damping, self.tolerance, self.max_iter = damping, tolerance, max_iter
        jid = {n: self.model.getJointId(n) for n in (*LEG_UNKNOWNS, "RHipYawPitch")}
        self.iq = {n: self.model.joints[j].idx_q for n, j in jid.items()}
        self.iv = {n: self.model.joints[j].idx_v for n, j in jid.items()}
        self.frames = {f: self.model.getFrameId(f"{f[0]}AnkleRoll", pin.FrameType.BODY) for f in ("LFoot", "RFoot")}
        table = joint_map()
        self.lo = np.array([table["LHipYawPitch" if n == "RHipYawPitch" else n].lower for n in LEG_UNKNOWNS])
        self.hi = np.array([table["LHipYawPitch" if n == "RHipYawPitch" else n].upper for n in LEG_UNKNOWNS])
        # columns of the unknowns in the model's velocity vector; the shared hip adds both sides'
        self._cols = [[self.iv[n]] + ([self.iv["RHipYawPitch"]] if n == "LHipYawPitch" else []) for n in LEG_UNKNOWNS]
        self.residual = 0.0
        self.iterations = 0
        #: task weights (position xyz, then rotation about x, y, z of each ankle). NAO's single
        #: hip yaw-pitch motor cannot yaw both feet the same way, so with a leaning torso a
        #: sideways shift leaves a small error no solution removes: the solver stops at the
        #: least-squares best. (Weighting the yaw down to 0.1 helped forward walking and ruined
        #: sideways walking: the feet turned and slipped.)
        self.weights = np.ones(12)

    def set(self, angles: Mapping[str, float]) -> None:
        """Seed (or reset) the solution with joint angles (the others of the body too)."""
        for n, i in self.iq.items():
            v = angles.get("LHipYawPitch" if n == "RHipYawPitch" else n)
            if v is not None:
                self.q[i] = v

    def _x(self) -> np.ndarray:
        return np.array([self.q[self.iq[n]] for n in LEG_UNKNOWNS])

    def _put(self, x: np.ndarray) -> None:
        for n, v in zip(LEG_UNKNOWNS, x):
            self.q[self.iq[n]] = v
        self.q[self.iq["RHipYawPitch"]] = x[0]

    def ankles(self) -> dict[str, pin.SE3]:
        pin.forwardKinematics(self.model, self.data, self.q)
        pin.updateFramePlacements(self.model, self.data)
        return {f: self.data.oMf[i].copy() for f, i in self.frames.items()}

    def solve(self, targets: Mapping[str, pin.SE3]) -> dict[str, float]:
        """Leg angles putting each ankle frame (``LFoot``, ``RFoot``) at its torso-frame target."""
        x = self._x()
        lam2 = self.damping ** 2
        W = self.weights
        for self.iterations in range(1, self.max_iter + 1):  # noqa: B020 (the count is kept)
            self._put(x)
            pin.forwardKinematics(self.model, self.data, self.q)
            pin.updateFramePlacements(self.model, self.data)
            errs, rows = [], []
            for f, fid in self.frames.items():
                dM = targets[f].actInv(self.data.oMf[fid])
                errs.append(pin.log6(dM).vector)
                Jf = pin.computeFrameJacobian(self.model, self.data, self.q, fid, pin.ReferenceFrame.LOCAL)
                Jl = pin.Jlog6(dM) @ Jf
                rows.append(np.stack([Jl[:, c].sum(axis=1) for c in self._cols], axis=1))
            e = np.concatenate(errs) * W
            self.residual = float(np.linalg.norm(e))
            if self.residual < self.tolerance:
                break
            J = np.vstack(rows) * W[:, None]
            step = J.T @ np.linalg.solve(J @ J.T + lam2 * np.eye(12), e)
            x = np.clip(x - step, self.lo, self.hi)
            if np.linalg.norm(step) < self.tolerance:  # the least-squares best: no exact solution
                break
        self._put(x)
        out = dict(zip(LEG_UNKNOWNS, x.tolist()))
        out["RHipYawPitch"] = out["LHipYawPitch"]
        return out
