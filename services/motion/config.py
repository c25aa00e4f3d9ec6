"""ALMotion's configuration (``configs/motion.yaml``), validated at start."""
from __future__ import annotations

from pydantic import Field

from ..runtime.config import ServiceConfig
from .fall_manager.config import FallManagerConfig
from .walk.engine import MoveConfig


class MotionConfig(ServiceConfig):
    period_ms: float = Field(default=20.0, gt=0, le=1000)
    fall_manager: FallManagerConfig = Field(default_factory=FallManagerConfig)
    #: wakeUp: stiffness ramp [s] and the posture it goes to
    wake_up_s: float = Field(default=0.5, gt=0, le=10)
    wake_up_posture: str = "StandInit"
    rest_posture: str = "Crouch"
    #: goToPosture's time at speed 1.0 is the slowest joint at this fraction of its max speed
    posture_speed_fraction: float = Field(default=0.5, gt=0, le=1)
    #: fraction of max speed below which setAngles would take longer than this is refused
    blocking_timeout_s: float = Field(default=60.0, gt=0)
    #: the walk (NAOqi's move config names and the gait's own parameters)
    walk: MoveConfig = Field(default_factory=MoveConfig)
    #: wall clock: no DCM frame for this long is the safe state (motion stopped and refused)
    sensor_timeout_ms: float = Field(default=100.0, gt=0, le=10000)
