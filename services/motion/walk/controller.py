"""ALMotion's walk as a part: NAOqi's move, moveToward, moveTo, stopMove, moveIsActive,
waitUntilMoveIsFinished, getRobotPosition, getMoveConfig on :class:`.engine.WalkEngine`.

Inputs, each cycle: the snapshot (gyro, FSRs, inertial angles) and the measured kinematics
(the ankles, for the sensor odometry). Outputs: one timed DCM command per leg joint with the
engine's two new 10 ms points, the walk keys and ``ALMotion/MoveFailed``. A walk is one
exclusive motion task on the legs: a leg command while it runs is refused, and the fall
manager's reflex (or the safe state) ends the task, which ends the walk.
"""
from __future__ import annotations

import logging
import math
from collections.abc import Callable
from typing import Any

import numpy as np

from zenoqi.robot_sim.description.postures import get as get_posture
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import BadArgumentsError, MotionRefused

from ..bus import MotionBus
from ..tasks import POSITION, STIFFNESS, Task, resources
from . import move_config
from .engine import MoveConfig, WalkEngine, compose, relative_pose
from .feedback import Sensed
from .legik import LEG_UNKNOWNS
from .odometry import LegOdometry, support_foot

log = logging.getLogger("zenoqi.motion.walk")
#: moveTo walks at most this share of the walk's top speed: at full speed its sensor odometry
#: (slip unseen) ended a metre up to 18 cm short, and the reflex cut 2 of 6 such walks
MOVE_TO_SHARE = 0.6
#: moveTo is done when the odometry is this close to the target [m], [rad]
REACHED_M, REACHED_RAD = 0.03, 0.08
WALK_POSTURE = "StandInit"
#: a torso tilted more than this [rad] ends the walk (the fall manager may be off)
TILT_ABORT = 0.8
#: after the last step, back to the walk posture over [ms]
END_MS = 400.0
#: foot contact protection: both feet together under this load [kg] means the robot is off the ground
FOOT_CONTACT_KG = 0.5
#: ... for this many cycles in a row ends a walk
NO_CONTACT_CYCLES = 10
#: what a walk owns: both legs, positions and stiffness (RHipYawPitch follows LHipYawPitch)
WALK_RESOURCES = resources((*LEG_UNKNOWNS, "RHipYawPitch"), POSITION, STIFFNESS)


def _rot2(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s], [s, c]])


