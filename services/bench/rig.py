"""What every benchmark shares: a temporary stack of real processes, clients that load it, and
how figures are printed.

    with stack(FOUR, "sim", STANDING) as st:
        motion = st.session.service("ALMotion")
        st.session.subscribe(st.keys.sensors(), on_frame)
"""
from __future__ import annotations

import os
import random
import shutil
import socket
import sys
import tempfile
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.zconf import Keys

from ..runtime.config import StackConfig, config_dir, load_model
from ..runtime.launcher import Supervisor

#: the four processes of the patent's Fig. 14
FOUR = ["ALMemory", "DCM", "ALRobotPose", "ALMotion"]
#: the DCM's simulated NAO standing, stiff, from the start
STANDING = {"DCM": {"backend_params": {"posture": "StandInit", "stiffness": 1.0}}}


def pct(xs) -> str:
    """p50 / p99 / max of durations given in seconds, printed in ms."""
    a = np.asarray(xs) * 1e3
    return f"p50 {np.percentile(a, 50):.3f} ms, p99 {np.percentile(a, 99):.3f} ms, max {a.max():.3f} ms"


def free_ports(n: int) -> list[int]:
    """``n`` free loopback ports, below Linux's ephemeral range (32768 and up), where every
    outgoing connection takes its source port: a port picked there (bind to 0) can be taken by
    some session's connection before the service binds it ("address already in use")."""
    rng = random.Random(os.getpid() ^ time.time_ns())
    ports: list[int] = []
    while len(ports) < n:
        p = rng.randrange(20000, 32000)
        if p in ports:
            continue
        with socket.socket() as so:
            try:
                so.bind(("127.0.0.1", p))
            except OSError:
                continue
        ports.append(p)
    return ports


def temp_stack(services: list[str], clock: str, configs: dict[str, dict] | None = None) -> Path:
    """A stack of ``services`` on free loopback ports in a temp dir, configs copied from
    configs/ with ``configs`` (service -> fields) merged into each service's file."""
    tmp = Path(tempfile.mkdtemp())
    for f in config_dir().glob("*.yaml"):
        shutil.copy(f, tmp / f.name)
    ports = dict(zip(services, free_ports(len(services))))
    base = yaml.safe_load((config_dir() / "stack.yaml").read_text())
    for name, extra in (configs or {}).items():
        cfg_file = tmp / base["services"][name]["config"]
        cfg = yaml.safe_load(cfg_file.read_text()) or {}
        cfg.update(extra)
        cfg_file.write_text(yaml.safe_dump(cfg))
    (tmp / "stack.yaml").write_text(yaml.safe_dump({
        "clock": clock, "ports": ports, "services": {n: base["services"][n] for n in services},
        "sim_participants": [n for n in base.get("sim_participants", []) if n in services]}))
    return tmp


@dataclass
class Stack:
    """A running temporary stack and one client session on it."""

    dir: Path
    config: StackConfig
    supervisor: Supervisor
    session: Session
    keys: Keys

    def client(self, timeout: float = 5.0) -> Session:
        """Another session (a second client); the caller closes it."""
        return Session(self.config.client_zenoh().open(), timeout=timeout)


class Flood:
    """``clients`` sessions, each putting telemetry as fast as it can: ``size``-byte ALMemory
    inserts on the insert topic at Zenoh's data priority (what the services' own telemetry
    uses), every one decoded and stored by ALMemory. The load the reflex must cut through.

    The clients run in a process of their own: in the benchmark's process their threads held
    Python's interpreter lock against the tap that times the frames and the cut, and the tap
    measured its own delays (a cut seen 64 ms "before" its frame, p99 25 ms)."""

    def __init__(self, st: Stack, clients: int, size: int = 32768) -> None:
        import multiprocessing as mp
        self.st, self.size, self.clients = st, size, clients
        ctx = mp.get_context("spawn")
        self.stop_event = ctx.Event()
        self.sent = ctx.Value("q", 0)
        self.proc = ctx.Process(target=_flood, args=(str(st.dir / "stack.yaml"), clients, size, self.stop_event,
                                                     self.sent), daemon=True)
        self.t0 = time.monotonic()

    def __enter__(self) -> Flood:
        """Returns once the flood runs (its process takes a second or two to start)."""
        self.proc.start()
        end = time.monotonic() + 60
        while self.sent.value == 0:
            if not self.proc.is_alive() or time.monotonic() > end:
                self.proc.kill()
                raise RuntimeError(f"the flood's process did not start putting (exit code {self.proc.exitcode})")
            time.sleep(0.01)
        self.t0 = time.monotonic()
        return self

    def __exit__(self, *exc) -> None:
        self.stop_event.set()
        self.proc.join(10)
        if self.proc.is_alive():
            self.proc.kill()

    def rate(self) -> str:
        n, el = self.sent.value, max(1e-9, time.monotonic() - self.t0)
        return f"{n / el:.0f} puts/s, {n * self.size / el / 1e6:.0f} MB/s"


