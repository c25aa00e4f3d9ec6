"""One cycle's view of the robot, shared by every part of ALMotion.

The shell takes a :class:`Snapshot` at the start of each cycle, from the latest DCM frame and
ALRobotPose's latest state, and swaps it in as one object: an RPC that plans a motion reads the
angles and the DCM time of the same frame (never new angles with an older time).
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from zenoqi.shared_memory import keys as K


@dataclass(frozen=True)
class Snapshot:
    values: Mapping[str, float] = field(default_factory=dict)
    #: the frame's DCM time [ms]
    time_ms: float = 0.0
    #: ALRobotPose's latest state message (None before the first)
    pose_state: Mapping[str, Any] | None = None
    #: whether that message is recent (the fall manager's pre-filter ignores a stale one)
    pose_fresh: bool = False

    def value(self, key: str, default: float = 0.0) -> float:
        return float(self.values.get(key, default))

    def angles(self, sensors: bool = True) -> dict[str, float]:
        """Every body joint's measured (``sensors``) or commanded angle [rad]."""
        key = K.joint_position_sensor if sensors else K.joint_position_actuator
        out = {j: float(self.values.get(key(j), 0.0)) for j in K.BODY_JOINTS}
        out["RHipYawPitch"] = float(self.values.get(key("RHipYawPitch"), out["LHipYawPitch"]))  # one motor
        return out

    def stiffness(self, joint: str) -> float:
        if joint == "RHipYawPitch":  # no actuator of its own: LHipYawPitch's motor
            joint = "LHipYawPitch"
        return float(self.values.get(K.joint_hardness_actuator(joint), 0.0))

    def limp(self, joints: list[str], below: float = 1e-9) -> list[str]:
        return [j for j in joints if self.stiffness(j) < below]

    @property
    def pose(self) -> str | None:
        """ALRobotPose's debounced pose (``Stand``, ``Sit``...), None when unknown."""
        return self.pose_state.get("pose") if self.pose_state else None

    @property
    def raw_pose(self) -> str | None:
        """ALRobotPose's pose of the last cycle, before debouncing."""
        return self.pose_state.get("raw") if self.pose_state else None

    @property
    def family(self) -> str | None:
        return self.pose_state.get("family") if self.pose_state else None

    def tilt(self) -> float:
        """The larger inertial angle, roll or pitch [rad]."""
        return max(abs(self.value(K.inertial("AngleX"))), abs(self.value(K.inertial("AngleY"))))
