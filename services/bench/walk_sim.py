"""The walk engine on the simulated NAO in one process, timed as through ALMotion and the DCM.

Every 20 ms the engine reads one frame of the simulator's sensors and makes two 10 ms points;
the DCM plays each point in the cycle after the one it was made for (the 10 ms the processes
take), as :mod:`zenoqi.services.motion.walk.controller` and the DCM do. No Zenoh, no services: what
the walk's own tests and its tuning need, many runs a minute. ``bench walk`` measures the walk
through the real processes.

``python -m zenoqi.services.bench.walk_sim`` prints the robustness table the defaults were tuned on;
``--pushes`` the pushes at five moments of the gait; ``--set NAME=VALUE`` changes a setting.
"""
from __future__ import annotations

import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from zenoqi.robot_sim.description.postures import get
from zenoqi.robot_sim.sim import NaoSim, rpy_from_quat
from zenoqi.services.motion.fall_manager.kinematics import Kinematics
from zenoqi.services.motion.walk.engine import WalkEngine
from zenoqi.services.motion.walk.feedback import Sensed
from zenoqi.services.motion.walk.move_config import MoveConfig
from zenoqi.services.motion.walk.odometry import LegOdometry, support_foot
from zenoqi.shared_memory import keys as K

#: the sensor noise of ``bench falls``' and ``bench walk``'s robot
NOISE: dict[str, Any] = {"encoder_noise": 0.002, "fsr_noise": 0.02}
#: the torso below this height [m] is a fall (standing: about 0.33)
FALLEN_Z = 0.25
#: the robot placed in StandInit rocks on its compliant joints for about 1.5 s: a walk started
#: sooner begins from a tilt it will not have again (0.134 rad at 1 s, 0.161 at rest), unlike
#: through the processes, where the robot has stood a while when ``move`` comes
START_SETTLE_S = 3.0


@dataclass
class Run:
    """What a walk did: when it fell (None: it did not), the torso's track, one row per
    10 ms: (time [s], x, y, heading unwrapped, then the ankles' midpoint x, y) in the world, and
    the sensor odometry's, one row per 20 ms cycle while walking (time, x, y, heading unwrapped:
    ALMotion's :class:`.odometry.LegOdometry` on the frame)."""
    fell: float | None
    track: np.ndarray
    engine: WalkEngine = field(repr=False)
    odometry: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)), repr=False)

    def move(self, t0: float, t1: float, of: str = "torso") -> np.ndarray:
        """(x, y, turn) from t0 to t1 in the frame the robot had at t0: of the torso, or of the
        sensor odometry ("odometry")."""
        tr = self.odometry if of == "odometry" else self.track
        a, b = _at(tr, t0), _at(tr, t1)
        c, s = math.cos(a[3]), math.sin(a[3])
        d = b[1:3] - a[1:3]
        return np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1], b[3] - a[3]])

    def speed(self, t0: float, t1: float, axis: int) -> float:
        """Mean speed over [t0, t1] along the robot's x (0), y (1) at t0, or turning (2)."""
        return float(self.move(t0, t1)[axis] / (t1 - t0))

    def odometry_error(self, t0: float, t1: float) -> float:
        """The sensor odometry's error over [t0, t1] as a share of the distance walked (of the
        turn when it turned more than it walked, at 1 rad a metre): :func:`odometry_error` on
        the ankles' midpoint (the robot frame) and the odometry, aligned where the walk began."""
        truth = self.track[:, [0, 4, 5, 3]]
        return odometry_error(truth[0, 1:], self.odometry[0, 1:], _at(truth, t0)[1:], _at(truth, t1)[1:],
                              _at(self.odometry, t0)[1:], _at(self.odometry, t1)[1:])


def _at(track: np.ndarray, t: float) -> np.ndarray:
    """The row of ``track`` (time first) at ``t``, or its last."""
    return track[min(len(track) - 1, int(np.searchsorted(track[:, 0], t)))]


