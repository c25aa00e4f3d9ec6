"""ALMotion's walk methods, NAOqi's names: move, moveToward, moveTo, stopMove, moveIsActive,
waitUntilMoveIsFinished, getRobotPosition, getMoveConfig.

Mixed into :class:`.service.ALMotion`; the walk itself is :class:`.walk.WalkEngine`, advanced
twice per 20 ms ALMotion cycle (its 10 ms step) on the gyro of the latest DCM frame, and
sent to the DCM as one timed command per leg joint with the two new points.
"""
from __future__ import annotations

import logging
from typing import Any

import numpy as np

from robot_sim.postures import get as get_posture
from shared_memory import keys as K
from shared_memory.errors import BadArgumentsError, MotionRefused

from ..runtime.rpc import rpc
from .legik import LEG_UNKNOWNS
from .odometry import LegOdometry
from .walk import WalkEngine, compose, relative_pose

log = logging.getLogger("zenoqi.motion.walk")
#: moveTo is done when the odometry is this close to the target [m], [rad]
REACHED_M, REACHED_RAD = 0.03, 0.08
WALK_POSTURE = "StandInit"
#: a torso tilted more than this [rad] ends the walk (the fall manager may be off)
TILT_ABORT = 0.8
#: after the last step, back to the walk posture over [ms]
END_MS = 400.0


