r"""NAOqi's whole-body balancer (``wbEnable`` and the other ``wb*`` methods): with it on, the
legs keep the centre of mass over the support polygon while the arms, the head and the torso
move.

Each ALMotion cycle, on the measured joint angles (Pinocchio, the torso frame), the balancer
takes the CoM :math:`c` into the robot frame of the feet (``frames.robot_from_torso``: origin
between the soles, z along their normal) and moves the torso over the fixed feet by

.. math:: \Delta = \operatorname{clip}\big(k\,(c^* - c_{xy}),\ \Delta_{max}\big)

per cycle, a proportional step on the CoM's error from its target :math:`c^*`: the middle of
both soles' FSR points (``Legs``), or of one sole's (``LLeg``/``RLeg``, :meth:`WholeBody.go_to_balance`).
The torso's new pose is solved for the legs with the feet held where they are (the same damped
least-squares IK as the Cartesian moves, on the commanded angles, so each cycle's step adds to
the last). A torso target (``setPositions("Torso", ...)`` while balancing) sets the torso's
height and orientation; its horizontal place is the balancer's. What cannot be reached (a joint
limit, a target too far) goes as near as it can: the CoM's error stays in
``ALMotion/WholeBody/BalanceError``.

The balancer holds the legs with a background task (``tasks.py``): a walk, a posture move or a
user's leg command takes them, and it resumes when they are free again. An arm or head target
given in FRAME_ROBOT while it balances is held there as the torso moves (:meth:`WholeBody.hold`),
re-solved each cycle, until a user's command takes those joints. It does nothing while
the fall manager is not monitoring, or with a leg limp.
"""
from __future__ import annotations

import numpy as np

from zenoqi.robot_sim.description.geometry import convex_hull, signed_distance
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import BadArgumentsError, MotionRefused

from .. import commands as dcm
from ..bus import MotionBus
from ..tasks import POSITION, Task, resources
from . import frames as F
from .effectors import EFFECTORS, LEG_L, LEG_R
from .ik import EffectorModel
from .ik import Task as Goal

#: the joints the balancer moves (RHipYawPitch follows LHipYawPitch)
LEGS = LEG_L + LEG_R[1:]
#: NAOqi's support legs and foot states
SUPPORTS = ("Legs", "LLeg", "RLeg")
FOOT_STATES = ("Fixed", "Plane", "Free")
#: effectors under whole-body control (NAOqi's: the head and the arms)
CONTROLLED = ("Head", "LArm", "RArm")
#: the proportional gain a cycle, the largest torso step a cycle [m] and the error left alone [m]
GAIN, MAX_STEP_M, DEADBAND_M = 0.5, 0.003, 0.002
#: the largest torso height [m] and rotation [rad] step a cycle towards a torso target
MAX_Z_STEP_M, MAX_ROT_STEP = 0.002, 0.01
#: a step that would leave a foot farther than this from where it is [m, rad] is not taken
FOOT_SLIP_M, FOOT_SLIP_RAD = 0.001, 0.01
#: the sole points the support polygon is drawn through (the FSRs)
SOLE_POINTS = tuple(f"{f}/FSR/{p}" for f in K.FEET for p in K.FSR_POINTS)


