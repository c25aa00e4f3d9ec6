"""Shared fixtures: a stack file on free loopback ports, and services as real processes."""
from __future__ import annotations

import contextlib
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml

# the suite's housekeeping: no process left behind, where the time went (tests/housekeeping.py)
from housekeeping import (  # noqa: F401
    _module_leaves_no_process,
    _test_leaves_no_process,
    pytest_addoption,
    pytest_runtest_logreport,
    pytest_sessionfinish,
    pytest_sessionstart,
    pytest_terminal_summary,
)

from zenoqi.services.bench.rig import free_ports  # noqa: F401  (the tests' ports: below the ephemeral range)

REPO = Path(__file__).resolve().parents[1]
CONFIGS = REPO / "configs"


def wait_for(pred, timeout: float = 5.0) -> bool:
    """Poll ``pred`` every 20 ms until it is true (True) or ``timeout`` s pass (False)."""
    import time
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if pred():
            return True
        time.sleep(0.02)
    return False


def write_stack(tmp_path: Path, services: list[str], clock: str = "sim",
                overrides: dict | None = None, service_configs: dict | None = None) -> Path:
    """A stack file for ``services`` on fresh ports; per-service configs copied from configs/."""
    base = yaml.safe_load((CONFIGS / "stack.yaml").read_text())
    all_names = ["ALMemory", "DCM", "ALRobotPose", "ALMotion"]
    ports = dict(zip(all_names, free_ports(len(all_names))))
    stack: dict[str, Any] = {
        "namespace": "nao",
        "clock": clock,
        "host": "127.0.0.1",
        "ports": {n: ports[n] for n in services},
        "services": {},
        "sim_participants": [n for n in base.get("sim_participants", []) if n in services],
    }
    for name in services:
        entry = dict(base["services"][name])
        cfg_name = entry.get("config")
        if cfg_name:
            cfg = yaml.safe_load((CONFIGS / cfg_name).read_text()) or {}
            cfg.update((service_configs or {}).get(name, {}))
            (tmp_path / cfg_name).write_text(yaml.safe_dump(cfg))
        stack["services"][name] = entry
    if "ALRobotPose" in services:  # the reference postures file the service reads
        (tmp_path / "robot_pose_references.yaml").write_text((CONFIGS / "robot_pose_references.yaml").read_text())
    stack.update(overrides or {})
    path = tmp_path / "stack.yaml"
    path.write_text(yaml.safe_dump(stack))
    return path


@pytest.fixture
def stack_factory(tmp_path):
    def make(services, **kw):
        return write_stack(tmp_path, services, **kw)
    return make


@pytest.fixture
def almemory(tmp_path):
    """ALMemory as a real process; yields (stack_path, client session)."""
    from zenoqi.services.runtime.config import StackConfig, load_model
    from zenoqi.services.runtime.launcher import Supervisor
    from zenoqi.shared_memory.client import Session

    path = write_stack(tmp_path, ["ALMemory"])
    sup = Supervisor(path, log_dir=tmp_path / "logs", restart=False)
    sup.start(wait_timeout=30)
    stack = load_model(path, StackConfig)
    session = Session(stack.client_zenoh().open(), timeout=5.0)
    try:
        yield path, session, sup
    finally:
        session.close()
        sup.stop()


def cli(*args: str, stack: Path, timeout: float = 30.0):
    import subprocess
    return subprocess.run([sys.executable, "-m", "zenoqi.services.cli", "--stack", str(stack), *args],
                          capture_output=True, text=True, timeout=timeout)


@contextlib.contextmanager
def running_stack(tmp_path: Path, services: list[str], clock: str = "wall", **kw):
    """``services`` as real processes on a fresh stack file; yields (stack config, supervisor)."""
    from zenoqi.services.runtime.config import StackConfig, load_model
    from zenoqi.services.runtime.launcher import Supervisor
    path = write_stack(tmp_path, services, clock=clock, **kw)
    sup = Supervisor(path, log_dir=tmp_path / "logs", restart=False)
    sup.start(wait_timeout=60)
    try:
        yield load_model(path, StackConfig), sup
    finally:
        sup.stop()


@pytest.fixture(scope="module")
def bench_rig():
    """The benchmarks' harness (the four services on the simulated NAO, sim clock, taps on its
    truth), one for a test module."""
    from zenoqi.services.bench.harness import Rig
    r = Rig()
    try:
        yield r
    finally:
        r.close()
