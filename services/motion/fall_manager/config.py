"""The fall manager's configuration (``fall_manager:`` in ``configs/motion.yaml``)."""
from __future__ import annotations

from typing import Literal

from pydantic import Field, field_validator, model_validator

from zenoqi.shared_memory.keys import BODY_JOINTS

from ...runtime.config import Strict
from .detectors import DEFAULT_TIMING
from .kinematics import default_extremities
from .sectors import DEFAULT_SECTORS, validate_sectors

_ALL_TESTED = ["LFoot", "RFoot", "LHand", "RHand", "LFingers", "RFingers", "LElbow", "RElbow",
               "LKnee", "RKnee", "Buttocks"]


class FallManagerConfig(Strict):
    enabled: bool = True
    #: which detector acts; the others run in shadow mode and publish their decisions
    #: (xcom since 2026-12-16: the same catches and silences as the patent's virtual polygon,
    #: decided earlier, lead p50 460 against 340 ms in bench falls; docs/FALL_MANAGER.md)
    acting: Literal["virtual", "prior_art", "tilt", "xcom"] = "xcom"
    #: near-contact height [m]: an extremity lower than this joins the virtual polygon
    h0: float = Field(default=0.045, gt=0, le=0.3)
    contact_on_kg: float = Field(default=0.3, ge=0)
    contact_off_kg: float = Field(default=0.15, ge=0)
    #: with no foot in contact, the feet that lost contact this recently still make the support
    #: [ms]: a robot knocked off its feet unloads both of them for a few cycles while it tips
    contact_memory_ms: float = Field(default=150.0, ge=0, le=1000)
    #: claim 7: use the inertial vertical when it and the sole normal differ by more than this [rad]
    imu_correction: bool = True
    tilt_tolerance: float = Field(default=0.05, ge=0, le=1.0)
    #: CoM this far outside the polygon [m] counts as falling
    margin_m: float = Field(default=0.0, ge=-0.05, le=0.2)
    confirm_cycles: int = Field(default=1, ge=1, le=50)
    #: the extrapolated-CoM detector: the velocity filter's time constant [ms] and its margin [m]
    #: (1 cm: at 0 it alarmed on 4 of the 47 runs without a fall in bench falls, at 1 cm on none)
    xcom_tau_ms: float = Field(default=30.0, ge=0, le=500)
    xcom_margin_m: float = Field(default=0.01, ge=-0.05, le=0.2)
    #: ... while ALMotion walks: a fast gait's XCoM leads its CoM by 4-5 cm and came within
    #: 1.2 cm of the polygon at 0.27 m/s in one process, and over the 1 cm through the processes
    #: (a moveTo of 1 m cut by the reflex, the walk alone walking it)
    xcom_walk_margin_m: float = Field(default=0.03, ge=-0.05, le=0.2)
    #: the CoM's velocity along the inertial vertical (the tipping shows at once) or in the
    #: polygons' ground frame (the sole's normal until the tilt tolerance is passed)
    xcom_velocity: Literal["inertial", "support"] = "inertial"
    #: baseline: inertial tilt threshold [rad]
    tilt_threshold: float = Field(default=0.6, gt=0, lt=1.5)
    #: the pre-filter (docs/FALL_MANAGER.md): detection runs while a foot carries weight or the
    #: trunk is within this of vertical [rad], whatever ALRobotPose says ...
    upright_rad: float = Field(default=0.5, gt=0, lt=1.5)
    #: ... but not while the robot is lifted: no foot has carried weight for this long [ms], the
    #: trunk is held within ``lifted_tilt_rad`` of vertical and the pose is none that rests on
    #: the floor, such as Knee (a push unloads both feet for up to about 200 ms while the robot
    #: tips: that is not a lift)
    lifted_ms: float = Field(default=500.0, gt=0, le=10000)
    lifted_tilt_rad: float = Field(default=0.35, gt=0, lt=1.5)
    #: poses (ALRobotPose's raw pose) in which a fallen robot counts as up again (re-arm)
    rearm_poses: list[str] = Field(default_factory=lambda: ["Stand", "Crouch"])
    #: with no pose from ALRobotPose for this long, detect anyway (fail towards protection)
    pose_timeout_s: float = Field(default=1.0, gt=0)
    #: extremities tested for near contact, per pose ("default" for the others)
    extremities: dict[str, list[str]] = Field(default_factory=lambda: {"default": list(_ALL_TESTED)})
    #: with no foot carrying weight (kneeling, on all fours) the support is what touches the floor
    #: (``support.analyse_floor``): these are tested too (the insteps a kneeling robot rests on),
    #: and an extremity within ``floor_touch_m`` [m] of the lowest one carries the robot (the
    #: first polygon; the virtual one adds what lies within h0, but for an unloaded sole)
    floor_extremities: list[str] = Field(default_factory=lambda: ["LAnkle", "RAnkle"])
    floor_touch_m: float = Field(default=0.015, gt=0, le=0.1)
    sectors: dict[str, tuple[float, float]] = Field(default_factory=lambda: dict(DEFAULT_SECTORS))
    #: protective postures per sector (joint -> rad); missing sectors use the built-in ones
    reflexes: dict[str, dict[str, float]] = Field(default_factory=dict)
    #: a fallen robot seen upright (raw pose in rearm_poses) this long re-arms [ms]
    rearm_ms: float = Field(default=1000.0, ge=0, le=60000)
    move_ms: float = Field(default=300.0, gt=0, le=5000)
    #: per sector: (how long the protective movement takes, how long it holds the posture once
    #: reached) [ms]; a sector not named moves for ``move_ms`` and does not hold
    reflex_timing: dict[str, tuple[float, float]] = Field(default_factory=lambda: dict(DEFAULT_TIMING))
    settle_ms: float = Field(default=200.0, ge=0, le=5000)

    @model_validator(mode="before")
    @classmethod
    def _renamed(cls, v):
        if isinstance(v, dict) and "detection_poses" in v:
            raise ValueError("detection_poses is gone: detection no longer depends on the pose (it runs while a "
                             "foot carries weight or the trunk is upright, docs/FALL_MANAGER.md); the poses that "
                             "re-arm a fallen robot are rearm_poses")
        return v

    @field_validator("sectors")
    @classmethod
    def _sectors(cls, v):
        validate_sectors(v)
        return v

    @field_validator("extremities")
    @classmethod
    def _extremities(cls, v):
        known = default_extremities()
        if "default" not in v:
            raise ValueError("extremities needs a 'default' entry")
        for pose, names in v.items():
            for n in names:
                if n not in known:
                    raise ValueError(f"extremities.{pose}: unknown extremity {n!r}; known: {', '.join(sorted(known))}")
        return v

    @field_validator("floor_extremities")
    @classmethod
    def _floor_extremities(cls, v):
        known = default_extremities()
        for n in v:
            if n not in known:
                raise ValueError(f"floor_extremities: unknown extremity {n!r}; known: {', '.join(sorted(known))}")
        return v

    @field_validator("reflexes")
    @classmethod
    def _reflexes(cls, v):
        for sec, targets in v.items():
            for j in targets:
                if j not in BODY_JOINTS:
                    raise ValueError(f"reflexes.{sec}: unknown joint {j!r}")
        return v

    @model_validator(mode="after")
    def _contacts(self):
        if self.contact_off_kg > self.contact_on_kg:
            raise ValueError("contact_off_kg must be <= contact_on_kg")
        missing = set(self.sectors) - set(self.reflexes) - {"Forward", "Back", "Left", "Right"}
        if missing:
            raise ValueError(f"no protective posture (reflexes) for sector(s) {sorted(missing)}")
        for sec, (move, hold) in self.reflex_timing.items():
            if sec not in self.sectors:
                raise ValueError(f"reflex_timing.{sec}: not a sector; sectors: {', '.join(self.sectors)}")
            if not 0 < move <= 5000 or not 0 <= hold <= 5000:
                raise ValueError(f"reflex_timing.{sec}: (move_ms, hold_ms) need 0 < move_ms <= 5000 and "
                                 f"0 <= hold_ms <= 5000, got ({move}, {hold})")
        return self
