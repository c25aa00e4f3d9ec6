r"""The walk: footsteps from a velocity, ZMP preview control, leg IK — pure, clocked from outside.

:class:`WalkEngine` is advanced by its owner (ALMotion's cycle) in steps of ``dt``; each step
returns the joint angles for the end of that step. Inside:

1. **Footsteps** (:func:`next_footstep`): each step puts the swing foot relative to the
   support foot, in the support foot's frame, at :math:`(v_x T,\ \pm d + 2 v_y T,\ 2 v_\theta T)`
   (the lateral and turning terms only on the side the robot moves or turns towards, so the
   feet never cross), clipped to the move config; stopping puts it beside the support foot.
2. **ZMP reference**: in each step's double support the ZMP moves from the previous support
   foot to the new one, then stays there while the other foot swings.
3. **CoM** by :mod:`.lipm` preview control at the walk's constant CoM height.
4. **Swing foot**: a 5th-order smoothstep in the plane and :math:`h (1-\cos 2\pi s)/2` in
   height, landing flat; the torso yaws with the mean of the feet.
5. **Legs** by :class:`.legik.LegIK`: the torso placed so that the model's CoM (on the
   previous solution) is the preview CoM, the ankles where the feet are.

Poses are planar ``(x, y, theta)`` in the walk's odometry frame, on the ground.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from zenoqi.robot_sim.description.table import load_table, sole_box

from .compliance import static_torques
from .feedback import Balance, Sensed
from .legik import LegIK
from .lipm import PreviewController, shared_gains
from .move_config import MoveConfig

#: the capture point's running means (the gait's own, per swing foot) over [s] of that foot's steps
CP_MEAN_S = 0.6
#: the feet's centres never closer sideways than this [m] (NAO's feet are 9 cm wide)
MIN_SEPARATION = 0.09
#: the side and turning speeds from which forward steps are halved [m/s], [rad/s]
SIDE_FULL_MS, TURN_FULL_RADS = 0.05, 0.3
#: a heading correction turns a step by at most this [rad]
HEADING_FIX_MAX = 0.1


def compose(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Planar pose ``a ⊕ b``: b expressed in a's frame, returned in a's parent frame."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return np.array([a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2]])


def relative_pose(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a^-1 ⊕ b``: pose b in the frame of a."""
    c, s = math.cos(a[2]), math.sin(a[2])
    dx, dy = b[0] - a[0], b[1] - a[1]
    return np.array([c * dx + s * dy, -s * dx + c * dy, _wrap(b[2] - a[2])])


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def next_footstep(support: np.ndarray, swing_side: int, velocity: np.ndarray, cfg: MoveConfig,
                  separation: float, stop: bool = False, turn: float = 0.0) -> np.ndarray:
    """Where the swing foot (side +1 left, -1 right) lands, from the support foot's pose;
    ``turn`` [rad]: a heading correction added to a walking step (the stop's puts the feet
    together, as planned)."""
    if stop:
        return compose(support, np.array([0.0, swing_side * separation, 0.0]))
    turn = float(np.clip(turn, -HEADING_FIX_MAX, HEADING_FIX_MAX))
    T = cfg.timing(velocity)[0]
    vx, vy, vt = velocity
    # shorter steps forward while side-stepping or turning, down to half at full side or turning
    # speed: a step that turns must land where the other leg can follow; graded, so that a
    # turn begun at full speed forward (moveTo correcting its heading) is no sudden brake
    side = min(1.0, max(abs(vy) / SIDE_FULL_MS, abs(vt) / TURN_FULL_RADS)) if T != cfg.period() else 0.0
    reach = cfg.MaxStepX * (1.0 - 0.5 * side)
    dx = float(np.clip(vx * T, -reach * cfg.back_share, reach))  # backwards shorter, as NAO
    extra_y = 2 * vy * T if vy * swing_side > 0 else 0.0
    dy = swing_side * float(np.clip(separation + abs(extra_y), separation, cfg.MaxStepY))
    dth = float(np.clip(2 * vt * T, -cfg.MaxStepTheta, cfg.MaxStepTheta)) if vt * swing_side > 0 else 0.0
    return compose(support, np.array([dx, dy, float(np.clip(dth + turn, -cfg.MaxStepTheta, cfg.MaxStepTheta))]))


