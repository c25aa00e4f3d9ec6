"""``zenoqi bench view``: does watching the robot slow its cycles? The four services on the wall
clock, standing; each cycle's start jitter and overruns over ``seconds`` without any view, then as
long with ``zenoqi view`` subscribed and Rerun's web viewer open in a headless Chromium on the
same machine (the worst case: the browser's WebGL is CPU-rendered here); the view's own CPU, the
frames it drew and how far the viewer's data lags behind."""
from __future__ import annotations

import os
import time

from .rig import FOUR, STANDING, progress, stack
from .timing import read_stats, report_phases


def _cpu_s(pid: int) -> float:
    """User + system CPU seconds of a process so far."""
    fields = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def bench_view(seconds: float = 60.0, rate_hz: float = 30.0, browser: bool = True) -> None:
    """Three phases of ``seconds``: no view; ``zenoqi view`` subscribed; the view and a headless
    Chromium showing its page (the browser's loading is left out of the phases)."""
    from zenoqi.services.view.browser import HeadlessChromium, find_chromium, wait_for_entities
    from zenoqi.services.view.process import spawn
    names = FOUR[1:]
    browser = browser and find_chromium() is not None
    phases = []
    with stack(FOUR, "wall", STANDING, timeout=10) as st:
        st.session.service("ALMotion").wakeUp()

        def phase(label: str) -> None:
            before = read_stats(st, names)
            progress(f"view bench, {label}", seconds)
            phases.append((label, before, read_stats(st, names)))

        phase("no view")
        view, url = spawn(st.dir / "stack.yaml", "--rate", str(rate_hz))
        page = None
        try:
            cpu0, t0 = _cpu_s(view.pid), time.monotonic()
            phase("view")
            cpu = (_cpu_s(view.pid) - cpu0) / (time.monotonic() - t0)
            if browser:
                page = HeadlessChromium()
                page.open(url)
                wait_for_entities(page, ["/world/robot/Torso", "/world/ground/virtual_polygon"])
                phase("view+browser")
        finally:
            if page is not None:
                page.close()
            view.terminate()
            view.wait(timeout=30)
    report_phases(names, phases, seconds, "shipped")
    drawn = next((ln.strip() for ln in reversed(view.lines) if "frames drawn" in ln), "?")
    print(f"view process: {cpu * 100:.0f} % of one core at --rate {rate_hz:g} (view phase); "
          f"{drawn.removeprefix('zenoqi view: ')} in all")
