"""``zenoqi bench dcm`` (the DCM's cycle, wall clock) and ``zenoqi bench set`` (client -> backend write)."""
from __future__ import annotations

import random
import sys
import time

from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.codec import encode

from .rig import pct, progress, stack


def bench_dcm(seconds: float = 60.0) -> None:
    """ALMemory + DCM (MuJoCo backend) as processes in the wall clock; the DCM's own statistics."""
    with stack(["ALMemory", "DCM"], "wall") as st:
        m = st.session.service("ALMemory")
        progress("dcm", seconds)
        stats = {k: m.getData(K.cycle_stats("DCM", k)) for k in
              ("Count", "Overruns", "Skipped", "JitterP50Ms", "JitterP99Ms", "JitterMaxMs", "ExecP50Ms", "ExecP99Ms")}
        share = 100.0 * stats["Overruns"] / max(1, stats["Count"] + stats["Skipped"])
        print(
            f"dcm (wall, mujoco, {seconds:.0f} s): {stats['Count']} cycles, start jitter p50 "
            f"{stats['JitterP50Ms']:.3f} ms, "
            f"p99 {stats['JitterP99Ms']:.3f} ms, max {stats['JitterMaxMs']:.3f} ms; exec p50 "
            f"{stats['ExecP50Ms']:.3f} ms, "
            f"p99 {stats['ExecP99Ms']:.3f} ms; overruns {stats['Overruns']} ({share:.2f}%), skipped {stats['Skipped']}"
        )


def bench_set(commands: int = 200) -> None:
    """Wall clock, ALMemory + DCM (MuJoCo) as processes: from a client's ``set`` to the DCM
    writing the command to the backend, by the RPC (``DCM.set``) and by the fire-and-forget
    actuator topic (the path ALMotion uses). Client and DCM stamp CLOCK_MONOTONIC, which all
    processes of a host share; commands are spaced off the 10 ms grid so they land anywhere
    in a cycle."""
    rng = random.Random(7)
    with stack(["ALMemory", "DCM"], "wall", timeout=10) as st:
        s = st.session
        dcm = s.service("DCM")
        dcm.getStatus()
        for path in ("rpc", "topic"):
            sent: list[float] = []
            for i in range(commands):
                cmd = K.position_command("HeadYaw", [[0.1 * (i % 5), 0]])
                sent.append(time.monotonic())
                if path == "rpc":
                    dcm.set(cmd)
                else:
                    s.z.put(st.keys.actuators(), encode(cmd))
                time.sleep(rng.uniform(0.011, 0.029))
                if (i + 1) % 50 == 0:
                    print(f"\r  set via {path}: {i + 1}/{commands}", end="", file=sys.stderr, flush=True)
            print(file=sys.stderr)
            time.sleep(0.1)
            trace = dcm.getCommandTrace(commands)
            if len(trace) != commands or any(w is None for _k, _a, w in trace):
                print(f"set via {path}: {len(trace)} of {commands} commands traced; incomplete")
                continue
            arrive = [a - t for t, (_k, a, _w) in zip(sent, trace)]
            write = [w - a for _k, a, w in trace]
            total = [w - t for t, (_k, _a, w) in zip(sent, trace)]
            print(f"set via {path}, {commands} commands: client -> DCM {pct(arrive)}")
            print(f"    DCM -> backend write (waits for the next 10 ms cycle) {pct(write)}")
            print(f"    client -> backend {pct(total)}")