@dataclass
class Step:
    swing: str          # "LFoot" | "RFoot"
    support_pose: np.ndarray
    zmp_from: np.ndarray
    swing_from: np.ndarray
    swing_to: np.ndarray
    t0: float
    t_ds: float         # end of double support: the swing foot lifts (held back by the FSRs)
    t1: float           # the swing foot lands (held back by the FSRs)
    height: float = 0.025  # the swing foot's lift [m], fixed when planned (a new config never jerks it)
    #: the walk's velocity this step was planned for (the ramp goes on from it)
    v: np.ndarray = field(default_factory=lambda: np.zeros(3))
    #: when the ZMP reference reaches the support foot (the planned end of double support;
    #: the FSR holds move t_ds, not this)
    t_zmp: float = math.nan

    def __post_init__(self) -> None:
        if math.isnan(self.t_zmp):
            self.t_zmp = self.t_ds

    #: how long the FSRs have held this step's lift-off and landing back [s]
    held_lift: float = 0.0
    held_land: float = 0.0
    #: the step adjustment's move of the landing so far [m, support frame]
    nudge: np.ndarray = field(default_factory=lambda: np.zeros(2))
    #: the heading correction this step turns, beyond what the velocity asks [rad]
    fix: float = 0.0

    def shift(self, dt: float) -> None:
        self.t0 += dt
        self.t_zmp += dt
        self.t_ds += dt
        self.t1 += dt


def _smooth(s: np.ndarray | float):
    return s * s * s * (10 - 15 * s + 6 * s * s)


SIDE = {"LFoot": 1, "RFoot": -1}
OTHER = {"LFoot": "RFoot", "RFoot": "LFoot"}


