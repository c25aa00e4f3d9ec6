"""NAOqi's ``moveConfig``: the per-call walk settings of move, moveToward and moveTo, pure.

A move config is a list of ``[name, value]`` pairs (or a map) of NAOqi's names; a call without
one walks with the configured defaults, as in NAOqi. Each value must lie in the range that
``getMoveConfig("Min")`` / ``("Max")`` report: the bounds of :class:`MoveConfig`'s
fields. ``Frequency`` (moveToward's normalised step frequency, 0 slowest, 1 fastest) sets
``MaxStepFrequency`` to ``0.5 + 0.5 * Frequency``: at 0 a step takes twice its shortest time.
"""
from __future__ import annotations

import math
from typing import Any, cast

import annotated_types as at
import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from zenoqi.shared_memory.errors import BadArgumentsError


class MoveConfig(BaseModel):
    """NAOqi's move config names (getMoveConfig), then the gait's own parameters; the
    defaults are the fastest gait tuned on the simulator (docs/WALK.md: how)."""

    model_config = ConfigDict(extra="forbid")
    MaxStepX: float = Field(default=0.08, gt=0, le=0.08)       # m, forward per step
    MaxStepY: float = Field(default=0.185, gt=0.09, le=0.2)     # m, foot separation at most
    MaxStepTheta: float = Field(default=0.5, gt=0, le=0.5)    # rad per step
    MaxStepFrequency: float = Field(default=1.0, ge=0.5, le=1.0)  # 1: the shortest step period, 0.5: twice it
    StepHeight: float = Field(default=0.025, gt=0.005, le=0.04)  # m
    #: step period at MaxStepFrequency 1 [s] and its double-support share
    step_period_s: float = Field(default=0.27, ge=0.2, le=1.0)
    double_support: float = Field(default=0.14, gt=0.05, lt=0.6)
    #: sideways and turning steps are slower and longer in double support: the weight must be
    #: wholly on the support foot before the other one moves aside or turns
    side_step_period_s: float = Field(default=0.265, ge=0.2, le=1.0)
    side_double_support: float = Field(default=0.2, gt=0.05, lt=0.6)
    #: the swing foot's path is played over this share of the single support, then waits at its
    #: landing place: compliant servos lag their targets (~60 ms in the simulator), and a foot
    #: still travelling when it touches lands short
    swing_share: float = Field(default=1.0, gt=0.3, le=1.0)
    #: servo lag compensation: each leg joint commanded ``lead_s`` times its planned velocity
    #: ahead of its planned angle (a first-order servo of time constant lead_s then tracks it)
    lead_s: float = Field(default=0.0, ge=0.0, le=0.1)
    lead_support_s: float = Field(default=0.0, ge=0.0, le=0.1)
    #: FSR step switching: the swing foot lifts once the support foot carries this share of the
    #: weight, and a step ends once the swing foot carries touch_kg; each waits at most
    #: switch_wait_s (0: on the clock only)
    switch_share: float = Field(default=0.6, ge=0.5, le=1.0)
    touch_kg: float = Field(default=0.3, ge=0.0, le=3.0)
    switch_wait_s: float = Field(default=0.04, ge=0.0, le=0.2)
    #: step adjustment: the swing foot's landing moves by push_gain times the capture point's
    #: offset from the plan (:meth:`.feedback.Balance.capture_offset`) once it passes
    #: push_threshold_m sideways, plus push_side_sway_s times the step's sideways speed (a
    #: sideways walk sways more), push_threshold_back_m backwards and push_threshold_front_m
    #: forwards (the walk's own next step catches a push from behind: moving it further made
    #: such pushes fall), by at most push_max_m and push_rate_m per 10 ms (0: off)
    push_gain: float = Field(default=1.5, ge=0.0, le=3.0)
    push_threshold_m: float = Field(default=0.015, ge=0.0, le=0.1)
    push_side_sway_s: float = Field(default=0.15, ge=0.0, le=1.0)
    push_threshold_back_m: float = Field(default=0.06, ge=0.0, le=0.5)
    push_threshold_front_m: float = Field(default=0.2, ge=0.0, le=0.5)
    push_max_m: float = Field(default=0.04, ge=0.0, le=0.08)
    push_rate_m: float = Field(default=0.004, gt=0.0, le=0.05)
    #: heading hold: each step turns by this share of the heading error the gyro measures
    #: (the feet turn on the floor: a sideways walk otherwise spins slowly)
    heading_gain: float = Field(default=0.6, ge=0.0, le=1.0)
    #: the walk's velocity changes by at most this much per step [m/s, m/s, rad/s]: any command
    #: (a reversal, the stop) is reached over steps, each planned from the one before
    ramp_x: float = Field(default=0.08, gt=0.0, le=1.0)
    ramp_y: float = Field(default=0.05, gt=0.0, le=1.0)
    ramp_theta: float = Field(default=0.2, gt=0.0, le=5.0)
    #: backward steps at most this share of MaxStepX
    back_share: float = Field(default=0.6, gt=0.1, le=1.0)
    #: preview horizon [s]
    preview_s: float = Field(default=1.0, ge=0.3, le=2.0)
    #: the servos' stiffness at Hardness 1 [N*m/rad], to command each joint past its target by
    #: its static load / stiffness (:mod:`.compliance`); 0 for stiff servos (a real NAO)
    servo_stiffness: float = Field(default=42.0, ge=0.0)
    #: gyro balance: ankle pitch / roll offsets per rad/s of torso rotation (damps the sway)
    gyro_pitch_gain: float = Field(default=0.06, ge=0.0, le=0.5)
    gyro_roll_gain: float = Field(default=0.12, ge=0.0, le=0.5)
    #: ... and on the hips (pitch, roll), for the trunk's own sway over the legs
    gyro_hip_pitch_gain: float = Field(default=0.0, ge=-0.5, le=0.5)
    gyro_hip_roll_gain: float = Field(default=0.0, ge=-0.5, le=0.5)
    #: tilt balance: ankle pitch / roll offsets per rad of the torso's tilt away from where it
    #: stood when the walk started (the compliant ankles let the body rock on its feet)
    tilt_pitch_gain: float = Field(default=0.25, ge=0.0, le=2.0)
    tilt_roll_gain: float = Field(default=0.25, ge=0.0, le=2.0)
    tilt_hip_gain: float = Field(default=0.0, ge=-2.0, le=2.0)
    #: foot damping control: each loaded foot's ankle turns with its centre of pressure's offset
    #: from where the plan puts it [rad/s per m], decaying back over cop_decay_s
    cop_roll_gain: float = Field(default=60.0, ge=-100.0, le=100.0)
    cop_pitch_gain: float = Field(default=0.0, ge=-100.0, le=100.0)
    cop_decay_s: float = Field(default=0.2, gt=0.0, le=2.0)
    #: sensor odometry heading from the inertial yaw (AngleZ); off: through the legs (LoLA)
    imu_heading: bool = True

    def period(self) -> float:
        return self.step_period_s / self.MaxStepFrequency

    def timing(self, velocity: np.ndarray) -> tuple[float, float]:
        """(step period [s], double-support share) for a commanded velocity."""
        if abs(velocity[1]) > 0.01 or abs(velocity[2]) > 0.05:  # not for small corrections
            return self.side_step_period_s / self.MaxStepFrequency, self.side_double_support
        return self.period(), self.double_support


