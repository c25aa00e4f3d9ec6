"""``zenoqi bench flood``: the cycles and ALMotion's frames under a telemetry flood."""
from __future__ import annotations

import time

from zenoqi.shared_memory import keys as K

from .rig import FOUR, Flood, stack
from .timing import phase_figures, read_stats


def bench_flood(seconds: float = 20.0, clients: int = 2) -> None:
    """Wall clock, four processes, the robot standing awake: ``seconds`` of a telemetry flood
    (:class:`.rig.Flood`); each cycle service's overruns, skipped cycles and jitter over it, and
    every time ALMotion lost its frames long enough for the safe state."""
    names = FOUR[1:]
    with stack(FOUR, "wall") as st:
        mem = st.session.service("ALMemory")
        lost: list[str] = []
        mem.subscriber(K.MOTION_SAFE_STATE).signal.connect(lambda why: lost.append(why) if why else None)
        st.session.service("ALMotion").wakeUp()
        before = read_stats(st, names)
        with Flood(st, clients) as f:
            time.sleep(seconds)
            load = f.rate()
        after = read_stats(st, names)
    print(f"flood ({seconds:g} s, {clients} clients putting 32 KB ALMemory inserts at data priority, {load} offered):")
    for n in names:
        x = phase_figures(before[n], after[n])
        print(f"    {n:12s} {x['cycles']:6d} cycles, {x['overruns']} overruns, {x['skipped']} skipped, "
              f"jitter p99 {x['p99']:.2f} ms, max {x['max']:.2f}{'+' if x['beyond'] else ''} ms")
    print(f"    ALMotion's safe state (frames lost): {len(lost)} times" + (f": {'; '.join(lost)}" if lost else ""))
