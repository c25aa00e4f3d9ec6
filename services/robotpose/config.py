"""ALRobotPose's configuration: the references, the acceptance threshold, the distance's
weights, the debouncing and the foot contact's hysteresis."""
from __future__ import annotations

from pydantic import Field, model_validator

from ..runtime.config import ServiceConfig, Strict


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
