"""The containers, built and run: docker/build.sh makes the image offline, compose brings the
router and the four services up (one container each, configs mounted read-only), and a client
on the host drives the stack through the router's published port.

Skipped, with the reason, only where containers cannot run at all (no podman or docker, or an
engine that cannot start one); ``make test`` installs podman, runc and debootstrap when it is
root and they are missing. The image size and the build and start-up times are printed.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
import yaml
from conftest import free_ports
from housekeeping import record_part

from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.zconf import ZenohSettings

REPO = Path(__file__).resolve().parents[1]
ENGINE = shutil.which("podman") or shutil.which("docker")
ENV = {**os.environ, "CONTAINERS_CONF": str(REPO / "docker" / "containers.conf")}
COMPOSE = (
    [sys.executable, "-m", "podman_compose"]
    if ENGINE and ENGINE.endswith("podman")
    else [ENGINE or "docker", "compose"]
)


def _cannot_run() -> str | None:
    if ENGINE is None:
        return "no container engine (podman or docker) on this machine, and none could be installed"
    probe = subprocess.run([ENGINE, "info"], capture_output=True, text=True, env=ENV, timeout=60)
    if probe.returncode != 0:
        return f"{Path(ENGINE).name} cannot run here: {(probe.stderr or probe.stdout).strip().splitlines()[-1:]}"
    return None


def _compose_file(tmp: Path, port: int) -> Path:
    """docker/compose.yaml with absolute paths and the router on ``port`` of the host."""
    spec = yaml.safe_load((REPO / "docker" / "compose.yaml").read_text())
    for svc in spec["services"].values():
        svc["build"]["context"] = str(REPO)
        svc["volumes"] = [v.replace("../configs", str(REPO / "configs")) for v in svc["volumes"]]
        svc["restart"] = "no"  # a test stack is never brought back behind the test's back
    spec["services"]["router"]["ports"] = [f"{port}:7447"]
    path = tmp / "compose.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def image():
    if why := _cannot_run():
        pytest.skip(why)
    t = time.monotonic()
    r = subprocess.run(["bash", str(REPO / "docker" / "build.sh")], capture_output=True, text=True, env=ENV,
                       timeout=1800)
    print(r.stdout, file=sys.stderr)
    assert r.returncode == 0, f"docker/build.sh failed:\n{r.stdout[-2000:]}\n{r.stderr[-3000:]}"
    size = subprocess.run([ENGINE, "image", "inspect", "zenoqi:0.1.0", "--format", "{{.Size}}"],
                          capture_output=True, text=True, env=ENV).stdout.strip()
    print(f"containers: image zenoqi:0.1.0 {int(size) / 1e6:.0f} MB, built in {time.monotonic() - t:.0f} s "
          f"(cached parts reused)", file=sys.stderr)
    record_part(f"containers: image zenoqi:0.1.0 built ({int(size) / 1e6:.0f} MB, cached parts reused)",
                time.monotonic() - t)
    return "zenoqi:0.1.0"


def _remove_project(compose: list[str], project: str) -> tuple[subprocess.CompletedProcess | None, list[str]]:
    """``compose down``, then whatever of the project it left (a failed ``up`` leaves containers
    "Created") removed by force; returns down's result and the containers that were left."""
    assert ENGINE is not None  # without one the test is skipped before it starts anything
    try:
        down = subprocess.run([*compose, "down"], capture_output=True, text=True, env=ENV, timeout=300)
    except subprocess.TimeoutExpired:
        down = None
    listed = subprocess.run([ENGINE, "ps", "-a", "--filter", f"name={project}", "--format", "{{.Names}}"],
                            capture_output=True, text=True, env=ENV, timeout=60).stdout.split()
    if listed:
        subprocess.run([ENGINE, "rm", "-f", "-t", "2", *listed], capture_output=True, env=ENV, timeout=120)
    subprocess.run([ENGINE, "network", "rm", "-f", f"{project}_default"], capture_output=True, env=ENV, timeout=60)
    return down, listed


def test_compose_brings_the_stack_up_a_host_client_drives_it_and_it_goes_down(image, tmp_path):
    port = free_ports(1)[0]
    project = f"zenoqi-test-{os.getpid()}"
    compose = [*COMPOSE, "-p", project, "-f", str(_compose_file(tmp_path, port))]
    t0 = time.monotonic()
    downed = False
    try:
        up = subprocess.run([*compose, "up", "-d"], capture_output=True, text=True, env=ENV, timeout=180)
        assert up.returncode == 0, up.stderr[-2000:]
        endpoint = f"tcp/127.0.0.1:{port}"
        listed, deadline = "", time.monotonic() + 120
        while time.monotonic() < deadline:  # as a user would: the CLI on the host, through the port
            r = subprocess.run([sys.executable, "-m", "zenoqi.services.cli", "--connect", endpoint, "services"],
                               capture_output=True, text=True, timeout=60, cwd=REPO)
            listed = r.stdout
            if r.returncode == 0 and all(s in listed for s in ("ALMemory", "DCM", "ALRobotPose", "ALMotion")):
                break
            time.sleep(1.0)
        started = time.monotonic() - t0
        for s in ("ALMemory", "DCM", "ALRobotPose", "ALMotion", "ALRobotPosture"):
            assert s in listed, f"{s} not listed by zenoqi services:\n{listed}"
        print(f"containers: compose up to the four services answering: {started:.1f} s", file=sys.stderr)

        with Session(ZenohSettings(mode="client", connect=[endpoint]).open(), timeout=30) as s:
            memory, motion, dcm = s.service("ALMemory"), s.service("ALMotion"), s.service("DCM")
            deadline = time.monotonic() + 30
            # ALRobotPose writes Unknown as it starts, then the classified posture once it is sure
            while time.monotonic() < deadline and ("robotPose" not in memory.getDataList("robotPose")
                                                   or memory.getData("robotPose") == "Unknown"):
                time.sleep(0.2)
            assert memory.getData("robotPose") in ("Crouch", "Stand")
            memory.insertData("containers/hello", [1, 2.5, "three"])
            assert memory.getData("containers/hello") == [1, 2.5, "three"]
            motion.wakeUp()
            falling, fallen = threading.Event(), threading.Event()
            seen: list = []
            subs = [
                s.subscribe(
                    "nao/ALMemory/event/ALMotion/RobotIsFalling", lambda _k, v: (seen.append(v), falling.set())
                ),
                s.subscribe("nao/ALMemory/event/robotHasFallen", lambda _k, v: fallen.set()),
            ]
            try:
                dcm.injectFault("push", {"direction": 0, "impulse": 3.0})
                assert falling.wait(10), "the push was not caught"
                assert seen[0]["sector"] == "Forward"
                assert fallen.wait(10)
            finally:
                for sub in subs:
                    sub.undeclare()
            legs = motion.getStiffnesses("LLeg")
            assert max(legs[1:]) == 0.0  # the reflex cut the legs, through the router, in containers
        t = time.monotonic()
        down, left = _remove_project(compose, project)
        downed = True
        print(f"containers: compose down in {time.monotonic() - t:.1f} s", file=sys.stderr)
        record_part("containers: compose up, drive, down", time.monotonic() - t0)
        assert down is not None and down.returncode == 0, down and down.stderr[-2000:]
        assert left == [], f"containers left after down: {left}"
    finally:
        if not downed:  # the test failed before: nothing of the project stays behind
            _remove_project(compose, project)
