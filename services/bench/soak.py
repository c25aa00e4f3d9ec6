"""``zenoqi bench soak``: the four services for minutes under remote clients, with real-time
scheduling off and then as configured: cycles (overruns, skipped, start jitter) against the
real-time targets, memory, frames lost."""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

from zenoqi.shared_memory import keys as K

from .figures import histograms
from .rig import FOUR, STANDING, Hammer, Stack, progress, stack
from .timing import NO_REALTIME, phase_figures, read_stats, report_phases

#: the real-time targets under the 3-client load: DCM overruns, and per cycle service the p99
#: and the max of the start jitter [ms]
TARGET_DCM_OVERRUNS, TARGET_P99_MS, TARGET_MAX_MS = 0, 0.5, 2.0
CYCLES = FOUR[1:]
SCHEDULES = {"normal": NO_REALTIME, "realtime": {}}


def _rss_mb(pid: int | None) -> float:
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    except (OSError, TypeError):
        pass
    return float("nan")


def bench_soak(minutes: float = 10.0, clients: int = 3, sample_s: float = 30.0, idle_minutes: float = 1.0,
               schedules: tuple[str, ...] = ("normal", "realtime"), out_dir: str = "out") -> None:
    """Wall clock, the four services with the MuJoCo NAO standing and awake, once per scheduling
    (every cycle at normal priority, then the configs' real-time scheduling): ``idle_minutes``
    idle, then ``minutes`` with ``clients`` remote clients hammering ALMemory (insert then read
    back) and one counting every sensor frame. Every ``sample_s``: each service's resident
    memory and overruns. At the end of each: the cycles' table, the frames seen against those
    published, inserts lost, growth; then the targets, and a jitter histogram per service."""
    panels: dict[str, list[float]] = {}
    verdicts: list[str] = []
    for label in schedules:
        overrides = SCHEDULES[label]
        configs = {n: {**STANDING.get(n, {}), **overrides.get(n, {})} for n in set(STANDING) | set(overrides)}
        with stack(FOUR, "wall", configs, timeout=10) as st:
            st.session.service("ALMotion").wakeUp()
            r0 = read_stats(st, CYCLES)
            progress(f"soak {label}, idle", idle_minutes * 60, every=30.0)
            r1 = read_stats(st, CYCLES)
            floor = Cyclictest(minutes * 60)
            with Hammer(st, clients, "soak") as hammer:
                samples, seen, published, skipped = _soak(st, hammer, FOUR, minutes, sample_s, label)
            r2 = read_stats(st, CYCLES)
            sched = {n: st.session.service("ALMemory").getData(K.cycle_stats(n, "SchedPolicy")) for n in CYCLES}
        print(f"\n-- scheduling: {label} ({', '.join(f'{n} {sched[n]}' for n in CYCLES)})")
        panels.update(report_phases(CYCLES, [("idle", r0, r1), (f"{clients} clients", r1, r2)],
                                    f"{idle_minutes:g} min idle, then {minutes:g} min loaded", label))
        _report(samples, seen, published, skipped, FOUR, minutes, clients)
        print(f"    the machine itself: {floor.result()}")
        verdicts.append(_targets(label, {n: phase_figures(r1[n], r2[n]) for n in CYCLES}, minutes, clients))
    print()
    for v in verdicts:
        print(v)
    p = histograms(panels, Path(out_dir) / "bench_soak_jitter.png",
                   f"Cycle start jitter, {idle_minutes:g} min idle and {minutes:g} min under {clients} clients, "
                   "normal and real-time scheduling", "start jitter [ms] (last bin: beyond)", bins=50,
                   xrange=(0.0, 5.0), marks={"p99 target 0.5 ms": TARGET_P99_MS, "max target 2 ms": TARGET_MAX_MS})
    print(f"figure: {p}")


class Cyclictest:
    """The machine's own wake-up latency beside the load: rt-tests' ``cyclictest`` (C, one
    thread at SCHED_FIFO 99, memory locked, a 1 ms interval), when it is installed and we may
    run it real-time. What no cycle of ours can beat: a VM that stalls shows here too."""

    def __init__(self, seconds: float) -> None:
        self.proc = None
        self.why = ""
        exe = shutil.which("cyclictest")
        if exe is None:
            self.why = "cyclictest not installed (Debian: apt install rt-tests)"
        elif os.geteuid() != 0:
            self.why = "cyclictest needs root for SCHED_FIFO 99"
        else:
            self.proc = subprocess.Popen(
                [exe, "-m", "-p", "99", "-t", "1", "-i", "1000", "-D", f"{int(seconds)}", "-q"],
                stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT,
                text=True,
            )

    def result(self) -> str:
        if self.proc is None:
            return self.why
        try:
            out, _ = self.proc.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            return "cyclictest did not end"
        m = re.search(r"C:\s*(\d+).*Avg:\s*(\d+)\s+Max:\s*(\d+)", out)
        if m is None:
            return f"cyclictest said: {out.strip()[-200:]}"
        n, avg, top = map(int, m.groups())
        return (f"cyclictest (C, SCHED_FIFO 99, 1 ms) over the same minutes: {n} wake-ups, "
                f"latency avg {avg / 1000:.3f} ms, max {top / 1000:.2f} ms")