def odometry_error(true_start, odo_start, true0, true1, odo0, odo1) -> float:
    """How far the odometry's move from ``odo0`` to ``odo1`` (x, y, heading unwrapped) is from
    the true one, ``true0`` to ``true1``, over the true distance (the heading's error over the
    true turn when the robot turned more radians than it walked metres). The two worlds are
    aligned where the walk began (``true_start``, ``odo_start``: the robot standing, as a user
    lines the odometry up with the room), so a heading the odometry lost before the window
    counts too."""
    true0, true1, odo0, odo1 = (np.asarray(p, float) for p in (true0, true1, odo0, odo1))
    t, o = true1 - true0, odo1 - odo0
    if abs(t[2]) > np.hypot(*t[:2]):
        return float(abs(o[2] - t[2]) / abs(t[2]))
    a = float(true_start[2] - odo_start[2])
    c, s = math.cos(a), math.sin(a)
    o_world = np.array([c * o[0] - s * o[1], s * o[0] + c * o[1]])
    return float(np.hypot(*(o_world - t[:2])) / max(1e-6, np.hypot(*t[:2])))


def walk(cfg: MoveConfig | None, schedule: list[tuple[float, tuple[float, float, float]]],
         pushes: Sequence[tuple[float, float, float]] = (), seed: int = 1, settle: float = 2.5,
         noise: dict[str, Any] | None = None) -> Run:
    """From StandInit, the velocities of ``schedule`` ((time [s], (vx, vy, vtheta)), the last
    one's time ends the walk's commands) and ``pushes`` ((time [s], direction [deg], impulse
    [N*s])); runs ``settle`` s past the last command, or until the robot falls. ``noise``:
    NaoSim's encoder_noise and fsr_noise (``NOISE``: what ``bench falls``' robot has)."""
    sim = NaoSim(seed=seed, **(noise or {}))
    sim.set_posture("StandInit", settle=START_SETTLE_S, stiffness=1.0)
    eng = WalkEngine(cfg or MoveConfig())
    start = dict(get("StandInit").angles)
    eng.start(start)
    held, nxt = start, start
    todo, kicks = sorted(schedule), sorted(pushes)
    last = rpy_from_quat(sim.d.xquat[sim.torso])[2]
    track, turned = [], last
    kin, odo, odo_track = Kinematics(), LegOdometry(np.zeros(3)), []
    for k in range(int((todo[-1][0] + settle) / 0.01)):
        t = k * 0.01
        while todo and todo[0][0] <= t + 1e-9:
            eng.set_velocity(np.array(todo.pop(0)[1], float))
        while kicks and kicks[0][0] <= t + 1e-9:
            _, d, imp = kicks.pop(0)
            sim.push(d, imp)
        if k % 2 == 0:  # ALMotion's cycle: one frame, two points
            values = sim.read_sensors()
            sensed = Sensed.from_values(values.__getitem__)
            if eng.active:
                odo_track.append((t, *_odometry(kin, odo, values)))
            first = eng.advance(sensed) if eng.active else held
            second = eng.advance(sensed) if eng.active else first
            sim.set_targets(held)
            held, nxt = second, first
        else:
            sim.set_targets(nxt)
        sim.step(0.01)
        yaw = rpy_from_quat(sim.d.xquat[sim.torso])[2]
        turned += math.remainder(yaw - last, 2 * math.pi)
        last = yaw
        mid = (sim.d.xpos[sim.foot_body["LFoot"]][:2] + sim.d.xpos[sim.foot_body["RFoot"]][:2]) / 2
        track.append((t + 0.01, *sim.d.xpos[sim.torso][:2], turned, *mid))
        if sim.d.xpos[sim.torso][2] < FALLEN_Z:
            return Run(t, np.array(track), eng, _unwrapped(odo_track))
    return Run(None, np.array(track), eng, _unwrapped(odo_track))


def _odometry(kin: Kinematics, odo: LegOdometry, values: dict) -> np.ndarray:
    """ALMotion's sensor odometry on one frame (the controller's ``_measure``)."""
    kin.update_from_frame(values)
    ankles = {f: kin.placement(f"{f[0]}AnkleRoll") for f in K.FEET}
    return odo.update(ankles, values[K.inertial("AngleX")], values[K.inertial("AngleY")], values[K.inertial("AngleZ")],
                      support_foot(odo.support, {f: values[K.fsr_total(f)] for f in K.FEET}))


def _unwrapped(rows: list) -> np.ndarray:
    out = np.array(rows, float).reshape(-1, 4)
    if len(out):
        out[:, 3] = np.unwrap(out[:, 3])
    return out


#: the directions at full speed (about the move config's fastest; the footsteps are clipped to
#: it) [m/s, m/s, rad/s], and the axis each is measured on
DIRECTIONS = {"forward": (0.3, 0, 0, 0), "backward": (-0.18, 0, 0, 0), "left": (0, 0.16, 0, 1),
              "right": (0, -0.16, 0, 1), "turn left": (0, 0, 0.95, 2), "turn right": (0, 0, -0.95, 2)}
