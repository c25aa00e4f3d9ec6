"""ALRobotPose's configuration: the references, the acceptance threshold, the distance's
weights, the debouncing and the feet's full load."""
from __future__ import annotations

from pydantic import Field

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
    #: a foot's load is compared as a share of this [kg] (capped at 1): standing, each foot
    #: carries about 2.7 kg; sitting 0.7; lying on the belly the toes 0.2-0.4
    contact_full_kg: float = Field(default=1.0, gt=0, le=10)
