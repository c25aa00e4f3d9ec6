"""``zenoqi view`` as a child process (the demo's, the benchmark's, the tests'): no Rerun and no
MuJoCo imported here, so a parent that renders with OSMesa keeps its GL backend choice."""
from __future__ import annotations

import subprocess
import sys
import threading
from pathlib import Path

from .browser import renice


def spawn(stack_path: str | Path, *extra: str, nice: int = 0) -> tuple[subprocess.Popen, str]:
    """``zenoqi view`` on a stack as its own process (``extra``: its options); returns the
    process, once it serves, and the page's address. Its output is drained on a thread.
    ``nice``: its niceness (as :class:`services.view.browser.HeadlessChromium`'s)."""
    view = subprocess.Popen(
        [sys.executable, "-m", "services.cli", "--stack", str(stack_path), "view", *extra],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        preexec_fn=lambda: renice(nice),
    )
    lines: list[str] = []
    for line in view.stdout:
        lines.append(line)
        if "open http" in line:
            view.lines = lines  # type: ignore[attr-defined]  (what it said, for the caller)
            threading.Thread(target=lambda: lines.extend(view.stdout), daemon=True).start()
            return view, line.split("open ", 1)[1].strip()
    raise RuntimeError(f"zenoqi view exited with {view.wait()} before serving: {''.join(lines)[-600:]}")
