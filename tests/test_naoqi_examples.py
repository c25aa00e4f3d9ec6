"""The corpus of NAOqi example scripts (``tests/naoqi_examples/``), each written as Aldebaran's
published examples are and changed only in its import and connect lines, run as a user runs
it: a subprocess on a fresh session that must exit, against the simulated NAO (sim clock).
Each one's ``label: value`` lines are checked for what its example shows: the arm reaches,
the robot walks the distance, the event fires."""
from __future__ import annotations

import ast
import math
import subprocess
import sys
from pathlib import Path

import pytest
from test_fall_manager_process import Rig, started

from zenoqi.services.runtime.config import StackConfig, load_model

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "tests" / "naoqi_examples"


def _near(a, b, tol):
    return abs(a - b) <= tol


#: what each example shows, checked on what it printed
SHOWS = {
    "almotion_wakeUp": lambda o: o["awake"] is True and o["stiffness after wakeUp"] >= 0.9
    and o["awake after rest"] is False and o["stiffness after rest"] == 0.0,
    "almotion_setStiffnesses": lambda o: o["head stiffnesses"] == pytest.approx([0.6, 0.6])
    and o["head stiffnesses after"] == [1.0, 1.0],
    # a blocking call returns as its last key is due; the frame read then may be a cycle short of it
    "almotion_stiffnessInterpolation": lambda o: o["head stiffnesses"] == pytest.approx([1.0, 1.0], abs=0.03),
    "almotion_angleInterpolation": lambda o: _near(o["yaw after first move"], 1.0, 0.05)
    and o["head at the end"] == pytest.approx([0.0, 0.0], abs=0.05),
    "almotion_angleInterpolationWithSpeed": lambda o: o["arm"] == pytest.approx(o["target"], abs=0.06),
    "almotion_angleInterpolationBezier": lambda o: _near(o["yaw at the end"], 0.0, 0.05),
    "almotion_setAngles": lambda o: abs(o["returned at once, yaw"]) < 0.3 and _near(o["yaw after waiting"], 0.5, 0.05),
    "almotion_changeAngles": lambda o: _near(o["yaw after two changes"], 0.5, 0.06),
    "almotion_getAngles": lambda o: o["joints"] == 26 and o["largest error"] < 0.1 and o["limits"] == 26,
    "almotion_openHand": lambda o: o["open"] > 0.8 and o["closed"] < 0.2,
    "almotion_move": lambda o: o["velocity"][0] > 0.0 and o["moved x"] > 0.02 and o["active"] is False,
    "almotion_moveTo": lambda o: o["robot move"] == pytest.approx([0.2, 0.0], abs=0.04),
    "almotion_moveToward": lambda o: o["moved"][0] > 0.03 and o["moved"][1] > 0.1,
    "almotion_moveToWithConfig": lambda o: o["arrived"] is True and _near(o["moved x"], 0.15, 0.04)
    and o["default MaxStepX"] > 0.02,
    # the left foot 4 cm past the right, the right 4 cm past it, the feet closed: 6 to 8 cm on
    "almotion_setFootSteps": lambda o: 0.04 < o["moved x"] < 0.1,
    "almotion_getFootSteps": lambda o: o["parts"] == 3 and len(o["feet now"]) == 2
    and o["steps that cannot change"] <= 1 and o["steps that can"] >= 1
    and set(o["legs"]) <= {"LLeg", "RLeg"},
    "almotion_robotPosition": lambda o: o["next"][:2] == pytest.approx(o["reached"][:2], abs=0.05),
    "almotion_getMoveConfig": lambda o: all(lo <= d <= hi for lo, d, hi in zip(o["Min"], o["Default"], o["Max"])),
    "almotion_cartesianArm1": lambda o: o["back at the start"] < 0.01 and o["at the target"] < 0.015,
    "almotion_cartesianArm2": lambda o: o["LArm off by"] < 0.015 and o["RArm off by"] < 0.015,
    "almotion_cartesianTorso": lambda o: abs(o["torso back to"]) < 0.01 and o["fall manager"] == "Monitoring",
    "almotion_transformInterpolations": lambda o: o["height off by"] < 0.015,
    "almotion_getPosition": lambda o: o["LLeg"][2] == pytest.approx(0.0, abs=0.01) and o["Head"][2] > 0.35
    and o["transform rows"] == 16 and 0.2 < o["com"][2] < 0.35 and _near(o["mass"], 5.36, 0.05),
    "almotion_taskManagement": lambda o: o["listed"] == ["angleInterpolation"] and o["available"] is False
    and o["still running"] is False and o["available after"] is True and o["running after stop"] is False
    and o["yaw"] > -1.0,
    "alrobotposture_goToPosture": lambda o: {"Sit", "Stand", "StandInit", "Crouch"} <= set(o["postures"])
    and o["after Sit"] == ["Sit", "Sitting"] and o["after StandInit"] == ["StandInit", "Standing"]
    and o["again"] is True,
    "almemory_events": lambda o: o["read back"] == [1, 2, 3] and o["heard"] == ["hello"] and o["listed"] is True
    and o["events"] is True,
    "almemory_sensors": lambda o: 3.0 < o["weight on the feet"] < 7.0 and all(abs(a) < 0.3 for a in o["trunk angles"])
    and 0.0 <= o["battery"] <= 1.0,
    "almotion_wbEffectorControlHead": lambda o: o["head yaw"] > 0.2 and o["fall manager"] == "Monitoring",
    "almotion_postWait": lambda o: o["loops while walking"] >= 3 and o["running"] is False,
}


def test_the_corpus_is_every_example_and_has_the_size_asked():
    assert sorted(p.stem for p in EXAMPLES.glob("*.py")) == sorted(SHOWS) and len(SHOWS) >= 25
    for p in EXAMPLES.glob("*.py"):  # NAOqi's but for the import and the connect
        lines = p.read_text().splitlines()
        assert sum("# NAOqi:" in line for line in lines) == 2, p.name
        assert [line for line in lines if "zenoqi" in line and "# NAOqi:" not in line] == [], p.name


def parse(out: str) -> dict:
    """``label: value`` lines, the value read as a Python literal."""
    found = {}
    for line in out.splitlines():
        label, sep, value = line.partition(": ")
        if sep:
            try:
                found[label] = ast.literal_eval(value)
            except (ValueError, SyntaxError):
                found[label] = value
    return found


@pytest.fixture(scope="module")
def rig(tmp_path_factory):
    r = started(Rig, tmp_path_factory.mktemp("examples"), standing=True)
    try:
        yield r
    finally:
        r.close()


@pytest.mark.parametrize("name", sorted(SHOWS))
def test_a_naoqi_example_runs_and_shows_what_its_example_shows(rig, name):
    if rig.motion.getFallManagerState()["state"] != "Monitoring" or rig.pose.getActualPoseAndTime()[0] != "Stand":
        rig.standing()  # one example's fall must not fail the next ones
    falls_before = sum(e == "robotHasFallen" for e, _ in rig.events)
    url = f"tcp/127.0.0.1:{load_model(rig.path, StackConfig).ports['ALMemory']}"
    r = subprocess.run([sys.executable, str(EXAMPLES / f"{name}.py"), url], cwd=EXAMPLES, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-3000:]
    seen = parse(r.stdout)
    assert SHOWS[name](seen), r.stdout[-3000:]
    assert not any(isinstance(v, float) and math.isnan(v) for v in seen.values())
    assert sum(e == "robotHasFallen" for e, _ in rig.events) == falls_before, f"{name}: the robot fell"
