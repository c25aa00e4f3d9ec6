"""One sensor frame in, ALRobotPose's pose out: the classifier over the reference postures,
the feet's loads, and the debouncing (:class:`PoseTracker`). Pure but for
that state; the service, the view (replaying a log) and the benchmark run the same one."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from zenoqi.shared_memory import keys as K

from ..runtime.config import ConfigError
from .classifier import Classifier, Weights, contact_share, load_references, sample
from .config import RobotPoseConfig

UNKNOWN = "Unknown"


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


class PoseEstimator:
    """The classifier and the tracker of one robot, from its config
    (``references`` relative to ``config_dir``)."""

    def __init__(self, config: RobotPoseConfig, config_dir: Path) -> None:
        path = Path(config.references)
        if not path.is_absolute():
            path = config_dir / path
        try:
            refs = load_references(path)
        except (OSError, ValueError) as exc:
            raise ConfigError(f"references: {exc}") from None
        self.classifier = Classifier(refs, Weights(**config.weights.model_dump()), config.threshold)
        self.full_kg = config.contact_full_kg
        self.tracker = PoseTracker(config.stable_ms)

    def classify_frame(self, values: dict[str, Any]) -> tuple[str, float, str | None]:
        """Pose, normalised distance and reference name of one sensor frame."""
        joints = {j: values.get(K.joint_position_sensor(j), 0.0) for j in K.BODY_JOINTS}
        loads = {f: contact_share(values.get(K.fsr_total(f), 0.0), self.full_kg) for f in K.FEET}
        x = sample(joints, loads,
                   values.get(K.inertial("AngleX"), 0.0), values.get(K.inertial("AngleY"), 0.0))
        ref, ratio = self.classifier.classify(x)
        return (ref.pose if ref else UNKNOWN), ratio, (ref.name if ref else None)

    def pose_of(self, values: dict[str, Any], now_ms: float) -> str:
        """The debounced pose after this frame (what a replay shows)."""
        raw, _distance, _ref = self.classify_frame(values)
        self.tracker.update(raw, now_ms)
        return self.tracker.pose or raw