def _flood(stack_file: str, clients: int, size: int, stop, sent) -> None:
    """The flood's process: ``clients`` threads, a session each, putting until ``stop``."""
    import zenoh

    from zenoqi.shared_memory.codec import encode
    cfg = load_model(Path(stack_file), StackConfig)
    key = Keys(cfg.namespace).insert()

    def run(i: int) -> None:
        payload = encode({f"flood/client{i}": "x" * size})
        with Session(cfg.client_zenoh().open()) as c:
            pub = c.z.declare_publisher(key, priority=zenoh.Priority.DATA)
            n = 0
            try:
                while not stop.is_set():
                    pub.put(payload)
                    n += 1
                    if n % 64 == 0:
                        with sent.get_lock():
                            sent.value += 64
            finally:
                pub.undeclare()

    threads = [threading.Thread(target=run, args=(i,), daemon=True) for i in range(clients)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()


@contextmanager
def stack(services: list[str], clock: str, configs: dict[str, dict] | None = None,
          timeout: float = 30.0, start_timeout: float = 60.0, restart: bool = False) -> Iterator[Stack]:
    """Start ``services`` as processes (see :func:`temp_stack`), yield them with a session,
    and stop everything on the way out, whatever happened; ``restart``: the launcher brings
    back a service that dies (the chaos bench's kills)."""
    tmp = temp_stack(services, clock, configs)
    sup = Supervisor(tmp / "stack.yaml", restart=restart, log_dir=tmp / "logs")
    sup.start(start_timeout)
    try:
        cfg = load_model(tmp / "stack.yaml", StackConfig)
        s = Session(cfg.client_zenoh().open(), timeout=timeout)
        try:
            yield Stack(tmp, cfg, sup, s, Keys(cfg.namespace))
        finally:
            s.close()
    finally:
        sup.stop()


class Hammer:
    """``clients`` remote clients, each in its own session and thread, calling ALMemory as
    busy clients would (insert a key, read it back, read two more) every 2 ms until stopped."""

    def __init__(self, st: Stack, clients: int, prefix: str) -> None:
        self.st, self.prefix = st, prefix
        self.stop_event = threading.Event()
        self.lock = threading.Lock()
        self.counts = {"calls": 0, "lost": 0, "errors": 0}
        self.threads = [threading.Thread(target=self._run, args=(i,), daemon=True) for i in range(clients)]

    def __enter__(self) -> Hammer:
        for t in self.threads:
            t.start()
        return self

    def __exit__(self, *exc) -> None:
        self.stop()

    def stop(self) -> None:
        self.stop_event.set()
        for t in self.threads:
            t.join(10)

    def _run(self, i: int) -> None:
        with self.st.client() as c:
            mem, n = c.service("ALMemory"), 0
            while not self.stop_event.is_set():
                key = f"{self.prefix}/client{i}/k{n % 500}"
                try:
                    mem.insertData(key, n)
                    if mem.getData(key) != n:
                        with self.lock:
                            self.counts["lost"] += 1
                    mem.getListData([K.joint_position_sensor("HeadYaw"), K.ROBOT_POSE])
                except Exception:
                    with self.lock:
                        self.counts["errors"] += 1
                n += 1
                with self.lock:
                    self.counts["calls"] += 3
                time.sleep(0.002)  # busy remote clients, not a denial of service on 2 cores


def progress(label: str, seconds: float, every: float = 10.0) -> None:
    """Sleep ``seconds``, saying how far on stderr every ``every`` s (long runs show progress)."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        time.sleep(min(every, max(0.0, end - time.monotonic())))
        print(
            f"  {label}: {seconds - max(0.0, end - time.monotonic()):.0f} / {seconds:.0f} s",
            file=sys.stderr,
            flush=True,
        )
