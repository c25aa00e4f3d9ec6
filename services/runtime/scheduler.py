"""Fixed-period cycle scheduler with absolute deadlines and measured statistics.

Cycle ``k`` is due at ``t_k = t_0 + k * T``: deadlines never drift with execution time.
A cycle that ends past the next deadline is an *overrun*; the schedule then jumps to the
first slot still in the future (the missed slots are counted as *skipped*), so a slow cycle
never causes a burst of catch-up cycles. A wake-up that comes a whole period late is an
overrun too, and that slot is skipped.
"""
from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .clock import Clock, ClockStopped


class RingBuffer:
    """The last ``size`` samples, for percentiles without unbounded memory."""

    def __init__(self, size: int = 10000) -> None:
        if size < 1:
            raise ValueError(f"ring buffer size must be >= 1, got {size}")
        self._buf = np.zeros(size)
        self._n = 0

    def add(self, x: float) -> None:
        self._buf[self._n % len(self._buf)] = x
        self._n += 1

    def values(self) -> np.ndarray:
        return self._buf[: min(self._n, len(self._buf))]

    def __len__(self) -> int:
        return min(self._n, len(self._buf))


#: start-jitter histogram: bins of this width [s], the last one for everything beyond
HIST_BIN_S = 0.00005
HIST_BINS = 100


@dataclass
class CycleStats:
    period: float
    count: int = 0
    overruns: int = 0
    skipped: int = 0
    #: schedules started again on a clock that went back
    restarts: int = 0
    jitter: RingBuffer = field(default_factory=RingBuffer)
    exec_time: RingBuffer = field(default_factory=RingBuffer)
    #: cumulative start-jitter counts since the start (differences between two readings give
    #: the histogram of the interval between them)
    jitter_hist: np.ndarray = field(default_factory=lambda: np.zeros(HIST_BINS + 1, dtype=np.int64))

    def add_jitter(self, late: float) -> None:
        self.jitter.add(late)
        self.jitter_hist[min(int(late / HIST_BIN_S), HIST_BINS)] += 1

    def summary(self) -> dict[str, Any]:
        """Counts and p50/p99/max of start jitter and execution time, in milliseconds."""
        out: dict[str, float | int] = {
            "Count": self.count, "Overruns": self.overruns, "Skipped": self.skipped, "ClockRestarts": self.restarts,
            "PeriodMs": self.period * 1e3,
            "JitterHistogram": self.jitter_hist.tolist(), "JitterHistogramBinMs": HIST_BIN_S * 1e3,
        }
        for name, buf in (("Jitter", self.jitter), ("Exec", self.exec_time)):
            v = buf.values()
            if len(v):
                p50, p99 = np.percentile(v, [50, 99])
                out[f"{name}P50Ms"] = float(p50 * 1e3)
                out[f"{name}P99Ms"] = float(p99 * 1e3)
                out[f"{name}MaxMs"] = float(v.max() * 1e3)
            else:
                out[f"{name}P50Ms"] = out[f"{name}P99Ms"] = out[f"{name}MaxMs"] = 0.0
        return out


class Scheduler:
    """Runs ``step(cycle_index, t)`` every ``period`` seconds of ``clock``.

    The scheduler, not the module, owns time: a step never sleeps or reads a clock.
    Execution time is measured with ``perf_counter`` (host time, also under the sim clock).
    """

    def __init__(self, period: float, clock: Clock,
                 perf: Callable[[], float] = time.perf_counter) -> None:
        if not (period > 0 and math.isfinite(period)):
            raise ValueError(f"period must be a positive number of seconds, got {period!r}")
        self.period = period
        self.clock = clock
        self.stats = CycleStats(period)
        self._perf = perf
        self._stop = False

    def stop(self) -> None:
        self._stop = True
        self.clock.stop()

    def run(self, step: Callable[[int, float], None], max_cycles: int | None = None,
            after_cycle: Callable[[CycleStats], None] | None = None) -> None:
        T = self.period
        try:
            t0 = self.clock.now()
            k = 0
            last_start = -math.inf
            while not self._stop and (max_cycles is None or self.stats.count < max_cycles):
                deadline = t0 + k * T
                self.clock.sleep_until(deadline)
                start = self.clock.now()
                if start < last_start:
                    # the clock went back (a restarted DCM's, from its own zero): the schedule
                    # starts again from now, or it would wait for the old clock's time for good.
                    # Waking before the deadline is not that: a clock paced by a robot's frames
                    # wakes early on each frame of a burst, and its cycles go on counting
                    self.stats.restarts += 1
                    t0, k, deadline = start, 0, start
                last_start = start
                late = start - deadline
                if late >= T:
                    # woke a whole slot late: count it and go to the first future slot
                    self.stats.overruns += 1
                    nk = math.floor((start - t0) / T + 1e-9) + 1
                    self.stats.skipped += nk - k
                    k = nk
                    continue
                p0 = self._perf()
                step(k, start)
                self.stats.exec_time.add(self._perf() - p0)
                self.stats.add_jitter(max(late, 0.0))
                self.stats.count += 1
                k += 1
                end = self.clock.now()
                if end > t0 + k * T + 1e-9:
                    self.stats.overruns += 1
                    nk = math.ceil((end - t0) / T - 1e-9)
                    self.stats.skipped += nk - k
                    k = nk
                if after_cycle is not None:
                    after_cycle(self.stats)
        except ClockStopped:
            pass
