"""zenoqi as an installed package: the wheel built from this checkout, installed with its
dependencies into a fresh virtual environment in a temporary folder, runs there as a user runs
it: ``zenoqi up`` on the shipped configuration, ``zenoqi services``, a NAOqi script through
``import zenoqi``, ``zenoqi init`` and ``--stack``, ``zenoqi down``. Nothing of the checkout is
on the path (the commands run in an empty folder, without PYTHONPATH)."""
from __future__ import annotations

import email
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import pytest
import yaml

import zenoqi

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "tests" / "naoqi_scripts" / "almotion_tour.py"
#: what `zenoqi services` lists of the shipped stack (ALRobotPosture is served by ALMotion)
SERVICES = ["ALMemory", "ALMotion", "ALRobotPose", "ALRobotPosture", "DCM"]
#: the ports of the shipped configs/stack.yaml, which `zenoqi up` uses without --stack
SHIPPED_PORTS = yaml.safe_load((ROOT / "configs" / "stack.yaml").read_text())["ports"]


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(the wheel, the fresh environment's bin/, an empty working folder, its environment)."""
    tmp = tmp_path_factory.mktemp("wheel")
    assert ROOT not in tmp.parents
    # built from a copy: a build/ left in the checkout would put stale modules in the wheel
    src = tmp / "src"
    shutil.copytree(ROOT, src, symlinks=True, ignore=shutil.ignore_patterns(
        ".git", ".venv", "out", "build", "*.egg-info", "__pycache__", ".*_cache", "wheels", "rootfs*"))
    built = subprocess.run([sys.executable, "-m", "pip", "wheel", str(src), "--no-deps", "-q",
                            "-w", str(tmp / "dist")], capture_output=True, text=True, timeout=600)
    assert built.returncode == 0, built.stderr[-3000:]
    wheel = next((tmp / "dist").glob("zenoqi-*.whl"))
    subprocess.run([sys.executable, "-m", "venv", str(tmp / "venv")], check=True, timeout=300)
    bin_ = tmp / "venv" / "bin"
    got = subprocess.run([str(bin_ / "pip"), "install", "-q", "--disable-pip-version-check", str(wheel)],
                         capture_output=True, text=True, timeout=900)
    assert got.returncode == 0, got.stderr[-3000:]
    work = tmp / "work"
    work.mkdir()
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "ZENOQI_CONFIG_DIR", "VIRTUAL_ENV", "PYTHONHOME")}
    env.update(PATH=f"{bin_}:{env.get('PATH', '')}", ZENOQI_RUN_DIR=str(tmp))
    yield wheel, bin_, work, env
    shutil.rmtree(tmp / "venv", ignore_errors=True)  # 0.8 GB of dependencies


def test_the_wheel_is_one_distribution_under_one_name_with_the_configs_and_an_index_s_metadata(installed):
    wheel = installed[0]
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
        meta = email.message_from_string(z.read(next(n for n in names if n.endswith("/METADATA"))).decode())
    assert {n.split("/")[0] for n in names} == {"zenoqi", f"zenoqi-{zenoqi.__version__}.dist-info"}
    shipped = {f.name for f in (ROOT / "configs").glob("*.yaml")}
    assert {n.split("/")[-1] for n in names if n.startswith("zenoqi/configs/")} == shipped
    assert meta["Version"] == zenoqi.__version__ and meta["License-Expression"] == "Apache-2.0"
    assert any(c.startswith("Programming Language :: Python :: 3.11") for c in meta.get_all("Classifier"))
    assert {u.split(",")[0] for u in meta.get_all("Project-URL")} >= {"Homepage", "Source", "Issues"}


def _free(port: int) -> bool:
    with socket.socket() as so:
        so.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            so.bind(("127.0.0.1", port))
            return True
        except OSError:
            return False


