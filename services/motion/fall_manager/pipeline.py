"""The fall manager's cycle as one pure object: sensor frame values in, decisions and commands out.

ALMotion runs it on the DCM's frames; the evaluation runs the very same object on a
simulator read directly (faster than the processes, same code).
"""
from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from zenoqi.robot_sim.description.geometry import trunk_tilt
from zenoqi.shared_memory import keys as K

from .config import FallManagerConfig
from .detectors import (
    DEFAULT_REFLEXES,
    ExtrapolatedComDetector,
    FallEvent,
    FallManager,
    FootContact,
    Observation,
    PriorArtDetector,
    TiltDetector,
    VirtualPolygonDetector,
)
from .kinematics import Kinematics
from .support import FEET, Support, analyse, analyse_floor, imu_vertical, inertial_offset, projection_axis

#: the extremity name of a step under way (the walk's planned landing)
LANDING = "Landing"
#: what the pre-filter says (:attr:`FallPipeline.prefilter`): detecting, or why not
DETECTING, DELIBERATE, LIFTED, ON_THE_FLOOR = "detecting", "deliberate move", "lifted", "on the floor"
#: ALRobotPose's poses of a robot resting on the floor with no weight on its feet: such a robot
#: is not lifted, whatever its FSRs say (a kneeling robot's trunk is upright, its feet unloaded)
RESTING_POSES = frozenset({"Knee", "Sit", "Frog", "Back", "Belly", "Left", "Right"})


