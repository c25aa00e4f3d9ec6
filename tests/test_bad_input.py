"""A careless or hostile caller's bad input, case by case, through the running stack: each call
is refused with a typed error that names what was wrong, no traceback lands in a service's log
for it, no task is left booked, and afterwards every service is alive with the same pid and a
marker key is unchanged."""
from __future__ import annotations

import math
import time

import pytest
from conftest import write_stack

from services.runtime.config import StackConfig, load_model
from services.runtime.launcher import Supervisor
from shared_memory.client import Session
from shared_memory.errors import BadArgumentsError, ZenoqiError

MARKER = ("badinput/marker", {"kept": [1, 2.5, "three"]})
NAN, INF = math.nan, math.inf

#: (service, method, args, what the error must say)
CASES = [
    # strings are not numbers or flags
    ("ALMotion", "setAngles", ["HeadYaw", 0.1, "0.5"], r"argument fractionMaxSpeed: Input should be a valid number"),
    ("ALMotion", "setAngles", ["HeadYaw", "0.1", 0.5], r"argument angles"),
    (
        "ALMotion",
        "angleInterpolation",
        ["HeadYaw", [0.1], [1.0], "yes"],
        r"argument isAbsolute: Input should be a valid boolean",
    ),
    ("ALMotion", "getAngles", ["Body", "true"], r"argument useSensors"),
    ("ALMotion", "getAngles", ["Body", 2], r"argument useSensors"),
    ("ALMotion", "setStiffnesses", ["Head", "1"], r"argument stiffnesses"),
    ("ALMotion", "moveTo", ["0.1", 0.0, 0.0], r"x must be a number, got '0.1' \(str\)"),
    ("ALMotion", "move", [0.1, 0.0, "fast"], r"argument"),
    ("ALMotion", "getPosition", ["LArm", "0", True], r"argument"),
    ("ALMotion", "setFallManagerEnabled", ["no"], r"argument"),
    # empty, mismatched and non-finite trajectories
    ("ALMotion", "angleInterpolation", ["HeadYaw", [], []], r"angleLists is empty"),
    (
        "ALMotion",
        "angleInterpolation",
        [["HeadYaw", "HeadPitch"], [[0.1], [0.1]], [[1.0]]],
        r"2 joints need as many angle and time lists",
    ),
    ("ALMotion", "angleInterpolation", ["HeadYaw", [0.1, 0.2], [1.0]], r"HeadYaw has 2 angles for 1 times"),
    ("ALMotion", "angleInterpolation", ["HeadYaw", [NAN], [1.0]], r"must be finite numbers, got nan"),
    ("ALMotion", "angleInterpolation", ["HeadYaw", [0.1], [INF]], r"must be finite numbers, got inf"),
    ("ALMotion", "angleInterpolation", ["HeadYaw", [0.1, 0.2], [1.0, 0.5]], r"positive and increasing"),
    ("ALMotion", "stiffnessInterpolation", ["Body", [], []], r"stiffnessLists is empty"),
    ("ALMotion", "stiffnessInterpolation", ["HeadYaw", [[]], [[]]], r"at least one \(got 0 stiffnesses, 0 times\)"),
    ("ALMotion", "stiffnessInterpolation", ["HeadYaw", [1.5], [1.0]], r"stiffnesses in \[0, 1\]"),
    ("ALMotion", "stiffnessInterpolation", ["HeadYaw", [NAN], [1.0]], r"finite numbers, got nan"),
    ("ALMotion", "setAngles", ["HeadYaw", NAN, 0.5], r"angles must be finite numbers, got nan"),
    ("ALMotion", "setAngles", ["HeadYaw", 0.1, 0.0], r"fractionMaxSpeed must be in \(0, 1\]"),
    ("ALMotion", "setAngles", [["HeadYaw", "HeadPitch"], [0.1], 0.5], r"2 joints but 1 angles"),
    ("ALMotion", "setAngles", ["Nose", 0.1, 0.5], r"Nose"),
    ("ALMotion", "setStiffnesses", ["Head", NAN], r"nan"),
    ("ALMotion", "getLimits", ["Tail"], r"Tail"),
    # unknown methods and missing parameters
    ("ALMotion", "moveToo", [0.1, 0.0, 0.0], r"has no method 'moveToo'"),
    ("ALMotion", "setAngles", ["HeadYaw", 0.1], r"argument fractionMaxSpeed: Missing required argument"),
    ("ALMemory", "insertData", ["only-key"], r"missing|required"),
    ("ALMemory", "getData", [42], r"key"),
    # keys are names, not patterns
    ("ALMemory", "insertData", ["a/*/b", 7], r"'\*' may not appear in a key name"),
    ("ALMemory", "insertData", ["a/$*", 7], r"'\$' '\*' may not appear"),
    ("ALMemory", "insertData", ["k?x=1", 7], r"'\?' may not appear"),
    ("ALMemory", "raiseEvent", ["ev/**", 1], r"'\*' may not appear"),
    ("ALMemory", "declareEvent", ["a//b"], r"an empty part between '/'"),
    ("ALMemory", "insertListData", [[["fine", 1], ["bad#", 2]]], r"'#' may not appear"),
    # the DCM: timed commands and faults
    ("DCM", "set", [["HeadYaw/Position/Actuator/Value", "Merge", [[NAN, 0]]]], r"holds NaN"),
    ("DCM", "set", [["HeadYaw/Position/Actuator/Value", "Merge", [[0.1, INF]]]], r"holds infinity"),
    ("DCM", "set", [["HeadYaw/Position/Actuator/Value", "Merge", [["0.1", 0]]]], r"must hold numbers"),
    (
        "DCM",
        "injectFault",
        ["push", {"direction": NAN, "impulse": 3.0}],
        r"direction must be a number in \[-360, 360\], got nan",
    ),
    ("DCM", "injectFault", ["push", {"impulse": "x"}], r"missing parameter 'direction'"),
    ("DCM", "injectFault", ["push", {"direction": 0, "impulse": "x"}], r"impulse must be a number .*got 'x' \(str\)"),
    ("DCM", "injectFault", ["push", {}], r"missing parameter 'direction'"),
    ("DCM", "injectFault", ["encoder", {"joint": "LKneePitch", "amount": NAN}], r"amount must be a number .*got nan"),
    ("DCM", "injectFault", ["inertial_spike", {"sensor": "AngleY", "value": NAN}], r"value must be a number .*got nan"),
    ("DCM", "injectFault", ["teleport", {}], r"unknown fault 'teleport'"),
    ("DCM", "injectFault", ["hold", {"on": "yes"}], r"on must be true or false"),
    ("DCM", "getCommandTrace", [0], r"count must be an int in 1..1024"),
]