class Walking:
    """The walk surface of ALMotion (needs the ALMotion attributes it names)."""

    def _init_walk(self) -> None:
        self.walker = WalkEngine(self.config.walk, dt=0.01)
        ik = self.walker.ik  # the engine's, seeded here only to measure the stance
        ik.set(get_posture(WALK_POSTURE).angles)
        a = ik.ankles()
        sep = float(a["LFoot"].translation[1] - a["RFoot"].translation[1])
        c = self.config.walk
        T, Ts = c.period(), c.side_step_period_s / c.MaxStepFrequency
        #: the fastest the footstep rules can go: forward, sideways, turning
        self.max_speed = np.array([c.MaxStepX / T, max(0.0, c.MaxStepY - sep) / (2 * Ts), c.MaxStepTheta / (2 * Ts)])
        self.odo = LegOdometry(np.zeros(3), self.config.walk.imu_heading)
        self._move_target: np.ndarray | None = None
        self._move_plan: list[np.ndarray] = []
        self._move_ok = True
        self._walk_gen = 0

    # -- the cycle ----------------------------------------------------------------------------
    def _walk_cycle(self) -> None:
        w = self.walker
        if not w.active:
            return
        if self.fall.state != "Monitoring":  # the reflex owns the joints now
            w.active = False
            self._move_target, self._move_ok = None, False
            self.ctx.raise_event("ALMotion/MoveFailed", ["preempted by the fall manager", self.fall.state])
            self._walk_done()
            return
        self._measure()
        tilt = max(abs(float(self.values.get(K.inertial("AngleX"), 0.0))),
                   abs(float(self.values.get(K.inertial("AngleY"), 0.0))))
        if tilt > TILT_ABORT:  # down with the fall manager off, or tipped over by hand
            w.active = False
            self._move_target, self._move_ok = None, False
            self.ctx.raise_event("ALMotion/MoveFailed", ["the robot is not upright", f"tilt {tilt:.2f} rad"])
            self._walk_done()
            return
        if self._move_target is not None:
            self._steer()
        gyro = (float(self.values.get(K.inertial("GyroscopeX"), 0.0)),
                float(self.values.get(K.inertial("GyroscopeY"), 0.0)))
        a1 = w.advance(gyro)
        a2 = w.advance(gyro) if w.active else a1
        now = self.now_ms
        self._send([[K.joint_position_actuator(j)[len(K.DEV) + 1:], "ClearAll", [[a1[j], now + 10.0], [a2[j], now + 20.0]]]
                    for j in LEG_UNKNOWNS])
        if not w.active:
            # the walk ends where it began, in the walk posture, without the load offsets the
            # last commands carry: the next walk starts from the posture its model assumes
            init = get_posture(WALK_POSTURE).angles
            self._send([[K.joint_position_actuator(j)[len(K.DEV) + 1:], "ClearAll",
                         [[a2[j], now + 20.0], [init[j], now + 20.0 + END_MS]]] for j in LEG_UNKNOWNS])
            self._walk_done()

    def _walk_done(self) -> None:
        self.ctx.memory_insert({"ALMotion/Walk/Active": False, "ALMotion/Walk/Odometry": self.walker.odometry.tolist(),
                                "ALMotion/Walk/SensorOdometry": self.odo.pose.tolist()})
        if self.cond is not None:
            self.cond.notify_all()

    def _measure(self) -> None:
        """The sensor odometry, on the angles the fall pipeline has just measured."""
        w, v = self.walker, self.values
        step = w.steps[0] if w.steps and w.steps[0].t0 <= w.t and w.t > w.steps[0].t_ds else None
        if step is not None:
            support = "RFoot" if step.swing == "LFoot" else "LFoot"
        else:  # double support: the foot that carries more
            support = max(("LFoot", "RFoot"), key=lambda f: float(v.get(K.fsr_total(f), 0.0)))
        kin = self.pipeline.kin
        ank = {f: kin.placement(f"{f[0]}AnkleRoll") for f in ("LFoot", "RFoot")}
        self.odo.update(ank, float(v.get(K.inertial("AngleX"), 0.0)), float(v.get(K.inertial("AngleY"), 0.0)),
                        float(v.get(K.inertial("AngleZ"), 0.0)), support)

    def _steer(self) -> None:
        """moveTo: a velocity towards the target (by the sensor odometry), then the stop."""
        err = relative_pose(self.odo.pose, self._move_target)
        if np.hypot(err[0], err[1]) < REACHED_M and abs(err[2]) < REACHED_RAD:
            if self._move_plan:  # on to the next leg of the plan without stopping
                self._move_target = self._move_plan.pop(0)
                return
            self._move_target = None
            self.walker.stop()
            return
        # small side and heading errors wait for the end (the last steps correct them): steering
        # on every wobble of the measured heading would make the walk weave
        far = np.hypot(err[0], err[1]) > 0.1
        if far:
            err = err * np.array([1.0, 0.0 if abs(err[1]) < 0.05 else 1.0, 0.0 if abs(err[2]) < 0.15 else 1.0])
        T = self.config.walk.timing(err)[0]
        v = np.clip(err / (2 * T), -self.max_speed, self.max_speed)  # about two steps to close the gap
        floor = 0.3 * self.max_speed  # not ever smaller steps: the stop's last step closes the gap
        v = np.where((np.abs(v) < floor) & (np.abs(err) > [REACHED_M, REACHED_M, REACHED_RAD]),
                     np.sign(v) * floor, v)
        self.walker.set_velocity(v)

    # -- starting and commanding ---------------------------------------------------------------
    def _begin_walk(self, what: str) -> None:
        self._check_can_move(list(LEG_UNKNOWNS))
        if self.walker.active:
            return
        if self.pose is not None and self.pose.get("pose") not in ("Stand", "Crouch"):
            raise MotionRefused(f"ALMotion.{what}: the walk starts on the feet, the robot is in {self.pose.get('pose')}")
        init = get_posture(WALK_POSTURE).angles
        cur = self._angles(sensors=False)
        if max(abs(cur[j] - init[j]) for j in LEG_UNKNOWNS) > 0.01:
            self.goToPosture(WALK_POSTURE, 0.6)  # NAOqi's walk init: the legs bent, as StandInit
        self.walker.start(init)
        self.odo = LegOdometry(self.odo.pose, self.config.walk.imu_heading)  # re-anchored, same pose
        self._walk_gen = self._generation
        self.ctx.memory_insert({"ALMotion/Walk/Active": True})

    def _velocity(self, x: float, y: float, theta: float, what: str) -> np.ndarray:
        v = np.array([x, y, theta], float)
        if not np.all(np.isfinite(v)):
            raise BadArgumentsError(f"ALMotion.{what}: velocities must be finite numbers, got {v.tolist()}")
        return v

    @rpc
    def move(self, x: float, y: float, theta: float) -> None:
        """Walk at (x [m/s], y [m/s], theta [rad/s]) in the robot frame until told otherwise;
        speeds beyond the move config's reach are clipped; (0, 0, 0) stops."""
        v = np.clip(self._velocity(x, y, theta, "move"), -self.max_speed, self.max_speed)
        if not np.any(v):
            if self.walker.active:
                self.walker.stop()
            return
        self._begin_walk("move")
        self._move_target = None
        self.walker.set_velocity(v)

    @rpc
    def moveToward(self, x: float, y: float, theta: float) -> None:
        """move with each speed as a fraction of its maximum, in [-1, 1]."""
        v = self._velocity(x, y, theta, "moveToward")
        if np.any(np.abs(v) > 1.0):
            raise BadArgumentsError(f"ALMotion.moveToward: normalised velocities must be in [-1, 1], got {v.tolist()}")
        self.move(*(v * self.max_speed).tolist())

    @rpc
    def moveTo(self, x: float, y: float, theta: float) -> bool:
        """Blocking: walk to (x, y, theta) given in the robot frame now. True when reached by
        the odometry, False when stopped (stopMove) or preempted by the fall manager."""
        d = self._velocity(x, y, theta, "moveTo")
        if abs(d[2]) > np.pi:
            raise BadArgumentsError(f"ALMotion.moveTo: theta must be in [-pi, pi], got {d[2]}")
        self._begin_walk("moveTo")
        start = self.odo.pose.copy()
        # translation first, then the turn: side steps and turning steps at once are the walk's
        # least stable gait, and NAO's own moveTo ends with its orientation anyway
        legs = [np.array([d[0], d[1], 0.0])] if np.any(d[:2]) and d[2] else []
        self._move_plan = [compose(start, p) for p in legs] + [compose(start, d)]
        self._move_target = self._move_plan.pop(0)
        self._move_ok = True
        expected = float(np.sum(np.abs(d) / np.maximum(self.max_speed, 1e-6)))
        self._wait_walk(max(self.config.blocking_timeout_s, 4 * expected + 20.0))
        return self._move_ok

    @rpc
    def stopMove(self) -> None:
        """Stop the walk in double support (or, not walking, every joint where it is)."""
        if self.walker.active:
            self._move_target, self._move_ok = None, False
            self.walker.stop()
            return
        self._stop_joints()

    @rpc
    def moveIsActive(self) -> bool:
        return bool(self.walker.active)

    @rpc
    def waitUntilMoveIsFinished(self) -> None:
        """Blocking until the walk has ended (at once when none runs)."""
        self._wait_walk(self.config.blocking_timeout_s)

    def _wait_walk(self, timeout: float) -> None:
        if not self.cond.wait_for(lambda: not self.walker.active, timeout):
            raise MotionRefused(f"ALMotion.waitUntilMoveIsFinished: still walking after {timeout:.0f} s")

    @rpc
    def getRobotPosition(self, useSensors: bool = False) -> list[float]:
        """The robot's [x, y, theta] in the odometry frame: the commanded feet (useSensors
        false), or the measured legs and the inertial heading (true)."""
        return (self.odo.pose if useSensors else self.walker.odometry).tolist()

    @rpc
    def getMoveConfig(self, config: str = "Default") -> list[list[Any]]:
        """NAOqi's [[name, value], ...]: the walk's step limits ("Max"/"Min"/"Default" alike)."""
        if config not in ("Default", "Max", "Min"):
            raise BadArgumentsError(f"ALMotion.getMoveConfig: config must be Default, Max or Min, got {config!r}")
        c = self.config.walk
        return [["MaxStepX", c.MaxStepX], ["MaxStepY", c.MaxStepY], ["MaxStepTheta", c.MaxStepTheta],
                ["MaxStepFrequency", c.MaxStepFrequency], ["StepHeight", c.StepHeight],
                ["TorsoWx", 0.0], ["TorsoWy", 0.0]]
