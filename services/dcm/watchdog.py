"""The DCM's last resort: what the joints do when the process commanding them is gone.

ALMotion commands the legs and runs the fall manager. When it dies (SIGKILL, a crash, its
session cut) while the legs are stiff, the DCM would go on holding the last targets, mid-stride,
with nothing to catch the fall that follows. The DCM is the one process that must stay up, so it
keeps a small safety layer of its own, in the spirit of ros2_control's controller manager (which
deactivates a dead controller's command interfaces) and of the minimal safety behaviours RoboCup
teams keep below their main process on LoLA:

- **commander lost** (its liveliness token gone, or on the wall clock its heartbeat silent for
  ``heartbeat_timeout_s``, while a leg is stiff): within the next cycle the
  joints either ``hold`` where the robot is, or (``crouch``, the default) move slowly to the
  Crouch posture, statically stable on both feet with the centre of mass low, the legs softened;
- **tipping** while the commander is lost (trunk tilt, from the inertial unit's angles, beyond
  ``tilt_limit_rad``): the leg stiffness is cut at once, as the fall reflex would;
- **commander back**: the DCM hands the joints back and does nothing more.

This is not a second fall manager: no polygon, no sectors, one threshold. Pure logic here (the
DCM turns the orders into its own timed commands); the tilt is
:func:`zenoqi.robot_sim.description.geometry.trunk_tilt`.
"""
from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from zenoqi.robot_sim.description.postures import get as posture
from zenoqi.shared_memory import keys as K

from .commands import Timeline

#: the watchdog's states, as published in ALMemory under ``DCM/Commander``
COMMANDED, LOST, LIMP, NONE = "commanded", "lost", "limp", "none"


class WatchdogConfig(BaseModel):
    """The ``watchdog:`` section of the DCM config."""

    model_config = ConfigDict(extra="forbid")

    enabled: bool = True
    #: the service whose liveliness says the joints have a commander
    commander: str = "ALMotion"
    #: hold: every joint stays where the robot is; crouch: a slow move to Crouch, legs softened
    action: Literal["hold", "crouch"] = "crouch"
    #: seconds the move to Crouch takes (slow: the robot may be on one foot when it starts)
    move_s: float = Field(default=1.5, gt=0.0, le=10.0)
    #: the legs' stiffness during the safe action (enough to hold a crouch, soft on impact)
    leg_stiffness: float = Field(default=0.6, ge=0.0, le=1.0)
    #: a leg joint above this stiffness makes the robot "stiff" (a resting robot needs nothing)
    stiff_above: float = Field(default=0.1, ge=0.0, lt=1.0)
    #: trunk tilt [rad] past which the robot is falling: the legs go limp
    tilt_limit_rad: float = Field(default=0.6, gt=0.0, lt=math.pi / 2)
    #: wall clock: a commander that has beaten and then not for this long [s] is lost too,
    #: token or not (wedged, stopped); long enough for a busy machine's late cycles
    heartbeat_timeout_s: float = Field(default=0.5, gt=0.05, le=10.0)


class Watchdog:
    """Commander liveliness and trunk tilt in, at most one order per cycle out.

    Orders: ``"lost"`` (say so, and take the safe action when the state is ``lost``: a robot
    already limp is left so), ``"limp"`` (cut the legs), ``"returned"`` (hand the joints back). States:
    ``none`` (no commander seen yet: at boot nothing is taken over),
    ``commanded``, ``lost``, ``limp``.
    """

    def __init__(self, config: WatchdogConfig) -> None:
        self.config = config
        self.state = NONE
        self.lost_at_ms: float | None = None
        self.lost_count = 0

    def update(self, now_ms: float, alive: bool, tilt: float, leg_stiffness: float) -> str | None:
        cfg = self.config
        if not cfg.enabled:
            return None
        if alive:
            if self.state in (LOST, LIMP):
                self.state = COMMANDED
                return "returned"
            self.state = COMMANDED
            return None
        if self.state == COMMANDED:
            self.lost_at_ms = now_ms
            self.lost_count += 1
            # limp already (resting, or the reflex ran): said, but there is nothing to soften
            self.state = LIMP if leg_stiffness <= cfg.stiff_above else LOST
            return "lost"
        if self.state == LOST and tilt > cfg.tilt_limit_rad:
            self.state = LIMP
            return "limp"
        return None


def safe_action(timelines: Mapping[str, Timeline], values: Mapping[str, Any], now_ms: float, cfg: WatchdogConfig,
                legs: Iterable[str]) -> None:
    """The lost commander's safe action, as timed commands on the DCM's ``timelines``: every
    joint's pending commands dropped; ``hold``: where the robot is (``values``, the frame);
    ``crouch``: a slow move to Crouch from there; the ``legs`` softened to ``leg_stiffness``."""
    target: dict[str, float] = posture("Crouch").angles if cfg.action == "crouch" else {}
    end = now_ms + cfg.move_s * 1000.0
    legs = set(legs)
    for j in K.MOTOR_JOINTS:
        here = float(values.get(K.joint_position_sensor(j), timelines[K.joint_position_actuator(j)].value))
        cmds = [(now_ms, here)] + ([(end, target[j])] if j in target else [])
        timelines[K.joint_position_actuator(j)].add(K.CLEAR_ALL, cmds, now_ms)
        if j in legs:
            stiff = timelines[K.joint_hardness_actuator(j)]
            stiff.add(K.CLEAR_ALL, [(now_ms + 100.0, min(cfg.leg_stiffness, stiff.value_at(now_ms)))], now_ms)
