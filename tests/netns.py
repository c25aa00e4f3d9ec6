"""Several hosts on one machine: Linux network namespaces on one bridge (tests only, root).

Each host is a namespace with one veth into a bridge that lives in its own namespace, so
the hosts reach each other on 10.<net>.0.0/24 and nothing else. Processes run in a host with
``ip netns exec``.
"""
from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path


def available() -> str | None:
    """Why namespaces cannot be used here, or None."""
    if os.geteuid() != 0:
        return "needs root for ip netns"
    if shutil.which("ip") is None:
        return "needs iproute2 (ip)"
    probe = f"zqprobe{os.getpid()}"
    r = subprocess.run(["ip", "netns", "add", probe], capture_output=True, text=True)
    if r.returncode != 0:
        return f"ip netns add failed: {r.stderr.strip()}"
    subprocess.run(["ip", "netns", "del", probe], capture_output=True)
    return None


def _ip(*args: str) -> None:
    subprocess.run(["ip", *args], check=True, capture_output=True, text=True)


class Hosts:
    """``Hosts({"router": 1, "a": 2})``: host name -> last octet of its address."""

    def __init__(self, hosts: dict[str, int], net: int = 77) -> None:
        tag = f"zq{os.getpid() % 100000}"
        self.switch = f"{tag}sw"
        self.ns = {h: f"{tag}{h}" for h in hosts}
        self.addr = {h: f"10.{net}.0.{n}" for h, n in hosts.items()}
        self.procs: list[subprocess.Popen] = []
        _ip("netns", "add", self.switch)
        try:
            _ip("-n", self.switch, "link", "add", "br0", "type", "bridge")
            _ip("-n", self.switch, "link", "set", "br0", "up")
            for i, (h, ns) in enumerate(self.ns.items()):
                _ip("netns", "add", ns)
                _ip("-n", ns, "link", "set", "lo", "up")
                # both ends made in the host namespace, then one end moved to the switch
                _ip("-n", ns, "link", "add", "eth0", "type", "veth", "peer", "name", f"p{i}")
                _ip("-n", ns, "link", "set", f"p{i}", "netns", self.switch)
                _ip("-n", self.switch, "link", "set", f"p{i}", "master", "br0", "up")
                _ip("-n", ns, "addr", "add", f"{self.addr[h]}/24", "dev", "eth0")
                _ip("-n", ns, "link", "set", "eth0", "up")
        except Exception:
            self.close()
            raise

    def popen(self, host: str, argv: list[str], log: Path | None = None, env: dict | None = None) -> subprocess.Popen:
        out = open(log, "ab") if log else None
        p = subprocess.Popen(["ip", "netns", "exec", self.ns[host], *argv],
                             stdout=out if out is not None else subprocess.DEVNULL, stderr=subprocess.STDOUT,
                             env={**os.environ, **(env or {})}, start_new_session=True)
        if out is not None:
            out.close()
        self.procs.append(p)
        return p

    def run(
        self, host: str, argv: list[str], timeout: float = 60.0, env: dict | None = None
    ) -> subprocess.CompletedProcess:
        return subprocess.run(["ip", "netns", "exec", self.ns[host], *argv], capture_output=True, text=True,
                              timeout=timeout, env={**os.environ, **(env or {})})

    def close(self) -> None:
        for p in self.procs:
            if p.poll() is None:
                try:
                    os.killpg(p.pid, 15)
                    p.wait(15)
                except (ProcessLookupError, subprocess.TimeoutExpired):
                    try:
                        os.killpg(p.pid, 9)
                    except ProcessLookupError:
                        pass
        for ns in [*self.ns.values(), self.switch]:
            subprocess.run(["ip", "netns", "del", ns], capture_output=True)