def test_installed_zenoqi_runs_from_any_folder_on_its_shipped_configuration(installed):
    _, bin_, work, env = installed

    def run(*argv, timeout=120):
        return subprocess.run([str(a) for a in argv], cwd=work, env=env, capture_output=True, text=True,
                              timeout=timeout)

    where = run(bin_ / "python", "-c", "import zenoqi, importlib.util as u; print(zenoqi.__file__); "
                "print([n for n in ('services', 'shared_memory', 'robot_sim', 'lab') if u.find_spec(n)])")
    assert where.returncode == 0, where.stderr
    path, squatted = where.stdout.splitlines()
    assert Path(path).is_relative_to(bin_.parent) and squatted == "[]"  # the wheel's, and no generic name
    version = run(bin_ / "zenoqi", "--version")
    assert version.stdout.strip() == f"zenoqi {zenoqi.__version__}"

    taken = [p for p in SHIPPED_PORTS.values() if not _free(p)]
    assert not taken, f"the shipped stack's ports {taken} are taken on this machine: stop what holds them"
    up = subprocess.Popen([bin_ / "zenoqi", "up"], cwd=work, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    try:
        lines = []
        end = time.monotonic() + 120
        while time.monotonic() < end and not (lines and lines[-1].startswith(("up:", "error", "Traceback"))):
            line = up.stdout.readline()
            if not line and up.poll() is not None:
                break
            lines.append(line)
        said = "".join(lines)
        assert lines and lines[-1].startswith("up:"), said
        config = next(x for x in lines if x.startswith("config: "))
        read = config[len("config: "):].strip().split(", ")
        assert len(read) == 5 and all(Path(f).is_relative_to(bin_.parent) for f in read), config  # the package's own
        assert Path(read[0]).name == "stack.yaml"

        services = run(bin_ / "zenoqi", "--json", "services")
        assert services.returncode == 0, services.stderr
        assert sorted(json.loads(services.stdout)) == SERVICES

        # a NAOqi script, changed in its import and connect lines only, run by the installed Python
        shutil.copy(SCRIPT, work / SCRIPT.name)
        url = f"tcp/127.0.0.1:{SHIPPED_PORTS['ALMemory']}"
        tour = run(bin_ / "python", SCRIPT.name, url, timeout=600)
        assert tour.returncode == 0, tour.stdout[-3000:] + tour.stderr[-3000:]
        assert int(tour.stdout.strip().splitlines()[-1].split()[-1]) >= 42
        probe = run(bin_ / "python", "-c", f"""
import zenoqi
with zenoqi.connect({url!r}) as s:
    m = s.service("ALMotion")
    try:
        m.noSuchMethod()
    except zenoqi.UnknownMethodError as e:
        print("typed:", type(e).__name__)
    print(m.version(), zenoqi.motion.FRAME_ROBOT, zenoqi.ALMemoryFastAccess.__name__)
""")
        assert probe.returncode == 0, probe.stderr[-3000:]
        assert probe.stdout.split() == ["typed:", "UnknownMethodError", zenoqi.__version__, "2", "ALMemoryFastAccess"]

        # an editable copy of the configuration, named by --stack
        made = run(bin_ / "zenoqi", "init", "robot")
        assert made.returncode == 0 and "robot/stack.yaml" in made.stdout, made.stderr
        assert sorted(f.name for f in (work / "robot").iterdir()) == sorted(
            f.name for f in (ROOT / "configs").glob("*.yaml"))
        again = run(bin_ / "zenoqi", "init", "robot")
        assert again.returncode == 2 and "--force" in again.stderr  # nothing overwritten unasked
        mine = work / "robot" / "stack.yaml"
        same = run(bin_ / "zenoqi", "--stack", mine, "--json", "services")
        assert sorted(json.loads(same.stdout)) == SERVICES, same.stderr
        mine.write_text(mine.read_text().replace("namespace: nao", "namespace: mine"))
        other = run(bin_ / "zenoqi", "--stack", mine, "--json", "services")  # another robot's name: none of it up
        assert other.returncode == 0 and json.loads(other.stdout) == {}, other.stderr

        # the simulator, a benchmark (its own stack, from the package's configuration) and the view
        render = run(bin_ / "zenoqi", "sim", "render", "push", "--out", "push.png")
        assert render.returncode == 0 and (work / "push.png").stat().st_size > 10_000, render.stderr[-2000:]
        bench = run(bin_ / "zenoqi", "bench", "memory", timeout=300)
        assert bench.returncode == 0, bench.stdout[-2000:] + bench.stderr[-2000:]
        copied = next(x for x in bench.stdout.splitlines() if x.startswith("config: "))
        assert str(bin_.parent) in copied and "inserts/s" in bench.stdout, copied
        view = run(bin_ / "zenoqi", "view", "--seconds", "1")  # installed without the 'view' extra
        assert view.returncode == 2 and "pip install 'zenoqi[view]'" in view.stderr, view.stderr[-2000:]

        down = run(bin_ / "zenoqi", "down", timeout=60)
        assert down.returncode == 0 and down.stdout.strip() == "down", down.stderr
        assert up.wait(30) == 0
    finally:
        if up.poll() is None:
            up.send_signal(signal.SIGTERM)
            up.wait(30)
