"""``zenoqi bench sim``: simulator steps per second, real-time factor, cost and size of a DCM frame."""
from __future__ import annotations

import time

from zenoqi.robot_sim.sim import NaoSim
from zenoqi.shared_memory.codec import encode
from zenoqi.shared_memory.frame import Schema, pack_frame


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
    v = s.read_sensors()
    schema = Schema.of(v)
    packed, as_map = encode(pack_frame(1, 0.01, v, schema)), encode({"cycle": 1, "time": 0.01, "values": v})
    t = time.perf_counter()
    for _ in range(500):
        encode(pack_frame(1, 0.01, v, schema))
    print(
        f"sim: a DCM frame on the wire {len(packed)} bytes packed ({len(v)} values), {len(as_map)} bytes as a "
        f"map of NAOqi keys ({len(as_map) / len(packed):.1f}x); packing {(time.perf_counter() - t) / 500 * 1e3:.3f} ms"
    )
