"""The launcher behind ``zenoqi up`` / ``zenoqi down``: services as supervised processes.

Each configured service runs as its own process (``python -m <module> --stack ... --config
...``). The supervisor waits until each one's liveliness token is up, restarts a crashed one
with exponential back-off (logged), and stops them all cleanly, in reverse order.
"""
from __future__ import annotations

import logging
import os
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from zenoqi.shared_memory.zconf import Keys

from .config import StackConfig, load_model

log = logging.getLogger("zenoqi.launcher")


@dataclass
class Child:
    name: str
    argv: list[str]
    log_path: Path | None
    proc: subprocess.Popen | None = None
    restarts: int = 0
    started_at: float = 0.0
    backoff: float = 0.5
    next_start: float = 0.0
    history: list[str] = field(default_factory=list)


class Supervisor:
    """Starts, watches and stops the services of one stack file."""

    MAX_BACKOFF = 10.0
    #: a service that ran this long [s] before it died was not crash-looping: back at once
    #: (0.5 s); one that dies sooner waits twice as long each time (the chaos bench kills each
    #: service every half minute: with 30 s here its restarts had grown to 8 s)
    RAN_WELL_S = 10.0

    def __init__(self, stack_path: str | Path, names: list[str] | None = None,
                 log_dir: str | Path | None = None, restart: bool = True,
                 env: dict[str, str] | None = None) -> None:
        self.stack_path = Path(stack_path).resolve()
        self.stack: StackConfig = load_model(self.stack_path, StackConfig)
        unknown = [n for n in (names or []) if n not in self.stack.services]
        if unknown:
            raise ValueError(f"unknown service(s) {unknown}; the stack has {list(self.stack.services)}")
        self.names = names or list(self.stack.services)
        self.log_dir = Path(log_dir) if log_dir else None
        self.restart = restart
        self.env = {**os.environ, **(env or {})}
        self.children: dict[str, Child] = {}
        self._stop = threading.Event()
        self._lock = threading.Lock()
        self._monitor: threading.Thread | None = None

    def config_file(self, name: str) -> Path | None:
        """The service's own config file (beside the stack file), None when it has none."""
        entry = self.stack.services[name]
        return (self.stack_path.parent / entry.config).resolve() if entry.config else None

    def config_files(self) -> list[Path]:
        """What the started services read: the stack file, then each one's own."""
        return [self.stack_path] + [f for n in self.names if (f := self.config_file(n)) is not None]

    def command(self, name: str) -> list[str]:
        argv = [sys.executable, "-m", self.stack.services[name].module, "--stack", str(self.stack_path)]
        if (cfg := self.config_file(name)) is not None:
            argv += ["--config", str(cfg)]
        return argv

    def _spawn(self, child: Child) -> None:
        out = open(child.log_path, "ab") if child.log_path is not None else None
        child.proc = subprocess.Popen(child.argv, stdout=out if out is not None else subprocess.DEVNULL,
                                      stderr=subprocess.STDOUT, env=self.env, start_new_session=True)
        if out is not None:
            out.close()
        child.started_at = time.monotonic()
        log.info("started %s (pid %d)", child.name, child.proc.pid)

    def start(self, wait_timeout: float = 60.0) -> None:
        if self.log_dir:
            self.log_dir.mkdir(parents=True, exist_ok=True)
        for name in self.names:
            lp = self.log_dir / f"{name}.log" if self.log_dir else None
            child = Child(name, self.command(name), lp)
            self.children[name] = child
            self._spawn(child)
        self._monitor = threading.Thread(target=self._watch, daemon=True, name="supervisor")
        self._monitor.start()
        self.wait_alive(self.names, wait_timeout)

    def wait_alive(self, names: list[str], timeout: float) -> None:
        """Block until every named service has its liveliness token (or raise TimeoutError)."""
        keys = Keys(self.stack.namespace)
        z = self.stack.client_zenoh().open()
        try:
            deadline = time.monotonic() + timeout
            missing = set(names)
            while missing:
                for reply in z.liveliness().get(keys.alive_all(), timeout=1.0):
                    if reply.ok is not None:
                        missing.discard(str(reply.ok.key_expr).rsplit("/", 1)[-1])
                if not missing:
                    break
                dead = [n for n in missing if (p := self.children[n].proc) is not None and p.poll() is not None
                        and not self.restart]
                if dead:
                    raise RuntimeError(f"service(s) exited during start: {dead} (see logs in {self.log_dir})")
                if time.monotonic() > deadline:
                    raise TimeoutError(f"service(s) not alive after {timeout:.0f} s: {sorted(missing)}")
                time.sleep(0.1)
        finally:
            z.close()

    def _watch(self) -> None:
        while not self._stop.wait(0.2):
            with self._lock:
                for child in self.children.values():
                    p = child.proc
                    now = time.monotonic()
                    if p is not None and p.poll() is not None:
                        msg = f"{child.name} exited with status {p.returncode}"
                        child.history.append(msg)
                        child.proc = None
                        if not self.restart:
                            log.error("%s; not restarting", msg)
                            continue
                        if now - child.started_at > self.RAN_WELL_S:
                            child.backoff = 0.5  # it ran well for a while: forget old crashes
                        child.next_start = now + child.backoff
                        log.error("%s; restarting in %.1f s", msg, child.backoff)
                        child.backoff = min(child.backoff * 2, self.MAX_BACKOFF)
                    elif p is None and self.restart and child.next_start and now >= child.next_start:
                        child.restarts += 1
                        child.next_start = 0.0
                        self._spawn(child)

    def kill(self, name: str, sig: int = signal.SIGKILL) -> int:
        """Send ``sig`` to one service (a chaos test's kill); its pid. With ``restart`` on, the
        watcher brings it back as after any crash."""
        with self._lock:
            proc = self.children[name].proc
            if proc is None or proc.poll() is not None:
                raise RuntimeError(f"{name} is not running")
            proc.send_signal(sig)
            return proc.pid

    def respawn(self, name: str) -> None:
        """Start a service that is down again, now (without ``restart``, nothing else does)."""
        with self._lock:
            child = self.children[name]
            if child.proc is not None and child.proc.poll() is None:
                try:  # one just killed may still be on its way out (its sockets close before it ends)
                    child.proc.wait(timeout=5.0)
                except subprocess.TimeoutExpired:
                    raise RuntimeError(f"{name} is running (pid {child.proc.pid})") from None
            if child.proc is not None:
                child.proc.wait()
            child.restarts += 1
            child.next_start = 0.0
            self._spawn(child)

    def pids(self) -> dict[str, int | None]:
        with self._lock:
            return {n: (c.proc.pid if c.proc else None) for n, c in self.children.items()}

    def stop(self, timeout: float = 10.0) -> dict[str, int | None]:
        """SIGTERM every service in reverse start order, SIGKILL what is left after ``timeout``."""
        self._stop.set()
        if self._monitor is not None:
            self._monitor.join()
        codes: dict[str, int | None] = {}
        for name in reversed(self.names):
            child = self.children.get(name)
            if child and child.proc and child.proc.poll() is None:
                child.proc.send_signal(signal.SIGTERM)
        deadline = time.monotonic() + timeout
        for name in reversed(self.names):
            child = self.children.get(name)
            if not child or not child.proc:
                continue
            try:
                codes[name] = child.proc.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                log.error("%s did not stop in %.0f s: killing it", name, timeout)
                child.proc.kill()
                codes[name] = child.proc.wait()
        return codes

    def __enter__(self) -> Supervisor:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()


def pid_file(namespace: str) -> Path:
    return Path(os.environ.get("ZENOQI_RUN_DIR", "/tmp")) / f"zenoqi-{namespace}.pid"
