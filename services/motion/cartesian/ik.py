r"""Forward and inverse kinematics of NAOqi's effectors with Pinocchio, in the torso frame.

One :class:`EffectorModel` holds its own copy of the shared model's data, the root at the
identity. :meth:`EffectorModel.solve` moves the joints of one or more tasks (an effector, a
target pose in the torso frame, an axis mask) by damped least squares on the masked errors,
world-aligned:

.. math::
    e = \begin{bmatrix} p - p^* \\ \log_3(R R^{*\top}) \end{bmatrix}, \qquad
    \delta q = -J^\top (J J^\top + \lambda^2 I)^{-1} e,

each row of :math:`J` and :math:`e` kept only where the mask selects its axis, the step
bounded and the joints clamped to their limits after it. NAO's two hip yaw-pitch joints are
one motor: they share one unknown. What remains of :math:`e` at the end is the distance left,
which the caller turns into "unreachable".
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from zenoqi.robot_sim.description.kinematic_model import pinocchio_model
from zenoqi.robot_sim.description.table import joint_map
from zenoqi.shared_memory import keys as K

from .effectors import EFFECTORS, Effector

#: bits of NAOqi's axis mask, in the order of the error rows (x, y, z, wx, wy, wz)
AXIS_BITS = (1, 2, 4, 8, 16, 32)


def mask_rows(mask: int) -> np.ndarray:
    """The error rows an axis mask selects (``AXIS_MASK_VEL`` = 7: the position only)."""
    if not isinstance(mask, int) or isinstance(mask, bool) or not 0 < mask <= 63:
        raise ValueError(f"an axis mask is an integer in 1..63 (AXIS_MASK_X=1 ... AXIS_MASK_ALL=63), got {mask!r}")
    return np.array([i for i, b in enumerate(AXIS_BITS) if mask & b])


@dataclass(frozen=True)
class Task:
    effector: Effector
    target: np.ndarray  # 4x4, torso frame
    mask: int = 63


@dataclass(frozen=True)
class Solution:
    angles: dict[str, float]
    #: per effector: (position left [m], rotation left [rad]) on the masked axes
    left: dict[str, tuple[float, float]]
    iterations: int


class EffectorModel:
    def __init__(self, damping: float = 1e-3, max_step: float = 0.2) -> None:
        self.model = pinocchio_model()
        self.data = self.model.createData()
        self.q = pin.neutral(self.model)  # the root at the identity: the torso frame is the world
        self.damping, self.max_step = damping, max_step
        self.iq: dict[str, int] = {}
        self.iv: dict[str, int] = {}
        for n in K.BODY_JOINTS:
            if n in ("LHand", "RHand"):
                continue
            j = self.model.joints[self.model.getJointId(n)]
            self.iq[n], self.iv[n] = j.idx_q, j.idx_v
        self.frame = {e.name: self._frame_id(e.frame) for e in EFFECTORS.values()}
        table = joint_map()
        self.limits = {n: (table["LHipYawPitch" if n == "RHipYawPitch" else n].lower,
                           table["LHipYawPitch" if n == "RHipYawPitch" else n].upper) for n in self.iq}

    def _frame_id(self, name: str) -> int:
        for kind in (pin.FrameType.BODY, pin.FrameType.OP_FRAME):
            fid = self.model.getFrameId(name, kind)
            if fid < len(self.model.frames):
                return fid
        raise ValueError(f"no frame {name!r} in the NAO model")

    # -- forward ------------------------------------------------------------------------------
    def set(self, angles: Mapping[str, float]) -> None:
        """Joint angles (missing ones keep their value); RHipYawPitch follows LHipYawPitch."""
        for n, i in self.iq.items():
            v = angles.get("LHipYawPitch" if n == "RHipYawPitch" else n)
            if v is not None:
                self.q[i] = float(v)
        self._fk()

    def _fk(self) -> None:
        pin.forwardKinematics(self.model, self.data, self.q)
        pin.updateFramePlacements(self.model, self.data)

    def transform(self, name: str) -> np.ndarray:
        """``torso_T_effector`` (4x4) after :meth:`set`."""
        return self.data.oMf[self.frame[name]].homogeneous.copy()

    def frame_transform(self, name: str) -> np.ndarray | None:
        """``torso_T_frame`` of any body or named frame of the model (a joint's body, a sensor
        such as CameraTop or LFoot/FSR/FrontLeft), None when the model has none by that name."""
        for kind in (pin.FrameType.BODY, pin.FrameType.OP_FRAME):
            fid = self.model.getFrameId(name, kind)
            if fid < len(self.model.frames):
                return self.data.oMf[fid].homogeneous.copy()
        return None

    def com(self) -> np.ndarray:
        return pin.centerOfMass(self.model, self.data, self.q, False).copy()

    def mass(self, joints: Sequence[str] | None = None) -> float:
        """The mass of the bodies the joints move (each joint's own link), or of the whole robot."""
        if joints is None:
            return float(sum(i.mass for i in self.model.inertias))
        return float(sum(self.model.inertias[self.model.getJointId(j)].mass for j in joints if j in self.iq))

    def angles(self, joints: Sequence[str]) -> dict[str, float]:
        return {j: float(self.q[self.iq[j]]) for j in joints}

    # -- inverse ------------------------------------------------------------------------------
    def _error(self, task: Task) -> np.ndarray:
        M = self.data.oMf[self.frame[task.effector.name]]
        e = np.empty(6)
        e[:3] = M.translation - task.target[:3, 3]
        e[3:] = pin.log3(M.rotation @ task.target[:3, :3].T)
        return e

    def _left(self, task: Task) -> tuple[float, float]:
        e = self._error(task)
        rows = mask_rows(task.mask)
        return float(np.linalg.norm(e[rows[rows < 3]])), float(np.linalg.norm(e[rows[rows >= 3]]))

    def solve(self, tasks: Sequence[Task], tolerance: float = 1e-5, max_iter: int = 200,
              enough: float = 1e-3) -> Solution:
        """Joint angles that bring every task's effector to its target (least squares when
        they cannot all be met), from the angles :meth:`set` last; the model keeps them.

        Joint limits can trap the descent short of a reachable target, so when more than
        ``enough`` [m or rad] is left it starts again from the joints at zero and at the middle
        of their ranges, and keeps the best."""
        start = self.q.copy()
        best: tuple[float, np.ndarray, Solution] | None = None
        for seed in ("current", "zero", "middle"):
            if seed != "current":
                self.q[:] = start
                for j in {j for t in tasks for j in t.effector.joints}:
                    lo, hi = self.limits[j]
                    self.q[self.iq[j]] = float(np.clip(0.0, lo, hi)) if seed == "zero" else (lo + hi) / 2
                self._fk()
            sol = self._descend(tasks, tolerance, max_iter)
            worst = max(max(v) for v in sol.left.values())
            if best is None or worst < best[0]:
                best = (worst, self.q.copy(), sol)
            if worst <= enough:
                break
        assert best is not None  # the loop ran at least once
        self.q[:] = best[1]
        self._fk()
        return best[2]

    def _descend(self, tasks: Sequence[Task], tolerance: float, max_iter: int) -> Solution:
        unknowns = sorted({j for t in tasks for j in t.effector.joints}, key=list(self.iq).index)
        cols = {j: [self.iv[j]] for j in unknowns}
        if "LHipYawPitch" in cols or "RHipYawPitch" in cols:  # one motor: one unknown
            cols.pop("RHipYawPitch", None)
            cols["LHipYawPitch"] = [self.iv["LHipYawPitch"], self.iv["RHipYawPitch"]]
        names = [j for j in unknowns if j in cols]
        lo = np.array([self.limits[j][0] for j in names])
        hi = np.array([self.limits[j][1] for j in names])
        rows = [mask_rows(t.mask) for t in tasks]
        it, last = 0, np.inf
        for it in range(1, max_iter + 1):  # noqa: B007 (the count is read after the loop)
            e = np.concatenate([self._error(t)[r] for t, r in zip(tasks, rows)])
            norm = float(np.linalg.norm(e))
            if norm < tolerance or last - norm < 1e-9:  # there, or as near as it gets
                break
            last = norm
            pin.computeJointJacobians(self.model, self.data, self.q)
            J = np.vstack([self._jacobian(t)[r] for t, r in zip(tasks, rows)])
            Jr = np.column_stack([J[:, c].sum(axis=1) for c in (cols[n] for n in names)])
            dq = -Jr.T @ np.linalg.solve(Jr @ Jr.T + self.damping ** 2 * np.eye(len(e)), e)
            big = np.max(np.abs(dq))
            if big > self.max_step:
                dq *= self.max_step / big
            x = np.clip(np.array([self.q[self.iq[n]] for n in names]) + dq, lo, hi)
            for n, v in zip(names, x):
                self.q[self.iq[n]] = v
                if n == "LHipYawPitch":
                    self.q[self.iq["RHipYawPitch"]] = v
            self._fk()
        out = self.angles(unknowns)
        return Solution(out, {t.effector.name: self._left(t) for t in tasks}, it)

    def _jacobian(self, task: Task) -> np.ndarray:
        return pin.getFrameJacobian(self.model, self.data, self.frame[task.effector.name],
                                    pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
