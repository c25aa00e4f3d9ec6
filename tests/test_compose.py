"""docker/: compose and the launcher agree, and the compose commands run as they are written.

No Docker engine runs here: the containers' commands are run as plain processes instead,
with the mount point swapped for a copy of configs/ and the router's host name for loopback.
"""
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import time

import yaml
from conftest import CONFIGS, REPO, free_ports

from zenoqi.services.runtime.compose import MOUNT, render
from zenoqi.services.runtime.config import StackConfig, load_model
from zenoqi.shared_memory.client import Session

COMPOSE = REPO / "docker" / "compose.yaml"
DOCKERFILE = REPO / "docker" / "Dockerfile"


def test_committed_compose_is_what_the_launcher_would_run():
    committed = yaml.safe_load(COMPOSE.read_text())
    assert committed == render(CONFIGS / "stack.compose.yaml"), "regenerate: zenoqi compose > docker/compose.yaml"


def test_compose_runs_the_services_of_the_main_stack():
    main = load_model(CONFIGS / "stack.yaml", StackConfig)
    boxed = load_model(CONFIGS / "stack.compose.yaml", StackConfig)
    assert boxed.services == main.services  # same modules, same config files
    assert boxed.namespace == main.namespace and boxed.clock == "wall"  # containers keep real time
    compose = yaml.safe_load(COMPOSE.read_text())["services"]
    assert set(compose) == {"router"} | {n.lower() for n in main.services}
    for name, entry in main.services.items():
        cmd = compose[name.lower()]["command"]
        assert cmd[:3] == ["python", "-m", entry.module] and importlib.util.find_spec(entry.module)
        assert cmd[cmd.index("--config") + 1] == f"{MOUNT}/{entry.config}" and (CONFIGS / entry.config).exists()
        assert f"../configs:{MOUNT}:ro" in compose[name.lower()]["volumes"]


def test_dockerfile_installs_what_the_services_need():
    text = DOCKERFILE.read_text()
    assert "ARG BASE=python:3.11-slim" in text and "FROM ${BASE}" in text
    assert "libosmesa6" in text and "libgomp1" in text and "MUJOCO_GL=osmesa" in text
    assert f"ZENOQI_CONFIG_DIR={MOUNT}" in text
    pyproject = (REPO / "pyproject.toml").read_text()
    packages = re.search(r'include = \[(.*?)\]', pyproject).group(1)
    for pkg in re.findall(r'"(\w+)\*"', packages):
        assert f"COPY {pkg} {pkg}" in text, f"the image lacks package {pkg}"
    assert "COPY configs configs" in text and "pip install --no-cache-dir -e ." in text


def test_compose_commands_bring_the_stack_up(tmp_path):
    port = free_ports(1)[0]
    conf = tmp_path / "etc"
    shutil.copytree(CONFIGS, conf)
    stack = conf / "stack.compose.yaml"
    stack.write_text(stack.read_text().replace("tcp/router:7447", f"tcp/127.0.0.1:{port}"))
    compose = yaml.safe_load(COMPOSE.read_text())["services"]
    procs = []
    try:
        for name, svc in compose.items():  # compose starts the router first (depends_on)
            argv = [sys.executable if a == "python" else a.replace(MOUNT, str(conf)).replace(":7447", f":{port}")
                    for a in svc["command"]]
            env = {**os.environ, **{k: v.replace(MOUNT, str(conf)) for k, v in svc["environment"].items()}}
            log = open(tmp_path / f"{name}.log", "wb")
            procs.append(subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, env=env))
        s = Session(load_model(stack, StackConfig).client_zenoh().model_copy(update={"connect_timeout_ms": -1}).open(),
                    timeout=10)
        try:
            end = time.monotonic() + 60
            while len(s.services()) < 5 and time.monotonic() < end:
                time.sleep(0.2)
            # the four processes, and ALRobotPosture answered by the ALMotion one
            assert sorted(s.services()) == ["ALMemory", "ALMotion", "ALRobotPose", "ALRobotPosture", "DCM"]
            mem = s.service("ALMemory")
            key = "Device/SubDeviceList/HeadYaw/Position/Sensor/Value"
            while time.monotonic() < end:
                try:
                    mem.getData(key)
                    break
                except Exception:
                    time.sleep(0.2)
            assert isinstance(mem.getData(key), float)
            assert s.service("ALMotion").getFallManagerEnabled() is True
        finally:
            s.close()
    finally:
        for p in procs[::-1]:
            p.terminate()
            p.wait(15)
    assert [p.returncode for p in procs[1:]] == [0, 0, 0, 0], [
        (tmp_path / f"{n}.log").read_text()[-500:] for n in compose
    ]
