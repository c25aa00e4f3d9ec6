"""``zenoqi bench getup``: ``goToPosture("Stand")`` from where seeded falls leave the robot.

Each run pushes the standing, awake robot over with the fall manager acting (a seeded direction
and impulse, and now and then a push while it walks), lets it settle, notes how it lies (the
trunk's angles and ALRobotPose's pose), then asks for Stand as a NAOqi script would, once. It
has stood up when the simulator's torso is back at standing height and ALRobotPose says Stand.
The four processes under the sim clock (``bench falls``' rig), the simulator deciding
everything.
"""
from __future__ import annotations

import math
import random
import sys
import time
from collections import Counter

from zenoqi.shared_memory import keys as K

from .harness import Rig

#: the torso over the floor [m] above which the robot stands (standing: about 0.33)
STANDING_Z = 0.28
#: how long a get-up may take, DCM time [ms] (three tries of the longest one)
GETUP_MS = 60000.0


def seeded_falls(n: int, seed: int) -> list[tuple[float, float, bool]]:
    """``n`` (direction [deg], impulse [N*s], while walking) that fell the robot."""
    rng = random.Random(seed)
    return [(rng.uniform(-180.0, 180.0), rng.uniform(4.5, 8.0), rng.random() < 0.2) for _ in range(n)]


def trunk(rig: Rig) -> tuple[float, float]:
    return rig.values.get(K.inertial("AngleX"), 0.0), rig.values.get(K.inertial("AngleY"), 0.0)


def lying(ax: float, ay: float) -> str:
    """How the trunk lies, in words: which of its axes points most nearly down (the inertial
    unit's roll ``ax`` and pitch ``ay``; pitch forward is positive)."""
    down = {"belly": math.sin(ay), "back": -math.sin(ay),  # the trunk's x axis (forward): -sin(pitch) up
            "left side": -math.sin(ax) * math.cos(ay), "right side": math.sin(ax) * math.cos(ay),
            "feet": math.cos(ax) * math.cos(ay)}
    return max(down, key=lambda side: down[side])


def one(rig: Rig, direction: float, impulse: float, walking: bool) -> dict:
    rig.reset(fall_manager=True)
    if walking:
        rig.motion.move(0.1, 0.0, 0.0)
        rig.wait(1200)
    rig.dcm.injectFault("push", {"direction": direction, "impulse": impulse})
    rig.wait(3000)
    ax, ay = trunk(rig)
    out = {"direction": direction, "impulse": impulse, "walking": walking, "fell": rig.torso_z < 0.2,
           "lies": lying(ax, ay), "pose": rig.pose.getPosture(), "ok": False, "answer": None, "ms": None}
    if not out["fell"]:
        return out
    t0 = rig.dcm.getTime()
    try:
        out["answer"] = rig.s.call("ALMotion", "goToPosture", "Stand", 0.8, _timeout=GETUP_MS / 1000.0 * 3)
    except Exception as exc:
        out["answer"] = f"{type(exc).__name__}: {exc}"
    out["ms"] = rig.dcm.getTime() - t0
    rig.wait(1000)
    out["end_pose"] = rig.pose.getPosture()
    out["ok"] = rig.torso_z > STANDING_Z and out["end_pose"] == "Stand"
    return out


def bench_getup(n: int = 40, seed: int = 0) -> None:
    rig = Rig()
    results = []
    t_wall = time.monotonic()
    try:
        for i, (d, imp, walking) in enumerate(seeded_falls(n, seed), 1):
            r = one(rig, d, imp, walking)
            results.append(r)
            print(f"  [{i}/{n}] push {d:+6.1f} deg {imp:.1f} N*s{' walking' if walking else ''}: "
                  + (f"lies on its {r['lies']} ({r['pose']}); goToPosture -> {r['answer']} in {r['ms'] / 1000:.1f} s; "
                     f"{'STANDS' if r['ok'] else 'not standing (' + str(r.get('end_pose')) + ')'}"
                     if r["fell"] else "did not fall"), file=sys.stderr, flush=True)
    finally:
        rig.close()
    fallen = [r for r in results if r["fell"]]
    ok = [r for r in fallen if r["ok"]]
    print(f"getup ({n} seeded pushes, seed {seed}, sim clock, {time.monotonic() - t_wall:.0f} s): "
          f"{len(fallen)} fell; goToPosture('Stand') stood the robot up in {len(ok)} of {len(fallen)} "
          f"({100.0 * len(ok) / max(1, len(fallen)):.0f} %)")
    print(f"{'lying on':12s} {'runs':>5s} {'stood up':>9s} {'time p50':>9s}")
    for where, count in sorted(Counter(r["lies"] for r in fallen).items()):
        mine = [r for r in fallen if r["lies"] == where]
        good = [r["ms"] for r in mine if r["ok"]]
        p50 = f"{sorted(good)[len(good) // 2] / 1000:.1f} s" if good else "-"
        print(f"{where:12s} {count:5d} {len(good):9d} {p50:>9s}")
    for r in fallen:
        if not r["ok"]:
            print(f"  not standing: push {r['direction']:+.1f} deg {r['impulse']:.1f} N*s, lay on its {r['lies']} "
                  f"({r['pose']}), goToPosture -> {r['answer']}, ended {r.get('end_pose')}")
