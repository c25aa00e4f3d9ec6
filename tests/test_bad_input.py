"""A careless or hostile caller's bad input, case by case, through the running stack: each call
is refused with a typed error that names what was wrong, no traceback lands in a service's log
for it, no task is left booked, and afterwards every service is alive with the same pid and a
marker key is unchanged."""
from __future__ import annotations

import math
import time

import pytest
from conftest import write_stack

from zenoqi.services.runtime.config import StackConfig, load_model
from zenoqi.services.runtime.launcher import Supervisor
from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.codec import decode, encode
from zenoqi.shared_memory.errors import BadArgumentsError, KeyNotFoundError, ZenoqiError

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
    # more of ALMotion: lengths, ranges, names, types and the precondition named
    ("ALMotion", "setStiffnesses", ["Head", [1.0, 0.5, 0.2]], r"2 joints but 3 stiffnesses"),
    ("ALMotion", "setStiffnesses", ["Head", 2.0], r"stiffness of HeadYaw must be in \[0, 1\], got 2.0"),
    ("ALMotion", "setStiffnesses", ["Head", -0.5], r"must be in \[0, 1\], got -0.5"),
    ("ALMotion", "setStiffnesses", [42, 1.0], r"argument names.str: Input should be a valid string \(got int 42\)"),
    ("ALMotion", "getStiffnesses", ["Wing"], r"unknown joint or chain name 'Wing'"),
    ("ALMotion", "changeAngles", ["HeadYaw", NAN, 0.2], r"angles must be finite numbers, got nan"),
    ("ALMotion", "changeAngles", ["HeadYaw", 0.1, 1.5], r"fractionMaxSpeed must be in \(0, 1\], got 1.5"),
    ("ALMotion", "changeAngles", ["HeadYaw", "a", 0.2], r"argument changes.float: Input should be a valid number"),
    ("ALMotion", "angleInterpolationWithSpeed", ["HeadYaw", 0.2, 0.0], r"fractionMaxSpeed must be in \(0, 1\]"),
    ("ALMotion", "angleInterpolationWithSpeed", ["HeadYaw", INF, 0.5], r"angles must be finite numbers, got inf"),
    ("ALMotion", "angleInterpolationWithSpeed", ["Foo", 0.2, 0.5], r"unknown joint or chain name 'Foo'"),
    ("ALMotion", "angleInterpolationBezier", ["HeadYaw", [], []], r"1 joints need as many time and control-point"),
    ("ALMotion", "angleInterpolationBezier", [["HeadYaw"], [[1.0]], "x"], r"a control point of HeadYaw is \[angle"),
    ("ALMotion", "angleInterpolation", ["HeadYaw", [0.1], [-1.0]], r"positive and increasing, got \[-1.0\]"),
    ("ALMotion", "angleInterpolation", ["HeadYaw", [0.1], [0.0]], r"positive and increasing, got \[0.0\]"),
    ("ALMotion", "stiffnessInterpolation", ["HeadYaw", [0.5], [-1.0]], r"increasing positive times"),
    ("ALMotion", "stiffnessInterpolation", ["Nose", [0.5], [1.0]], r"unknown joint or chain name 'Nose'"),
    ("ALMotion", "getAngles", ["Wing", True], r"unknown joint or chain name 'Wing'"),
    ("ALMotion", "getAngles", [None, True], r"argument names.str: Input should be a valid string \(got NoneType"),
    ("ALMotion", "getLimits", [7], r"argument name.str: Input should be a valid string \(got int 7\)"),
    ("ALMotion", "getBodyNames", ["Tail"], r"unknown joint or chain name 'Tail'"),
    ("ALMotion", "getJointNames", ["Tail"], r"unknown joint or chain name 'Tail'"),
    ("ALMotion", "openHand", ["MiddleHand"], r"hand must be 'LHand' or 'RHand', got 'MiddleHand'"),
    ("ALMotion", "closeHand", [3], r"argument handName: Input should be a valid string \(got int 3\)"),
    ("ALMotion", "setExternalCollisionProtectionEnabled", ["Legs2", True], r"not supported: the NAO has no"),
    ("ALMotion", "setCollisionProtectionEnabled", ["Tail", True], r"chain must be Arms, LArm or RArm, got 'Tail'"),
    ("ALMotion", "getCollisionProtectionEnabled", ["Tail"], r"chain must be Arms, LArm or RArm, got 'Tail'"),
    ("ALMotion", "isCollision", ["Tail"], r"chain must be Arms, LArm or RArm, got 'Tail'"),
    ("ALMotion", "killTask", ["abc"], r"argument motionTaskID: Input should be a valid integer \(got str 'abc'\)"),
    ("ALMotion", "killTask", [1.5], r"argument motionTaskID: Input should be a valid integer \(got float 1.5\)"),
    ("ALMotion", "areResourcesAvailable", ["HeadYaw"], r"argument resourceNames: Input should be a valid list"),
    ("ALMotion", "areResourcesAvailable", [["Nose"]], r"unknown joint or chain name 'Nose'"),
    ("ALMotion", "killTasksUsingResources", [["Nose"]], r"unknown joint or chain name 'Nose'"),
    ("ALMotion", "goToPosture", ["Flying", 0.5], r"unknown posture 'Flying'; known: Stand, StandInit"),
    ("ALMotion", "goToPosture", ["Stand", 0.0], r"maxSpeedFraction must be in \(0, 1\], got 0.0"),
    ("ALMotion", "goToPosture", ["Stand", NAN], r"maxSpeedFraction must be in \(0, 1\], got nan"),
    ("ALMotion", "goToPosture", ["Stand", "fast"], r"argument maxSpeedFraction: Input should be a valid number"),
    ("ALMotion", "move", [NAN, 0.0, 0.0], r"velocities must be finite numbers, got \[nan, 0.0, 0.0\]"),
    ("ALMotion", "move", [0.1, INF, 0.0], r"velocities must be finite numbers, got \[0.1, inf, 0.0\]"),
    ("ALMotion", "moveToward", [2.0, 0.0, 0.0], r"normalised velocities must be in \[-1, 1\], got \[2.0"),
    ("ALMotion", "moveToward", [0.5, 0.0, 0.0, [["Bogus", 1]]], r"unknown moveConfig setting 'Bogus'; known: MaxStepX"),
    ("ALMotion", "moveTo", [NAN, 0.0, 0.0], r"finite numbers, got \[nan, 0.0, 0.0\]"),
    ("ALMotion", "moveTo", [[[0.1, 0.0]]], r"targets must be \[x, y, theta\] lists, got \[\[0.1, 0.0\]\]"),
    ("ALMotion", "moveTo", [0.1, 0.0, 0.0, [["MaxStepX", "x"]]], r"MaxStepX must be a finite number, got 'x'"),
    ("ALMotion", "moveAlong", ["x"], r"a trajectory is \[\"Holonomic\", path, theta, time\]"),
    ("ALMotion", "setWalkTargetVelocity", [0.5, 0.0, 0.0, 2.0], r"Frequency must be in \[0, 1\], got 2.0"),
    ("ALMotion", "setFootSteps", [["LLeg"], [[0.05, 0.1, 0.0]], ["soon"], True],
     r"timeList must hold one finite number of seconds per step, got \['soon'\]"),
    ("ALMotion", "setFootSteps", [["LLeg", "RLeg"], [[0.05, 0.1, 0.0]], [0.5], True], r"one leg name and one \[x"),
    ("ALMotion", "setFootSteps", [["Tail"], [[0.05, 0.1, 0.0]], [0.5], True], r"step 0: leg must be LLeg or RLeg"),
    ("ALMotion", "setFootStepsWithSpeed", [["LLeg"], [[0.05, 0.1, 0.0]], [NAN], True],
     r"fractionMaxSpeed must be a number in \(0, 1\], got nan"),
    ("ALMotion", "setMoveArmsEnabled", ["yes", True], r"argument leftArmEnable: Input should be a valid boolean"),
    ("ALMotion", "getMoveArmsEnabled", ["Tail"], r"unknown joint or chain name 'Tail'"),
    ("ALMotion", "getMoveConfig", ["Turbo"], r"config must be Default, Max or Min, got 'Turbo'"),
    ("ALMotion", "setIdlePostureEnabled", ["Tail", True], r"chain must be one of Body, Arms, Head, LArm, RArm"),
    ("ALMotion", "setBreathEnabled", ["Tail", True], r"chain must be one of Body, Arms, Head, LArm, RArm"),
    ("ALMotion", "setBreathConfig", [[["Bpm", NAN]]], r"Bpm must be a finite number, got nan"),
    ("ALMotion", "setBreathConfig", [[["Colour", 1.0]]], r"settings are \[\['Bpm', 5..30\]"),
    ("ALMotion", "getSupportPolygon", [7, True], r"only FRAME_ROBOT \(2\) is supported"),
    ("ALMotion", "getCOM", ["Tail", 0, True], r"only 'Body' is supported, got 'Tail'"),
    ("ALMotion", "getCOM", ["Body", 9, True], r"space must be 0 \(FRAME_TORSO\), 1 \(FRAME_WORLD\) or 2"),
    ("ALMotion", "getMass", ["Tail"], r"unknown joint or chain name 'Tail'"),
    ("ALMotion", "getPosition", ["Tail", 0, True], r"'Tail' is no effector \(Head, LArm"),
    ("ALMotion", "getPosition", ["LArm", 5, True], r"space must be 0 \(FRAME_TORSO\).*got 5"),
    ("ALMotion", "getTransform", ["LArm", 0, "x"], r"argument useSensorValues: Input should be a valid boolean"),
    ("ALMotion", "setPositions", ["LArm", 0, [0.1, 0.1], 0.5, 63], r"LArm: a target is a Position6D \(6 numbers\)"),
    ("ALMotion", "setPositions", ["LArm", 0, [NAN, 0, 0, 0, 0, 0], 0.5, 63], r"LArm: a target must be finite numbers"),
    ("ALMotion", "setPositions", ["LArm", 0, [0.1, 0.1, 0.1, 0, 0, 0], 0.5, 64], r"an axis mask is an integer in"),
    ("ALMotion", "setTransforms", ["LArm", 0, [1.0] * 11, 0.5, 63], r"a transform is 12 or 16 numbers .*got 11"),
    ("ALMotion", "changePosition", ["LArm", 0, [0.0] * 5, 0.5, 63], r"a transform is 12 or 16 numbers .*got 5"),
    ("ALMotion", "changeTransform", ["LArm", 0, [INF] * 12, 0.5, 63], r"LArm: a target must be finite numbers"),
    ("ALMotion", "positionInterpolations", ["LArm", 0, [], 63, []], r"LArm: 1 targets but 0 times"),
    ("ALMotion", "transformInterpolations", ["LArm", 0, [[1.0] * 12], 63, [-1.0]], r"times must be positive and incr"),
    ("ALMotion", "positionInterpolation", ["LArm", 0, [[0.0] * 6], 63, [1.0, 2.0], True], r"LArm: 1 targets but 2"),
    ("ALMotion", "wbFootState", ["Hover", "Legs"], r"unknown state 'Hover'; states are Fixed, Plane, Free"),
    ("ALMotion", "wbFootState", ["Fixed", "Arms"], r"unknown support leg 'Arms'; one of Legs, LLeg, RLeg"),
    ("ALMotion", "wbEnableBalanceConstraint", [True, "Wings"], r"unknown support leg 'Wings'"),
    ("ALMotion", "wbGoToBalance", ["Legs", -1.0], r"a duration in \(0, 60\] s, got -1.0"),
    ("ALMotion", "wbGoToBalance", ["Legs", NAN], r"a duration in \(0, 60\] s, got nan"),
    ("ALMotion", "wbGoToBalance", ["Legs", 1.0], r"the balancer is off: call wbEnable\(True\)"),
    ("ALMotion", "wbEnableEffectorControl", ["Tail", True], r"unknown effector 'Tail'; whole-body control takes"),
    ("ALMotion", "wbSetEffectorControl", ["Head", [NAN, 0, 0]], r"Head must be finite numbers, got nan"),
    ("ALMotion", "wbSetEffectorControl", ["Head", [0.1]], r"Head takes 3 numbers \(\[wx, wy, wz\]\)"),
    ("ALMotion", "wbSetEffectorControl", ["LArm", [0.1, 0.1, 0.1]], r"LArm is not under whole-body control"),
    ("ALMotion", "updateTrackerTarget", [NAN, 0.0, 0.5, 1.0], r"argument pTimeSinceDetectionMS: Input should be a"),
    ("ALMotion", "setMotionConfig", [[["Nope", 1]]], r"unknown setting 'Nope'; known: ENABLE_FOOT_CONTACT"),
    ("ALMotion", "setMotionConfig", ["x"], r"a list of \[name, value\] pairs, got 'x'"),
    ("ALMotion", "setEnableNotifications", ["on"], r"argument enable: Input should be a valid boolean"),
    ("ALMotion", "getRobotPosition", ["x"], r"argument useSensors: Input should be a valid boolean"),
    # more of ALMemory
    ("ALMemory", "getData", ["no/such/key"], r"ALMemory has no key 'no/such/key'"),
    ("ALMemory", "getData", [""], r"invalid key '': empty or surrounded by spaces"),
    ("ALMemory", "getData", [None], r"argument key: Input should be a valid string \(got NoneType None\)"),
    ("ALMemory", "getListData", ["notalist"], r"argument keys: Input should be a valid list"),
    ("ALMemory", "getListData", [["fine", 5]], r"argument keys.1: Input should be a valid string \(got int 5\)"),
    ("ALMemory", "insertData", [["a"], 1], r"argument key: Input should be a valid string \(got list"),
    ("ALMemory", "insertData", ["/lead", 1], r"invalid key '/lead': an empty part between '/'"),
    ("ALMemory", "insertData", ["trail/", 1], r"invalid key 'trail/': an empty part"),
    ("ALMemory", "insertListData", ["x"], r"argument list: Input should be a valid list"),
    ("ALMemory", "insertListData", [[["k"]]], r"item 0 must be \[key, value\], got \['k'\]"),
    ("ALMemory", "removeData", ["no/such/key/at/all"], r"ALMemory has no key"),
    ("ALMemory", "removeData", ["a*"], r"'\*' may not appear in a key name"),
    ("ALMemory", "getDataList", [5], r"argument filter: Input should be a valid string"),
    ("ALMemory", "addMapping", ["s", "sig", "ev"], r"ALMemory.addMapping: NAOqi's, not served by zenoqi: NAOqi 2"),
    ("ALMemory", "getDataPtr", ["k"], r"not served by zenoqi: a pointer into the local process's memory"),
    ("ALMotion", "getChainClosestObstaclePosition", ["LArm", 0], r"not served by zenoqi: no obstacles are sensed"),
    ("ALMotion", "setOrthogonalSecurityDistance", [0.1], r"not served by zenoqi: zenoqi's walk has no obstacle"),
    ("DCM", "calibration", [[]], r"DCM.calibration: NAOqi's, not served by zenoqi: the real robot's joint sensor"),
    ("ALMemory", "unsubscribeToEvent", ["ev/never", "mod"], r"no subscription to 'ev/never'"),
    ("ALMemory", "raiseEvent", ["", 1], r"invalid key '': empty"),
    ("ALMemory", "declareEvent", [""], r"invalid key '': empty"),
    ("ALMemory", "getEventHistory", ["x", "y"], r"argument 1: Unexpected positional argument \(got str 'y'\)"),
    # more of the DCM
    ("DCM", "set", ["notalist"], r"argument command: Input should be a valid list \(got str"),
    ("DCM", "set", [["HeadYaw/Position/Actuator/Value", "Bogus", [[0.1, 0]]]], r"unknown update type 'Bogus'"),
    ("DCM", "set", [["Nose/Position/Actuator/Value", "Merge", [[0.1, 0]]]], r"unknown actuator 'Nose/Position"),
    ("DCM", "set", [["HeadYaw/Position/Actuator/Value", "Merge", [[0.1]]]], r"command 0 must be \[value, time\]"),
    ("DCM", "getTime", ["x"], r"argument offset: Input should be a valid integer \(got str 'x'\)"),
    ("DCM", "getTime", [NAN], r"argument offset: Input should be a valid integer \(got float nan\)"),
    ("DCM", "createAlias", [["x"]], r"createAlias takes \[aliasName, \[actuator key"),
    ("DCM", "setAlias", [["nope", "Merge", "time-separate", 0, [[0.1]]]], r"unknown alias 'nope'; create it"),
    ("DCM", "injectFault", ["push", {"direction": 0, "impulse": INF}], r"impulse must be a number in .*got inf"),
    ("DCM", "injectFault", ["push", {"direction": 0, "impulse": -1}], r"impulse must be a number in \[0, 50\], got -1"),
    ("DCM", "injectFault", ["push", {"direction": 0, "impulse": 3, "extra": 1}], r"unknown parameter 'extra'"),
    ("DCM", "injectFault", ["fsr_dropout", {"foot": "Hand", "point": "FrontLeft"}], r"foot must be one of LFoot"),
    ("DCM", "injectFault", ["fsr_dropout", {"foot": "LFoot", "point": "Middle"}], r"point must be one of FrontLeft"),
    ("DCM", "injectFault", ["posture", {"name": "Flying"}], r"name must be one of StandInit, .*got 'Flying'"),
    ("DCM", "injectFault", ["encoder", {"joint": "Nose", "mode": "jump", "amount": 0.1}], r"joint must be one of"),
    ("DCM", "injectFault", ["encoder", {"joint": "HeadYaw", "mode": "wobble", "amount": 0.1}], r"mode must be one of"),
    ("DCM", "injectFault", [3, {}], r"argument kind: Input should be a valid string \(got int 3\)"),
    ("DCM", "injectFault", ["push", "x"], r"argument params: Input should be a valid dictionary"),
    ("DCM", "getCommandTrace", ["x"], r"argument count: Input should be a valid integer"),
    ("DCM", "getCommandTrace", [5000], r"count must be an int in 1..1024, got 5000"),
    # ALRobotPose
    ("ALRobotPose", "getPosture", [1], r"argument 0: Unexpected positional argument \(got int 1\)"),
    ("ALRobotPose", "nope", [], r"ALRobotPose has no method 'nope' \(methods: getActualPoseAndTime"),
    ("ALRobotPose", "getActualPoseAndTime", ["x"], r"argument 0: Unexpected positional argument"),
]


