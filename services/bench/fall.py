"""``zenoqi bench fall``: the fall manager's cycle cost; virtual polygon vs prior art vs tilt vs XCoM on 24
pushes (no processes)."""

from __future__ import annotations

import time

import numpy as np

from zenoqi.robot_sim.sim import NaoSim
from zenoqi.services.motion.fall_manager.config import FallManagerConfig
from zenoqi.services.motion.fall_manager.pipeline import FallPipeline
from zenoqi.services.motion.fall_manager.sectors import sector

from .rig import pct


def _fall_run(direction: float, impulse: float, seed: int, pipe, record: list | None = None) -> dict:
    """One push on the simulated robot with the fall pipeline in shadow mode (no reflex applied);
    ``record`` collects the 20 ms frames the pipeline saw (to time it alone afterwards)."""
    sim = NaoSim(seed=seed, encoder_noise=0.002, fsr_noise=0.02)
    sim.set_posture("StandInit")
    first: dict[str, tuple[float, float]] = {}
    impact = None
    for k in range(300):
        if k == 50:
            sim.push(direction, impulse)
        v = sim.read_sensors()
        if k % 2 == 0:
            obs = pipe.observe(v, k * 10.0, "Stand")
            decisions = {n: d.decide(obs) for n, d in pipe.manager.detectors.items()}
            if record is not None:
                record.append(v)
            for n, d in decisions.items():
                if d.falling and n not in first:
                    first[n] = (k * 10.0, d.direction)
        if impact is None and set(b for b, f in sim.floor_contacts().items() if f > 1.0) - {"LAnkleRoll", "RAnkleRoll"}:
            impact = k * 10.0
        sim.step(0.01)
    return {"first": first, "impact": impact, "fell": sim.d.qpos[2] < 0.2}


def bench_fall() -> None:
    """Fall-manager cycle cost, and the three detectors side by side on the same pushes."""
    frames: list[dict] = []
    rows = []
    directions = [0, 45, 90, 135, 180, -135, -90, -45]
    impulses = [1.5, 3.0, 6.0]
    n = len(directions) * len(impulses)
    for i, (d, imp) in enumerate((d, imp) for d in directions for imp in impulses):
        pipe = FallPipeline(FallManagerConfig())
        r = _fall_run(d, imp, seed=i, pipe=pipe, record=frames)
        rows.append((d, imp, r))
        print(f"  [{i + 1}/{n}] push {d:+4d} deg {imp:.1f} N*s: {'fell' if r['fell'] else 'stood'}", flush=True)
    # the cycle alone, as ALMotion runs it (no physics in between to evict the caches)
    pipe = FallPipeline(FallManagerConfig())
    costs = []
    for k, v in enumerate(frames):
        t0 = time.perf_counter()
        obs = pipe.observe(v, k * 20.0, "Stand")
        for detector in pipe.manager.detectors.values():
            detector.decide(obs)
        costs.append(time.perf_counter() - t0)
    print(f"fall manager cycle (FK + CoM + contacts + polygons + 4 detectors) on the {len(costs)} frames "
          f"of the runs: {pct(costs)}")
    print("detector    falls caught  lead before impact (median)  right sector  false alarms (pushes survived)")
    for det in ("virtual", "prior_art", "tilt", "xcom"):
        falls = [(d, r) for d, _, r in rows if r["fell"]]
        stood = [r for _, _, r in rows if not r["fell"]]
        caught = [
            (d, r) for d, r in falls if det in r["first"] and (r["impact"] is None or r["first"][det][0] < r["impact"])
        ]
        leads = [r["impact"] - r["first"][det][0] for _, r in caught if r["impact"] is not None]
        want = lambda d: sector(d)  # noqa: E731
        right = sum(1 for d, r in caught if sector(r["first"][det][1]) == want(d))
        false = sum(1 for r in stood if det in r["first"])
        print(
            f"{det:10s}  {len(caught):2d}/{len(falls):2d}         {np.median(leads) if leads else float('nan'):6.0f} ms"
            f"                    {right:2d}/{len(caught):2d}         {false}/{len(stood)}"
        )
