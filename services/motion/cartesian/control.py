"""ALMotion's Cartesian methods as a part: getPosition, getTransform, setPositions,
setTransforms, positionInterpolations, transformInterpolations (and NAOqi's older
single-effector forms, which the shell maps onto these).

Inputs: the snapshot's commanded or measured angles and inertial vertical, and the walk's
odometry (``FRAME_WORLD``). Outputs: joint motions through :class:`..joints.JointControl`, so
a Cartesian command is a joint task like any other (it books its joints; the fall reflex ends
it). The inverse kinematics runs outside the service's lock, under a lock of this part's own
(its model is shared by the calls), so that no cycle waits for it; only booking the task and
sending the commands take the service's lock. A target given in a space is placed with that
space as the sensors see it now, then solved on the commanded model, as NAOqi plans.

A target an arm or the head cannot reach is gone to as near as the chain can, as NAOqi does,
and said (``ALMotion/Cartesian/OutOfReach``, and a notification where those are on). A torso
target out of reach is refused, with the distance left, and nothing is sent: part of the way to
a pose the legs cannot hold may tip the robot.
"""
from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import BadArgumentsError, MotionRefused

from ..bus import MotionBus
from ..fall_manager.support import imu_vertical
from ..joints import JointControl
from . import frames as F
from .effectors import EFFECTORS, Effector, effector
from .ik import AXIS_BITS, EffectorModel, Task, mask_rows

log = logging.getLogger("zenoqi.motion.cartesian")
#: what IK may leave of a target and still call it reached
REACH_M, REACH_RAD = 0.005, 0.05
#: a Cartesian path is followed through IK points at most this far apart in time [s]
SAMPLE_S = 0.1
#: the pause between two IK points of a path [s]
YIELD_S = 0.0005
SPACES = (F.FRAME_TORSO, F.FRAME_WORLD, F.FRAME_ROBOT)


@dataclass(frozen=True)
class Path:
    """One effector's motion: its targets in the torso frame, reached at ``times`` [s]."""

    effector: Effector
    mask: int
    start: np.ndarray
    targets: list[np.ndarray]
    times: list[float]
    #: the feet in the torso frame when the path was planned (they stay there while the torso moves)
    feet: dict[str, np.ndarray]

    def at(self, f: float) -> np.ndarray:
        """The pose ``f`` targets along: 0 at the first target, -1 at the start, 0.5 half way
        from the first to the second (the straight line between them)."""
        lo = int(np.floor(f))
        A = self.start if lo < 0 else self.targets[lo]
        B = self.targets[min(lo + 1, len(self.targets) - 1)]
        return F.interpolate(A, B, f - lo)

    def samples(self) -> list[tuple[float, float]]:
        """(time [s], fraction along) every at most ``SAMPLE_S``, ending on each target."""
        out, t0 = [], 0.0
        for k, t1 in enumerate(self.times):
            n = max(1, int(np.ceil((t1 - t0) / SAMPLE_S - 1e-9)))
            out += [(t0 + (t1 - t0) * s / n, k - 1 + s / n) for s in range(1, n + 1)]
            t0 = t1
        return out


def _motor(j: str) -> str:
    return "LHipYawPitch" if j == "RHipYawPitch" else j


