"""How a freshly started fall manager finds the robot: on its feet, or already on the floor.

A restarted ALMotion (after a crash or a kill) must not report ``Monitoring`` for a robot
lying on the floor: a reliability engineer reads the state to decide what to do next. The first
frames decide it, the pose from ALRobotPose first (its classifier is restarted-safe: it works
on each frame), the inertial unit's tilt alone when no pose has come within ``pose_wait_ms``:

- a lying pose (``Back``, ``Belly``, ``Left``, ``Right``), or a trunk tilted past
  ``LYING_TILT_RAD`` from vertical: ``Fallen`` (``robotHasFallen`` is raised once, as after
  a fall the manager saw);
- anything else: ``Monitoring`` (a robot sitting or crouching is not fallen).
"""
from __future__ import annotations

#: ALRobotPose's poses of a robot on the floor
LYING_POSES = ("Back", "Belly", "Left", "Right")
#: a trunk this far from vertical [rad] (57 degrees) is not on its feet, whatever the pose says
LYING_TILT_RAD = 1.0


def judge_start(pose: str | None, tilt: float, waited_ms: float, pose_wait_ms: float) -> str | None:
    """``"Fallen"``, ``"Monitoring"``, or None while a pose is still awaited."""
    if pose in LYING_POSES or tilt > LYING_TILT_RAD:
        return "Fallen"
    if pose is not None or waited_ms >= pose_wait_ms:
        return "Monitoring"
    return None
