"""ALRobotPosture: NAOqi's posture service, answered by the ALMotion process.

NAOqi code asks ``ALRobotPosture`` for goToPosture, getPosture, getPostureFamily... Here the
planner and the motion are ALMotion's and the classifier is ALRobotPose's, so this facade, a
second RPC surface of the ALMotion process under ALRobotPosture's name, is given the parts it
forwards to: ``session.service("ALRobotPosture").goToPosture("Sit", 0.5)`` works unchanged.
Its queries read the latest frame and pose (``snapshot`` gives them), not the last cycle's.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping

from zenoqi.robot_sim.description.postures import of_pose
from zenoqi.robot_sim.description.postures import postures as posture_table

from ...runtime.rpc import rpc
from ..snapshot import Snapshot
from .graph import default_graph

UNKNOWN = "Unknown"


def closest_posture(pose: str | None, angles: Mapping[str, float], predefined: list[str] | None = None) -> str:
    """The predefined posture (of goToPosture's graph) the robot is in: among those of its pose,
    the nearest to ``angles`` (sum of squared joint differences); Unknown for a pose with none."""
    known = predefined if predefined is not None else default_graph().postures
    names = [n for n in of_pose(pose) if n in known]
    if not names:
        return UNKNOWN
    table = posture_table()
    return min(names, key=lambda n: sum((table[n].angles[j] - angles.get(j, 0.0)) ** 2 for j in table[n].angles))


class ALRobotPosture:
    name = "ALRobotPosture"

    def __init__(self, snapshot: Callable[[], Snapshot], go: Callable[[str, float], bool],
                 stop: Callable[[], None], posture_names: list[str], apply: Callable[[str, float], bool],
                 set_tries: Callable[[int], None]) -> None:
        self._snapshot, self._go, self._stop = snapshot, go, stop
        self._apply, self._set_tries = apply, set_tries
        self._names = posture_names

    @rpc
    def goToPosture(self, postureName: str, maxSpeedFraction: float) -> bool:
        """Blocking: ALMotion's planned move to a predefined posture."""
        return self._go(postureName, maxSpeedFraction)

    @rpc
    def applyPosture(self, postureName: str, maxSpeedFraction: float) -> bool:
        """Blocking: straight to a posture's angles, without a plan (only within the current pose)."""
        return self._apply(postureName, maxSpeedFraction)

    @rpc
    def setMaxTryNumber(self, maxTryNumber: int) -> None:
        """How many plans goToPosture tries when a keyframed move ends elsewhere (3 by default)."""
        self._set_tries(maxTryNumber)

    @rpc
    def getPosture(self) -> str:
        return self._current(self._snapshot())

    @rpc
    def getPostureFamily(self) -> str:
        snap = self._snapshot()
        name = self._current(snap)
        return posture_table()[name].family if name != UNKNOWN else str(snap.family or UNKNOWN)

    def _current(self, snap: Snapshot) -> str:
        """The posture the robot is in: ALRobotPose's pose of this cycle first, then its debounced
        one. The debounced pose lags a move that has just ended (a Sit-to-StandInit move passes
        through Crouch), and NAOqi's getPosture names the posture goToPosture reached at once."""
        angles = snap.angles(sensors=True)
        for pose in (snap.raw_pose, snap.pose):
            name = closest_posture(pose, angles, self._names)
            if name != UNKNOWN:
                return name
        return UNKNOWN

    @rpc
    def getPostureList(self) -> list[str]:
        return list(self._names)

    @rpc
    def getPostureFamilyList(self) -> list[str]:
        return sorted({p.family for n, p in posture_table().items() if n in self._names}) + [UNKNOWN]

    @rpc
    def stopMove(self) -> None:
        self._stop()
