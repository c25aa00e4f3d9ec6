"""goToPosture: a plan of the posture graph (``graph.py``) played as one exclusive motion task.

The task owns the whole body from the first step to the last: a joint command that would
interfere is refused (``tasks.py``), and the fall manager's reflex or ``stopMove`` ends the
task, which ends the move. A keyframed step is open-loop: when ALRobotPose does not see the
robot in the planned posture's group within 2 s of its end, the move plans again from where the
robot is and tries again, up to ``max_tries`` plans (NAOqi's setMaxTryNumber, 3 by default),
then stops there and says so (False), as NAOqi's goToPosture does.

applyPosture is the unplanned move: straight to the posture's angles, allowed only within the
pose the robot is in (Stand to StandInit, Sit to SitRelax); a jump across poses would throw the
robot, so it is refused where NAOqi leaves it to the caller.
"""
from __future__ import annotations

import logging

from zenoqi.robot_sim.description.postures import LIMP_ARMS, POSES, lying_pose, of_pose
from zenoqi.robot_sim.description.postures import postures as posture_table
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import BadArgumentsError, MotionRefused

from .. import commands as dcm
from ..bus import MotionBus
from ..joints import JointControl, names
from ..tasks import POSITION, STIFFNESS, Task, resources
from .graph import PostureGraph, Step, default_graph, keyframe_trajectory

log = logging.getLogger("zenoqi.motion.postures")
#: a move stopped mid-way goes to where the robot is over [s]
HOLD_S = 0.3
#: the joints a posture move commands (the hands and the slaved RHipYawPitch are not)
POSTURE_JOINTS = [j for j in K.BODY_JOINTS if j not in ("LHand", "RHand", "RHipYawPitch")]
#: the poses of a robot on its feet: a move from or to any other is a deliberate move to or
#: from the floor, which the fall manager's pre-filter lets go (docs/FALL_MANAGER.md)
ON_FEET = frozenset({"Stand", "Crouch"})


