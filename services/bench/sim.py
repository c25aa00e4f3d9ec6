"""``zenoqi bench sim``: simulator steps per second, real-time factor, cost of a DCM frame."""
from __future__ import annotations

import time

from robot_sim.sim import NaoSim


def bench_sim(seconds: float = 20.0) -> None:
    s = NaoSim()
    s.set_posture("StandInit", settle=0.5)
    n = int(seconds / s.timestep)
    t = time.perf_counter()
    s.step(seconds)
    el = time.perf_counter() - t
    print(f"sim: {n / el:.0f} physics steps/s ({s.timestep * 1e3:.0f} ms step), real-time factor {seconds / el:.1f}")
    t = time.perf_counter()
    for _ in range(500):
        s.read_sensors()
    print(f"sim: read_sensors (one DCM frame) {(time.perf_counter() - t) / 500 * 1e3:.3f} ms")
