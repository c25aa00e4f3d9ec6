"""``zenoqi bench walk``: the walk through the four processes, driven as a NAOqi script drives it.

Three parts, each run from the robot placed standing (``bench falls``' rig, sim clock, the
simulator deciding everything):

1. **Speeds**: ``moveToward`` at full speed in each direction for :data:`SPEED_S`; the speed
   the simulator's torso reached over the last 8 s (in the robot's frame when the window
   began), and the error of both odometries (``getRobotPosition(True)``, measured legs, and
   ``(False)``, the commanded feet) over the same window, as a share of the distance walked:
   against the robot frame they report (the simulator's ankles' midpoint), each odometry lined
   up with the world where the robot stood before the walk (``walk_sim.odometry_error``).
2. **Robustness**: scripted velocity sequences, reversals, ``moveTo`` with a turn, ``stopMove``
   in each quarter of a step, and pushes of 0.5 / 1.0 / 1.5 N*s from 8 directions (in the
   robot's frame) while walking; for each, whether the robot stayed up and whether the fall
   manager stayed silent; each push is played again with the fall manager off (did the walk
   alone stay up?).
3. **Getting up** (``--runs``, 0 to skip): ``bench getup``'s seeded falls and one
   ``goToPosture("Stand")`` each.

Prints the tables and draws ``bench_walk.png`` (speeds against the targets, the push grid).
"""
from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from zenoqi.services.motion.walk.engine import MoveConfig

from .harness import ACTING, Rig
from .walk_sim import odometry_error

#: how long each speed run walks [DCM ms], and the window its speed is taken over
SPEED_S = 10.0
WINDOW_FROM_S = 2.0
#: the walk's targets: forward, backward, sideways [m/s], turning [rad/s]
TARGETS = {"forward": 0.25, "backward": 0.1, "left": 0.1, "right": 0.1, "turn left": 0.5, "turn right": 0.5}
DIRECTIONS = {"forward": (1.0, 0.0, 0.0), "backward": (-1.0, 0.0, 0.0), "left": (0.0, 1.0, 0.0),
              "right": (0.0, -1.0, 0.0), "turn left": (0.0, 0.0, 1.0), "turn right": (0.0, 0.0, -1.0)}
PUSHES = (0.5, 1.0, 1.5)
PUSH_DIRECTIONS = tuple(range(0, 360, 45))
#: the walk the pushes hit [m/s forward]
PUSH_WALK = 0.15


def in_frame(start: tuple[float, float, float], end: tuple[float, float, float]) -> np.ndarray:
    """``end`` seen from ``start`` (x, y, yaw): the move in the frame the robot had at the start."""
    c, s = math.cos(start[2]), math.sin(start[2])
    dx, dy = end[0] - start[0], end[1] - start[1]
    return np.array([c * dx + s * dy, -s * dx + c * dy, end[2] - start[2]])  # headings unwrapped


@dataclass
class Case:
    name: str
    kind: str
    act: Callable[[Rig], None]
    seconds: float = 3.0  # after the act, before the verdict


def _walk_and_unwind(rig: Rig, ms: float) -> None:
    rig.wait(ms)
    rig.motion.stopMove()
    rig.wait_for(lambda: not rig.motion.moveIsActive(), 8000)


def _script(steps: list[tuple[float, tuple[float, float, float]]]) -> Callable[[Rig], None]:
    """move() calls, each held for its time [ms], then stopMove."""
    def act(rig: Rig) -> None:
        for ms, v in steps:
            rig.motion.move(*v)
            rig.wait(ms)
        _walk_and_unwind(rig, 0.0)
    return act


def _moveto(x: float, y: float, th: float) -> Callable[[Rig], None]:
    def act(rig: Rig) -> None:
        rig.s.call("ALMotion", "moveTo", x, y, th, _timeout=300)
    return act


