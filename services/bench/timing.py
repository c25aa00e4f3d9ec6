"""``zenoqi bench timing``: every service's cycle idle and loaded, with real-time scheduling off
and then as configured (``realtime:`` in each service's config), with a jitter histogram; then
latency, memory, sim."""
from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np

from zenoqi.shared_memory import keys as K

from .figures import histograms
from .latency import bench_latency
from .memory import bench_memory
from .rig import FOUR, STANDING, Hammer, Stack, progress, stack
from .sim import bench_sim


def _hist_pct(h: np.ndarray, bin_ms: float, q: float) -> float:
    total = h.sum()
    if total == 0:
        return float("nan")
    return float((np.searchsorted(np.cumsum(h), q * total) + 1) * bin_ms)


#: every cycle service at normal priority: the baseline real-time scheduling is measured against
NO_REALTIME = {n: {"realtime": {"policy": "other", "priority": 0, "lock_memory": False}}
               for n in ("DCM", "ALRobotPose", "ALMotion")}


def bench_timing(seconds: float = 60.0, clients: int = 3, out_dir: str = "out") -> None:
    """Wall clock, the four services: each cycle's start jitter and overruns over ``seconds``
    idle, then as long with ``clients`` remote clients hammering ALMemory, first with every
    cycle at normal priority, then with the configured real-time scheduling; then the
    end-to-end fall latency, ALMemory's latency and throughput, and the simulator's real-time
    factor."""
    names = FOUR[1:]
    panels: dict[str, list[float]] = {}
    for label, overrides in (("normal", NO_REALTIME), ("realtime", {})):
        configs = {n: {**STANDING.get(n, {}), **overrides.get(n, {})} for n in set(STANDING) | set(overrides)}
        with stack(FOUR, "wall", configs, timeout=10) as st:
            r0, r1, r2 = _phases(st, names, seconds, clients)
            sched = {n: st.session.service("ALMemory").getData(K.cycle_stats(n, "SchedPolicy")) for n in names}
        print(f"\n-- scheduling: {label} ({', '.join(f'{n} {sched[n]}' for n in names)})")
        panels.update(_report(names, r0, r1, r2, seconds, clients, label))
    p = histograms(panels, Path(out_dir) / "bench_timing_jitter.png",
                   "Cycle start jitter per service, idle and loaded, normal and real-time scheduling",
                   "start jitter [ms] (last bin: beyond)", bins=50, xrange=(0.0, 5.0), marks={"1 ms target": 1.0})
    print(f"figure: {p}")
    bench_latency()
    bench_memory()
    bench_sim()


def read_stats(st: Stack, names: list[str]) -> dict[str, dict]:
    """Each service's cumulative CycleStats (counts, overruns, jitter histogram, exec times)."""
    m = st.session.service("ALMemory")
    time.sleep(1.2)  # one more statistics publication
    return {n: {k: m.getData(K.cycle_stats(n, k)) for k in
                ("Count", "Overruns", "Skipped", "JitterHistogram", "JitterHistogramBinMs", "ExecP50Ms", "ExecP99Ms")}
            for n in names}


def _phases(st: Stack, names: list[str], seconds: float, clients: int) -> tuple[dict, dict, dict]:
    st.session.service("ALMotion").wakeUp()
    r0 = read_stats(st, names)
    progress("timing, idle", seconds)
    r1 = read_stats(st, names)
    with Hammer(st, clients, "timing"):
        progress(f"timing, {clients} clients", seconds)
        r2 = read_stats(st, names)
    return r0, r1, r2


def _report(names: list[str], r0: dict, r1: dict, r2: dict, seconds: float, clients: int,
            sched: str) -> dict[str, list[float]]:
    """Print the table of a run, idle (r0 -> r1) then loaded (r1 -> r2); return its jitter
    samples per panel of the figure."""
    return report_phases(names, [("idle", r0, r1), (f"{clients} clients", r1, r2)], seconds, sched)


def phase_figures(a: dict, b: dict) -> dict[str, Any]:
    """One service's figures between two reads of its CycleStats: cycles, overruns, skipped,
    start jitter p50 / p99 / max [ms] from the histogram (max: the top bin's edge; ``beyond``
    when cycles landed in the last bin, "later than 5 ms")."""
    h = np.array(b["JitterHistogram"]) - np.array(a["JitterHistogram"])
    w = float(b["JitterHistogramBinMs"])
    nz = np.nonzero(h)[0]
    return {"cycles": b["Count"] - a["Count"], "overruns": b["Overruns"] - a["Overruns"],
            "skipped": b["Skipped"] - a["Skipped"], "p50": _hist_pct(h, w, 0.5), "p99": _hist_pct(h, w, 0.99),
            "max": (nz[-1] + 1) * w if len(nz) else 0.0, "beyond": bool(h[-1]), "hist": h, "bin": w}


def report_phases(names: list[str], phases: list[tuple[str, dict, dict]], seconds: float | str,
                  sched: str) -> dict[str, list[float]]:
    """Print each phase's cycles per service (``(name, stats before, stats after)``); return
    the jitter samples per panel of the figure. ``seconds``: each phase's length, or words."""
    span = f"{seconds:.0f} s per phase" if isinstance(seconds, (int, float)) else seconds
    print(f"cycles (wall clock, {span}; exec over each service's last 10000 cycles)")
    print(
        f"{'service':12s} {'phase':12s} {'cycles':>7s} {'overruns':>9s} {'skipped':>8s} {'jitter p50':>11s} "
        f"{'p99':>8s} "
        f"{'max bin':>8s} {'exec p50':>9s} {'p99':>7s}"
    )
    panels: dict[str, list[float]] = {}
    for n in names:
        for label, a, b in phases:
            f = phase_figures(a[n], b[n])
            print(f"{n:12s} {label:12s} {f['cycles']:7d} {f['overruns']:9d} {f['skipped']:8d} {f['p50']:8.2f} ms "
                  f"{f['p99']:5.2f} ms {f['max']:5.2f}{'+' if f['beyond'] else ' '}ms {b[n]['ExecP50Ms']:6.2f} ms "
                  f"{b[n]['ExecP99Ms']:5.2f} ms")
            centres = (np.arange(len(f["hist"])) + 0.5) * f["bin"]
            panels[f"{n}, {label}, {sched}"] = np.repeat(centres, f["hist"]).tolist()
    return panels
