"""ALRobotPose: every 20 ms, the posture of the robot from the DCM sensor frame.

Pure core: :class:`~services.robotpose.classifier.Classifier` and :class:`PoseTracker`
(debouncing). The shell publishes each cycle's state on ``<ns>/ALRobotPose/state`` and the
keys ``robotPose`` / ``robotPoseSince``, and raises ``robotPoseChanged`` and
``PostureFamilyChanged`` once the new pose has held for ``stable_ms``.
"""
from __future__ import annotations

import logging
import time
from pathlib import Path
from typing import Any

from pydantic import Field, model_validator

from shared_memory import keys as K

from ..motion.fall_manager.detectors import FootContact
from ..runtime.config import ConfigError, ServiceConfig, Strict
from ..runtime.rpc import rpc
from ..runtime.shell import Context, Service
from .classifier import Classifier, Weights, load_references, sample
from .references import FAMILIES

log = logging.getLogger("zenoqi.robotpose")
UNKNOWN = "Unknown"


class WeightsConfig(Strict):
    joint: float = Field(default=1.0, ge=0)
    contact: float = Field(default=6.0, ge=0)
    imu: float = Field(default=3.0, ge=0)
    joint_scale: float = Field(default=0.35, gt=0)
    contact_scale: float = Field(default=1.0, gt=0)
    imu_scale: float = Field(default=0.3, gt=0)


class RobotPoseConfig(ServiceConfig):
    period_ms: float = Field(default=20.0, gt=0, le=1000)
    references: str = "robot_pose_references.yaml"
    #: acceptance: distance < threshold x (sum of the weights)
    threshold: float = Field(default=0.2, gt=0, le=10)
    weights: WeightsConfig = Field(default_factory=WeightsConfig)
    #: a new pose is reported once it has held this long (NAOqi: 500 ms)
    stable_ms: float = Field(default=500.0, ge=0, le=10000)
    contact_on_kg: float = Field(default=0.3, ge=0)
    contact_off_kg: float = Field(default=0.15, ge=0)

    @model_validator(mode="after")
    def _contacts(self):
        if self.contact_off_kg > self.contact_on_kg:
            raise ValueError("contact_off_kg must be <= contact_on_kg")
        return self


class PoseTracker:
    """Debounces raw classifications: a pose is adopted after holding ``stable_ms``.

    The first classification is adopted at once (there is no previous pose to keep).
    """

    def __init__(self, stable_ms: float) -> None:
        self.stable_ms = stable_ms
        self.pose: str | None = None
        self.since_ms = 0.0
        self._candidate: str | None = None
        self._candidate_ms = 0.0

    def update(self, raw: str, now_ms: float) -> bool:
        """Feed this cycle's raw pose; True when the reported pose changed."""
        if self.pose is None:
            self.pose, self.since_ms = raw, now_ms
            return True
        if raw == self.pose:
            self._candidate = None
            return False
        if raw != self._candidate:
            self._candidate, self._candidate_ms = raw, now_ms
        if now_ms - self._candidate_ms >= self.stable_ms:
            self.pose, self.since_ms, self._candidate = raw, self._candidate_ms, None
            return True
        return False


class ALRobotPose(Service[RobotPoseConfig]):
    name = "ALRobotPose"
    config_model = RobotPoseConfig
    default_config = "robotpose.yaml"
    wants_frames = True

    def __init__(self, config: RobotPoseConfig, stack, config_dir: Path | None = None) -> None:
        super().__init__(config, stack, config_dir)
        path = Path(config.references)
        if not path.is_absolute():
            path = self.config_dir / path
        try:
            refs = load_references(path)
        except (OSError, ValueError) as exc:
            raise ConfigError(f"references: {exc}") from None
        self.classifier = Classifier(refs, Weights(**config.weights.model_dump()), config.threshold)
        self.contacts = FootContact(config.contact_on_kg, config.contact_off_kg)
        self.tracker = PoseTracker(config.stable_ms)
        self.family: str | None = None
        self.raw = UNKNOWN
        self.distance = float("inf")
        self.now_ms = 0.0
        self.exec_ns: list[int] = []

    def start(self, ctx: Context) -> None:
        super().start(ctx)
        ctx.memory_insert({K.ROBOT_POSE: UNKNOWN, K.ROBOT_POSE_SINCE: 0.0, K.POSE_FAMILY: UNKNOWN})

    def classify_frame(self, values: dict[str, Any]) -> tuple[str, float, str | None]:
        """Pose, normalised distance and reference name of one sensor frame (pure)."""
        joints = {j: values.get(K.joint_position_sensor(j), 0.0) for j in K.BODY_JOINTS}
        feet = self.contacts.update({f: values.get(K.fsr_total(f), 0.0) for f in K.FEET})
        x = sample(joints, {f: f in feet for f in K.FEET},
                   values.get(K.inertial("AngleX"), 0.0), values.get(K.inertial("AngleY"), 0.0))
        ref, ratio = self.classifier.classify(x)
        return (ref.pose if ref else UNKNOWN), ratio, (ref.name if ref else None)

    def step(self, cycle: int, t: float) -> None:
        if self.frame is None:
            return
        t0 = time.perf_counter_ns()
        self.now_ms = float(self.frame["time"]) * 1000.0
        self.raw, self.distance, ref = self.classify_frame(self.frame.get("values", {}))
        changed = self.tracker.update(self.raw, self.now_ms)
        pose = self.tracker.pose or self.raw  # adopted at the first update
        family = FAMILIES.get(pose, UNKNOWN)
        state = {"pose": pose, "family": family, "raw": self.raw, "reference": ref,
                 "distance": self.distance, "since": self.tracker.since_ms / 1000.0, "time": self.now_ms / 1000.0}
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
        pose = self.tracker.pose or UNKNOWN
        return [pose, max(0.0, (self.now_ms - self.tracker.since_ms) / 1000.0)]

    @rpc
    def getPosture(self) -> str:
        return self.tracker.pose or UNKNOWN

    @rpc
    def getPostureFamily(self) -> str:
        return FAMILIES.get(self.tracker.pose or UNKNOWN, UNKNOWN)

    @rpc
    def getPostureList(self) -> list[str]:
        return sorted({r.pose for r in self.classifier.refs}) + [UNKNOWN]

    @rpc
    def getPostureFamilyList(self) -> list[str]:
        return sorted({r.family for r in self.classifier.refs}) + [UNKNOWN]

    @rpc
    def getReferenceList(self) -> list[str]:
        """The reference postures (the patent's classes) this classifier compares against."""
        return [r.name for r in self.classifier.refs]