def _stop_at(phase: float) -> Callable[[Rig], None]:
    period = MoveConfig().period()

    def act(rig: Rig) -> None:
        rig.motion.moveToward(1.0, 0.0, 0.0)
        _walk_and_unwind(rig, 2500.0 + phase * period * 1000.0)
    return act


def _push(direction: float, impulse: float) -> Callable[[Rig], None]:
    """``direction``: in the robot's frame, clockwise from its front (the simulator's push is
    in the world's: the robot is placed with the heading it had)."""
    def act(rig: Rig) -> None:
        rig.motion.move(PUSH_WALK, 0.0, 0.0)
        rig.wait(2500)
        world = direction - math.degrees(rig.torso_pose[2])
        rig.dcm.injectFault("push", {"direction": math.remainder(world, 360.0), "impulse": impulse})
        _walk_and_unwind(rig, 2500.0)
    return act


def cases() -> list[Case]:
    out = [
        Case("sequence: fwd, back, left+turn, right+fwd", "sequence",
             _script([(2000, (0.2, 0.0, 0.0)), (2000, (-0.1, 0.0, 0.0)), (2000, (0.05, 0.08, 0.3)),
                      (2000, (0.15, -0.06, -0.4))])),
        Case("sequence: start, stop, start again", "sequence",
             _script([(1500, (0.25, 0.0, 0.0)), (600, (0.0, 0.0, 0.0)), (2000, (0.1, 0.05, 0.2))])),
        Case("reversal: full forward -> full backward", "reversal",
             _script([(3000, (1.0, 0.0, 0.0)), (3000, (-1.0, 0.0, 0.0))])),
        Case("reversal: full left -> full right", "reversal",
             _script([(3000, (0.0, 1.0, 0.0)), (3000, (0.0, -1.0, 0.0))])),
        Case("reversal: turn left -> turn right", "reversal",
             _script([(3000, (0.0, 0.0, 1.0)), (3000, (0.0, 0.0, -1.0))])),
        Case("moveTo 0.6 m, 0.3 m left, 90 deg", "moveTo", _moveto(0.6, 0.3, math.pi / 2)),
        Case("moveTo 0.3 m back, 45 deg right", "moveTo", _moveto(-0.3, 0.0, -math.pi / 4)),
    ]
    out += [Case(f"stopMove at {q}/4 of a step", "stop", _stop_at(q / 4)) for q in range(4)]
    out += [Case(f"push {imp} N*s from {d} deg", f"push {imp}", _push(float(d), imp))
            for imp in PUSHES for d in PUSH_DIRECTIONS]
    return out


def _odometries(rig: Rig) -> tuple[list[float], list[float]]:
    return rig.motion.getRobotPosition(True), rig.motion.getRobotPosition(False)


def _follow(rig: Rig, ms: float, every_ms: float = 250.0) -> tuple[list[float], list[float]]:
    """Both odometries after ``ms``, their headings unwrapped (read every ``every_ms``: a turn
    of several radians adds up)."""
    last = [list(o) for o in _odometries(rig)]
    t0 = rig.dcm.getTime()
    while rig.dcm.getTime() < t0 + ms:
        rig.wait(every_ms)
        for keep, now in zip(last, _odometries(rig)):
            keep[2] += math.remainder(now[2] - keep[2], 2 * math.pi)
            keep[0], keep[1] = now[0], now[1]
    return last[0], last[1]


