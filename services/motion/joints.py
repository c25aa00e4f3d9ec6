"""ALMotion's joint and stiffness control: NAOqi's setAngles family as motion tasks.

Each method checks its arguments (:mod:`.commands`), books its joints with the task arbiter
(:mod:`.tasks`), sends the DCM commands and, when blocking, waits on its task. The
``*_under`` methods play a motion inside a task someone else holds (a posture move stiffening
its joints), without booking again.
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import BadArgumentsError

from . import commands as dcm
from .bus import MotionBus
from .tasks import POSITION, STIFFNESS, Task, resources


def nonempty(what: str, **lists: list) -> None:
    """Refuse, by name, a list argument that is empty (NAOqi's trajectories need a point)."""
    for name, value in lists.items():
        if not value:
            raise BadArgumentsError(f"ALMotion.{what}: {name} is empty; it needs at least one value")

HANDS = ("LHand", "RHand")


def naoqi_names(x: Any) -> list[str]:
    """Joint or chain names as NAOqi 2.8 lists them on a V6 (getBodyNames, getAngles...):
    RHipYawPitch included, which follows LHipYawPitch ("RLeg" is 6 joints, "Body" 26)."""
    try:
        return K.expand(x)
    except ValueError as exc:
        raise BadArgumentsError(str(exc)) from None


def names(x: Any) -> list[str]:
    """The joints a command to ``x`` moves: the slaved RHipYawPitch is left out of a list of
    several (LHipYawPitch has the priority, as in NAOqi; alone, it is commanded)."""
    out = naoqi_names(x)
    return [n for n in out if n != "RHipYawPitch"] if len(out) > 1 else out


def per_joint(x: Any, values: list) -> list:
    """``values`` given one per joint of NAOqi's list of ``x`` (RHipYawPitch's too, as a
    script that reads getBodyNames and getAngles passes them back) or one per joint moved:
    those of the joints moved (:func:`names`)."""
    full = naoqi_names(x)
    if len(full) > 1 and "RHipYawPitch" in full and len(values) == len(full):
        return [v for j, v in zip(full, values) if j != "RHipYawPitch"]
    return values


class JointControl:
    def __init__(self, bus: MotionBus, limits: dcm.JointLimits,
                 guard: Callable[[list, dict, str], None] | None = None) -> None:
        """``guard(cmds, current angles, what)`` may refuse a planned motion (self-collision)."""
        self.bus, self.limits, self.guard = bus, limits, guard

    # -- stiffness ------------------------------------------------------------------------
    def set_stiffnesses(self, joint_names: Any, stiffnesses: Any) -> None:
        joints = names(joint_names)
        vals = per_joint(joint_names, dcm.finite(dcm.as_list(stiffnesses), "setStiffnesses", "stiffnesses"))
        if len(vals) == 1:
            vals = vals * len(joints)
        if len(vals) != len(joints):
            raise BadArgumentsError(f"ALMotion.setStiffnesses: {len(joints)} joints but {len(vals)} stiffnesses")
        for j, s in zip(joints, vals):
            if not 0.0 <= s <= 1.0:
                raise BadArgumentsError(f"ALMotion.setStiffnesses: stiffness of {j} must be in [0, 1], got {s}")
        self.bus.refuse_if_blind("setStiffnesses")
        self.bus.refuse_if_reflex("setStiffnesses")
        now = self.bus.snapshot.time_ms
        task = self.bus.start("setStiffnesses", resources(joints, STIFFNESS), end_ms=now)
        self.bus.send(task, [c for j, s in zip(joints, vals) for c in dcm.stiffness([j], s, now)])

    def get_stiffnesses(self, joint_names: Any) -> list[float]:
        joints = naoqi_names(joint_names)
        snap = self.bus.read("getStiffnesses")
        return [snap.stiffness(j) for j in joints]

    def stiffness_interpolation(self, joint_names: Any, stiffness_lists: Any, time_lists: Any) -> None:
        joints = names(joint_names)
        sl, tl = dcm.as_list(stiffness_lists), dcm.as_list(time_lists)
        nonempty("stiffnessInterpolation", stiffnessLists=sl, timeLists=tl)
        if not isinstance(sl[0], list):
            sl, tl = [sl] * len(joints), [tl] * len(joints)
        sl, tl = per_joint(joint_names, sl), per_joint(joint_names, tl)
        self.bus.refuse_if_reflex("stiffnessInterpolation")
        self.bus.refuse_if_blind("stiffnessInterpolation")
        # checked before the joints are booked: a refused call leaves no task behind
        snap = self.bus.snapshot
        dcm.stiffness_interpolation(joints, sl, tl, {j: snap.stiffness(j) for j in joints}, snap.time_ms)
        task = self.bus.start("stiffnessInterpolation", resources(joints, STIFFNESS))
        try:
            self.stiffness_under(task, joints, sl, tl, "stiffnessInterpolation")
        finally:
            self.bus.end(task)

    def stiffness_under(
        self, task: Task, joints: list[str], stiffness_lists: list, time_lists: list, what: str
    ) -> None:
        snap = self.bus.snapshot
        cmds, end = dcm.stiffness_interpolation(joints, stiffness_lists, time_lists,
                                                {j: snap.stiffness(j) for j in joints}, snap.time_ms)
        self.bus.send(task, cmds)
        self.bus.wait(task, end, what)

    # -- joints ----------------------------------------------------------------------------
    def set_angles(self, joint_names: Any, angles: Any, fraction: float, absolute: bool, what: str,
                   wait: bool = False) -> None:
        """setAngles / changeAngles (non-blocking) and angleInterpolationWithSpeed (``wait``)."""
        joints = names(joint_names)
        vals = per_joint(joint_names, dcm.finite(dcm.as_list(angles), what, "angles"))
        if len(vals) != len(joints):
            raise BadArgumentsError(f"ALMotion.{what}: {len(joints)} joints but {len(vals)} angles")
        fraction = dcm.finite([fraction], what, "fractionMaxSpeed")[0]
        if not 0.0 < fraction <= 1.0:
            raise BadArgumentsError(f"ALMotion.{what}: fractionMaxSpeed must be in (0, 1], got {fraction}")
        self.bus.check_joint_command(what)
        cur = self.bus.snapshot.angles(sensors=False)
        targets = vals if absolute else [cur[j] + a for j, a in zip(joints, vals)]
        al, tl = dcm.at_speed(self.limits, joints, targets, fraction, cur, self.bus.period_ms / 1000.0)
        self.interpolate(joints, al, tl, True, what, wait=wait)

    def angle_interpolation(self, joint_names: Any, angle_lists: Any, time_lists: Any, absolute: bool) -> None:
        joints = names(joint_names)
        al, tl = dcm.as_list(angle_lists), dcm.as_list(time_lists)
        nonempty("angleInterpolation", angleLists=al, timeLists=tl)
        if len(joints) == 1 and not isinstance(al[0], list):
            al, tl = [al], [tl]
        al, tl = per_joint(joint_names, al), per_joint(joint_names, tl)
        self.bus.check_joint_command("angleInterpolation")
        self.interpolate(joints, al, tl, absolute, "angleInterpolation", wait=True)

    def interpolate(self, joints: list[str], angle_lists: list, time_lists: list, absolute: bool, what: str,
                    wait: bool) -> None:
        """Plan the DCM commands, check them with the guard, then book the joints, send and
        (``wait``) wait. The guard runs before the service's lock is taken when the caller holds
        none: it tests every sample of the motion (the self-collision model: 150-190 ms for a
        10 s Cartesian path), and the frames and the cycle need that lock. Booked under the
        lock, the plan is made again from the snapshot of that moment (it starts at its DCM
        time), and checked again only if someone moved these joints meanwhile."""
        snap = self.bus.snapshot
        cmds, end = dcm.interpolation(self.limits, joints, angle_lists, time_lists, absolute,
                                      snap.angles(sensors=False), snap.time_ms, what)
        if self.guard is not None:
            self.guard(cmds, snap.angles(sensors=False), what)
        with self.bus.planning():
            now = self.bus.snapshot
            if now is not snap:
                cmds, end = dcm.interpolation(self.limits, joints, angle_lists, time_lists, absolute,
                                              now.angles(sensors=False), now.time_ms, what)
                before, after = snap.angles(sensors=False), now.angles(sensors=False)
                if self.guard is not None and any(before[j] != after[j] for j in joints):
                    self.guard(cmds, after, what)
            self.bus.check_joint_command(what)
            task = self.bus.start(what, resources(joints, POSITION), end_ms=end)
            self.bus.send(task, cmds)
            if wait:
                self.bus.wait(task, end + self.bus.period_ms, what)

    def angle_interpolation_bezier(self, joint_names: Any, times: Any, control_points: Any) -> None:
        joints = names(joint_names)
        tl, cp = dcm.as_list(times), dcm.as_list(control_points)
        if len(joints) == 1 and tl and not isinstance(tl[0], (list, tuple)):
            tl, cp = [tl], [cp]
        tl, cp = per_joint(joint_names, tl), per_joint(joint_names, cp)
        self.bus.check_joint_command("angleInterpolationBezier")
        al, tl = dcm.bezier(joints, tl, cp, self.bus.snapshot.angles(sensors=False))
        self.interpolate(joints, al, tl, True, "angleInterpolationBezier", wait=True)

    def play_under(self, task: Task, joints: list[str], angle_lists: list, time_lists: list, what: str) -> float:
        """Send an interpolation inside ``task`` and wait for it; returns its end [DCM ms]."""
        _, end = self.send_under(task, joints, angle_lists, time_lists, what)
        self.bus.wait(task, end + 2 * self.bus.period_ms, what)
        return end

    def send_under(self, task: Task, joints: list[str], angle_lists: list, time_lists: list,
                   what: str) -> tuple[float, float]:
        """Send an interpolation inside ``task`` without waiting; its (start, end) [DCM ms]."""
        snap = self.bus.snapshot
        cmds, end = dcm.interpolation(self.limits, joints, angle_lists, time_lists, True,
                                      snap.angles(sensors=False), snap.time_ms, what)
        self.bus.send(task, cmds)
        return snap.time_ms, end

    def get_angles(self, joint_names: Any, use_sensors: bool) -> list[float]:
        joints = naoqi_names(joint_names)
        a = self.bus.read("getAngles").angles(sensors=bool(use_sensors))
        return [a[j] for j in joints]

    def limits_of(self, joint_names: Any) -> list[list[float]]:
        """Per joint: [min angle, max angle, max velocity, max torque] as in NAOqi."""
        lim = self.limits
        return [[*lim.range[j if j != "RHipYawPitch" else "LHipYawPitch"], lim.speed[j], lim.torque[j]]
                for j in naoqi_names(joint_names)]

    def hand(self, hand: str, value: float) -> None:
        if hand not in HANDS:
            raise BadArgumentsError(f"ALMotion: hand must be 'LHand' or 'RHand', got {hand!r}")
        self.set_angles(hand, value, 1.0, True, "openHand" if value else "closeHand", wait=True)