class WholeBody:
    def __init__(self, bus: MotionBus) -> None:
        self.bus = bus
        self.enabled = False
        self.foot_state = {"LLeg": "Fixed", "RLeg": "Fixed"}
        self.balance = False
        self.support = "Legs"
        self.effector_control = {e: False for e in CONTROLLED}
        #: wbGoToBalance under way: the CoM target it started from, and its start and end [DCM ms]
        self._ramp: tuple[np.ndarray, float, float] | None = None
        #: the torso's height [m] and rotation (3x3) in the robot frame a torso target asked for
        self.torso_target: tuple[float, np.ndarray] | None = None
        self.task: Task | None = None
        #: effector targets held in FRAME_ROBOT as the torso moves: effector -> (robot_T_target, mask)
        self.holds: dict[str, tuple[np.ndarray, int]] = {}
        self._hold_tasks: dict[str, Task] = {}
        self.measured, self.commanded = EffectorModel(), EffectorModel()
        #: the CoM's error from its target and its margin inside the support polygon [m] (None: idle)
        self.error: float | None = None
        self.margin: float | None = None

    # -- NAOqi's settings ---------------------------------------------------------------------
    def set_enabled(self, on: bool) -> None:
        self.enabled = bool(on)
        if not self.enabled:
            self._release()
            self.torso_target, self._ramp = None, None
            self.holds.clear()

    def hold(self, effector: str, robot_T_target: np.ndarray, mask: int) -> None:
        """Keep ``effector`` at its FRAME_ROBOT target while the balancer moves the torso (the
        move there is the Cartesian control's; the hold begins when its task has ended). A
        user's later command on the effector's joints ends the hold."""
        self._end_hold_task(effector)
        self.holds[effector] = (robot_T_target.copy(), int(mask))

    def set_foot_state(self, state: str, leg: str) -> None:
        """``Fixed``, or ``Plane`` (the foot may slide on the floor; this balancer never slides
        it, so the same as Fixed); ``Free`` is refused: no free leg is controlled here."""
        if state not in FOOT_STATES:
            raise BadArgumentsError(f"ALMotion.wbFootState: unknown state {state!r}; states are "
                                    f"{', '.join(FOOT_STATES)}")
        legs = self._legs(leg, "wbFootState")
        if state == "Free":
            raise MotionRefused(f"ALMotion.wbFootState: 'Free' is not supported ({leg}): the balancer keeps both "
                                "feet where they are ('Fixed' or 'Plane')")
        for leg_name in legs:
            self.foot_state[leg_name] = state

    def set_balance(self, on: bool, support: str) -> None:
        self._legs(support, "wbEnableBalanceConstraint")
        self.balance, self.support = bool(on), support
        self._ramp = None

    def set_effector_control(self, name: str, on: bool) -> None:
        self._effector(name, "wbEnableEffectorControl")
        self.effector_control[name] = bool(on)

    def set_optimization(self, name: str, on: bool) -> None:
        """NAOqi's soft targets: the name is checked, and nothing changes (a soft target behaves
        as a hard one here: both go as near as they can)."""
        self._effector(name, "wbEnableEffectorOptimization")

    def check_effector_control(self, name: str) -> None:
        """wbSetEffectorControl's precondition: the balancer on, the effector under its control."""
        self._effector(name, "wbSetEffectorControl")
        if not self.enabled or not self.effector_control[name]:
            raise MotionRefused(f"ALMotion.wbSetEffectorControl: {name} is not under whole-body control: call "
                                f"wbEnable(True) and wbEnableEffectorControl({name!r}, True) first")

    @property
    def balancing(self) -> bool:
        return self.enabled and self.balance

    def set_torso(self, robot_T_torso: np.ndarray) -> None:
        """A torso target (FRAME_ROBOT): its height and orientation; the balancer places it."""
        self.torso_target = (float(robot_T_torso[2, 3]), robot_T_torso[:3, :3].copy())

    def go_to_balance(self, support: str, duration_s: float) -> float:
        """Move the CoM target to ``support``'s centre over ``duration_s``; the DCM time [ms] it
        is there (the caller waits for it)."""
        self._legs(support, "wbGoToBalance")
        # the caller's arguments first: a wrong one is said as such whatever the balancer's state
        if not isinstance(duration_s, (int, float)) or isinstance(duration_s, bool) or not 0 < duration_s <= 60:
            raise BadArgumentsError(f"ALMotion.wbGoToBalance: a duration in (0, 60] s, got {duration_s!r}")
        if not self.balancing:
            raise MotionRefused("ALMotion.wbGoToBalance: the balancer is off: call wbEnable(True) and "
                                f"wbEnableBalanceConstraint(True, {support!r}) first")
        now = self.bus.snapshot.time_ms
        start = self._target(self._support_frame()[0], now)  # from where the target is now
        self.support = support
        self._ramp = (start, now, now + 1000.0 * duration_s)
        return now + 1000.0 * duration_s

    # -- the cycle ------------------------------------------------------------------------------
    def cycle(self) -> None:
        snap = self.bus.snapshot
        wanted = resources(LEGS, POSITION)
        if not self.balancing or self.bus.fall_state() != "Monitoring" or snap.limp(list(LEGS)) \
                or self.bus.yields_to(wanted):
            self._release()
            return
        if self.task is None or not self.task.running:
            self.task = self.bus.start("whole-body balance", wanted, background=True)
        robot_T_torso, polygon = self._support_frame()
        com = (robot_T_torso @ np.append(self.measured.com(), 1.0))[:3]
        err = self._target(robot_T_torso, snap.time_ms) - com[:2]
        self.error = float(np.linalg.norm(err))
        self.margin = -signed_distance(polygon, com[:2])
        step = np.zeros(3)
        if self.error > DEADBAND_M:
            step[:2] = GAIN * err
            n = float(np.linalg.norm(step[:2]))
            if n > MAX_STEP_M:
                step[:2] *= MAX_STEP_M / n
        new = self._move_torso(step)
        self._hold_effectors(new)

    def keys(self) -> dict:
        return {K.WB_ENABLED: self.enabled, K.WB_BALANCING: self.task is not None and self.task.running,
                K.WB_BALANCE_ERROR: self.error if self.error is not None else -1.0,
                K.WB_COM_MARGIN: self.margin if self.margin is not None else 0.0}

    # -- inside ---------------------------------------------------------------------------------
    def _support_frame(self) -> tuple[np.ndarray, np.ndarray]:
        """``robot_T_torso`` of the measured feet, and the support polygon (the soles' FSR
        points, of the support legs) in the robot frame."""
        m = self.measured
        m.set(self.bus.snapshot.angles(sensors=True))
        lf, rf = m.transform("LLeg"), m.transform("RLeg")
        robot_T_torso = F.robot_from_torso(lf, rf, lf[:3, 2] + rf[:3, 2])
        return robot_T_torso, convex_hull(self._sole_points(self.support, robot_T_torso))

    def _sole_points(self, support: str, robot_T_torso: np.ndarray) -> np.ndarray:
        """The FSR points of ``support``'s soles on the ground of the robot frame, (n, 2)."""
        feet = K.FEET if support == "Legs" else (f"{support[0]}Foot",)
        pts = [(robot_T_torso @ T[:, 3])[:2] for p in SOLE_POINTS
               if p.split("/")[0] in feet and (T := self.measured.frame_transform(p)) is not None]
        return np.array(pts)

    def _centre(self, support: str, robot_T_torso: np.ndarray) -> np.ndarray:
        """The middle of ``support``'s soles: the centre of their FSR points (a sole reaches
        farther ahead of the ankle than behind it; the ankle's point would leave the CoM near
        the heels)."""
        return self._sole_points(support, robot_T_torso).mean(axis=0)

    def _target(self, robot_T_torso: np.ndarray, now_ms: float) -> np.ndarray:
        """The CoM's target on the ground: the support's centre, or on the way to it."""
        goal = self._centre(self.support, robot_T_torso)
        if self._ramp is None:
            return goal
        start, t0, t1 = self._ramp
        s = min(1.0, max(0.0, (now_ms - t0) / max(t1 - t0, 1e-6)))
        if s >= 1.0:
            self._ramp = None
        return start + s * (goal - start)

    def _move_torso(self, step: np.ndarray) -> np.ndarray:
        """The torso moved by ``step`` (robot frame) and towards its target's height and
        orientation, over the fixed feet, solved for the legs and sent. A pose the legs cannot
        take with the feet flat where they are is not taken: first the orientation's step is
        dropped, then the height's; the balance step alone goes as near as the legs can."""
        snap, m = self.bus.snapshot, self.commanded
        current = snap.angles(sensors=False)
        m.set(current)
        lf, rf = m.transform("LLeg"), m.transform("RLeg")
        robot_T_torso = F.robot_from_torso(lf, rf, lf[:3, 2] + rf[:3, 2])
        feet = {"LLeg": robot_T_torso @ lf, "RLeg": robot_T_torso @ rf}  # fixed, in the robot frame
        if self.task is None:
            return robot_T_torso
        for candidate in self._candidates(robot_T_torso, step):
            if np.allclose(candidate, robot_T_torso, atol=1e-6):
                return robot_T_torso
            m.set(current)
            torso_T_robot = F.inverse(candidate)
            sol = m.solve([Goal(EFFECTORS[leg], torso_T_robot @ foot, 63) for leg, foot in feet.items()])
            if any(dp > FOOT_SLIP_M or dr > FOOT_SLIP_RAD for dp, dr in sol.left.values()):
                continue  # a leg at its limit: the feet would no longer stay flat (a roll over a sole's edge)
            joints = [j for j in LEGS if j in sol.angles]
            now = snap.time_ms
            self.bus.send(self.task, dcm.ramp({j: sol.angles[j] for j in joints}, now,
                                              now + 2 * self.bus.period_ms, current))
            return candidate
        return robot_T_torso

    def _hold_effectors(self, robot_T_torso: np.ndarray) -> None:
        """Each held effector re-solved in the torso's new place and sent (a few mm a cycle)."""
        snap, m = self.bus.snapshot, self.commanded
        current = snap.angles(sensors=False)
        for eff, (target, mask) in list(self.holds.items()):
            joints = [j for j in EFFECTORS[eff].joints]
            wanted = resources(joints, POSITION)
            task = self._hold_tasks.get(eff)
            if task is not None and not task.running:
                if task.replaced_by is not None:  # someone else's command on the joints: theirs now
                    del self.holds[eff]
                del self._hold_tasks[eff]
                continue
            if self.bus.yields_to(wanted) or snap.limp(joints):
                continue  # the move there is under way (or a user's)
            if task is None:
                self._hold_tasks[eff] = task = self.bus.start(f"whole-body hold {eff}", wanted, background=True)
            m.set(current)
            sol = m.solve([Goal(EFFECTORS[eff], F.inverse(robot_T_torso) @ target, mask)])
            now = snap.time_ms
            self.bus.send(task, dcm.ramp({j: sol.angles[j] for j in joints}, now, now + 2 * self.bus.period_ms,
                                         current))  # as near as it can: what is left is the arm's reach

    def _candidates(self, robot_T_torso: np.ndarray, step: np.ndarray) -> list[np.ndarray]:
        """The torso poses to try, best first: the balance step with the target's height and
        orientation steps, without the orientation's, without the height's either."""
        out = []
        for with_z, with_rot in ((True, True), (True, False), (False, False)):
            new = robot_T_torso.copy()
            new[:3, 3] += step
            if self.torso_target is not None:
                z, R = self.torso_target
                if with_z:
                    new[2, 3] += float(np.clip(z - new[2, 3], -MAX_Z_STEP_M, MAX_Z_STEP_M))
                if with_rot:
                    new[:3, :3] = _towards(new[:3, :3], R, MAX_ROT_STEP)
            elif (with_z, with_rot) != (True, True):
                break
            out.append(new)
        return out

    def _release(self) -> None:
        if self.task is not None and self.task.running:
            self.bus.end(self.task)
        self.task = None
        self.error = self.margin = None
        for eff in list(self._hold_tasks):
            self._end_hold_task(eff)

    def _end_hold_task(self, effector: str) -> None:
        task = self._hold_tasks.pop(effector, None)
        if task is not None and task.running:
            self.bus.end(task)

    @staticmethod
    def _legs(leg: str, what: str) -> tuple[str, ...]:
        if leg not in SUPPORTS:
            raise BadArgumentsError(f"ALMotion.{what}: unknown support leg {leg!r}; one of {', '.join(SUPPORTS)}")
        return ("LLeg", "RLeg") if leg == "Legs" else (leg,)

    @staticmethod
    def _effector(name: str, what: str) -> None:
        if name not in CONTROLLED:
            raise BadArgumentsError(f"ALMotion.{what}: unknown effector {name!r}; whole-body control takes "
                                    f"{', '.join(CONTROLLED)}")


def _towards(R: np.ndarray, goal: np.ndarray, max_angle: float) -> np.ndarray:
    """``R`` turned towards ``goal`` by at most ``max_angle`` [rad]."""
    import pinocchio as pin
    w = pin.log3(R.T @ goal)
    n = float(np.linalg.norm(w))
    if n > max_angle:
        w *= max_angle / n
    return R @ pin.exp3(w)
