"""ALMotion's command builder: joint targets in, NAOqi DCM timed commands out (pure).

Every motion of ALMotion reaches the robot as ``DCM.set`` commands on the actuator topic:
``[actuator, "ClearAll", [[value, time_ms], ...]]`` (the form is
:func:`zenoqi.shared_memory.keys.dcm_command`). ``ClearAll`` drops what was pending on that actuator,
so the newest command of a joint always wins at the DCM; which task may send it is the task
arbiter's business (``tasks.py``), not this module's.

The checks of NAOqi's joint methods live here too, so that an RPC is validation-free: every
angle finite, times positive and increasing, targets clamped to the joint's range, and no
segment faster than the joint's maximum speed.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from zenoqi.robot_sim.description.table import joint_limits
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import BadArgumentsError

Points = list[list[float]]


def as_list(x: Any) -> list:
    return list(x) if isinstance(x, (list, tuple)) else [x]


def stiffness(joints: Sequence[str], value: float, t_ms: float) -> list[list]:
    """These joints' hardness to ``value`` at ``t_ms``, pending ones dropped."""
    return [K.hardness_command(j, [[value, t_ms]]) for j in joints]


def ramp(targets: Mapping[str, float], t0_ms: float, t1_ms: float, current: Mapping[str, float]) -> list[list]:
    """Each joint from its current angle at ``t0_ms`` to its target at ``t1_ms``."""
    return [K.position_command(j, [[current.get(j, v), t0_ms], [v, t1_ms]]) for j, v in targets.items()]


def hold(angles: Mapping[str, float], t_ms: float) -> list[list]:
    """Each joint held at its angle from ``t_ms`` on (pending commands dropped)."""
    return [K.position_command(j, [[a, t_ms]]) for j, a in angles.items()]


def trajectories(points: Mapping[str, Points]) -> list[list]:
    """One position command per joint through its ``[[angle, time_ms], ...]``."""
    return [K.position_command(j, p) for j, p in points.items()]


class JointLimits:
    """Range and maximum speed of every joint and hand (the robot description's table)."""

    def __init__(self) -> None:
        table = joint_limits()
        self.range = {j: (lo, hi) for j, (lo, hi, _v, _t) in table.items()}
        self.speed = {j: v for j, (_lo, _hi, v, _t) in table.items()}
        self.torque = {j: t for j, (_lo, _hi, _v, t) in table.items()}

    def clamp(self, joint: str, angle: float) -> float:
        lo, hi = self.range["LHipYawPitch" if joint == "RHipYawPitch" else joint]
        return float(min(max(angle, lo), hi))

    def duration(self, joint: str, start: float, target: float, fraction: float) -> float:
        """Seconds to go from ``start`` to ``target`` at ``fraction`` of the joint's speed."""
        return abs(target - start) / (self.speed[joint] * fraction)


def finite(values: Sequence[Any], what: str, name: str) -> list[float]:
    """``values`` as floats, refusing anything that is not a finite number (NaN, inf, text)."""
    out = []
    for v in values:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise BadArgumentsError(f"ALMotion.{what}: {name} must be finite numbers, got {v!r}")
        out.append(float(v))
    return out


def interpolation(limits: JointLimits, joints: Sequence[str], angle_lists: Sequence[Any],
                  time_lists: Sequence[Any], absolute: bool, current: Mapping[str, float],
                  now_ms: float, what: str) -> tuple[list[list], float]:
    """NAOqi's angleInterpolation as DCM commands: each joint from its current angle through
    its (absolute or relative) angles at its times [s after ``now_ms``]. Returns the commands
    and the end time [DCM ms]; raises :class:`BadArgumentsError` naming the joint at fault."""
    if len(angle_lists) != len(joints) or len(time_lists) != len(joints):
        raise BadArgumentsError(f"ALMotion.{what}: {len(joints)} joints need as many angle and time lists")
    cmds, end = [], now_ms
    for j, angles, times in zip(joints, angle_lists, time_lists):
        angles = finite(as_list(angles), what, f"angles of {j}")
        times = finite(as_list(times), what, f"times of {j}")
        if len(angles) != len(times) or not angles:
            raise BadArgumentsError(f"ALMotion.{what}: {j} has {len(angles)} angles for {len(times)} times")
        if any(b <= a for a, b in zip([0.0] + times, times)):
            raise BadArgumentsError(f"ALMotion.{what}: times of {j} must be positive and increasing, got {times}")
        prev, prev_t, pts = current[j], 0.0, [[current[j], now_ms]]
        for a, tt in zip(angles, times):
            target = limits.clamp(j, a if absolute else prev + a)
            need = abs(target - prev) / (tt - prev_t)
            if need > limits.speed[j] * 1.0001:
                raise BadArgumentsError(f"ALMotion.{what}: {j} would move at {need:.2f} rad/s, over its "
                                        f"limit of {limits.speed[j]:.2f} rad/s (segment ending at {tt} s)")
            pts.append([target, now_ms + tt * 1000.0])
            prev, prev_t = target, tt
        cmds.append(K.position_command(j, pts))
        end = max(end, now_ms + times[-1] * 1000.0)
    return cmds, end


#: points per Bezier segment sent to the DCM, which interpolates linearly between them
BEZIER_POINTS = 8