#: raw request payloads on a method's queryable: (service, method, payload, error type, what it must say)
RAW_CALLS = [
    ("ALMemory", "getData", b"\xc1", "BadPayloadError", r"malformed msgpack: FormatError in the bytes c1"),
    ("ALMemory", "getData", encode(12), "BadPayloadError", r"request must be a map \{args, kwargs"),
    ("ALMemory", "getData", encode({"args": "x"}), "BadPayloadError", r"'args' must be a list and 'kwargs' a map"),
    ("ALMemory", "getData", encode({"args": [], "kwargs": []}), "BadPayloadError", r"'kwargs' a map"),
    ("ALMemory", "getData", encode({"args": ["k"], "bogus": 1}), "BadPayloadError", r"unknown request field\(s\)"),
    ("ALMemory", "getData", b"\x91" * 10000 + b"\x00", "BadPayloadError", r"nested deeper than the decoder's limit"),
    ("ALMotion", "setAngles", b"", "BadArgumentsError", r"argument names: Missing required argument"),
    ("ALMotion", "setAngles", encode(["HeadYaw", 0.1, 0.5])[:-3], "BadPayloadError", r"incomplete input"),
    ("ALMemory", "getData", encode(["x" * (5 * 1024 * 1024)]), "BadPayloadError", r"exceeds the limit of 4194304"),
    ("DCM", "getTime", encode({"args": [0], "deadline": "soon"}), "BadPayloadError", r"'deadline' must be a finite"),
    ("DCM", "getTime", encode({"args": [0], "deadline": NAN}), "BadPayloadError", r"'deadline' must be a finite time"),
    ("DCM", "getTime", encode({"args": [0], "post": "id"}), "BadPayloadError", r"'post' must be a posted call's id"),
    ("DCM", "getTime", encode({"args": [0], "post": -1}), "BadPayloadError", r"'post' must be a posted call's id"),
    ("ALMemory", "getData", encode({"kwargs": {"key": "a", "extra": 1}}), "BadArgumentsError",
     r"argument extra: Unexpected keyword argument"),
    ("ALMemory", "getData", encode({"kwargs": {"nokey": 1}}), "BadArgumentsError", r"argument key: Missing required"),
    ("ALMemory", "getData", encode(["x"]) + b"trailing", "BadPayloadError", r"trailing bytes after the first object"),
    ("ALMotion", "setAngles", encode({"args": ["HeadYaw", 0.1, 0.5], "kwargs": {"fractionMaxSpeed": 0.3}}),
     "BadArgumentsError", r"fractionMaxSpeed: Got multiple values"),
    ("ALMotion", "setAngles", encode({"args": ["HeadYaw", 0.1, 0.5], "kwargs": {1: 2}}), "BadPayloadError",
     r"keyword names must be strings"),
    ("ALRobotPose", "getPosture", b"\xff\xff", "BadPayloadError", r"malformed msgpack"),
    ("DCM", "nope", encode([]), "UnknownMethodError", r"DCM has no method 'nope'"),
]