#: NAOqi's names, in getMoveConfig's order
NAMES = ("MaxStepX", "MaxStepY", "MaxStepTheta", "MaxStepFrequency", "StepHeight", "TorsoWx", "TorsoWy")
#: the torso's lean while walking is not a setting of this walk: only 0 is taken
FIXED = {"TorsoWx": 0.0, "TorsoWy": 0.0}


def bounds(name: str) -> tuple[float, float, bool]:
    """(lowest, highest, whether the lowest is excluded) of a setting."""
    lo, hi, open_lo = -math.inf, math.inf, False
    for m in MoveConfig.model_fields[name].metadata:
        # the bounds are numbers (the fields' Field(gt=..., le=...)); annotated_types types them loosely
        if isinstance(m, at.Gt):
            lo, open_lo = float(cast(float, m.gt)), True
        elif isinstance(m, at.Ge):
            lo = float(cast(float, m.ge))
        elif isinstance(m, at.Le):
            hi = float(cast(float, m.le))
        elif isinstance(m, at.Lt):
            hi = float(cast(float, m.lt))
    return lo, hi, open_lo


def rows(config: MoveConfig, which: str) -> list[list[Any]]:
    """getMoveConfig's ``[[name, value], ...]`` for "Default" (the walk's now), "Min" or "Max"."""
    if which not in ("Default", "Max", "Min"):
        raise BadArgumentsError(f"ALMotion.getMoveConfig: config must be Default, Max or Min, got {which!r}")
    out = []
    for n in NAMES:
        if n in FIXED:
            out.append([n, FIXED[n]])
            continue
        lo, hi, _ = bounds(n)
        out.append([n, {"Default": getattr(config, n), "Min": lo, "Max": hi}[which]])
    return out


def apply(base: MoveConfig, move_config: Any, what: str, frequency: bool = False) -> MoveConfig:
    """``base`` with a NAOqi move config's settings; errors name the setting and its range."""
    if move_config is None:
        return base
    if isinstance(move_config, dict):
        pairs = list(move_config.items())
    elif isinstance(move_config, (list, tuple)) and all(isinstance(p, (list, tuple)) and len(p) == 2
                                                         for p in move_config):
        pairs = [tuple(p) for p in move_config]
    else:
        raise BadArgumentsError(f"ALMotion.{what}: moveConfig must be a list of [name, value] pairs, "
                                f"got {move_config!r}")
    changes: dict[str, float] = {}
    for name, value in pairs:
        known = NAMES + (("Frequency",) if frequency else ())
        if name not in known:
            side = isinstance(name, str) and name.startswith(("Left", "Right"))
            hint = " (per-foot settings are not supported: give the setting for both feet)" if side else ""
            raise BadArgumentsError(f"ALMotion.{what}: unknown moveConfig setting {name!r}{hint}; known: "
                                    f"{', '.join(known)}")
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise BadArgumentsError(f"ALMotion.{what}: moveConfig {name} must be a finite number, got {value!r}")
        value = float(value)
        if name in FIXED:
            if value != FIXED[name]:
                raise BadArgumentsError(f"ALMotion.{what}: moveConfig {name} is not supported: zenoqi's walk keeps "
                                        "the torso's lean of its start posture (only 0 is taken)")
            continue
        if name == "Frequency":
            if not 0.0 <= value <= 1.0:
                raise BadArgumentsError(f"ALMotion.{what}: moveConfig Frequency must be in [0, 1], got {value}")
            name, value = "MaxStepFrequency", 0.5 + 0.5 * value
        lo, hi, open_lo = bounds(name)
        if not (lo < value if open_lo else lo <= value) or value > hi:
            raise BadArgumentsError(f"ALMotion.{what}: moveConfig {name} must be in {'(' if open_lo else '['}"
                                    f"{lo:g}, {hi:g}], got {value:g}")
        changes[name] = value
    return base.model_copy(update=changes)