def speeds(rig: Rig) -> list[dict]:
    out = []
    for name, frac in DIRECTIONS.items():
        rig.reset(fall_manager=True)
        # the robot frame (the ankles' midpoint) and both odometries standing: their worlds lined up
        f_start, (s_start, c_start) = rig.feet_pose, _odometries(rig)
        rig.motion.moveToward(*frac)
        rig.wait(WINDOW_FROM_S * 1000.0)
        p0, f0 = rig.torso_pose, rig.feet_pose
        s0, c0, (s1, c1) = *_odometries(rig), _follow(rig, (SPEED_S - WINDOW_FROM_S) * 1000.0)
        p1, f1 = rig.torso_pose, rig.feet_pose
        fell = rig.torso_z < 0.2
        _walk_and_unwind(rig, 0.0)
        rig.wait(1000)
        fell_stopping = not fell and rig.torso_z < 0.2
        true = in_frame(p0, p1)
        turning = name.startswith("turn")
        axis = 2 if turning else (0 if name in ("forward", "backward") else 1)
        dt = SPEED_S - WINDOW_FROM_S
        out.append({"name": name, "fell": fell, "speed": abs(true[axis]) / dt, "true": true,
                    "sensor": odometry_error(f_start, s_start, f0, f1, s0, s1),
                    "planned": odometry_error(f_start, c_start, f0, f1, c0, c1),
                    "silent": ACTING not in rig.first, "fell_stopping": fell_stopping})
        r = out[-1]
        print(
            f"  {name:11s} {'FELL' if fell else ('up, fell stopping' if fell_stopping else 'up'):4s} "
            f"{r['speed']:.3f} {'rad' if turning else 'm'}/s "
            f"(target {TARGETS[name]}) true ({true[0]:+.2f}, {true[1]:+.2f}, {true[2]:+.2f}); odometry error: "
            f"sensor {100 * r['sensor']:.1f} %, commanded {100 * r['planned']:.1f} %",
            file=sys.stderr,
            flush=True,
        )
    return out


def _play(rig: Rig, c: Case, fall_manager: bool) -> tuple[bool, bool, str | None]:
    """(stayed up, the fall manager silent, the refusal if a call was refused)."""
    rig.reset(fall_manager=fall_manager)
    try:
        c.act(rig)
        err = None
    except Exception as exc:  # a refused call is a result
        err = f"{type(exc).__name__}: {exc}"
    rig.wait(c.seconds * 1000.0)
    return rig.torso_z > 0.2 and err is None, ACTING not in rig.first, err


def robustness(rig: Rig) -> list[dict]:
    """Each case with the fall manager on; a push also with it off (``alone``: whether the walk
    alone stays up, so that a reflex on a push the walk would have caught shows)."""
    out = []
    suite = cases()
    for i, c in enumerate(suite, 1):
        up, silent, err = _play(rig, c, True)
        alone = _play(rig, c, False)[0] if c.kind.startswith("push") else None
        out.append({"name": c.name, "kind": c.kind, "up": up, "silent": silent, "error": err, "alone": alone})
        print(f"  [{i}/{len(suite)}] {c.name}: {'up' if up else 'DOWN'}"
              f"{'' if silent else ', the fall manager acted'}{', ' + err if err else ''}"
              + ("" if alone is None else f"; without the fall manager {'up' if alone else 'DOWN'}"),
              file=sys.stderr, flush=True)
    return out