#: garbage put on the topics the services listen to: (key under the namespace, payload)
RAW_PUTS = [
    ("ALMemory/insert", b"\xc1"), ("ALMemory/insert", encode([1, 2])), ("ALMemory/insert", encode({"a*b": 1})),
    ("DCM/sensors", b"\xc1"), ("DCM/sensors", encode({"cycle": "x"})), ("DCM/schema", b"\xc1"),
    ("DCM/schema", encode({"id": 1})), ("ALMemory/event/badinput/ev", b"\xc1"), ("heartbeat/ALMotion", b"\xc1"),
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
        "MotionRefused",  # a precondition named (the balancer off, an effector not under control)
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

    from zenoqi import connect
    from zenoqi.shared_memory.errors import MotionRefused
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


def _same(s, sup, pids) -> None:
    assert sup.pids() == pids, "a service restarted"
    assert s.service("ALMemory").getData(MARKER[0]) == MARKER[1]


@pytest.mark.parametrize("service, method, payload, kind, said", RAW_CALLS,
                         ids=[f"raw-{c[0]}.{c[1]}-{i}" for i, c in enumerate(RAW_CALLS)])
def test_a_raw_request_that_is_no_call_is_refused_by_name(stack, service, method, payload, kind, said):
    """What a hand-made client could put on a method's queryable: each gets one error reply
    naming what was wrong."""
    import re
    s, sup, pids, _ = stack
    replies = list(s.z.get(s.keys.rpc(service, method), payload=payload, timeout=10))
    assert len(replies) == 1 and replies[0].err is not None, replies
    err = decode(replies[0].err.payload.to_bytes())
    assert err["type"] == kind and re.search(said, err["message"]), err
    _same(s, sup, pids)


def test_garbage_on_the_topics_is_refused_counted_and_said(stack):
    """Malformed inserts, frames, schemas, events and heartbeats: each refused where it lands,
    the frames counted, ALMemory's LastError says the last one; nothing stored, nobody down."""
    s, sup, pids, _ = stack
    mem = s.service("ALMemory")

    def refused() -> int:
        try:
            return mem.getData("ALMemory/FramesRefused")
        except KeyNotFoundError:  # none refused yet
            return 0
    before = refused()
    for key, payload in RAW_PUTS:
        s.z.put(f"{s.keys.ns}/{key}", payload)
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline and refused() < before + 2:
        time.sleep(0.05)
    assert refused() >= before + 2  # the two broken frames
    assert any(w in mem.getData("ALMemory/LastError") for w in ("refused", "rejected"))  # the last one said
    assert not [k for k in mem.getDataList("") if "a*b" in k]
    _same(s, sup, pids)


def test_the_dcms_clock_in_almemory_is_written_from_its_frames_alone(stack):
    """A restarted DCM goes on from DCM/Time and DCM/Cycle as ALMemory holds them: no call, insert
    or put may set or remove them (an operator's insertData while the DCM was down did)."""
    s, sup, pids, _ = stack
    mem = s.service("ALMemory")
    for call in (lambda: mem.insertData("DCM/Time", 1e6), lambda: mem.insertListData([["DCM/Cycle", 10**8]]),
                 lambda: mem.removeData("DCM/Time")):
        with pytest.raises(BadArgumentsError, match="the DCM's clock, written from its sensor frames alone"):
            call()
    s.z.put(s.keys.insert(), encode({"DCM/Time": 1e6}))
    s.z.put(s.keys.data("DCM/Time"), encode(1e6))
    time.sleep(0.3)
    assert mem.getData("DCM/Time") < 1e5 and mem.getData("DCM/Cycle") < 10**7
    _same(s, sup, pids)
