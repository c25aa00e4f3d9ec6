"""``zenoqi bench soak``: the four services for minutes under remote clients: memory, overruns, frames lost."""
from __future__ import annotations

import sys
import threading
import time
from pathlib import Path

from .rig import FOUR, STANDING, Hammer, Stack, stack


def _rss_mb(pid: int | None) -> float:
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    except (OSError, TypeError):
        pass
    return float("nan")


def bench_soak(minutes: float = 10.0, clients: int = 3, sample_s: float = 30.0) -> None:
    """Wall clock, the four services with the MuJoCo NAO standing, ``clients`` remote clients
    hammering ALMemory (insert then read back) and one counting every sensor frame. Every
    ``sample_s``: each service's resident memory and overruns; at the end: frames seen against
    frames published, inserts lost, growth between the first and the last samples."""
    names = FOUR
    with stack(names, "wall", STANDING, timeout=10) as st, Hammer(st, clients, "soak") as hammer:
        samples, seen, published, skipped = _soak(st, hammer, names, minutes, sample_s)
    _report(samples, seen, published, skipped, names, minutes, clients)


def _soak(st: Stack, hammer: Hammer, names: list[str], minutes: float, sample_s: float):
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
        s.service("ALMotion").wakeUp()
        while True:
            time.sleep(max(0.0, min(sample_s, minutes * 60 - (time.monotonic() - t0))))
            left = minutes * 60 - (time.monotonic() - t0)
            pids = st.supervisor.pids()
            row = {"t": time.monotonic() - t0, **{f"rss:{n}": _rss_mb(pids[n]) for n in names}}
            for n in names[1:]:
                row[f"over:{n}"] = mem.getData(f"{n}/CycleStats/Overruns")
                row[f"count:{n}"] = mem.getData(f"{n}/CycleStats/Count")
            row["skipped"] = mem.getData("DCM/CycleStats/Skipped")
            with lock, hammer.lock:
                row.update(counts, **hammer.counts)
            samples.append(row)
            print(f"  soak {row['t'] / 60:5.1f} / {minutes:g} min: rss MB " +
                  " ".join(f"{n} {row[f'rss:{n}']:.0f}" for n in names) +
                  f"; overruns {[row[f'over:{n}'] for n in names[1:]]}; calls {row['calls']}, frames {row['frames']}",
                  file=sys.stderr, flush=True)
            if left <= 0.5:
                break
        hammer.stop()
        time.sleep(1.5)  # the last statistics publication
        published = mem.getData("DCM/CycleStats/Count")
        skipped = mem.getData("DCM/CycleStats/Skipped")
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