class PostureRunner:
    def __init__(self, bus: MotionBus, joints: JointControl, speed_fraction: float,
                 graph: PostureGraph | None = None) -> None:
        self.bus, self.joints = bus, joints
        self.speed_fraction = speed_fraction
        self.graph = graph or default_graph()
        #: plans goToPosture tries before it gives up (NAOqi's setMaxTryNumber)
        self.max_tries = 3
        #: a move to or from the floor is under way (sit, lie down, get up). Written by the RPC
        #: thread that runs the move, read by the frame thread's fall check: one bool
        self.floor_move = False

    @property
    def names(self) -> list[str]:
        return self.graph.postures

    def go(self, posture: str, speed: float, walking: bool = False) -> bool:
        """Blocking: to ``posture`` from where ALRobotPose sees the robot; see the module."""
        g = self.graph
        what = f"goToPosture({posture})"
        if posture not in g.postures:
            raise BadArgumentsError(
                f"ALMotion.goToPosture: unknown posture {posture!r}; known: {', '.join(g.postures)}"
            )
        if not 0.0 < speed <= 1.0:
            raise BadArgumentsError(f"ALMotion.goToPosture: maxSpeedFraction must be in (0, 1], got {speed}")
        if walking:
            raise MotionRefused(f"ALMotion.{what}: the robot is walking; stopMove first")
        self.bus.check_can_move(what, get_up=True)  # after a fall, getting up is what is asked
        pose = self._start_pose(self.bus.latest().pose or "Stand")
        start = [p for p in of_pose(pose) if p in g.group_of]
        if not start:
            starts = sorted({POSES[p] for p in g.group_of if p in POSES})
            raise MotionRefused(f"ALMotion.{what}: no planned transition from pose {pose} "
                                f"(plans start from {', '.join(starts)})")
        for attempt in range(1, self.max_tries + 1):
            if attempt > 1:
                pose = self._start_pose(self.bus.latest().raw_pose or pose)
                start = [p for p in of_pose(pose) if p in g.group_of]
                if not start or self.bus.fall_state() == "Falling":
                    return False
                log.warning("goToPosture(%s): try %d of %d, from pose %s", posture, attempt, self.max_tries, pose)
            try:
                steps = g.plan(g.group_of[start[0]], posture)
            except LookupError as exc:
                moves = ", ".join(f"{t.name} ({t.source} to {t.target})" for t in g.transitions)
                raise MotionRefused(f"ALMotion.{what} from pose {pose}: {exc}; the transitions are {moves}") from None
            task = self.bus.start(what, resources(POSTURE_JOINTS, POSITION, STIFFNESS), exclusive=True)
            self.floor_move = pose not in ON_FEET or POSES.get(posture) not in ON_FEET
            try:
                if self._play(task, posture, steps, speed):
                    return True
            finally:
                self.floor_move = False
                self.bus.end(task)
        return False

    def rest(self, posture: str, walking: bool = False) -> None:
        """NAOqi's rest: to ``posture`` (Crouch) when the robot is on its feet, the arms laid
        down by the knees where they hang limp (so that they do not drop), then every joint
        limp; blocking until the frames say limp, as NAOqi's (a call right after, goToPosture,
        stiffens what the frame says is limp). Sitting or lying, it just goes limp; the geared
        joints hold the limp crouch."""
        crouched = False
        if self.bus.fall_state() == "Monitoring" and self.bus.latest().pose in (None, "Stand", "Crouch"):
            self.go(posture, 0.6, walking=walking)
            crouched = posture == "Crouch"
        self.bus.refuse_if_reflex("rest")
        body = names("Body")
        task = self.bus.start("rest", resources(body, POSITION, STIFFNESS), exclusive=True)
        try:
            if crouched:
                arms = list(LIMP_ARMS)
                self.joints.play_under(task, arms, [[LIMP_ARMS[j]] for j in arms], [[1.0]] * len(arms), "rest")
            self.bus.send(task, dcm.stiffness(body, 0.0, self.bus.snapshot.time_ms))
            limp = self.bus.wait_for(lambda: not task.running
                                     or max(self.bus.snapshot.stiffness(j) for j in body) <= 0.0)
            if not task.running:
                raise MotionRefused(f"ALMotion.rest: {task.ended}")
            if not limp:
                raise MotionRefused("ALMotion.rest: the DCM's frames did not show the joints limp")
        finally:
            self.bus.end(task)

    def _start_pose(self, pose: str) -> str:
        """``pose``, or for a robot on the floor in a pose no plan starts from (Unknown, a side),
        the lying pose its trunk says (the get-up from there rolls it into place)."""
        if any(p in self.graph.group_of for p in of_pose(pose)):
            return pose
        snap = self.bus.latest()
        lying = lying_pose(snap.value(K.inertial("AngleX")), snap.value(K.inertial("AngleY")))
        if lying is not None:
            log.warning("goToPosture: pose %s, the trunk lies as in %s: planned from there", pose, lying)
            return lying
        return pose

    def set_max_tries(self, n: int) -> None:
        if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= 10:
            raise BadArgumentsError(f"ALRobotPosture.setMaxTryNumber: a number of tries in 1..10, got {n!r}")
        self.max_tries = n

    def apply(self, posture: str, speed: float) -> bool:
        """applyPosture: straight to the posture's angles at ``speed``, within the robot's pose."""
        g, what = self.graph, f"applyPosture({posture})"
        if posture not in g.postures:
            raise BadArgumentsError(f"ALRobotPosture.applyPosture: unknown posture {posture!r}; known: "
                                    f"{', '.join(g.postures)}")
        if not 0.0 < speed <= 1.0:
            raise BadArgumentsError(f"ALRobotPosture.applyPosture: maxSpeedFraction must be in (0, 1], got {speed}")
        self.bus.check_can_move(what)
        pose = self.bus.latest().pose
        if POSES.get(posture) != pose:
            raise MotionRefused(f"ALRobotPosture.{what}: the robot is in pose {pose}; applyPosture moves only within "
                                f"a pose (it does not plan): use goToPosture")
        task = self.bus.start(what, resources(POSTURE_JOINTS, POSITION, STIFFNESS), exclusive=True)
        try:
            return self._play(task, posture, [Step("interpolate", posture)], speed)
        finally:
            self.bus.end(task)

    def _play(self, task: Task, posture: str, steps: list, speed: float) -> bool:
        joints, lim = POSTURE_JOINTS, self.joints.limits
        limp = [j for j in joints if self.bus.snapshot.stiffness(j) < 1.0]
        if limp:
            self.joints.stiffness_under(task, limp, [[1.0]] * len(limp), [[0.3]] * len(limp), f"goToPosture({posture})")
        table = posture_table()
        for step in steps:
            cur = self.bus.snapshot.angles(sensors=False)
            if step.kind == "keyframes":
                angles, times = keyframe_trajectory(cur, step.transition, joints)
                what = f"goToPosture({posture}): {step.transition.name}"
            else:
                target = table[step.posture].angles
                frac = speed * self.speed_fraction
                dur = max(0.5, max(lim.duration(j, cur[j], lim.clamp(j, target[j]), frac) for j in joints))
                angles, times = [[target[j]] for j in joints], [[dur]] * len(joints)
                what = f"goToPosture({posture})"
            if step.kind == "keyframes" and step.transition is not None \
                    and any(k.expect for k in step.transition.keyframes):
                end = self._watched(task, joints, angles, times, step, what)
                if end is None:
                    return False
            else:
                end = self.joints.play_under(task, joints, angles, times, what)
            if step.kind == "keyframes" and not self._landed(step.posture, end):
                log.warning("goToPosture(%s): %s ended in pose %s, not %s", posture, step.transition.name,
                            self.bus.latest().raw_pose, step.posture)
                return False
        return True

    def _watched(self, task: Task, joints: list[str], angles: list, times: list, step: Step, what: str) -> float | None:
        """Play a keyframed move, checking the inertial unit and the FSRs as each keyframe ends
        against where it should leave the robot (its ``expect``). A phase that ends elsewhere
        stops the move where the robot is (None: the plan goes on from there, the next try
        starts from the pose the robot is in); else the move's end [DCM ms]."""
        start, end = self.joints.send_under(task, joints, angles, times, what)
        at = start
        transition = step.transition
        if transition is None:  # an interpolation: nothing to watch
            self.bus.wait(task, end + 2 * self.bus.period_ms, what)
            return end
        for i, k in enumerate(transition.keyframes):
            at += k.duration * 1000.0
            if k.expect is None:
                continue
            self.bus.wait(task, at, what)
            snap = self.bus.snapshot
            why = k.expect.deviation(snap.value(K.inertial("AngleX")), snap.value(K.inertial("AngleY")),
                                     sum(snap.value(K.fsr_total(f)) for f in K.FEET))
            if why is not None:
                log.warning("goToPosture: %s, keyframe %d of %d: %s; stopping there", transition.name, i + 1,
                            len(transition.keyframes), why)
                self.bus.event(K.EV_POSTURE_PHASE_FAILED, [transition.name, i, why])
                here = snap.angles(sensors=True)
                self.joints.play_under(task, joints, [[here[j]] for j in joints], [[HOLD_S]] * len(joints), what)
                return None
        self.bus.wait(task, end + 2 * self.bus.period_ms, what)
        return end

    def _landed(self, posture: str, end_ms: float) -> bool:
        """Whether ALRobotPose's raw pose is that of a posture in ``posture``'s group within 2 s of ``end_ms``."""
        g = self.graph
        poses = {POSES[p] for p in g.groups[g.group_of[posture]]}

        def there() -> bool:
            return self.bus.latest().raw_pose in poses

        self.bus.wait_for(lambda: there() or self.bus.snapshot.time_ms > end_ms + 2000.0)
        return there()