class WalkController:
    def __init__(self, bus: MotionBus, config: MoveConfig, ankles: Callable[[], dict],
                 go_to_posture: Callable[[str, float], bool], timeout_s: float) -> None:
        """``ankles()``: the measured ankle placements of the cycle's frame (the fall
        manager's kinematics); ``go_to_posture``: the posture runner, for the walk's start."""
        self.bus = bus
        #: the configured move config; a call's moveConfig changes a copy of it for that call
        self.default = config
        self._ankles, self._go_to_posture = ankles, go_to_posture
        self.timeout_s = timeout_s
        self.walker = WalkEngine(config, dt=0.01)
        ik = self.walker.ik  # the engine's, seeded here only to measure the stance
        ik.set(get_posture(WALK_POSTURE).angles)
        a = ik.ankles()
        self._separation = float(a["LFoot"].translation[1] - a["RFoot"].translation[1])
        self._use(config)
        self.odo = LegOdometry(np.zeros(3), config.imu_heading)
        #: NAOqi's ENABLE_FOOT_CONTACT_PROTECTION: no walk with the feet off the ground
        self.foot_contact_protection = True
        self._off_ground = 0
        self.task: Task | None = None
        self._target: np.ndarray | None = None
        self._plan: list[np.ndarray] = []
        self._ok = True

    def _use(self, config: MoveConfig) -> None:
        """Walk with ``config`` from now on (steps not begun yet are planned with it)."""
        c = self.config = self.walker.cfg = config
        T, Ts = c.period(), c.side_step_period_s / c.MaxStepFrequency
        #: the fastest the footstep rules can go: forward, sideways, turning
        self.max_speed = np.array([c.MaxStepX / T, max(0.0, c.MaxStepY - self._separation) / (2 * Ts),
                                   c.MaxStepTheta / (2 * Ts)])
        if self.walker.active:
            self.walker.steps = [s for s in self.walker.steps if s.t0 <= self.walker.t]

    def _configure(self, config: Any, what: str, frequency: bool = False) -> None:
        self._use(move_config.apply(self.default, config, what, frequency))

    @property
    def active(self) -> bool:
        return bool(self.walker.active)

    def landing(self) -> np.ndarray | None:
        """The swing foot's sole where the walk will put it (torso frame), None when no step is
        under way: the fall manager counts it as support to come. Read from the frame's thread:
        one attribute, replaced whole by the cycle."""
        w = self.walker
        return w.landing if w.active else None

    # -- the cycle ----------------------------------------------------------------------------
    def cycle(self) -> None:
        w, snap = self.walker, self.bus.snapshot
        if not w.active:
            return
        if self.task is None or not self.task.running:  # the reflex, the safe state or killTask
            reason = (self.task.ended if self.task is not None else None) or "no walk task"
            self._fail(reason, self.bus.fall_state())
            return
        self._measure()
        self._off_ground = self._off_ground + 1 if not self._on_ground() else 0
        if self._off_ground >= NO_CONTACT_CYCLES:
            self._fail("the feet lost contact with the ground", "foot contact protection")
            return
        tilt = snap.tilt()
        if tilt > TILT_ABORT:  # down with the fall manager off, or tipped over by hand
            self._fail("the robot is not upright", f"tilt {tilt:.2f} rad")
            return
        if self._target is not None:
            self._steer()
        sensed = Sensed.from_values(snap.value)
        a1 = w.advance(sensed)
        a2 = w.advance(sensed) if w.active else a1
        now = snap.time_ms
        self.bus.send(self.task, [K.position_command(j, [[a1[j], now + 10.0], [a2[j], now + 20.0]])
                                  for j in LEG_UNKNOWNS])
        if not w.active:
            self._done()
            # the walk ends where it began, in the walk posture, without the load offsets the
            # last commands carry: the next walk starts from the posture its model assumes. The
            # glide is a background task of its own: any motion may take the legs over from it
            init = get_posture(WALK_POSTURE).angles
            glide = self.bus.start("moveEnd", resources(LEG_UNKNOWNS, POSITION), end_ms=now + 20.0 + END_MS,
                                   background=True)
            self.bus.send(glide, [K.position_command(j, [[a2[j], now + 20.0], [init[j], now + 20.0 + END_MS]])
                                  for j in LEG_UNKNOWNS])

    def abort(self, why: str) -> None:
        """End a running walk from outside (the safe state): moveTo returns False,
        ``ALMotion/MoveFailed`` says why, and the walk keys say it stopped."""
        if self.walker.active:
            self._fail(why, "aborted")

    def protect_foot_contact(self, on: bool) -> None:
        """NAOqi's ENABLE_FOOT_CONTACT_PROTECTION: no walk with the feet off the ground."""
        self.foot_contact_protection = bool(on)

    def _on_ground(self) -> bool:
        snap = self.bus.snapshot
        load = sum(snap.value(K.fsr_total(f)) for f in K.FEET)
        return not self.foot_contact_protection or load >= FOOT_CONTACT_KG

    def _fail(self, why: str, detail: Any) -> None:
        self.walker.active = False
        self._target, self._ok = None, False
        self.bus.event(K.EV_MOVE_FAILED, [why, detail])
        self._done(why)

    def _done(self, reason: str = "done") -> None:
        if self.task is not None and self.task.running:
            self.bus.end(self.task, reason)
        self.bus.insert({K.WALK_ACTIVE: False, K.WALK_ODOMETRY: self.walker.odometry.tolist(),
                         K.WALK_SENSOR_ODOMETRY: self.odo.pose.tolist()})
        self.bus.notify()

    def _measure(self) -> None:
        """The sensor odometry, on the angles the fall pipeline has just measured."""
        snap = self.bus.snapshot
        support = support_foot(self.odo.support, {f: snap.value(K.fsr_total(f)) for f in K.FEET})
        self.odo.update(self._ankles(), snap.value(K.inertial("AngleX")), snap.value(K.inertial("AngleY")),
                        snap.value(K.inertial("AngleZ")), support)

    def _steer(self) -> None:
        """moveTo: a velocity towards the target (by the sensor odometry), then the stop."""
        if self._target is None:
            return
        err = relative_pose(self.odo.pose, self._target)
        if np.hypot(err[0], err[1]) < REACHED_M and abs(err[2]) < REACHED_RAD:
            if self._plan:  # on to the next leg of the plan without stopping
                self._target = self._plan.pop(0)
                return
            self._target = None
            self.walker.stop()
            return
        # small side and heading errors wait for the end (the last steps correct them): steering
        # on every wobble of the measured heading would make the walk weave
        far = np.hypot(err[0], err[1]) > 0.1
        if far:
            err = err * np.array([1.0, 0.0 if abs(err[1]) < 0.05 else 1.0, 0.0 if abs(err[2]) < 0.15 else 1.0])
        T = self.config.timing(err)[0]
        top = MOVE_TO_SHARE * self.max_speed
        v = np.clip(err / (2 * T), -top, top)  # about two steps to close the gap
        floor = 0.3 * top  # not ever smaller steps: the stop's last step closes the gap
        v = np.where((np.abs(v) < floor) & (np.abs(err) > [REACHED_M, REACHED_M, REACHED_RAD]),
                     np.sign(v) * floor, v)
        self.walker.set_velocity(v)

    # -- starting and commanding ---------------------------------------------------------------
    def _begin(self, what: str) -> None:
        self.bus.check_can_move(what, list(LEG_UNKNOWNS))
        if self.walker.active:
            return
        if not self._on_ground():
            raise MotionRefused(f"ALMotion.{what}: the feet are not on the ground (foot contact protection; "
                                "setMotionConfig([['ENABLE_FOOT_CONTACT_PROTECTION', False]]) walks anyway)")
        self._off_ground = 0
        pose = self.bus.latest().pose
        if pose is not None and pose not in ("Stand", "Crouch"):
            raise MotionRefused(f"ALMotion.{what}: the walk starts on the feet, the robot is in {pose}")
        self.bus.check_free(what, WALK_RESOURCES, exclusive=True)
        init = get_posture(WALK_POSTURE).angles
        cur = self.bus.snapshot.angles(sensors=False)
        if max(abs(cur[j] - init[j]) for j in LEG_UNKNOWNS) > 0.01:
            self._go_to_posture(WALK_POSTURE, 0.6)  # NAOqi's walk init: the legs bent, as StandInit
        self.task = self.bus.start(what, WALK_RESOURCES, exclusive=True)
        self.walker.start(init)
        self.odo = LegOdometry(self.odo.pose, self.config.imu_heading)  # re-anchored, same pose
        self.bus.insert({K.WALK_ACTIVE: True})

    @staticmethod
    def _velocity(x: float, y: float, theta: float, what: str) -> np.ndarray:
        for name, value in (("x", x), ("y", y), ("theta", theta)):
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise BadArgumentsError(
                    f"ALMotion.{what}: {name} must be a number, got {value!r} ({type(value).__name__})"
                )
        v = np.array([x, y, theta], float)
        if not np.all(np.isfinite(v)):
            raise BadArgumentsError(f"ALMotion.{what}: velocities must be finite numbers, got {v.tolist()}")
        return v

    def move(self, x: float, y: float, theta: float, config: Any = None, what: str = "move",
             frequency: bool = False) -> None:
        v = self._velocity(x, y, theta, what)
        self._configure(config, what, frequency)
        v = np.clip(v, -self.max_speed, self.max_speed)
        if not np.any(v):
            if self.walker.active:
                self.walker.stop()
            return
        self._begin(what)
        self._target = None
        self.walker.set_velocity(v)

    def move_toward(self, x: float, y: float, theta: float, config: Any = None, what: str = "moveToward") -> None:
        v = self._velocity(x, y, theta, what)
        if np.any(np.abs(v) > 1.0):
            raise BadArgumentsError(f"ALMotion.{what}: normalised velocities must be in [-1, 1], got {v.tolist()}")
        self._configure(config, what, frequency=True)  # the config's top speeds scale the fractions
        x, y, th = (v * self.max_speed).tolist()
        self.move(x, y, th, config, what, frequency=True)

    def move_to(self, targets: Any, config: Any = None, what: str = "moveTo") -> bool:
        """Blocking: through each [x, y, theta] target in turn, every one given in the robot
        frame at the call (NAOqi's control points); True when the last is reached."""
        points = targets if isinstance(targets, (list, tuple)) and targets and \
            all(isinstance(p, (list, tuple)) for p in targets) else None
        if points is None or any(len(p) != 3 for p in points):
            raise BadArgumentsError(f"ALMotion.{what}: targets must be [x, y, theta] lists, got {targets!r}")
        ds = [self._velocity(p[0], p[1], p[2], what) for p in points]
        for d in ds:
            if abs(d[2]) > np.pi:
                raise BadArgumentsError(f"ALMotion.{what}: theta must be in [-pi, pi], got {d[2]}")
        self._configure(config, what)
        self._begin(what)
        start = self.odo.pose.copy()
        self._plan = []
        for d in ds:
            # translation first, then the turn: side steps and turning steps at once are the
            # walk's least stable gait, and NAO's own moveTo ends with its orientation anyway
            if np.any(d[:2]) and d[2]:
                self._plan.append(compose(start, np.array([d[0], d[1], 0.0])))
            self._plan.append(compose(start, d))
        self._target = self._plan.pop(0)
        self._ok = True
        path = np.diff(np.vstack([np.zeros(3)] + ds), axis=0)
        expected = float(np.sum(np.abs(path) / np.maximum(self.max_speed, 1e-6)))
        self.wait(max(self.timeout_s, 4 * expected + 20.0))
        return self._ok

    def foot_steps_set(self, legs: Any, steps: Any, times: Any | None, fraction: float | None, clear: bool,
                       what: str) -> None:
        """NAOqi's setFootSteps (``times``: when each step ends [s]) and setFootStepsWithSpeed
        (``fraction`` of the fastest step): each step [x, y, theta] of the leg named, in the
        frame of the other foot. Legs alternate; the walk stops after the last step."""
        legs = [legs] if isinstance(legs, str) else legs
        if not isinstance(legs, (list, tuple)) or not legs or not isinstance(steps, (list, tuple)) or \
                len(steps) != len(legs):
            raise BadArgumentsError(f"ALMotion.{what}: one leg name and one [x, y, theta] per step, got {legs!r} "
                                    f"and {steps!r}")
        c = self.default  # no moveConfig here: NAOqi's setFootSteps walks with the defaults
        if fraction is not None:
            f = fraction
            if isinstance(f, bool) or not isinstance(f, (int, float)) or not 0.0 < f <= 1.0:  # NaN fails too
                raise BadArgumentsError(f"ALMotion.{what}: fractionMaxSpeed must be a number in (0, 1], got {f!r}")
            durations = [c.period() / f] * len(legs)
        else:
            ts = list(times) if isinstance(times, (list, tuple)) else [times]
            numbers = all(isinstance(t, (int, float)) and not isinstance(t, bool) and math.isfinite(t) for t in ts)
            if len(ts) != len(legs) or not numbers:
                raise BadArgumentsError(f"ALMotion.{what}: timeList must hold one finite number of seconds per step, "
                                        f"got {times!r}")
            durations = np.diff(np.concatenate([[0.0], np.asarray(ts, float)])).tolist()
        queued, prev = [], None
        for i, (leg, step, T) in enumerate(zip(legs, steps, durations)):
            if leg not in ("LLeg", "RLeg"):
                raise BadArgumentsError(f"ALMotion.{what}: step {i}: leg must be LLeg or RLeg, got {leg!r}")
            if leg == prev:
                raise BadArgumentsError(f"ALMotion.{what}: step {i}: the legs must alternate ({leg} twice)")
            if not (isinstance(step, (list, tuple)) and len(step) == 3):
                raise BadArgumentsError(f"ALMotion.{what}: step {i}: a step is [x, y, theta], got {step!r}")
            x, y, th = self._velocity(step[0], step[1], step[2], what).tolist()
            side = 1.0 if leg == "LLeg" else -1.0
            if not -0.6 * c.MaxStepX <= x <= c.MaxStepX or not 0.09 <= side * y <= c.MaxStepY or \
                    abs(th) > c.MaxStepTheta:
                raise BadArgumentsError(
                    f"ALMotion.{what}: step {i} ({leg} at {[x, y, th]}) is out of reach: x in "
                    f"[{-0.6 * c.MaxStepX:.3f}, "
                    f"{c.MaxStepX:.3f}] m, {'+' if side > 0 else '-'}y in [0.09, {c.MaxStepY:.2f}] m, "
                    f"|theta| <= {c.MaxStepTheta:.2f} rad (the other foot's frame)"
                )
            if not c.period() - 1e-9 <= T <= 3.0:
                raise BadArgumentsError(f"ALMotion.{what}: step {i} takes {T:.2f} s; a step takes "
                                        f"{c.period():.2f} to 3 s")
            queued.append(("LFoot" if leg == "LLeg" else "RFoot", np.array([x, y, th]), float(T)))
            prev = leg
        self._use(self.default)
        self._begin(what)
        self._target = None
        self.walker.queue_steps(queued, clear=bool(clear))

    def move_along(self, trajectory: Any, what: str = "moveAlong") -> bool:
        """NAOqi's moveAlong: a "Holonomic" trajectory (a "Line" to [x, y] or a "Circle" about
        [cx, cy] through an angle, ending at heading theta) or a "Composed" list of them, each
        from where the one before ends, walked through as control points. The trajectories'
        times are not kept: the walk goes at its own pace, as moveTo."""
        points: list[list[float]] = []
        pose = np.zeros(3)

        def one(t: Any) -> None:
            nonlocal pose
            if not (isinstance(t, (list, tuple)) and t and t[0] in ("Holonomic", "Composed")):
                raise BadArgumentsError(f"ALMotion.{what}: a trajectory is [\"Holonomic\", path, theta, time] or "
                                        f"[\"Composed\", trajectory, ...], got {t!r}")
            if t[0] == "Composed":
                for sub in t[1:]:
                    one(sub)
                return
            if len(t) != 4 or not isinstance(t[1], (list, tuple)) or not t[1]:
                raise BadArgumentsError(f"ALMotion.{what}: a Holonomic trajectory is [\"Holonomic\", path, theta, "
                                        f"time], got {t!r}")
            path, theta = t[1], float(self._velocity(t[2], 0, 0, what)[0])
            if path[0] == "Line" and len(path) == 2 and len(path[1]) == 2:
                x, y = self._velocity(path[1][0], path[1][1], 0.0, what)[:2]
                ends = [np.array([x, y])]
            elif path[0] == "Circle" and len(path) == 3 and len(path[1]) == 2:
                cx, cy, angle = self._velocity(path[1][0], path[1][1], path[2], what)
                n = max(1, int(np.ceil(abs(angle) / 0.5)))  # a point every 0.5 rad at most
                r0 = np.array([-cx, -cy])
                ends = [np.array([cx, cy]) + _rot2(angle * k / n) @ r0 for k in range(1, n + 1)]
            else:
                raise BadArgumentsError(f"ALMotion.{what}: a path is [\"Line\", [x, y]] or [\"Circle\", [cx, cy], "
                                        f"angle], got {path!r}")
            start = pose.copy()
            for k, e in enumerate(ends):
                heading = start[2] + theta * (k + 1) / len(ends)
                pose = compose(start, np.array([e[0], e[1], heading - start[2]]))
                points.append(pose.tolist())

        one(trajectory)
        return self.move_to(points, None, what)

    def stop(self) -> bool:
        """Stop the walk in double support; False when no walk runs."""
        if not self.walker.active:
            return False
        self._target, self._ok = None, False
        self.walker.stop()
        return True

    def wait(self, timeout: float) -> None:
        if not self.bus.wait_for(lambda: not self.walker.active, timeout):
            raise MotionRefused(f"ALMotion.waitUntilMoveIsFinished: still walking after {timeout:.0f} s")

    def velocity(self) -> list[float]:
        """The commanded walk velocity [m/s, m/s, rad/s] (zeros when not walking)."""
        return self.walker.velocity.tolist() if self.walker.active else [0.0, 0.0, 0.0]

    def next_position(self) -> list[float]:
        """Where the walk will end: moveTo's final target, or, walking by velocity, the
        midpoint of the last planned footsteps; where the robot is when not walking."""
        w = self.walker
        if not w.active:
            return w.odometry.tolist()
        if self._target is not None:
            return (self._plan[-1] if self._plan else self._target).tolist()
        feet = {f: p.copy() for f, p in w.feet.items()}
        for s in w.steps:
            feet[s.swing] = s.swing_to
        mid = (feet["LFoot"] + feet["RFoot"]) / 2.0
        mid[2] = float(np.arctan2(np.sin(feet["LFoot"][2]) + np.sin(feet["RFoot"][2]),
                                  np.cos(feet["LFoot"][2]) + np.cos(feet["RFoot"][2])))
        # the odometry's own convention: the feet's midpoint moved back by the torso's offset
        return compose(mid, np.array([-w.mid0[0], -w.mid0[1], 0.0])).tolist()

    def foot_steps(self) -> list:
        """NAOqi's getFootSteps, its three parts: the feet now (``[x, y, theta]`` of LLeg, then
        RLeg), the steps that can no longer change (under way: setFootSteps with
        ``clearExisting`` keeps them) and those that can (planned, not begun), each step
        ``[leg, [x, y, theta] where it lands, the time it ends (s)]``, in the walk's frame."""
        w = self.walker
        legs = {"LFoot": "LLeg", "RFoot": "RLeg"}
        if not w.active:
            return [[], [], []]
        now = [w.feet["LFoot"].tolist(), w.feet["RFoot"].tolist()]

        def step(s) -> list:
            return [legs[s.swing], s.swing_to.tolist(), float(s.t1)]
        fixed = [step(s) for s in w.steps if s.t0 <= w.t < s.t1]
        changeable = [step(s) for s in w.steps if s.t0 > w.t]
        return [now, fixed, changeable]

    def position(self, use_sensors: bool) -> list[float]:
        return (self.odo.pose if use_sensors else self.walker.odometry).tolist()

    def move_config(self, which: str) -> list[list[Any]]:
        """NAOqi's getMoveConfig: the defaults, or the lowest or highest each setting may take."""
        return move_config.rows(self.default, which)
