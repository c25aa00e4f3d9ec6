"""``zenoqi view`` as a child process (the demo's, the benchmark's, the tests'): no Rerun and no
MuJoCo imported here, so a parent that renders with OSMesa keeps its GL backend choice."""
from __future__ import annotations

import subprocess
import sys
import threading
from pathlib import Path

from .browser import renice


class ViewProcess(subprocess.Popen):
    """The view's process, with what it has said so far (its output, drained on a thread)."""

    lines: list[str]


def spawn(stack_path: str | Path, *extra: str, nice: int = 0) -> tuple[ViewProcess, str]:
    """``zenoqi view`` on a stack as its own process (``extra``: its options); returns the
    process, once it serves, and the page's address. Its output is drained on a thread.
    ``nice``: its niceness (as :class:`zenoqi.services.view.browser.HeadlessChromium`'s)."""
    view = ViewProcess(
        [sys.executable, "-m", "zenoqi.services.cli", "--stack", str(stack_path), "view", *extra],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        preexec_fn=lambda: renice(nice),
    )
    view.lines = lines = []
    out = view.stdout
    if out is None:
        raise RuntimeError("zenoqi view: no output pipe")
    for line in out:
        lines.append(line)
        if "open http" in line:
            threading.Thread(target=lambda: lines.extend(out), daemon=True).start()
            return view, line.split("open ", 1)[1].strip()
    raise RuntimeError(f"zenoqi view exited with {view.wait()} before serving: {''.join(lines)[-600:]}")
