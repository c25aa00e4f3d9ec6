"""``zenoqi bench protect``: the protective movement alone, in one process, fast.

The fall pipeline ALMotion runs, fed every 10 ms frame of the simulated NAO, its commands
played through the DCM's own timelines (``services/dcm/commands.py``), as the DCM would write
them; no processes, no Zenoh, so a push costs well under a second and a change to a sector's
reflex can be scored on dozens of falls. Each push is played with the fall manager and without
(the same seed and noise), and scored on the head: its speed into the floor (downwards, the
moment it first touches; 0 when it never does) and its peak acceleration (the head body's,
from the physics at each 2 ms step). ``bench falls`` scores the same through the processes.
"""
from __future__ import annotations

import math
import sys
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from zenoqi.robot_sim.sim import NaoSim
from zenoqi.services.dcm.commands import Timeline, parse_commands
from zenoqi.services.motion.fall_manager.config import FallManagerConfig
from zenoqi.services.motion.fall_manager.pipeline import FallPipeline
from zenoqi.shared_memory import keys as K

HEAD_BODIES = {"HeadPitch", "HeadYaw"}
NOISE: dict[str, Any] = {"encoder_noise": 0.002, "fsr_noise": 0.02}
#: the pushes: every 22.5 degrees, 3, 4.5 and 6 N*s (46 of the 48 fall with no fall manager)
PUSHES = [(22.5 * d, imp) for d in range(-7, 9) for imp in (3.0, 4.5, 6.0)]


@dataclass
class Landing:
    """How the head met the floor in one played push."""

    fell: bool
    head_speed: float          # m/s downwards at the first head contact; 0 when none
    head_peak_accel: float     # m/s^2, the head body's largest over the run
    decided_ms: float | None   # after the push; None when the fall manager did not act


def _timelines(sim: NaoSim, now_ms: float) -> dict[tuple[str, str], Timeline]:
    """(joint, "Position" or "Hardness") -> its timeline, holding what the robot does now."""
    angles, out = sim.joint_angles(), {}
    for j in K.BODY_JOINTS:
        out[(j, "Position")] = Timeline(float(angles.get(j, 0.0)), now_ms)
        out[(j, "Hardness")] = Timeline(1.0, now_ms)
    return out


def play(direction_deg: float, impulse: float, fm: FallManagerConfig | None, seed: int = 0,
         seconds: float = 2.5) -> Landing:
    """One push from StandInit, ``fm`` acting (None: no fall manager at all)."""
    sim = NaoSim(seed=seed, **NOISE)
    sim.set_posture("StandInit", settle=1.0, stiffness=1.0)
    pipe = FallPipeline(fm) if fm is not None else None
    lines = _timelines(sim, 0.0)
    head = sim.m.body("HeadPitch").id
    sub = max(1, int(round(0.01 / sim.timestep)))
    h = sim.timestep
    prev = [sim.d.xpos[head].copy(), None]  # position, velocity
    speed, peak, decided = None, 0.0, None
    push_at = 500.0
    for k in range(int(seconds * 100)):
        t = k * 10.0
        if t == push_at:
            sim.push(direction_deg, impulse)
        values = sim.read_sensors()
        if pipe is not None:
            out = pipe.step(values, t, "Stand")
            for key, update, raw in out.commands:  # [.../Joint/Position/Actuator/Value, update, points]
                joint, kind = key.split("/")[-4:-2]
                lines[(joint, kind)].add(update, parse_commands(raw, key), t)
            if decided is None and pipe.manager.fall_time_ms is not None:
                decided = pipe.manager.fall_time_ms - push_at
        sim.set_targets({j: lines[(j, "Position")].advance(t) for j in K.BODY_JOINTS})
        sim.set_stiffness({j: min(1.0, max(0.0, lines[(j, "Hardness")].advance(t))) for j in K.BODY_JOINTS})
        for _ in range(sub):  # the head's motion at the physics' own step
            sim.step(h)
            p = sim.d.xpos[head].copy()
            v = (p - prev[0]) / h
            if prev[1] is not None:
                peak = max(peak, float(np.linalg.norm(v - prev[1]) / h))
            prev[:] = [p, v]
            if speed is None and HEAD_BODIES & {b for b, f in sim.floor_contacts().items() if f > 1.0}:
                speed = max(0.0, -float(v[2]))
    return Landing(bool(sim.d.qpos[2] < 0.2), speed or 0.0, peak, decided)