@pytest.fixture(scope="module")
def stack(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("badinput")
    path = write_stack(tmp, ["ALMemory", "DCM", "ALRobotPose", "ALMotion"], clock="sim",
                       service_configs={"DCM": {"backend_params": {"posture": "StandInit", "stiffness": 1.0}}})
    sup = Supervisor(path, log_dir=tmp / "logs", restart=False)
    sup.start(wait_timeout=60)
    s = Session(load_model(path, StackConfig).client_zenoh().open(), timeout=10)
    s.service("ALMemory").insertData(*MARKER)
    pids = sup.pids()
    yield s, sup, pids, tmp / "logs"
    s.close()
    sup.stop()


@pytest.mark.parametrize("service, method, args, said", CASES, ids=[f"{c[0]}.{c[1]}-{i}" for i, c in enumerate(CASES)])
def test_bad_input_is_refused_by_name_and_changes_nothing(stack, service, method, args, said):
    s, sup, pids, logs = stack
    with pytest.raises(ZenoqiError, match=said) as err:
        s.call(service, method, *args)
    assert type(err.value).__name__ in (
        "BadArgumentsError",
        "UnknownMethodError",
        "CommandError",
        "KeyNotFoundError",
    ), f"{type(err.value).__name__}: {err.value}"
    assert sup.pids() == pids, "a service restarted"
    assert s.service("ALMemory").getData(MARKER[0]) == MARKER[1]
    if service == "ALMotion":
        assert s.service("ALMotion").getTaskList() == [], "a refused call left a task booked"


def test_no_traceback_in_any_log_and_the_robot_still_moves(stack):
    s, sup, pids, logs = stack
    time.sleep(0.5)
    for log in logs.glob("*.log"):
        assert "Traceback" not in log.read_text(), f"a traceback in {log.name} for a caller's mistake"
    motion = s.service("ALMotion")
    motion.setStiffnesses("Head", 1.0)
    motion.setAngles("HeadYaw", 0.3, 0.3)
    end = time.monotonic() + 30
    while abs(motion.getAngles("HeadYaw", True)[0] - 0.3) > 0.05 and time.monotonic() < end:
        time.sleep(0.05)
    assert abs(motion.getAngles("HeadYaw", True)[0] - 0.3) < 0.05
    assert sup.pids() == pids and s.service("DCM").getStatus()["status"] == "ok"


def test_numbers_still_pass_as_numbers_and_0_1_as_flags(stack):
    """Strictness refuses text, not NAOqi's usual forms: an int for a float, 0/1 for a flag."""
    s, *_ = stack
    motion = s.service("ALMotion")
    assert len(motion.getAngles("Head", 1)) == 2  # libqi converts 0/1 to a flag
    motion.setStiffnesses("Head", 1)  # an int for a float
    with pytest.raises(BadArgumentsError):
        motion.getAngles("Head", 0.5)


def test_almotion_before_any_frame_neither_reads_nor_moves_the_robot(tmp_path):
    """No DCM yet, so the robot has not been read: a query says so instead of answering zeros
    (a made-up posture), and a motion is refused (a plan from zero angles would jump)."""
    from conftest import running_stack

    from shared_memory import connect
    from shared_memory.errors import MotionRefused
    with running_stack(tmp_path, ["ALMemory", "ALMotion"], clock="wall") as (cfg, _):
        with connect(f"tcp/127.0.0.1:{cfg.ports['ALMemory']}") as s:
            m = s.service("ALMotion")
            calls = [("getAngles", ["Body", True]), ("getStiffnesses", ["Body"]), ("getPosition", ["LArm", 0, False]),
                     ("getCOM", ["Body", 0, True]), ("setAngles", ["HeadYaw", 0.3, 0.2]),
                     ("setStiffnesses", ["Head", 1.0]), ("angleInterpolation", ["HeadYaw", [0.2], [1.0]])]
            for method, args in calls:
                with pytest.raises(MotionRefused, match="no sensor frame from the DCM yet"):
                    getattr(m, method)(*args)
            assert m.getTaskList() == [] and m.getJointNames("Head") == ["HeadYaw", "HeadPitch"]  # the service is up