def picture(speed_rows: list[dict], rows: list[dict], path: Path) -> Path:
    from .figures import _save, plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 3.8), layout="constrained",
                               gridspec_kw={"width_ratios": [1.1, 1]})
    names = [r["name"] for r in speed_rows]
    got = [0.0 if r["fell"] else r["speed"] for r in speed_rows]
    x = np.arange(len(names))
    a.bar(x, got, color=["#2e86c1" if g >= TARGETS[n] else "#e67e22" for g, n in zip(got, names)])
    a.scatter(x, [TARGETS[n] for n in names], marker="_", s=900, color="#c0392b", label="target", zorder=3)
    a.set_xticks(x, names, rotation=20)
    a.set_ylabel("speed reached (m/s; rad/s turning)")
    a.set_title("moveToward at full speed, 8 s window")
    a.legend(loc="upper left")
    grid = np.full((len(PUSHES), len(PUSH_DIRECTIONS)), np.nan)
    for r in rows:
        if r["kind"].startswith("push"):
            imp = float(r["kind"].split()[1])
            d = int(r["name"].split("from ")[1].split()[0])
            grid[PUSHES.index(imp), PUSH_DIRECTIONS.index(d)] = 2 if r["up"] and r["silent"] else (1 if r["up"] else 0)
    b.imshow(grid, cmap=plt.matplotlib.colors.ListedColormap(["#c0392b", "#f5b041", "#27ae60"]), vmin=0, vmax=2,
             aspect="auto")
    words = {0: "down", 1: "up*", 2: "up"}
    for (i, j), v in np.ndenumerate(grid):
        if not np.isnan(v):
            b.text(j, i, words[int(v)], ha="center", va="center", color="white", fontsize=9)
    b.set_xticks(np.arange(len(PUSH_DIRECTIONS) + 1) - 0.5, minor=True)
    b.set_yticks(np.arange(len(PUSHES) + 1) - 0.5, minor=True)
    b.grid(which="minor", color="white", linewidth=2)
    b.tick_params(which="minor", length=0)
    b.set_xticks(range(len(PUSH_DIRECTIONS)), [f"{d}" for d in PUSH_DIRECTIONS])
    b.set_yticks(range(len(PUSHES)), [f"{p} N*s" for p in PUSHES])
    b.set_xlabel("push direction (deg: 0 towards the front, 90 towards the right)")
    b.set_title(f"pushed while walking {PUSH_WALK} m/s\n(up*: up, but the fall manager acted)")
    return _save(fig, path)


def bench_walk(runs: int = 10, seed: int = 0, out_dir: str = "out") -> None:
    t_wall = time.monotonic()
    rig = Rig()
    try:
        print("walk: speeds (moveToward at full speed)", file=sys.stderr, flush=True)
        speed_rows = speeds(rig)
        print("walk: robustness", file=sys.stderr, flush=True)
        rows = robustness(rig)
    finally:
        rig.close()
    print(f"walk (four processes, sim clock, {time.monotonic() - t_wall:.0f} s)")
    print(f"{'direction':11s} {'stayed up':>9s} {'speed':>7s} {'target':>6s} {'sensor odom err':>15s} "
          f"{'commanded odom err':>18s} {'fall manager silent':>19s}")
    for r in speed_rows:
        print(f"{r['name']:11s} {'yes' if not r['fell'] else 'NO':>9s} {r['speed']:7.3f} {TARGETS[r['name']]:6.2f} "
              f"{100 * r['sensor']:14.1f}% {100 * r['planned']:17.1f}% {'yes' if r['silent'] else 'no':>19s}")
    print(f"{'case':42s} {'stayed up':>9s} {'fall manager silent':>19s} {'without it, stayed up':>21s}")
    for r in rows:
        print(f"{r['name']:42s} {'yes' if r['up'] else 'NO':>9s} {'yes' if r['silent'] else 'no':>19s} "
              f"{'-' if r['alone'] is None else ('yes' if r['alone'] else 'NO'):>21s}"
              + (f"  ({r['error']})" if r["error"] else ""))
    kinds = sorted({r["kind"] for r in rows}, key=[r["kind"] for r in rows].index)
    print(
        "summary: "
        + ", ".join(
            f"{k} {sum(r['up'] for r in rows if r['kind'] == k)}/{sum(1 for r in rows if r['kind'] == k)} up"
            for k in kinds
        )
        + f"; the fall manager acted on {sum(1 for r in rows if r['up'] and not r['silent'])} of the runs that "
          f"stayed up"
        + f"; pushes the walk alone stayed up from but not with the reflex: "
        f"{sum(1 for r in rows if r['alone'] and not r['up'])}"
    )
    path = picture(speed_rows, rows, Path(out_dir) / "bench_walk.png")
    print(f"picture: {path}")
    if runs > 0:
        from .getup import bench_getup
        bench_getup(runs, seed)