class WalkEngine:
    """One walk at a time; :meth:`start` from the current angles, :meth:`advance` per ``dt``."""

    def __init__(self, cfg: MoveConfig | None = None, dt: float = 0.01) -> None:
        self.cfg = cfg or MoveConfig()
        self.dt = dt
        self.ik = LegIK()
        self.active = False
        #: the robot's pose in the odometry frame (the feet's midpoint and mean yaw, moved back by
        #: the torso's offset from it at the start), kept across walks
        self.odometry = np.zeros(3)
        self.velocity = np.zeros(3)
        self.stopping = False
        self.steps: list[Step] = []
        #: explicit footsteps still to plan (setFootSteps)
        self.queue: list[tuple[str, np.ndarray, float]] = []
        self.t = 0.0

    # -- set-up ------------------------------------------------------------------------------
    def start(self, angles: Mapping[str, float]) -> None:
        """Begin walking from the posture ``angles`` (both feet flat on the ground)."""
        ik = self.ik
        ik.set(angles)
        ank = ik.ankles()
        self.fixed = {k: float(v) for k, v in angles.items()}  # arms and head hold
        # the torso keeps the lean it has over flat feet in the start posture (StandInit: 0.1 rad);
        # "level" below is the torso frame turned by that lean: x forward along the ground
        self.tilt = ank["LFoot"].rotation.T
        level = {f: self.tilt @ ank[f].translation for f in ank}
        self.ankle_h = self._ankle_height()
        self._sole = self._sole_corners()
        #: the swing foot's sole where it will land (:meth:`_landing_sole`), for the fall manager
        self.landing: np.ndarray | None = None
        self.torso_z = self.ankle_h - float(np.mean([p[2] for p in level.values()]))
        mid = np.mean([p[:2] for p in level.values()], axis=0)
        self.mid0 = mid.copy()  # the feet's midpoint from the torso: odometry is that point, moved back
        self.separation = float(level["LFoot"][1] - level["RFoot"][1])
        self.feet = {f: compose(self.odometry, np.array([*p[:2], 0.0])) for f, p in level.items()}
        com = self.tilt @ self._model_com()
        self.com_offset = com[:2].copy()
        # the balance point on each foot: where the standing CoM is relative to the ankles, so
        # that standing still asks for no motion at all
        self.zmp_offset = float(com[0] - mid[0])
        self.zc = self.torso_z + float(com[2])
        gains = shared_gains(self.dt, self.zc, int(round(self.cfg.preview_s / self.dt)))
        com_w = compose(self.odometry, np.array([*com[:2], 0.0]))[:2]
        self.pc = PreviewController(gains, com_w)
        self.t = 0.0
        self.first_t0 = self.cfg.period()
        self.steps = []
        self.queue = []
        self.velocity = np.zeros(3)
        self.stopping = False
        self.active = True
        self.finished_at: float | None = None
        self.balance = Balance(self.dt)
        self.yaw0 = float(self.odometry[2])
        self._fix = 0.0
        #: the heading corrections of the steps landed so far: the plan's heading less these is
        #: the one the commands asked for
        self._fixed = 0.0
        self._cp_mean: dict[str | None, np.ndarray] = {}

    def _sole_corners(self) -> dict[str, np.ndarray]:
        """Each sole's four bottom corners in its ankle frame."""
        out = {}
        for side in "LR":
            c, h = sole_box(load_table(), side)
            out[side] = np.array(
                [[c[0] + sx * h[0], c[1] + sy * h[1], c[2] - h[2]] for sx in (-1, 1) for sy in (-1, 1)]
            )
        return out

    def _ankle_height(self) -> float:
        centre, half = sole_box(load_table(), "L")
        return float(-(centre[2] - half[2]))

    def _model_com(self) -> np.ndarray:
        return pin.centerOfMass(self.ik.model, self.ik.data, self.ik.q, False).copy()

    # -- commands ----------------------------------------------------------------------------
    def set_velocity(self, v: np.ndarray) -> None:
        """Robot-frame velocity (m/s, m/s, rad/s); zero plans the stop."""
        v = np.asarray(v, float)
        if np.allclose(v, self.velocity, atol=1e-4) and self.stopping == (not np.any(v)) and self.steps:
            return
        self.velocity = v
        self.stopping = not np.any(v)
        self.queue = []  # a velocity (or the stop) replaces explicit footsteps
        # steps not begun yet are planned again with the new command
        self.steps = [s for s in self.steps if s.t0 <= self.t]

    def stop(self) -> None:
        self.set_velocity(np.zeros(3))

    # -- planning ----------------------------------------------------------------------------
    def queue_steps(self, steps: list[tuple[str, np.ndarray, float]], clear: bool = True) -> None:
        """Explicit footsteps (NAOqi's setFootSteps): (swing foot, its landing pose in the other
        foot's frame, the step's duration [s]) each; the walk stops after the last."""
        if clear:
            self.queue = []
            self.steps = [s for s in self.steps if s.t0 <= self.t]
        self.queue += list(steps)
        self.velocity = np.zeros(3)
        self.stopping = True  # once the queue is walked: feet together, then rest

    def _ramp(self, last: Step | None) -> np.ndarray:
        """The next step's velocity: from the last planned step's towards the command (zero
        when stopping), by at most the ramp per step."""
        c = self.cfg
        prev = last.v if last is not None else np.zeros(3)
        goal = np.zeros(3) if self.stopping else self.velocity
        dv = np.array([c.ramp_x, c.ramp_y, c.ramp_theta])
        return prev + np.clip(goal - prev, -dv, dv)

    def _plan(self, until: float) -> None:
        queue = self.queue
        while True:
            last = self.steps[-1] if self.steps else None
            # the first step waits one period from the start: the preview sees the ZMP leave
            # the middle coming
            t0 = last.t1 if last else max(self.t, self.first_t0)
            if t0 > until:
                return
            if last is None:
                if self.stopping and not queue:
                    return
                swing = "RFoot" if (self.velocity[1] < 0 or self.velocity[2] < 0) else "LFoot"
                feet = dict(self.feet)
                zmp_from = (self._zp(feet["LFoot"]) + self._zp(feet["RFoot"])) / 2
            else:
                feet = {last.swing: last.swing_to, OTHER[last.swing]: last.support_pose}
                swing = OTHER[last.swing]
                zmp_from = self._zp(last.support_pose)
                if self.stopping and not queue and self._together(feet) and not np.any(last.v):
                    return
            if queue:  # an explicit footstep: its foot, where it lands, how long it takes
                swing, rel, Tq = queue.pop(0)
                support = feet[OTHER[swing]]
                self.steps.append(Step(swing, support.copy(), zmp_from, feet[swing].copy(), compose(support, rel),
                                       t0, t0 + self.cfg.double_support * Tq, t0 + Tq, self.cfg.StepHeight))
                continue
            support = feet[OTHER[swing]]
            v = self._ramp(last)
            T, ds = self.cfg.timing(v)
            halt = self.stopping and not np.any(np.abs(v) > 1e-9)
            fix = self._heading_fix()
            to = next_footstep(support, SIDE[swing], v, self.cfg, self.separation, halt, fix)
            if fix:  # what the step's bounds let through
                fix = _wrap(to[2] - next_footstep(support, SIDE[swing], v, self.cfg, self.separation, halt)[2])
            self.steps.append(Step(swing, support.copy(), zmp_from, feet[swing].copy(), to, t0, t0 + ds * T, t0 + T,
                                   self.cfg.StepHeight, v, fix=fix))

    def _heading_fix(self) -> float:
        """The turn the next step adds to bring the gyro's heading back to the commanded one:
        once per step (:meth:`_replan_heading`), ``heading_gain`` of the error. The corrections
        add up over the steps, an integral action: a robot that spins on its feet at a steady
        rate is turned back by steady corrections (the error measured against the plan with
        its corrections would grow with them)."""
        fix, self._fix = self._fix, 0.0
        return fix

    def _replan_heading(self) -> None:
        """At each step's start: the heading error now, for the first step planned from here
        (the steps not begun yet are planned again)."""
        if self.cfg.heading_gain <= 0 or self.balance.tilt_ref is None or self.queue:
            return
        err = _wrap(float(self.odometry[2]) - self._fixed - self.yaw0 - self.balance.yaw)
        self._fix = self.cfg.heading_gain * err
        self.steps = [s for s in self.steps if s.t0 <= self.t]

    def _together(self, feet: dict[str, np.ndarray]) -> bool:
        rel = relative_pose(feet["RFoot"], feet["LFoot"])
        return abs(rel[0]) < 1e-6 and abs(rel[1] - self.separation) < 1e-6 and abs(rel[2]) < 1e-6

    def _zp(self, foot: np.ndarray) -> np.ndarray:
        """The ZMP target on a foot (its balance point), in the odometry frame."""
        return compose(foot, np.array([self.zmp_offset, 0.0, 0.0]))[:2]

    def _final_zmp(self) -> np.ndarray:
        if self.steps:
            s = self.steps[-1]
            return (self._zp(s.swing_to) + self._zp(s.support_pose)) / 2
        return (self._zp(self.feet["LFoot"]) + self._zp(self.feet["RFoot"])) / 2

    def _zmp_ref(self, times: np.ndarray) -> np.ndarray:
        out = np.empty((len(times), 2))
        out[:] = self._final_zmp()
        first = self.steps[0].t0 if self.steps else math.inf
        if self.steps:
            out[times < first] = self.steps[0].zmp_from
        for s in self.steps:
            m = (times >= s.t0) & (times < s.t_zmp)
            if m.any():
                a = ((times[m] - s.t0) / (s.t_zmp - s.t0))[:, None]
                out[m] = (1 - a) * s.zmp_from + a * self._zp(s.support_pose)
            m = (times >= s.t_zmp) & (times < s.t1)
            out[m] = self._zp(s.support_pose)
        if self.steps:  # after the last step: back to the middle of the feet over a double support
            s = self.steps[-1]
            ds = s.t_zmp - s.t0
            m = (times >= s.t1) & (times < s.t1 + ds)
            if m.any():
                a = ((times[m] - s.t1) / ds)[:, None]
                out[m] = (1 - a) * self._zp(s.support_pose) + a * self._final_zmp()
        return out

    # -- the cycle ---------------------------------------------------------------------------
    def advance(self, sensed: Sensed | None = None) -> dict[str, float]:
        """One ``dt``: the joint angles for the end of it. ``sensed`` (the latest frame) closes
        the loop: the FSRs hold a step's lift-off and landing back (:meth:`_hold`), the inertial
        unit and the FSRs steer the ankles (:class:`.feedback.Balance`)."""
        if not self.active:
            raise RuntimeError("the walk is not active: call start() first")
        n = self.pc.horizon
        self._plan(self.t + n * self.dt)
        if sensed is not None:
            self._hold(sensed)
            self._adjust(sensed)
        times = self.t + self.dt * np.arange(1, n + 1)
        com = self.pc.step(self._zmp_ref(times))
        self.t += self.dt
        t = self.t
        # drop finished steps, keeping the feet where they landed
        while self.steps and self.steps[0].t1 <= t - 1e-9:
            s = self.steps.pop(0)
            self.feet[s.swing] = s.swing_to.copy()
            self._fixed += s.fix
            self._replan_heading()
        feet3 = {f: (p, 0.0) for f, p in self.feet.items()}
        swing = None
        if self.steps and self.steps[0].t0 <= t:
            s = self.steps[0]
            if t > s.t_ds:
                swing = s.swing
                u = min(1.0, (t - s.t_ds) / ((s.t1 - s.t_ds) * self.cfg.swing_share))
                k = _smooth(u)
                p = (1 - k) * s.swing_from + k * s.swing_to
                p[2] = s.swing_from[2] + k * _wrap(s.swing_to[2] - s.swing_from[2])
                feet3[s.swing] = (p, s.height * 0.5 * (1 - math.cos(2 * math.pi * u)))
        yaw = _circular_mean([feet3["LFoot"][0][2], feet3["RFoot"][0][2]])
        torso_xy = com - _rot(yaw) @ self.com_offset
        mid = (feet3["LFoot"][0][:2] + feet3["RFoot"][0][:2]) / 2
        self.odometry = compose(np.array([mid[0], mid[1], yaw]), np.array([-self.mid0[0], -self.mid0[1], 0.0]))
        M_torso = pin.SE3(
            pin.utils.rpyToMatrix(0, 0, yaw) @ self.tilt, np.array([torso_xy[0], torso_xy[1], self.torso_z])
        )
        targets = {}
        for f, (p, lift) in feet3.items():
            M = pin.SE3(pin.utils.rpyToMatrix(0, 0, p[2]), np.array([p[0], p[1], self.ankle_h + lift]))
            targets[f] = M_torso.actInv(M)
        self.landing = self._landing_sole(M_torso)
        legs = self.balance.lead(self.ik.solve(targets), swing, self.cfg)
        self.com_offset = (self.tilt @ self._model_com())[:2]
        if self.cfg.servo_stiffness > 0:
            legs = self._compensate(legs, M_torso.rotation, feet3)
        if sensed is not None:
            self.balance.apply(legs, sensed, self.zmp_offset, self.cfg)
        if not self.steps and self.stopping:
            if self.finished_at is None:
                self.finished_at = t
            if t - self.finished_at > self.cfg.preview_s:
                self.active = False  # the CoM has settled between the feet
        return {**self.fixed, **legs}

    def _adjust(self, sensed: Sensed) -> None:
        """Step adjustment: while the swing foot is in the first part of its swing (or about to
        lift), its landing moves with the capture point's offset; the steps after it are planned
        again from where it will land. The feet never come closer than :data:`MIN_SEPARATION`."""
        c = self.cfg
        off = self.balance.capture_offset(sensed, self.zc)
        # the gait's own sway: a few cm forward (the walk leans into its speed) and towards the
        # swing foot's side, alternating with the steps: learned per swing foot (running means
        # over the steps of that foot), only what lies past it is a push
        key = self.steps[0].swing if self.steps and self.steps[0].t0 <= self.t else None
        last = self._cp_mean.get(key, self._cp_mean.get(None))  # a foot's first step: the stance's
        mean = self._cp_mean[key] = off if last is None else last + (off - last) * (self.dt / CP_MEAN_S)
        dev = off - mean
        if c.push_gain <= 0 or not self.steps or self.steps[0].t0 > self.t or self.queue:
            return
        s = self.steps[0]
        if (self.t - s.t_ds) / max(1e-6, s.t1 - s.t_ds) > 0.6:  # too late in the swing to move it
            return
        dead = np.array([c.push_threshold_back_m if dev[0] < 0 else c.push_threshold_front_m,
                         c.push_threshold_m + c.push_side_sway_s * abs(float(s.v[1]))])
        goal = c.push_gain * np.sign(dev) * np.maximum(0.0, np.abs(dev) - dead)
        goal = np.clip(goal, -c.push_max_m, c.push_max_m)
        if not goal.any() and not s.nudge.any():
            return
        step = np.clip(goal - s.nudge, -c.push_rate_m, c.push_rate_m)
        # the goal is in the support foot's frame (the torso's, near enough); keep the feet apart
        rel = relative_pose(s.support_pose, s.swing_to)
        side = SIDE[s.swing]
        y = rel[1] + step[1]
        if side * y < MIN_SEPARATION:
            step[1] = side * MIN_SEPARATION - rel[1]
        rel[:2] += step
        s.nudge = s.nudge + step
        s.swing_to = compose(s.support_pose, rel)
        self.steps = [x for x in self.steps if x.t0 <= self.t]  # the rest planned from the new landing

    def _landing_sole(self, M_torso: pin.SE3) -> np.ndarray | None:
        """The swing foot's sole corners where it will land, (4, 3) in the planned torso frame
        (None in double support and standing): the fall manager counts a step under way."""
        if not self.steps or self.steps[0].t0 > self.t:
            return None
        s = self.steps[0]
        p = s.swing_to
        ankle = M_torso.actInv(pin.SE3(pin.utils.rpyToMatrix(0, 0, p[2]), np.array([p[0], p[1], self.ankle_h])))
        return self._sole[s.swing[0]] @ ankle.rotation.T + ankle.translation

    def _hold(self, sensed: Sensed) -> None:
        """Step switching on the FSRs: the swing foot lifts only once the support foot carries
        ``switch_share`` of the weight, and a step ends only once the swing foot has touched
        (``touch_kg``); each waits at most ``switch_wait_s``, the steps after it moving later."""
        c = self.cfg
        if not self.steps or c.switch_wait_s <= 0 or self.steps[0].t0 > self.t:
            return
        s, t1 = self.steps[0], self.t + self.dt
        support = OTHER[s.swing]
        later = self.steps[1:]
        if self.t < s.t_ds <= t1 + 1e-9 and s.held_lift < c.switch_wait_s and sensed.share(support) < c.switch_share:
            s.held_lift += self.dt
            s.t_ds += self.dt
            s.t1 += self.dt
        elif self.t < s.t1 <= t1 + 1e-9 and s.held_land < c.switch_wait_s and sensed.feet[s.swing][0] < c.touch_kg:
            s.held_land += self.dt
            s.t1 += self.dt
        else:
            return
        for x in later:
            x.shift(self.dt)

    def _compensate(self, legs: dict[str, float], R_torso: np.ndarray, feet3: dict) -> dict[str, float]:
        """Each leg joint commanded past its target by its static load over the servo stiffness."""
        ik = self.ik
        q = ik.q.copy()
        q[3:7] = pin.Quaternion(R_torso).coeffs()
        loaded = {f: p for f, (p, lift) in feet3.items() if lift <= 1e-4}
        zmp = self.pc.zmp()
        if len(loaded) == 2:  # share by where the ZMP is between the two balance points
            a, b = self._zp(loaded["LFoot"]), self._zp(loaded["RFoot"])
            ab = b - a
            r = float(np.clip(np.dot(zmp - a, ab) / max(np.dot(ab, ab), 1e-9), 0.0, 1.0))
            shares = {"LFoot": 1.0 - r, "RFoot": r}
        else:
            shares = {f: 1.0 for f in loaded}
        tau = static_torques(ik.model, ik.data, q, {ik.frames[f]: w for f, w in shares.items()})
        out = dict(legs)
        for n in legs:
            if n == "RHipYawPitch":
                continue
            t = tau[ik.iv[n] - 6]
            if n == "LHipYawPitch":  # one motor drives both
                t += tau[ik.iv["RHipYawPitch"] - 6]
            out[n] = legs[n] + t / self.cfg.servo_stiffness
        return out


def _rot(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s], [s, c]])


def _circular_mean(angles: list[float]) -> float:
    return math.atan2(sum(math.sin(a) for a in angles), sum(math.cos(a) for a in angles))