class CartesianControl:
    def __init__(self, bus: MotionBus, joints: JointControl, odometry: Callable[[bool], Sequence[float]]) -> None:
        """``odometry(use_sensors)``: the robot's [x, y, theta] in the world frame (the walk's)."""
        self.bus, self.joints, self._odometry = bus, joints, odometry
        self.model = EffectorModel()
        #: the model's lock: IK and FK calls take turns on it, never the cycle's lock
        self.model_lock = threading.Lock()

    # -- where things are --------------------------------------------------------------------------
    def _posed(self, use_sensors: bool, what: str = "getPosition") -> EffectorModel:
        self.model.set(self.bus.read(what).angles(sensors=bool(use_sensors)))
        return self.model

    def space_from_torso(self, space: Any, use_sensors: bool, what: str) -> np.ndarray:
        """``S_T_torso`` for a NAOqi space, on the model as :meth:`_posed` last set it."""
        if isinstance(space, bool) or space not in SPACES:
            raise BadArgumentsError(f"ALMotion.{what}: space must be 0 (FRAME_TORSO), 1 (FRAME_WORLD) or "
                                    f"2 (FRAME_ROBOT), got {space!r}")
        if space == F.FRAME_TORSO:
            return np.eye(4)
        m, snap = self.model, self.bus.snapshot
        lfoot, rfoot = m.transform("LLeg"), m.transform("RLeg")
        if use_sensors:
            up = imu_vertical(snap.value(K.inertial("AngleX")), snap.value(K.inertial("AngleY")))
        else:  # the commanded model has no inertial unit: the feet are taken flat on the ground
            up = lfoot[:3, 2] + rfoot[:3, 2]
        robot = F.robot_from_torso(lfoot, rfoot, up)
        return robot if space == F.FRAME_ROBOT else F.world_from_robot(self._odometry(bool(use_sensors))) @ robot

    def transform(self, name: Any, space: Any, use_sensors: bool, what: str = "getTransform") -> np.ndarray:
        """An effector's pose, or, as NAOqi's getPosition takes them, a joint's (its body) or a
        sensor's (CameraTop, LFoot/FSR/FrontLeft, ...)."""
        with self.model_lock:
            m = self._posed(use_sensors, what)
            T = m.transform(name) if name in EFFECTORS else \
                m.frame_transform(name) if isinstance(name, str) and name else None
            if T is None:
                raise BadArgumentsError(f"ALMotion.{what}: {name!r} is no effector ({', '.join(EFFECTORS)}), joint "
                                        "or sensor of the model")
            return self.space_from_torso(space, use_sensors, what) @ T

    def get_position(self, name: Any, space: Any, use_sensors: bool) -> list[float]:
        return F.position6d(self.transform(name, space, use_sensors, "getPosition"))

    def get_transform(self, name: Any, space: Any, use_sensors: bool) -> list[float]:
        return F.transform_list(self.transform(name, space, use_sensors))

    def com(self, space: Any, use_sensors: bool) -> list[float]:
        with self.model_lock:
            m = self._posed(use_sensors, "getCOM")
            c = self.space_from_torso(space, use_sensors, "getCOM") @ np.append(m.com(), 1.0)
        return c[:3].tolist()

    # -- commands ------------------------------------------------------------------------------------
    def set_positions(self, names: Any, spaces: Any, targets: Any, fraction: float, masks: Any,
                      what: str = "setPositions", relative: bool = False, nearest: bool | None = None) -> None:
        """Non-blocking: every effector to its target at ``fraction`` of its joints' speed
        (``nearest``: an unreachable target is gone to as near as the chain can, and said; None:
        so for an arm or the head, refused for the torso)."""
        effs = self._names(names, what)
        with self.model_lock:
            paths = self._paths(effs, spaces, [[t] for t in self._each(targets, names, what)],
                                [[1.0]] * len(effs), masks, what, relative)
            short: dict[str, tuple[float, float]] = {}
            angles = self._solve([(p, 0.0) for p in paths], what, nearest=nearest, short=short)
        self._say_short(short, what)
        joints = [j for j in angles if j != "RHipYawPitch"]
        with self.bus.planning():  # booked and sent on one snapshot
            self.joints.set_angles(joints, [angles[j] for j in joints], fraction, True, what)

    def interpolations(self, names: Any, spaces: Any, paths: Any, masks: Any, times: Any,
                       what: str = "positionInterpolations", relative: bool = False) -> None:
        """Blocking: every effector along its targets, each reached at its time [s] from now,
        on the straight Cartesian line between them."""
        effs = self._names(names, what)
        path_l, time_l = [], []
        for e, p, t in zip(effs, self._each(paths, names, what), self._each(times, names, what)):
            p = p if isinstance(p, list) and p and isinstance(p[0], (list, tuple)) else [p]
            t = t if isinstance(t, list) else [t]
            if len(p) != len(t):
                raise BadArgumentsError(f"ALMotion.{what}: {e}: {len(p)} targets but {len(t)} times")
            t = self._finite(t, e, "times", what)
            if any(b <= a for a, b in zip([0.0] + t, t)):
                raise BadArgumentsError(f"ALMotion.{what}: {e}: times must be positive and increasing, got {t}")
            path_l.append(p)
            time_l.append(t)
        short: dict[str, tuple[float, float]] = {}
        with self.model_lock:
            angle_lists, time_lists = self._sample(effs, spaces, path_l, time_l, masks, what, relative, short)
        self._say_short(short, what)
        joints = list(angle_lists)
        self.bus.check_joint_command(what)  # and again when booked, under the service's lock
        self.joints.interpolate(joints, [angle_lists[j] for j in joints], [time_lists[j] for j in joints],
                                True, what, wait=True)

    def _sample(self, effs: list[str], spaces: Any, path_l: list, time_l: list, masks: Any, what: str,
                relative: bool, short: dict[str, tuple[float, float]] | None = None,
                ) -> tuple[dict[str, list[float]], dict[str, list[float]]]:
        """Each effector's path solved at its samples: per joint, the angles and their times
        (``short``: what each effector fell short by, at worst along its path)."""
        plan = self._paths(effs, spaces, path_l, time_l, masks, what, relative)
        owner: dict[str, str] = {}
        for p in plan:
            for j in map(_motor, p.effector.joints):
                if owner.setdefault(j, p.effector.name) != p.effector.name:
                    raise BadArgumentsError(f"ALMotion.{what}: {p.effector.name} and {owner[j]} both move {j}; "
                                            "give them in two calls")
        angle_lists: dict[str, list[float]] = {}
        time_lists: dict[str, list[float]] = {}
        for p in plan:  # one path at a time, each IK point seeded by the one before
            for t, f in p.samples():
                # a real pause between points: other threads of the process (the ones bringing the
                # frames) need the interpreter, and a busy thread's periodic hand-over of it came
                # too rarely for them (frames held back for over 300 ms during a long plan)
                time.sleep(YIELD_S)
                sol = self._solve([(p, f)], what, keep_seed=True, short=short)
                for j in p.effector.joints:
                    if j != "RHipYawPitch":
                        angle_lists.setdefault(j, []).append(sol[j])
                        time_lists.setdefault(j, []).append(t)
        return angle_lists, time_lists

    # -- arguments ------------------------------------------------------------------------------------
    @staticmethod
    def _names(names: Any, what: str) -> list[str]:
        out = [names] if isinstance(names, str) else list(names) if isinstance(names, (list, tuple)) else []
        if not out:
            raise BadArgumentsError(f"ALMotion.{what}: effector names must be a name or a list of names, got {names!r}")
        for n in out:
            effector(n, what)
        if len(set(out)) != len(out):
            raise BadArgumentsError(f"ALMotion.{what}: an effector is named twice in {out}")
        return out

    @classmethod
    def split(cls, names: Any, spaces: Any, targets: Any, masks: Any,
              what: str = "setPositions") -> list[tuple[str, Any, Any, Any]]:
        """A setPositions call as one (effector, space, target, mask) per effector, its lists
        checked as the call itself checks them."""
        effs = cls._names(names, what)
        spaces_l, masks_l = cls._spaces_masks(effs, spaces, masks, what)
        return list(zip(effs, spaces_l, cls._each(targets, names, what), masks_l))

    @staticmethod
    def _spaces_masks(effs: list[str], spaces: Any, masks: Any, what: str) -> tuple[list, list]:
        """One space and one axis mask per effector (a single one serves them all)."""
        spaces_l = list(spaces) if isinstance(spaces, (list, tuple)) else [spaces] * len(effs)
        masks_l = list(masks) if isinstance(masks, (list, tuple)) else [masks] * len(effs)
        if len(spaces_l) != len(effs) or len(masks_l) != len(effs):
            raise BadArgumentsError(f"ALMotion.{what}: {len(effs)} effectors, {len(spaces_l)} spaces and "
                                    f"{len(masks_l)} axis masks")
        return spaces_l, masks_l

    @staticmethod
    def _each(values: Any, names: Any, what: str) -> list:
        """One value per effector: a single name (a string) takes its value bare, as in NAOqi."""
        if isinstance(names, str):
            return [values]
        if not isinstance(values, (list, tuple)) or len(values) != len(names):
            got = len(values) if isinstance(values, (list, tuple)) else "not a list of"
            raise BadArgumentsError(f"ALMotion.{what}: {len(names)} effectors but {got} values (one per effector)")
        return list(values)

    @staticmethod
    def _finite(values: Any, name: str, field: str, what: str) -> list[float]:
        try:
            v = np.asarray(values, float).reshape(-1)
        except (TypeError, ValueError):
            raise BadArgumentsError(f"ALMotion.{what}: {name}: {field} must be numbers, got {values!r}") from None
        if not np.all(np.isfinite(v)):
            raise BadArgumentsError(f"ALMotion.{what}: {name}: {field} must be finite numbers, got {v.tolist()}")
        return v.tolist()

    def _paths(self, effs: list[str], spaces: Any, targets: list, times: list, masks: Any, what: str,
               relative: bool) -> list[Path]:
        spaces_l, masks_l = self._spaces_masks(effs, spaces, masks, what)
        for e, mask in zip(effs, masks_l):
            try:
                mask_rows(mask)
            except ValueError as exc:
                raise BadArgumentsError(f"ALMotion.{what}: {e}: {exc}") from None
        self.bus.check_joint_command(what)
        self._posed(True, what)
        spaces_now = {s: self.space_from_torso(s, True, what) for s in spaces_l}  # where each space is now
        m = self._posed(False, what)  # NAOqi plans on the commanded model
        plan = []
        for e, space, mask, path, t in zip(effs, spaces_l, masks_l, targets, times):
            S = spaces_now[space]
            start_s = S @ m.transform(e)
            poses = [self._pose(e, v, start_s, mask, relative, what) for v in path]
            plan.append(Path(EFFECTORS[e], mask, m.transform(e), [F.inverse(S) @ T for T in poses], t,
                             {s: m.transform(s) for s in ("LLeg", "RLeg")}))
        return plan

    def _pose(self, name: str, value: Any, start: np.ndarray, mask: int, relative: bool, what: str) -> np.ndarray:
        v = np.asarray(self._finite(value, name, "a target", what))
        if v.size == 6:
            # NAOqi adds a Position6D change component by component
            p6 = np.asarray(F.position6d(start)) + v if relative else v
            T = F.transform_of(p6.tolist())
        else:
            try:
                T = F.transform_from_list(v.tolist())
            except ValueError as exc:
                raise BadArgumentsError(f"ALMotion.{what}: {name}: a target is a Position6D (6 numbers) or a "
                                        f"transform (12 or 16): {exc}") from None
            T = T @ start if relative else T
        if name == "Torso" and mask != 63:
            # the torso moves on fixed feet, so it has no free axes: the unselected ones stay
            keep = np.asarray(F.position6d(start))
            T = F.transform_of([p if mask & b else k for p, k, b in zip(F.position6d(T), keep, AXIS_BITS)])
        return T

    # -- solving -------------------------------------------------------------------------------------
    def _solve(self, points: list[tuple[Path, float]], what: str, keep_seed: bool = False,
               nearest: bool | None = None, short: dict[str, tuple[float, float]] | None = None,
               ) -> dict[str, float]:
        """The joint angles that put each path's effector at its pose ``f`` along; from the
        commanded angles, or (``keep_seed``) from the model's last solution. Out of reach:
        refused, or (``nearest``; None: unless the torso moves) the nearest pose, what is left
        noted in ``short`` (the worst of each effector; without ``short`` to say it in, refused)."""
        m = self.model
        if not keep_seed:
            m.set(self.bus.snapshot.angles(sensors=False))
        tasks: list[Task] = []
        for p, f in points:
            T = p.at(f)
            if p.effector.name == "Torso":  # the feet stay: each one's target in the new torso frame
                tasks += [Task(EFFECTORS[s], F.inverse(T) @ foot, 63) for s, foot in p.feet.items()]
            else:
                tasks.append(Task(p.effector, T, p.mask))
        # another seed only when the warm start falls short of the reach tolerance, and never
        # along a path: a path stays on one branch of the arm's solutions (a jump to another
        # would fling a joint at full speed), and is refused where that branch cannot follow
        sol = m.solve(tasks, enough=np.inf if keep_seed else min(REACH_M, REACH_RAD))
        torso = any(p.effector.name == "Torso" for p, _ in points)
        for name, (dp, dr) in sol.left.items():
            if not (dp > REACH_M or dr > REACH_RAD):
                continue
            if (nearest if nearest is not None else not torso) and short is not None:
                was = short.get(name, (0.0, 0.0))  # said by the caller (_say_short), once a call
                short[name] = (max(was[0], dp), max(was[1], dr))
            else:
                raise MotionRefused(f"ALMotion.{what}: {'Torso' if torso else name} cannot reach its target: "
                                    f"{dp:.3f} m and {dr:.2f} rad left on the axes of its mask")
        return sol.angles

    def _say_short(self, short: dict[str, tuple[float, float]], what: str) -> None:
        """Each effector that goes only as near as it can: logged, and an event (NAOqi says
        nothing and moves; a script can hear this)."""
        for name, (dp, dr) in short.items():
            log.warning("ALMotion.%s: %s goes as near as it can: %.3f m and %.2f rad left", what, name, dp, dr)
            self.bus.event(K.EV_CARTESIAN_OUT_OF_REACH, {"method": what, "effector": name,
                                                         "distanceLeft": dp, "angleLeft": dr})