class FallPipeline:
    """FK + CoM + contacts + polygons + detectors + reflex, for one robot."""

    def __init__(self, fm: FallManagerConfig, kinematics: Kinematics | None = None) -> None:
        self.cfg = fm
        self.kin = kinematics or Kinematics()
        self.contact = FootContact(fm.contact_on_kg, fm.contact_off_kg)
        reflexes = {**DEFAULT_REFLEXES, **fm.reflexes}
        self.manager = FallManager(
            [VirtualPolygonDetector(fm.margin_m, fm.confirm_cycles), PriorArtDetector(fm.margin_m, fm.confirm_cycles),
             TiltDetector(fm.tilt_threshold, fm.confirm_cycles),
             ExtrapolatedComDetector(fm.xcom_margin_m, fm.confirm_cycles, fm.xcom_tau_ms,
                                     velocity_from=fm.xcom_velocity, walk_margin_m=fm.xcom_walk_margin_m)],
            fm.acting, fm.move_ms, fm.settle_ms, fm.sectors, reflexes, fm.reflex_timing)
        self.manager.enabled = fm.enabled
        self.support: Support | None = None
        self.com = np.zeros(3)
        self._upright_since: float | None = None
        self._last_contact: dict[str, float] = {}
        #: DCM time a foot last carried weight (None before the first frame)
        self._loaded_ms: float | None = None
        #: the pre-filter's verdict on the last frame, and the lifted state
        self.prefilter = DETECTING
        self.lifted = False
        #: whether a foot was in contact on the last frame (NAOqi's footContact)
        self.foot_contact = False

    def observe(self, values: Mapping[str, Any], now_ms: float, pose: str | None,
                landing: np.ndarray | None = None, walking: bool | None = None,
                deliberate: bool = False) -> Observation:
        """Geometry of one frame and the pre-filter's verdict. ``pose``: ALRobotPose's, which
        picks the extremities tested (None: the default ones); it does not gate detection.
        ``landing``: while walking, the swing foot's sole corners where the walk will put it
        ((k, 3), torso frame): a step under way is support to come, tested as an extremity
        (within h0 of the ground it joins the virtual polygon). ``walking`` (default: a landing
        given): the XCoM's walking margin applies. ``deliberate``: ALMotion itself is moving the
        robot to or from the floor (sit, lie down, get up).

        The pre-filter (:attr:`prefilter`): detection runs while a foot carries weight or the
        trunk is within ``upright_rad`` of vertical, except during a deliberate move and while
        the robot is lifted (no foot loaded for ``lifted_ms``, the trunk within
        ``lifted_tilt_rad`` of vertical, and not in a pose that rests on the floor: a kneeling
        robot is not lifted). With no foot loaded and the trunk upright, detecting, the support is
        what touches the floor along the inertial vertical (:func:`analyse_floor`: a kneeling
        robot's knees and insteps); a lifted robot has none."""
        fm = self.cfg
        self.kin.update_from_frame(values)
        self.com = self.kin.com()
        weights = {f: float(values.get(K.fsr_total(f), 0.0)) for f in FEET}
        feet = self.contact.update(weights)
        self.foot_contact = bool(feet)
        if feet or self._loaded_ms is None:
            self._loaded_ms = now_ms
        for f in feet:
            self._last_contact[f] = now_ms
        if not feet:  # knocked off its feet, or lifted: judge it on the feet it just stood on
            feet = [f for f in FEET if 0.0 <= now_ms - self._last_contact.get(f, -np.inf) <= fm.contact_memory_ms]
        ax, ay = float(values.get(K.inertial("AngleX"), 0.0)), float(values.get(K.inertial("AngleY"), 0.0))
        tilt_trunk = trunk_tilt(ax, ay)
        self.lifted = (now_ms - self._loaded_ms >= fm.lifted_ms and tilt_trunk <= fm.lifted_tilt_rad
                       and pose not in RESTING_POSES)
        if deliberate:
            self.prefilter = DELIBERATE
        elif self.lifted:
            self.prefilter = LIFTED
        elif not feet and tilt_trunk > fm.upright_rad:
            self.prefilter = ON_THE_FLOOR
        else:
            self.prefilter = DETECTING
        allowed = self.prefilter == DETECTING
        tested = fm.extremities.get(pose or "default", fm.extremities["default"])
        support: Support | None = None  # built whole, then published: a reader on another thread never sees half of it
        if feet:
            foot = max(feet, key=lambda f: (weights[f], self._last_contact[f]))
            imu_up = imu_vertical(ax, ay) if fm.imu_correction else None
            axis, tilt = projection_axis(self.kin.sole_axis(foot), imu_up, fm.tilt_tolerance)
            points, radii = self.kin.points(), self.kin.radii()
            if landing is not None:
                points, radii, tested = {**points, LANDING: landing}, {**radii, LANDING: 0.0}, [*tested, LANDING]
            support = analyse(points, radii, self.com, feet, axis, tested, fm.h0)
            if support is not None:
                support.tilt = tilt
                support.com_inertial = inertial_offset(self.com, points, imu_up)
        elif self.prefilter == DETECTING:  # upright on other extremities (kneeling): what touches the floor;
            # not for a robot lifted (nothing touches) or let go
            up = imu_vertical(ax, ay)
            points = self.kin.points()
            support = analyse_floor(points, self.kin.radii(), self.com, up, [*FEET, *tested, *fm.floor_extremities],
                                    fm.h0, fm.floor_touch_m)
            if support is not None:
                support.com_inertial = inertial_offset(self.com, points, up)
        self.support = support
        return Observation(now_ms, support, ax, ay, allowed, landing is not None if walking is None else walking)

    def step(self, values: Mapping[str, Any], now_ms: float, pose: str | None,
             commanded: Mapping[str, float] | None = None, raw_pose: str | None = None,
             landing: np.ndarray | None = None, walking: bool | None = None,
             deliberate: bool = False) -> FallEvent:
        """One cycle. ``raw_pose``: ALRobotPose's undebounced pose; a fallen robot re-arms once
        it has been seen in a pose of ``rearm_poses`` for ``rearm_ms`` (put back on its feet).
        Raises NAOqi's ``footContactChanged`` when the feet's contact changes, and
        ``ALMotion/FallManager/Lifted`` when the robot is lifted or put down."""
        was_lifted, had_contact = self.lifted, self.foot_contact
        obs = self.observe(values, now_ms, pose, landing, walking, deliberate)
        m = self.manager
        if m.state == "Fallen":
            if raw_pose in self.cfg.rearm_poses:
                self._upright_since = now_ms if self._upright_since is None else self._upright_since
                if now_ms - self._upright_since >= self.cfg.rearm_ms:
                    m.rearm()
            else:
                self._upright_since = None
        if commanded is None:
            commanded = {j: float(values.get(K.joint_position_actuator(j), 0.0)) for j in K.BODY_JOINTS}
        out = m.step(obs, commanded)
        if self.foot_contact != had_contact:
            out.events[K.EV_FOOT_CONTACT_CHANGED] = self.foot_contact
        if self.lifted != was_lifted:
            out.events[K.EV_LIFTED] = self.lifted
        return out
