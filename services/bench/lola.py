"""``zenoqi bench lola``: the DCM against the simulated NAO behind LoLA's socket, its cycle
resampling LoLA's frames at 10 ms or locked to them at 12 ms, in one run.

For each mode: ``zenoqi sim lola`` and the four services on the wall clock, the robot woken
and walking (``moveTo`` 0.4 m, commands every cycle), then standing; the figures after 20 s:

- frame -> reply: from a frame's arrival to the reply that carries the commands computed
  from it (the lola backend's ``frame_to_reply_ms``): what a sensor reading takes to reach
  the motors at the DCM's end;
- replies that went without the DCM's cycle (frames mode: the cycle was late);
- the simulator's late replies (frames it had no command map for before the next) and frames it
  sent late itself;
- the DCM's cycle: start jitter p50/p99 and overruns.
"""
from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

from zenoqi.shared_memory import keys as K

from ..view.browser import renice
from .rig import FOUR, stack


class SimLolaProcess:
    """``zenoqi sim lola`` as a process and a client of its control channel (JSON lines)."""

    def __init__(self, directory: str | Path, posture: str = "StandInit", stiffness: float = 1.0,
                 noise: dict[str, float] | None = None) -> None:
        self.socket = str(Path(directory) / "robocup")
        self.control_socket = self.socket + ".control"
        self.log = Path(directory) / "sim_lola.log"
        extra = [a for k, v in (noise or {}).items() for a in (f"--{k.replace('_', '-')}", str(v))]
        # the robot behind LoLA keeps the wall's time on a real NAO whatever else runs: the
        # simulated one is favoured over the machine's other work (nice -10 where allowed), or
        # a busy machine slows its physics and the walk through LoLA fails
        self.proc = subprocess.Popen([sys.executable, "-m", "zenoqi.services.cli", "sim", "lola",
                                      "--socket", self.socket, "--posture", posture,
                                      "--stiffness", str(stiffness), *extra],
                                     stdout=open(self.log, "wb"), stderr=subprocess.STDOUT,
                                     preexec_fn=lambda: renice(-10))
        end = time.monotonic() + 30
        while not os.path.exists(self.control_socket):
            if self.proc.poll() is not None or time.monotonic() > end:
                raise RuntimeError(f"zenoqi sim lola did not start: {self.log.read_text()[-1000:]}")
            time.sleep(0.05)
        self._ctl = socket.socket(socket.AF_UNIX)
        self._ctl.connect(self.control_socket)
        self._file = self._ctl.makefile("rwb")
        self._lock = threading.Lock()

    def backend_params(self) -> dict[str, Any]:
        """The DCM's ``backend_params`` for this robot."""
        return {"socket": self.socket, "control_socket": self.control_socket}

    def ask(self, **request: Any) -> dict[str, Any]:
        with self._lock:
            self._file.write((json.dumps(request) + "\n").encode())
            self._file.flush()
            return json.loads(self._file.readline())

    def close(self) -> str:
        """Stop it; what it printed (its counts come last)."""
        try:
            self._ctl.close()
        except OSError:
            pass
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            self.proc.wait(10)
        return self.log.read_text()

    def __enter__(self) -> SimLolaProcess:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def run_mode(mode: str, seconds: float = 20.0) -> dict[str, Any]:
    with SimLolaProcess(tempfile.mkdtemp(), posture="StandInit") as robot:
        configs = {"DCM": {"backend": "lola", "backend_params": {**robot.backend_params(), "dcm_cycle": mode}}}
        with stack(FOUR, "wall", configs, timeout=30) as st:
            motion, dcm, mem = (st.session.service(n) for n in ("ALMotion", "DCM", "ALMemory"))
            motion.wakeUp()
            t0 = time.monotonic()
            motion.moveTo(0.4, 0.0, 0.0)
            time.sleep(max(0.0, seconds - (time.monotonic() - t0)))
            status = dcm.getStatus()["backend_stats"]
            cyc = {k: mem.getData(K.cycle_stats("DCM", k)) for k in ("Count", "Overruns", "JitterP50Ms", "JitterP99Ms",
                                                                    "PeriodMs")}
            sim = robot.ask(op="stats")
    return {"mode": mode, "backend": status, "cycle": cyc, "sim": sim}


def bench_lola(seconds: float = 20.0) -> list[dict[str, Any]]:
    rows = []
    for mode in ("resample", "frames"):
        print(f"  lola: {mode} ...", file=sys.stderr, flush=True)
        rows.append(run_mode(mode, seconds))
    print(f"\nlola: the DCM against `zenoqi sim lola`, wall clock, {seconds:.0f} s each (a 0.4 m walk, then standing)")
    print(f"{'DCM cycle':<26} {'frame->reply p50/p99 ms':>24} {'samples':>8} {'w/o cycle':>9} {'sim late':>8} "
          f"{'sim frames':>10} {'DCM jitter p50/p99 ms':>22} {'overruns':>8}")
    for r in rows:
        b, c, s = r["backend"], r["cycle"], r["sim"]
        lat = b["frame_to_reply_ms"]
        label = f"{r['mode']} ({c['PeriodMs']:.0f} ms)"
        print(f"{label:<26} {lat['p50']:>11.2f} / {lat['p99']:<10.2f} {lat['samples']:>8} "
              f"{b['replies_without_the_cycle']:>9} {s['late']:>8} {s['frames']:>10} "
              f"{c['JitterP50Ms']:>10.3f} / {c['JitterP99Ms']:<9.3f} {c['Overruns']:>8}")
    return rows
