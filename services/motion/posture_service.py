"""ALRobotPosture: NAOqi's posture service, answered by the ALMotion process.

NAOqi code asks ``ALRobotPosture`` for goToPosture, getPosture, getPostureFamily... Here the
planner and the motion are ALMotion's and the classifier is ALRobotPose's, so this facade, a
second RPC surface of the ALMotion process under ALRobotPosture's name, forwards to them:
``session.service("ALRobotPosture").goToPosture("Sit", 0.5)`` works unchanged.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from robot_sim.postures import postures as posture_table

from ..runtime.rpc import rpc
from .posture_graph import default_graph

if TYPE_CHECKING:
    from .service import ALMotion

#: ALRobotPose's pose -> the predefined postures it may be (the closest in joint space wins)
CANDIDATES = {"Stand": ("Stand", "StandInit", "StandZero"), "Crouch": ("Crouch",), "Sit": ("Sit", "SitRelax"),
              "Back": ("LyingBack",), "Belly": ("LyingBelly",)}
UNKNOWN = "Unknown"


def closest_posture(pose: str | None, angles: dict[str, float]) -> str:
    """The predefined posture the robot is in: among those of its pose, the nearest to ``angles``
    (sum of squared joint differences); Unknown for a pose with no predefined posture."""
    names = CANDIDATES.get(pose or "", ())
    if not names:
        return UNKNOWN
    table = posture_table()
    return min(names, key=lambda n: sum((table[n].angles[j] - angles.get(j, 0.0)) ** 2 for j in table[n].angles))


class ALRobotPosture:
    name = "ALRobotPosture"

    def __init__(self, motion: "ALMotion") -> None:
        self.motion = motion

    @rpc
    def goToPosture(self, postureName: str, maxSpeedFraction: float) -> bool:
        """Blocking: ALMotion's planned move to a predefined posture."""
        return self.motion.goToPosture(postureName, maxSpeedFraction)

    @rpc
    def getPosture(self) -> str:
        pose = self.motion.pose.get("pose") if self.motion.pose is not None else None
        return closest_posture(pose, self.motion._angles(sensors=True))

    @rpc
    def getPostureFamily(self) -> str:
        return str(self.motion.pose.get("family", UNKNOWN)) if self.motion.pose is not None else UNKNOWN

    @rpc
    def getPostureList(self) -> list[str]:
        return default_graph().postures

    @rpc
    def getPostureFamilyList(self) -> list[str]:
        return sorted({p.family for n, p in posture_table().items() if n in default_graph().group_of}) + [UNKNOWN]

    @rpc
    def stopMove(self) -> None:
        self.motion.stopMove()
