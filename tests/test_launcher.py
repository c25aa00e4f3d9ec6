"""The launcher: services as supervised processes, restart on crash, clean stop, bad config."""
import json
import os
import signal
import subprocess
import sys
import time

import yaml

from zenoqi.services.runtime.config import StackConfig, load_model
from zenoqi.services.runtime.launcher import Supervisor
from zenoqi.shared_memory.client import Session


def test_crashed_service_is_restarted(stack_factory, tmp_path):
    path = stack_factory(["ALMemory"])
    sup = Supervisor(path, log_dir=tmp_path / "logs")
    sup.start(wait_timeout=30)
    try:
        pid = sup.pids()["ALMemory"]
        os.kill(pid, signal.SIGKILL)
        for _ in range(100):
            new = sup.pids()["ALMemory"]
            if new and new != pid:
                break
            time.sleep(0.1)
        assert new and new != pid
        sup.wait_alive(["ALMemory"], 30)
        s = Session(load_model(path, StackConfig).client_zenoh().open())
        s.service("ALMemory").insertData("after", 1)
        s.close()
        assert "exited with status -9" in sup.children["ALMemory"].history[0]
    finally:
        codes = sup.stop()
    assert codes["ALMemory"] == 0  # clean exit on SIGTERM


def test_bad_config_exits_2_naming_file_and_field(tmp_path):
    bad = tmp_path / "almemory.yaml"
    bad.write_text("history_size: -3\n")
    r = subprocess.run([sys.executable, "-m", "zenoqi.services.almemory", "--config", str(bad)],
                       capture_output=True, text=True, timeout=30)
    assert r.returncode == 2
    assert str(bad) in r.stderr and "history_size" in r.stderr
    bad.write_text("histroy_size: 3\n")
    r = subprocess.run([sys.executable, "-m", "zenoqi.services.almemory", "--config", str(bad)],
                       capture_output=True, text=True, timeout=30)
    assert r.returncode == 2 and "histroy_size" in r.stderr
    stack = tmp_path / "stack.yaml"
    stack.write_text(yaml.safe_dump({"clock": "fast"}))
    r = subprocess.run([sys.executable, "-m", "zenoqi.services.almemory", "--stack", str(stack)],
                       capture_output=True, text=True, timeout=30)
    assert r.returncode == 2 and "clock" in r.stderr
    # a stack file of the checkout's folder names: the import name it needs, said
    stack.write_text(yaml.safe_dump({"services": {"DCM": {"module": "services.dcm"}}}))
    r = subprocess.run([sys.executable, "-m", "zenoqi.services.cli", "--stack", str(stack), "up"],
                       capture_output=True, text=True, timeout=30)
    assert r.returncode == 2 and "write 'zenoqi.services.dcm'" in r.stderr, r.stderr


def test_up_and_down(stack_factory, tmp_path):
    path = stack_factory(["ALMemory"])
    env = {**os.environ, "ZENOQI_RUN_DIR": str(tmp_path)}
    up = subprocess.Popen([sys.executable, "-m", "zenoqi.services.cli", "--stack", str(path), "up",
                           "--log-dir", str(tmp_path / "logs")], stdout=subprocess.PIPE, text=True, env=env)
    said = up.stdout.readline()
    assert said == f"config: {path.resolve()}, {(path.parent / 'almemory.yaml').resolve()}\n", said  # what it read
    line = up.stdout.readline()
    assert line.startswith("up: ALMemory"), line
    r = subprocess.run([sys.executable, "-m", "zenoqi.services.cli", "--stack", str(path), "--json", "services"],
                       capture_output=True, text=True, env=env, timeout=30)
    assert json.loads(r.stdout) == {"ALMemory": {}}
    r = subprocess.run([sys.executable, "-m", "zenoqi.services.cli", "--stack", str(path), "down"],
                       capture_output=True, text=True, env=env, timeout=60)
    assert r.returncode == 0, r.stderr
    assert up.wait(30) == 0
    assert "down: ALMemory (0)" in up.stdout.read()
