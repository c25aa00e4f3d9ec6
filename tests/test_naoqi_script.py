"""A NAOqi ALMotion script, changed only in its import and connect lines, runs to its end
against the simulated NAO, as a user would run it: a subprocess on a fresh session that must
exit. After its rest() the robot is crouched and limp, and no fall was called."""
import subprocess
import sys
from pathlib import Path

from conftest import running_stack

from zenoqi import connect

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "tests" / "naoqi_scripts" / "almotion_tour.py"


def test_the_naoqi_script_runs_unchanged(tmp_path):
    with running_stack(tmp_path, ["ALMemory", "DCM", "ALRobotPose", "ALMotion"], clock="sim") as (cfg, _):
        url = f"tcp/127.0.0.1:{cfg.ports['ALMemory']}"
        r = subprocess.run([sys.executable, str(SCRIPT), url], cwd=ROOT, capture_output=True, text=True,
                           timeout=600)
        assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
        calls = int(r.stdout.strip().splitlines()[-1].split()[-1])
        assert calls >= 42
        assert "robotIsWakeUp: False" in r.stdout
        with connect(url) as s:
            pose = s.service("ALRobotPose")
            assert s.service("ALRobotPosture").getPosture() == "Crouch", (  # rest(): crouched, limp
                pose.getActualPoseAndTime(), s.service("ALMemory").getData("ALRobotPose/RawPose"),
                s.service("ALMotion").getFallManagerState()["state"], r.stdout[-1500:])
            assert max(s.service("ALMotion").getStiffnesses("Body")) == 0.0
            falls = [e for e in s.service("ALMemory").getEventList() if e == "robotHasFallen"]
            assert not falls or s.service("ALMemory").getEventHistory("robotHasFallen") == []


WHOLEBODY = ROOT / "tests" / "naoqi_scripts" / "almotion_wholebody.py"


def test_the_naoqi_whole_body_script_runs_without_a_fall(tmp_path):
    """The torso example, an arm and the head under whole-body control, the CoM over each
    foot: the robot stays up throughout (the fall manager never acts), then rests."""
    with running_stack(tmp_path, ["ALMemory", "DCM", "ALRobotPose", "ALMotion"], clock="sim") as (cfg, _):
        url = f"tcp/127.0.0.1:{cfg.ports['ALMemory']}"
        r = subprocess.run([sys.executable, str(WHOLEBODY), url], cwd=ROOT, capture_output=True, text=True,
                           timeout=600)
        assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
        assert int(r.stdout.strip().splitlines()[-1].split()[-1]) >= 20
        torso = next(line for line in r.stdout.splitlines() if line.startswith("getPosition Torso"))
        assert abs(float(torso.split("[")[1].split(",")[2]) - 0.25) < 0.01, torso
        with connect(url) as s:
            mem = s.service("ALMemory")
            for ev in ("ALMotion/RobotIsFalling", "robotHasFallen"):  # never raised: no such event
                assert ev not in mem.getEventList() or mem.getEventHistory(ev) == [], r.stdout[-1500:]
            assert s.service("ALRobotPosture").getPosture() == "Crouch"


README = ROOT / "README.md"


def test_the_readme_s_python_example_runs_as_written(tmp_path):
    """The README's example, through ``import zenoqi``, run as a user runs it (its address the
    only change: the test stack's port)."""
    text = README.read_text()
    block = text.split("```python\n", 1)[1].split("```", 1)[0]
    assert block.startswith("import zenoqi\n")
    with running_stack(tmp_path, ["ALMemory", "DCM", "ALRobotPose", "ALMotion"], clock="sim") as (cfg, _):
        script = tmp_path / "example.py"
        script.write_text(block.replace("tcp/127.0.0.1:7447", f"tcp/127.0.0.1:{cfg.ports['ALMemory']}"))
        r = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
        lines = r.stdout.splitlines()
        assert "myEvent: {'hello': 'world'}" in lines, r.stdout
        walked = next(line for line in lines if line.startswith("True ["))  # result(task): moveTo's True
        assert float(walked.split("[")[1].split(",")[0]) > 0.4, walked  # and the robot 0.5 m on
