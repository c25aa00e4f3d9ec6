"""Forward geometric model of the NAO with Pinocchio, on measured joint angles.

The model is read from the same MJCF the simulator runs (``robot_sim/description/nao_v6.xml``), so the
two agree by construction. The free-flyer root is kept at the identity: every position is in
the **torso frame** (x forward, y left, z up along the trunk). The patent's transforms
between effectors, ``4H1 = 0H4^-1 x 0H1``, come from :func:`relative`.

An *extremity* is a point on a body with a radius (the collision sphere around it): its
lowest surface point is its centre minus the radius along the vertical.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from zenoqi.robot_sim.description.kinematic_model import pinocchio_model
from zenoqi.robot_sim.description.table import load_table, sole_box
from zenoqi.shared_memory import keys as K


@dataclass(frozen=True)
class Extremity:
    """Points of a body tested for (near) contact with the ground."""

    name: str
    body: str
    points: tuple[tuple[float, float, float], ...]
    radius: float = 0.0

    def __post_init__(self) -> None:
        if not self.points:
            raise ValueError(f"extremity {self.name!r} needs at least one point")
        if self.radius < 0:
            raise ValueError(f"extremity {self.name!r}: radius must be >= 0, got {self.radius}")


def _sole_corners(foot: str) -> tuple[tuple[float, float, float], ...]:
    centre, half = sole_box(load_table(), foot)
    z = centre[2] - half[2]
    return tuple((centre[0] + sx * half[0], centre[1] + sy * half[1], z)
                 for sx in (1, -1) for sy in (1, -1))


def default_extremities() -> dict[str, Extremity]:
    """The NAO's extremities: soles (4 corners each), hands, fingers, elbows, knees, ankles, buttocks, shoulders,
    head."""
    ex: list[Extremity] = [
        Extremity("LFoot", "LAnkleRoll", _sole_corners("L")),
        Extremity("RFoot", "RAnkleRoll", _sole_corners("R")),
        Extremity("Buttocks", "Torso", ((-0.03, 0.0, -0.06),), 0.04),
        Extremity("Head", "HeadPitch", ((0.0, 0.0, 0.053),), 0.053),
    ]
    for s, sign in (("L", 1.0), ("R", -1.0)):
        ex += [
            Extremity(f"{s}Hand", f"{s}WristYaw", ((0.045, 0.0, -0.005),), 0.022),
            Extremity(f"{s}Fingers", f"{s}WristYaw", ((0.08, 0.0, -0.005),), 0.01),
            Extremity(f"{s}Elbow", f"{s}ElbowRoll", ((0.0, 0.0, 0.0),), 0.036),
            Extremity(f"{s}Knee", f"{s}KneePitch", ((0.0, 0.0, 0.0),), 0.047),
            # the ankle's collision sphere: the instep a kneeling robot rests on
            Extremity(f"{s}Ankle", f"{s}AnklePitch", ((0.01, -sign * 0.005, 0.01),), 0.05),
            Extremity(f"{s}Shoulder", f"{s}ShoulderPitch", ((0.0, sign * 0.01, 0.0),), 0.04),
        ]
    return {e.name: e for e in ex}


def relative(H_a: np.ndarray, H_b: np.ndarray) -> np.ndarray:
    """``aHb = 0Ha^-1 x 0Hb``: the pose of b in the frame of a (4x4 homogeneous)."""
    R, p = H_a[:3, :3], H_a[:3, 3]
    inv = np.eye(4)
    inv[:3, :3] = R.T
    inv[:3, 3] = -R.T @ p
    return inv @ H_b


class Kinematics:
    """Pinocchio FK and CoM of the NAO, torso frame, from a dict of joint angles."""

    def __init__(self, extremities: Mapping[str, Extremity] | None = None) -> None:
        self.model = pinocchio_model()
        self.data = self.model.createData()
        self.q = pin.neutral(self.model)  # root at the identity: torso frame = world
        self.joint_q = {}
        for name in K.BODY_JOINTS:
            if name in ("LHand", "RHand"):
                continue
            jid = self.model.getJointId(name)
            if jid >= self.model.njoints:
                raise ValueError(f"joint {name!r} missing from the Pinocchio model")
            self.joint_q[name] = self.model.joints[jid].idx_q
        self.extremities = dict(extremities or default_extremities())
        self._frame: dict[str, int] = {}
        for e in self.extremities.values():
            self._frame[e.body] = self._body_frame(e.body)
        self._frame.setdefault("LAnkleRoll", self._body_frame("LAnkleRoll"))
        self._frame.setdefault("RAnkleRoll", self._body_frame("RAnkleRoll"))
        self._local = {n: np.array(e.points, float) for n, e in self.extremities.items()}

    def _body_frame(self, body: str) -> int:
        fid = self.model.getFrameId(body, pin.FrameType.BODY)
        if fid >= len(self.model.frames):
            raise ValueError(f"no body {body!r} in the model")
        return fid

    def update(self, angles: Mapping[str, float | None]) -> None:
        """Set the measured joint angles (missing joints keep their last value) and run FK."""
        q = self.q
        for name, i in self.joint_q.items():
            v = angles.get(name)
            if v is not None:
                q[i] = v
        pin.forwardKinematics(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)

    def update_from_frame(self, values: Mapping[str, float]) -> None:
        """:meth:`update` from a DCM sensor frame (NAOqi position sensor keys)."""
        self.update({n: values.get(K.joint_position_sensor(n)) for n in self.joint_q})

    def com(self) -> np.ndarray:
        """Centre of mass of the whole robot in the torso frame (after :meth:`update`)."""
        return pin.centerOfMass(self.model, self.data, self.q, False).copy()

    def placement(self, body: str) -> np.ndarray:
        """``0H_body``: 4x4 pose of a body in the torso frame."""
        fid = self._frame.get(body) or self._body_frame(body)
        return self.data.oMf[fid].homogeneous.copy()

    def points(self) -> dict[str, np.ndarray]:
        """Every extremity's points in the torso frame, ``(k, 3)`` each."""
        out = {}
        for name, e in self.extremities.items():
            M = self.data.oMf[self._frame[e.body]]
            out[name] = self._local[name] @ M.rotation.T + M.translation
        return out

    def radii(self) -> dict[str, float]:
        return {n: e.radius for n, e in self.extremities.items()}

    def sole_axis(self, foot: str) -> np.ndarray:
        """The sole's normal (z of the ankle-roll frame) in the torso frame."""
        return self.data.oMf[self._frame[foot[0] + "AnkleRoll"]].rotation[:, 2].copy()


def names_in(extremities: Sequence[str], known: Mapping[str, Extremity]) -> list[str]:
    """Validate extremity names against the model's; errors name the unknown one."""
    for n in extremities:
        if n not in known:
            raise ValueError(f"unknown extremity {n!r}; known: {', '.join(sorted(known))}")
    return list(extremities)