def bezier(joints: Sequence[str], time_lists: Sequence[Any], control_points: Sequence[Any],
           current: Mapping[str, float], what: str = "angleInterpolationBezier") -> tuple[list, list]:
    r"""NAOqi's angleInterpolationBezier as the angle and time lists of an interpolation.

    Each key is ``[angle, [type, dTime, dAngle], [type, dTime, dAngle]]`` (Choregraphe's
    timeline form: the handles before and after it, in seconds and radians from the key). The
    segment from key :math:`k-1` (or the current angle at 0 s) to key :math:`k` is the cubic
    Bezier through :math:`P_0`, :math:`P_0 + h^{out}_{k-1}`, :math:`P_3 + h^{in}_k`, :math:`P_3`
    in the (time, angle) plane, sampled at ``BEZIER_POINTS`` points.
    """
    if len(time_lists) != len(joints) or len(control_points) != len(joints):
        raise BadArgumentsError(f"ALMotion.{what}: {len(joints)} joints need as many time and control-point lists")
    angle_out, time_out = [], []
    for j, times, keys in zip(joints, time_lists, control_points):
        times = finite(as_list(times), what, f"times of {j}")
        keys = as_list(keys)
        if len(keys) != len(times) or not keys:
            raise BadArgumentsError(f"ALMotion.{what}: {j} has {len(keys)} control points for {len(times)} times")
        if any(b <= a for a, b in zip([0.0] + times, times)):
            raise BadArgumentsError(f"ALMotion.{what}: times of {j} must be positive and increasing, got {times}")
        parsed = []
        for k in keys:
            flat = [0, 0.0, 0.0]
            if isinstance(k, (int, float)) and not isinstance(k, bool):
                k = [k, flat, flat]  # an angle alone: flat handles
            try:
                if len(k) != 3 or len(k[1]) != 3 or len(k[2]) != 3:
                    raise TypeError
                vals = finite([k[0], k[1][1], k[1][2], k[2][1], k[2][2]], what, f"control points of {j}")
            except (TypeError, IndexError):
                raise BadArgumentsError(f"ALMotion.{what}: a control point of {j} is [angle, [type, dTime, dAngle], "
                                        f"[type, dTime, dAngle]], got {k!r}") from None
            parsed.append(vals)
        p0, h0 = (0.0, float(current[j])), (0.0, 0.0)
        angles: list[float] = []
        ts: list[float] = []
        for t, (a, in_dt, in_da, out_dt, out_da) in zip(times, parsed):
            p3 = (t, a)
            c1 = (p0[0] + h0[0], p0[1] + h0[1])
            c2 = (p3[0] + in_dt, p3[1] + in_da)
            for i in range(1, BEZIER_POINTS + 1):
                u = i / BEZIER_POINTS
                w = ((1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u * u * (1 - u), u ** 3)
                tt = w[0] * p0[0] + w[1] * c1[0] + w[2] * c2[0] + w[3] * p3[0]
                if ts and tt <= ts[-1]:  # a handle that bends time backwards: keep time moving
                    tt = ts[-1] + 1e-4
                ts.append(tt)
                angles.append(w[0] * p0[1] + w[1] * c1[1] + w[2] * c2[1] + w[3] * p3[1])
            p0, h0 = p3, (out_dt, out_da)
        angle_out.append(angles)
        time_out.append(ts)
    return angle_out, time_out


def at_speed(limits: JointLimits, joints: Sequence[str], targets: Sequence[float], fraction: float,
             current: Mapping[str, float], min_s: float) -> tuple[list[list[float]], list[list[float]]]:
    """setAngles' plan: each joint to its (clamped) target at ``fraction`` of its maximum speed,
    taking at least ``min_s``; the angle and time lists of an interpolation."""
    angles, times = [], []
    for j, a in zip(joints, targets):
        tgt = limits.clamp(j, a)
        angles.append([tgt])
        times.append([max(limits.duration(j, current[j], tgt, fraction), min_s)])
    return angles, times


def stiffness_interpolation(joints: Sequence[str], stiffness_lists: Sequence[Sequence[float]],
                            time_lists: Sequence[Sequence[float]], current: Mapping[str, float],
                            now_ms: float) -> tuple[list[list], float]:
    """NAOqi's stiffnessInterpolation as DCM commands, and its end time [DCM ms]."""
    if len(stiffness_lists) != len(joints) or len(time_lists) != len(joints):
        raise BadArgumentsError(f"ALMotion.stiffnessInterpolation: {len(joints)} joints need as many lists")
    cmds, end = [], now_ms
    for j, ss, ts in zip(joints, stiffness_lists, time_lists):
        ss = finite(as_list(ss), "stiffnessInterpolation", f"stiffnesses of {j}")
        ts = finite(as_list(ts), "stiffnessInterpolation", f"times of {j}")
        if (
            not ss
            or len(ss) != len(ts)
            or any(not 0 <= s <= 1 for s in ss)
            or any(b <= a for a, b in zip([0.0] + ts, ts))
        ):
            raise BadArgumentsError(f"ALMotion.stiffnessInterpolation: {j}: stiffnesses in [0, 1] and "
                                    f"increasing positive times, as many of each and at least one "
                                    f"(got {len(ss)} stiffnesses, {len(ts)} times)")
        cmds.append(K.hardness_command(j, [[current[j], now_ms]] + [[s, now_ms + t * 1000.0] for s, t in zip(ss, ts)]))
        end = max(end, now_ms + ts[-1] * 1000.0)
    return cmds, end
