"""``zenoqi bench scheduler``: start jitter of the wall-clock scheduler at 10 ms and 20 ms."""
from __future__ import annotations

from ..runtime.clock import WallClock
from ..runtime.scheduler import Scheduler


def bench_scheduler(seconds: float = 10.0) -> None:
    for period in (0.010, 0.020):
        sched = Scheduler(period, WallClock())
        sched.run(lambda k, t: None, max_cycles=int(seconds / period))
        s = sched.stats.summary()
        print(f"scheduler {period * 1e3:.0f} ms: {s['Count']} cycles, start jitter p50 {s['JitterP50Ms']:.3f} ms, "
              f"p99 {s['JitterP99Ms']:.3f} ms, max {s['JitterMaxMs']:.3f} ms, overruns {s['Overruns']}")
