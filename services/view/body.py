r"""The robot's bodies posed from a DCM frame, on the simulator's own geometry (pure: numpy + MuJoCo).

The view draws the collision primitives of ``robot_sim/description/nao_v6.xml`` (spheres,
cylinders, boxes: what the simulator collides with), each in its body's frame. A frame gives
the joints (measured angles) and the trunk's attitude (the inertial unit's AngleX, AngleY,
AngleZ); the trunk's position is not measured, so it is put where the lowest geom touches the
floor, at the walk's odometry in x, y when known. Where the simulator's truth is published
(``<ns>/sim/truth``: ``qpos``), it poses the robot exactly instead.

Attitude: :math:`R = R_z(\psi) R_y(\theta) R_x(\phi)` with :math:`\phi, \theta, \psi` =
AngleX, AngleY, AngleZ (the convention the simulator's inertial unit reports).
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from zenoqi.robot_sim.description.mjcf import MJCF
from zenoqi.robot_sim.sim import lowest_point
from zenoqi.shared_memory import keys as K

#: NAO V6's plastic shell is white; the feet's sole boxes a blue-grey so the stance reads
ROBOT_RGB = (236, 236, 242)
SOLE_RGB = (90, 120, 160)


@dataclass(frozen=True)
class Shape:
    """One collision primitive in its body's frame."""

    kind: str              # "sphere", "cylinder" or "box"
    centre: np.ndarray     # (3,)
    quat_xyzw: np.ndarray  # (4,), Rerun's order
    size: np.ndarray       # sphere (r,), cylinder (r, half length), box half sizes (3,)
    name: str


def rotation_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """:math:`R_z(\\psi) R_y(\\theta) R_x(\\phi)`."""
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def _xyzw(wxyz: np.ndarray) -> np.ndarray:
    return np.array([wxyz[1], wxyz[2], wxyz[3], wxyz[0]], float)


class RobotBody:
    """The simulator's model, posed frame by frame; :attr:`shapes` per body name."""

    KINDS = {mujoco.mjtGeom.mjGEOM_SPHERE: "sphere", mujoco.mjtGeom.mjGEOM_CYLINDER: "cylinder",
             mujoco.mjtGeom.mjGEOM_BOX: "box"}

    def __init__(self, model_path: str | Path = MJCF) -> None:
        m = self.m = mujoco.MjModel.from_xml_path(str(model_path))
        self.d = mujoco.MjData(m)
        self.joints = {m.joint(i).name: int(m.jnt_qposadr[i]) for i in range(m.njnt)
                       if m.jnt_type[i] == mujoco.mjtJoint.mjJNT_HINGE}
        self.floor = tuple(g for g in range(m.ngeom) if m.geom_bodyid[g] == 0)
        self.shapes: dict[str, list[Shape]] = {}
        for g in range(m.ngeom):
            kind = self.KINDS.get(int(m.geom_type[g]))
            if kind is None or g in self.floor:
                continue
            body = m.body(int(m.geom_bodyid[g])).name
            self.shapes.setdefault(body, []).append(
                Shape(kind, m.geom_pos[g].copy(), _xyzw(m.geom_quat[g]), m.geom_size[g].copy(), m.geom(g).name))
        self.bodies = list(self.shapes)
        self._ids = [m.body(b).id for b in self.bodies]
        self.torso = m.body("Torso").id

    def pose(self, values: Mapping[str, float], xy: Sequence[float] = (0.0, 0.0),
             qpos: Sequence[float] | None = None) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """Each body's world (position, quaternion xyzw) for one frame's values, or for the
        simulator's ``qpos`` when given."""
        m, d = self.m, self.d
        if qpos is not None:
            if len(qpos) != m.nq:
                raise ValueError(f"qpos has {len(qpos)} values, the model {m.nq}")
            d.qpos[:] = qpos
            mujoco.mj_kinematics(m, d)
        else:
            for name, adr in self.joints.items():
                d.qpos[adr] = float(values.get(K.joint_position_sensor(name), 0.0))
            R = rotation_rpy(*(float(values.get(K.inertial(a), 0.0)) for a in ("AngleX", "AngleY", "AngleZ")))
            q = np.zeros(4)
            mujoco.mju_mat2Quat(q, R.ravel())
            d.qpos[0:3] = [float(xy[0]), float(xy[1]), 0.0]
            d.qpos[3:7] = q
            mujoco.mj_kinematics(m, d)
            d.qpos[2] = -lowest_point(m, d, self.floor)
            mujoco.mj_kinematics(m, d)
        return {b: (d.xpos[i].copy(), _xyzw(d.xquat[i])) for b, i in zip(self.bodies, self._ids)}

    def torso_transform(self) -> np.ndarray:
        """The trunk's world pose (4x4) as last posed."""
        T = np.eye(4)
        T[:3, :3] = self.d.xmat[self.torso].reshape(3, 3)
        T[:3, 3] = self.d.xpos[self.torso]
        return T


def ground_to_world(torso: np.ndarray, to_torso: np.ndarray, xy: np.ndarray, lift: float = 0.002) -> np.ndarray:
    """Points of the fall manager's ground frame (n, 2) in the world, laid on the floor
    (``lift`` above it so they are drawn over it)."""
    xy = np.asarray(xy, float).reshape(-1, 2)
    pts = np.column_stack([xy, np.zeros(len(xy)), np.ones(len(xy))]) @ (torso @ to_torso).T
    out = pts[:, :3]
    out[:, 2] = lift
    return out