def _targets(label: str, loaded: dict[str, dict], minutes: float, clients: int) -> str:
    """One line per scheduling: each target and whether it was met."""
    parts, ok = [], True
    over = loaded["DCM"]["overruns"]
    ok &= over <= TARGET_DCM_OVERRUNS
    parts.append(f"DCM overruns {over}")
    for n in CYCLES:
        f = loaded[n]
        met = f["p99"] <= TARGET_P99_MS and f["max"] <= TARGET_MAX_MS and not f["beyond"]
        ok &= met
        parts.append(f"{n} p99 {f['p99']:.2f} ms max {f['max']:.2f}{'+' if f['beyond'] else ''} ms"
                     f"{'' if met else ' (missed)'}")
    return (f"targets ({clients} clients, {minutes:g} min, {label}: DCM overruns {TARGET_DCM_OVERRUNS}, jitter p99 <= "
            f"{TARGET_P99_MS} ms, max <= {TARGET_MAX_MS} ms): {'met' if ok else 'NOT met'}; " + "; ".join(parts))


def _soak(st: Stack, hammer: Hammer, names: list[str], minutes: float, sample_s: float, label: str):
    lock = threading.Lock()
    counts = {"frames": 0}
    frames_seen: list[int] = []

    def on_frame(_k, f):
        with lock:
            counts["frames"] += 1
            frames_seen.append(f["cycle"])

    s = st.session
    sub = s.subscribe(st.keys.sensors(), on_frame)
    mem = s.service("ALMemory")
    samples: list[dict] = []
    t0 = time.monotonic()
    try:
        while True:
            time.sleep(max(0.0, min(sample_s, minutes * 60 - (time.monotonic() - t0))))
            left = minutes * 60 - (time.monotonic() - t0)
            pids = st.supervisor.pids()
            row = {"t": time.monotonic() - t0, **{f"rss:{n}": _rss_mb(pids[n]) for n in names}}
            for n in names[1:]:
                row[f"over:{n}"] = mem.getData(K.cycle_stats(n, "Overruns"))
                row[f"count:{n}"] = mem.getData(K.cycle_stats(n, "Count"))
            row["skipped"] = mem.getData(K.cycle_stats("DCM", "Skipped"))
            with lock, hammer.lock:
                row.update(counts, **hammer.counts)
            samples.append(row)
            print(f"  soak {label} {row['t'] / 60:5.1f} / {minutes:g} min: rss MB " +
                  " ".join(f"{n} {row[f'rss:{n}']:.0f}" for n in names) +
                  f"; overruns {[row[f'over:{n}'] for n in names[1:]]}; calls {row['calls']}, frames {row['frames']}",
                  file=sys.stderr, flush=True)
            if left <= 0.5:
                break
        hammer.stop()
        time.sleep(1.5)  # the last statistics publication
        published = mem.getData(K.cycle_stats("DCM", "Count"))
        skipped = mem.getData(K.cycle_stats("DCM", "Skipped"))
    finally:
        sub.undeclare()
    with lock:
        seen = sorted(set(frames_seen))
    return samples, seen, published, skipped


def _report(samples: list[dict], seen: list[int], published: int, skipped: int, names: list[str],
            minutes: float, clients: int) -> None:
    first, last = samples[0], samples[-1]
    # a skipped cycle (an overrun's catch-up) has no frame: a gap in the indices, not a loss
    missing = sum(b - a - 1 for a, b in zip(seen, seen[1:]))
    half = len(samples) // 2
    rate = lambda a, b: (b["over:DCM"] - a["over:DCM"]) / max(1e-9, (b["t"] - a["t"]) / 60)  # noqa: E731
    print(f"soak ({minutes:g} min, wall, 4 services, {clients} clients hammering ALMemory): "
          f"{last['calls']} client calls, {last['errors']} errors, {last['lost']} inserts read back wrong")
    print(f"    frames: {len(seen)} seen, {missing} cycle indices missing in between, DCM skipped {skipped} cycles "
          f"in all ({published} run)")
    if len(samples) >= 3:
        print(f"    DCM overruns per minute: first half {rate(samples[0], samples[half]):.1f}, "
              f"second half {rate(samples[half], samples[-1]):.1f}")
    for n in names:
        print(f"    {n}: rss {first[f'rss:{n}']:.1f} -> {last[f'rss:{n}']:.1f} MB "
              f"({last[f'rss:{n}'] - first[f'rss:{n}']:+.1f} MB after the first {first['t']:.0f} s)"
              + (f"; overruns {first[f'over:{n}']} -> {last[f'over:{n}']} of {last[f'count:{n}']} cycles"
                 if n != "ALMemory" else ""))