LEVELS = (0.25, 0.5, 0.75, 1.0)
#: a scripted sequence: reversals, a combined move, a stop and a restart
SEQUENCE = [(0, (0.3, 0, 0)), (2.0, (-0.2, 0, 0)), (4.0, (0.1, 0.15, 0.4)), (6.0, (0.2, -0.1, -0.5)),
            (7.5, (0, 0, 0)), (8.3, (0.25, 0, 0)), (9.0, (0, 0, 0)), (10.5, (0, 0, 0))]


def robustness(cfg: MoveConfig | None = None, seconds: float = 7.0, out=sys.stdout) -> dict:
    """Each direction at a quarter, half, three quarters and all of full speed for ``seconds``
    (the speed over its last 5 s), the sequence, and 1 N*s pushes from 8 directions while
    walking 0.15 m/s forward: what the defaults were tuned on."""
    res: dict = {}
    for name, (*v, axis) in DIRECTIONS.items():
        row = []
        for lv in LEVELS:
            r = walk(cfg, [(0.0, tuple(lv * np.array(v))), (seconds, (0, 0, 0))])
            row.append(None if r.fell is not None else r.speed(2.0, seconds, axis))
        res[name] = row
        print(f"{name:10s} " + " ".join("  fell " if s is None else f"{s:+.3f}" for s in row), file=out, flush=True)
    res["sequence"] = walk(cfg, SEQUENCE).fell is None
    res["pushes"] = [walk(cfg, [(0.0, (0.15, 0, 0)), (6.0, (0, 0, 0))], [(3.0, float(d), 1.0)]).fell is None
                     for d in range(0, 360, 45)]
    print(f"sequence {'up' if res['sequence'] else 'FELL'}; 1 N*s pushes while walking: "
          f"{sum(res['pushes'])}/8 up", file=out, flush=True)
    return res


#: pushes at these moments of the walk [s after move] (0.1 s apart: the phases of a step)
PUSH_MOMENTS = (2.5, 2.6, 2.7, 2.8, 2.9)


def pushes_over_phases(cfg: MoveConfig | None, impulse: float, out=sys.stdout) -> list[str]:
    """``impulse`` [N*s] from 8 directions (the world's; the walk keeps its heading) at each of
    :data:`PUSH_MOMENTS` while walking 0.15 m/s, then ``stopMove`` 2.5 s later; each outcome
    ``"."`` (up and stopped), ``"F"`` (fell) or ``"A"`` (up, but still stepping 4 s after the
    stop), one string per direction."""
    rows = []
    for d in range(0, 360, 45):
        row = ""
        for t in PUSH_MOMENTS:
            r = walk(cfg, [(0.0, (0.15, 0, 0)), (t + 2.5, (0, 0, 0))], [(t, float(d), impulse)], settle=4.0,
                     noise=NOISE)
            row += "F" if r.fell is not None else ("A" if r.engine.active else ".")
        rows.append(row)
    up = sum(row.count(".") for row in rows)
    print(f"{impulse} N*s, by direction (deg) and moment: "
          + " ".join(f"{d}:{row}" for d, row in zip(range(0, 360, 45), rows)) + f"  {up}/{5 * len(rows)} up",
          file=out, flush=True)
    return rows


def main(argv: list[str] | None = None) -> None:
    import argparse
    p = argparse.ArgumentParser(prog="python -m zenoqi.services.bench.walk_sim", description=__doc__.splitlines()[0])
    p.add_argument("--pushes", action="store_true", help="pushes of 0.5, 1.0, 1.5 N*s at 5 moments of the gait "
                                                          "instead of the tuning table")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="a move config setting for this run (repeatable), e.g. --set gyro_hip_roll_gain=0.1")
    args = p.parse_args(argv)
    changes = {}
    for item in args.set:
        name, _, value = item.partition("=")
        changes[name] = value
    try:
        cfg = MoveConfig(**{**MoveConfig().model_dump(), **changes})
    except ValueError as exc:  # pydantic's ValidationError: names the setting and what is wrong
        p.error(f"--set: {exc}")
    if args.pushes:
        for imp in (0.5, 1.0, 1.5):
            pushes_over_phases(cfg, imp)
        return
    print(f"speeds reached at {', '.join(f'{lv:g}' for lv in LEVELS)} of full speed (m/s; rad/s turning):")
    robustness(cfg)


if __name__ == "__main__":
    main()
