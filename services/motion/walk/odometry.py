r"""Walk odometry from the sensors: measured leg kinematics, and the IMU for the heading.

The support foot does not move on the ground, so while it supports, the torso's place in the
world follows from the measured ankle pose in the torso frame; when the support changes (in
double support, both feet down) the new support foot's place is taken from the same
measurement. Which foot supports is read from the FSRs (:func:`support_foot`): the anchor
moves to the other foot only once it carries most of the weight, so that a foot still landing
is not taken for where it will stay (on the plan's support times, forward walks came out 5 %
short). Positions are levelled with the inertial roll and pitch. The heading is the
inertial yaw (``AngleZ``, gyro-integrated on a NAO), or, with ``imu_heading`` off (LoLA gives
no yaw), the support foot's yaw carried through the legs, which misses any slip.

The robot pose is the feet's midpoint with their mean yaw, moved back by the torso's offset
from that midpoint at the start, so that it begins where the last walk left it: the same
convention as :attr:`.walk.WalkEngine.odometry`.
"""
from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

#: the anchor moves to the other foot once it carries this share of both feet's load
SWITCH_SHARE = 0.8


def _rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rot(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s], [s, c]])


def _yaw(R: np.ndarray) -> float:
    return math.atan2(R[1, 0], R[0, 0])


def support_foot(current: str | None, loads: Mapping[str, float], share: float = SWITCH_SHARE) -> str:
    """The foot to anchor on: ``current`` until the other foot carries more than ``share`` of
    the load on both (``loads``: kg per foot, "LFoot" and "RFoot"); with none yet, the one
    that carries more."""
    if current is None:
        return max(("LFoot", "RFoot"), key=lambda f: loads[f])
    other = "RFoot" if current == "LFoot" else "LFoot"
    total = loads[current] + loads[other]
    return other if total > 0 and loads[other] > share * total else current


class LegOdometry:
    def __init__(self, pose: np.ndarray, imu_heading: bool = True) -> None:
        self.pose = np.asarray(pose, float).copy()
        self.imu_heading = imu_heading
        self.support: str | None = None
        self._foot_xy = np.zeros(2)   # the support foot's ankle in the world
        self._foot_yaw = 0.0
        self._yaw_offset = 0.0
        self._mid0 = np.zeros(2)

    def update(self, ankles: dict[str, np.ndarray], roll: float, pitch: float, yaw: float, support: str) -> np.ndarray:
        """One frame: ankle poses (4x4, torso frame), IMU angles, the foot that supports."""
        level = _ry(pitch) @ _rx(roll)
        p = {f: (level @ H[:3, 3])[:2] for f, H in ankles.items()}
        rel_yaw = {f: _yaw(level @ H[:3, :3]) for f, H in ankles.items()}
        mid = (p["LFoot"] + p["RFoot"]) / 2
        mid_yaw = math.atan2(sum(math.sin(a) for a in rel_yaw.values()), sum(math.cos(a) for a in rel_yaw.values()))
        if self.support is None:  # anchor: the robot is at self.pose now
            self._mid0 = _rot(mid_yaw).T @ mid
            torso_yaw = self.pose[2] - mid_yaw
            self._yaw_offset = torso_yaw - yaw
            torso_xy = self.pose[:2] + _rot(self.pose[2]) @ self._mid0 - _rot(torso_yaw) @ mid
            self.support = support
            self._foot_xy = torso_xy + _rot(torso_yaw) @ p[support]
            self._foot_yaw = torso_yaw + rel_yaw[support]
            return self.pose.copy()
        if self.imu_heading:
            torso_yaw = yaw + self._yaw_offset
        else:
            torso_yaw = self._foot_yaw - rel_yaw[self.support]
        torso_xy = self._foot_xy - _rot(torso_yaw) @ p[self.support]
        if support != self.support:  # the other foot has landed: it is the anchor now
            self.support = support
            self._foot_xy = torso_xy + _rot(torso_yaw) @ p[support]
            self._foot_yaw = torso_yaw + rel_yaw[support]
        robot_yaw = torso_yaw + mid_yaw
        xy = torso_xy + _rot(torso_yaw) @ mid - _rot(robot_yaw) @ self._mid0
        self.pose = np.array([xy[0], xy[1], math.atan2(math.sin(robot_yaw), math.cos(robot_yaw))])
        return self.pose.copy()
