"""ALRobotPose: every 20 ms, the posture of the robot from the DCM sensor frame.

Pure core: :class:`~zenoqi.services.robotpose.estimator.PoseEstimator` (the classifier over the
reference postures, the feet's contacts, the debouncing). The shell publishes each cycle's
state on ``<ns>/ALRobotPose/state`` and the keys ``robotPose`` / ``robotPoseSince``, and raises ``robotPoseChanged`` and
``PostureFamilyChanged`` once the new pose has held for ``stable_ms``.
"""
from __future__ import annotations

import logging
import time
from pathlib import Path
from typing import Any

from zenoqi.shared_memory import keys as K

from ..runtime.rpc import rpc
from ..runtime.shell import Context, Service
from .config import RobotPoseConfig
from .estimator import UNKNOWN, PoseEstimator
from .references import FAMILIES

log = logging.getLogger("zenoqi.robotpose")


class ALRobotPose(Service[RobotPoseConfig]):
    name = "ALRobotPose"
    config_model = RobotPoseConfig
    default_config = "robotpose.yaml"
    wants_frames = True

    def __init__(self, config: RobotPoseConfig, stack, config_dir: Path | None = None) -> None:
        super().__init__(config, stack, config_dir)
        self.estimator = PoseEstimator(config, self.config_dir)
        self.family: str | None = None
        self.raw = UNKNOWN
        self.distance = float("inf")
        self.now_ms = 0.0
        self.exec_ns: list[int] = []

    def start(self, ctx: Context) -> None:
        super().start(ctx)
        ctx.memory_insert({K.ROBOT_POSE: UNKNOWN, K.ROBOT_POSE_SINCE: 0.0, K.POSE_FAMILY: UNKNOWN})

    def step(self, cycle: int, t: float) -> None:
        if self.frame is None:
            return
        t0 = time.perf_counter_ns()
        self.now_ms = float(self.frame["time"]) * 1000.0
        self.raw, self.distance, ref = self.estimator.classify_frame(self.frame.get("values", {}))
        changed = self.estimator.tracker.update(self.raw, self.now_ms)
        pose = self.estimator.tracker.pose or self.raw  # adopted at the first update
        family = FAMILIES.get(pose, UNKNOWN)
        since = self.estimator.tracker.since_ms / 1000.0
        state = {"pose": pose, "family": family, "raw": self.raw, "reference": ref,
                 "distance": self.distance, "since": since, "time": self.now_ms / 1000.0}
        ctx = self.ctx
        ctx.publish(ctx.keys.pose(), state)
        ctx.memory_insert({K.ROBOT_POSE: pose, K.ROBOT_POSE_SINCE: state["since"], K.POSE_FAMILY: family,
                           K.POSE_RAW: self.raw, K.POSE_DISTANCE: self.distance})
        if changed:
            ctx.raise_event(K.EV_ROBOT_POSE_CHANGED, pose)
            if family != self.family:
                ctx.raise_event(K.EV_POSTURE_FAMILY_CHANGED, family)
        self.family = family
        self.exec_ns.append(time.perf_counter_ns() - t0)
        if len(self.exec_ns) > 1000:
            del self.exec_ns[:500]

    # -- NAOqi methods -------------------------------------------------------------------
    @rpc
    def getActualPoseAndTime(self) -> list[Any]:
        """``[pose, seconds in that pose]``."""
        pose = self.estimator.tracker.pose or UNKNOWN
        return [pose, max(0.0, (self.now_ms - self.estimator.tracker.since_ms) / 1000.0)]

    @rpc
    def getPosture(self) -> str:
        return self.estimator.tracker.pose or UNKNOWN

    @rpc
    def getPostureFamily(self) -> str:
        return FAMILIES.get(self.estimator.tracker.pose or UNKNOWN, UNKNOWN)

    @rpc
    def getPostureList(self) -> list[str]:
        return sorted({r.pose for r in self.estimator.classifier.refs}) + [UNKNOWN]

    @rpc
    def getPostureFamilyList(self) -> list[str]:
        return sorted({r.family for r in self.estimator.classifier.refs}) + [UNKNOWN]

    @rpc
    def getReferenceList(self) -> list[str]:
        """The reference postures (the patent's classes) this classifier compares against."""
        return [r.name for r in self.estimator.classifier.refs]