def compare(fm: FallManagerConfig, pushes: list[tuple[float, float]] = PUSHES, seed: int = 0,
            quiet: bool = False) -> dict[str, list[Landing]]:
    """Every push with ``fm`` acting and without a fall manager; prints a line a push."""
    out: dict[str, list[Landing]] = {"on": [], "off": []}
    for i, (d, imp) in enumerate(pushes, 1):
        on, off = play(d, imp, fm, seed), play(d, imp, None, seed)
        out["on"].append(on)
        out["off"].append(off)
        if not quiet:
            print(f"  [{i}/{len(pushes)}] {d:+6.1f} deg {imp:.1f} N*s: head {on.head_speed:.2f} m/s "
                  f"(off {off.head_speed:.2f}), peak {on.head_peak_accel:.0f} m/s^2 (off {off.head_peak_accel:.0f})"
                  + ("" if on.fell else ", on its feet"), file=sys.stderr, flush=True)
    return out


def summary(res: Mapping[str, list[Landing]]) -> str:
    falls = [i for i, off in enumerate(res["off"]) if off.fell]
    med = lambda xs: float(np.median(xs)) if xs else math.nan  # noqa: E731
    on_s, off_s = [res["on"][i].head_speed for i in falls], [res["off"][i].head_speed for i in falls]
    on_a, off_a = [res["on"][i].head_peak_accel for i in falls], [res["off"][i].head_peak_accel for i in falls]
    touched = (
        sum(1 for i in falls if res["on"][i].head_speed > 0),
        sum(1 for i in falls if res["off"][i].head_speed > 0),
    )
    return (f"{len(falls)} falls: head speed into the floor, median {med(on_s):.2f} m/s with the fall manager, "
            f"{med(off_s):.2f} without ({med(on_s) / med(off_s) * 100:.0f} %); the head touched in {touched[0]} "
            f"and {touched[1]}; peak head acceleration, median {med(on_a):.0f} and {med(off_a):.0f} m/s^2")


def per_sector(res: Mapping[str, list[Landing]], pushes: list[tuple[float, float]] = PUSHES) -> list[str]:
    """One line per sector the pushes fell towards (the patent's sectors of the push's
    direction): the falls, the median head speed with and without the fall manager and their
    ratio, and the median peak head acceleration with and without."""
    from zenoqi.services.motion.fall_manager.sectors import sector
    med = lambda xs: float(np.median(xs)) if xs else math.nan  # noqa: E731
    lines = [f"{'sector':8s} {'falls':>6s} {'head on':>8s} {'off':>6s} {'ratio':>6s} {'peak on':>8s} {'off':>6s}"]
    for name in ("Forward", "Right", "Back", "Left"):
        falls = [i for i, off in enumerate(res["off"]) if off.fell and sector(pushes[i][0]) == name]
        on_s, off_s = med([res["on"][i].head_speed for i in falls]), med([res["off"][i].head_speed for i in falls])
        on_a = med([res["on"][i].head_peak_accel for i in falls])
        off_a = med([res["off"][i].head_peak_accel for i in falls])
        lines.append(f"{name:8s} {len(falls):6d} {on_s:8.2f} {off_s:6.2f} {100 * on_s / off_s:5.0f}% "
                     f"{on_a:8.0f} {off_a:6.0f}")
    return lines


def bench_protect(seed: int = 0) -> None:
    print(f"protect: {len(PUSHES)} pushes from StandInit, each with the shipped fall manager and without, "
          f"one process (seed {seed})")
    res = compare(FallManagerConfig(), seed=seed)
    print(summary(res))
    print("per sector of the push (head speed into the floor [m/s], median; peak head acceleration [m/s^2], "
          "median):")
    for line in per_sector(res):
        print(line)
