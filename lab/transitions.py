"""Transitions played open-loop on the simulator, the way their keyframes were tuned:
``python -m zenoqi.lab.transitions --film SitDown`` renders one as a filmstrip PNG, ``--expect NAME``
prints where each keyframe leaves the robot (what its ``expect`` records), and with no option
the graph's groups and transitions are listed."""
from __future__ import annotations

import argparse
from collections.abc import Callable
from pathlib import Path

import numpy as np

from zenoqi.services.motion.postures.graph import FEET_ALL_KG, Expect, Transition, default_graph, keyframe_trajectory


def run_open_loop(sim, transition: Transition, after: float = 1.0, dt: float = 0.01,
                  on_step: Callable[[object], None] | None = None) -> None:
    """Play ``transition`` on a :class:`zenoqi.robot_sim.sim.NaoSim` as the DCM would (targets
    interpolated linearly between keyframes), then ``after`` seconds more."""
    joints = list(sim.actuators)
    angles, times = keyframe_trajectory(sim.joint_angles(), transition, joints)
    start = sim.joint_angles()
    for step in range(int(round((transition.duration + after) / dt))):
        now = (step + 1) * dt
        sim.set_targets({j: float(np.interp(now, [0.0] + times[i], [start[j]] + angles[i]))
                         for i, j in enumerate(joints)})
        sim.step(dt)
        if on_step is not None:
            on_step(sim)


def film(name: str, out: str, every: float = 0.25) -> Path:
    """Run one transition open-loop in the simulator from its start posture; save a filmstrip."""
    import os
    os.environ.setdefault("MUJOCO_GL", "osmesa")
    from zenoqi.robot_sim.render import Renderer, filmstrip, save_png
    from zenoqi.robot_sim.sim import NaoSim
    g = default_graph()
    t = next((t for t in g.transitions if t.name == name), None)
    if t is None:
        raise SystemExit(f"unknown transition {name!r}; known: {', '.join(x.name for x in g.transitions)}")
    sim = NaoSim()
    sim.set_posture(t.source)
    r = Renderer(sim, 240, 200, azimuth=90, elevation=-5, distance=0.9)
    frames: list = []
    stride = int(round(every / 0.01))

    def grab(s) -> None:
        if round(s.time / 0.01) % stride == 0:
            frames.append(r.render())

    run_open_loop(sim, t, on_step=grab)
    r.close()
    return save_png(filmstrip(frames, columns=8), out)


def expectations(name: str) -> list[Expect]:
    """Play one transition open-loop on the simulator from its start posture; where each
    keyframe leaves the robot (what its ``expect`` records)."""
    from zenoqi.robot_sim.sim import NaoSim
    from zenoqi.shared_memory import keys as K
    t = next((t for t in default_graph().transitions if t.name == name), None)
    if t is None:
        raise SystemExit(f"unknown transition {name!r}")
    sim = NaoSim()
    sim.set_posture(t.source)
    ends = np.cumsum([k.duration for k in t.keyframes])
    out: list[Expect] = []

    def look(s) -> None:
        if len(out) < len(ends) and s.time >= ends[len(out)] - 1e-6:
            v = s.read_sensors()
            kg = v[K.fsr_total("LFoot")] + v[K.fsr_total("RFoot")]
            out.append(
                Expect((round(v[K.inertial("AngleX")], 2), round(v[K.inertial("AngleY")], 2)), kg >= FEET_ALL_KG)
            )

    run_open_loop(sim, t, after=0.0, on_step=look)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--film", metavar="TRANSITION", help="render this transition to a PNG filmstrip")
    ap.add_argument("--expect", metavar="TRANSITION", help="print where each keyframe leaves the robot (its expect)")
    ap.add_argument("--out", default=None, help="PNG path (default out/transition_<name>.png)")
    a = ap.parse_args()
    g = default_graph()
    if a.film:
        print(film(a.film, a.out or f"out/transition_{a.film}.png"))
        return
    if a.expect:
        for i, e in enumerate(expectations(a.expect)):
            print(f"keyframe {i}: expect: {{trunk: [{e.trunk[0]}, {e.trunk[1]}], feet: {str(e.feet).lower()}}}")
        return
    for i, grp in enumerate(g.groups):
        print(f"group {i}: {', '.join(grp)}")
    for t in g.transitions:
        print(f"{t.name}: {t.source} -> {t.target}, {len(t.keyframes)} keyframes, {t.duration:.1f} s")


if __name__ == "__main__":
    main()
