"""The walk through the real processes (sim clock): forward, sideways, turning, stopped on
request, refused when it must be, preempted by the fall reflex; the virtual-polygon fall
manager stays silent while the robot walks. Displacements are the simulator's ground truth."""
import math
import threading

import numpy as np
import pytest
from test_fall_manager_process import Rig, started

from zenoqi.robot_sim.sim import rpy_from_quat
from zenoqi.shared_memory.errors import BadArgumentsError, MotionRefused


class WalkRig(Rig):
    def __init__(self, tmp):
        super().__init__(tmp)
        self.pose_truth = None
        self.failed: list = []
        self.notes: list = []
        self.mem.subscriber("ALMotion/MoveFailed").signal.connect(self.failed.append)
        self.mem.subscriber("ALNotificationManager/NotificationAdded").signal.connect(self.notes.append)
        self._truth2 = self.s.subscribe("nao/sim/truth", self._keep)

    def _keep(self, _k, gt):
        self.pose_truth = (np.array(gt["torso_pos"]), rpy_from_quat(np.array(gt["torso_quat"]))[2])

    def where(self):
        return self.pose_truth[0].copy(), self.pose_truth[1]

    def walk_to(self, x, y, theta):
        p0, yaw0 = self.where()
        ok = self.s.call("ALMotion", "moveTo", x, y, theta, _timeout=180)
        p1, yaw1 = self.where()
        c, s = math.cos(-yaw0), math.sin(-yaw0)
        d = p1 - p0
        return ok, np.array([c * d[0] - s * d[1], s * d[0] + c * d[1]]), math.remainder(yaw1 - yaw0, 2 * math.pi)


@pytest.fixture(scope="module")
def rig(tmp_path_factory):
    r = started(WalkRig, tmp_path_factory.mktemp("walkstack"), standing=True)
    try:
        yield r
    finally:
        r.close()


@pytest.fixture(autouse=True)
def upright(rig):
    """Each walk starts where the last ended, unless that one left the robot down: then it is
    put back standing, so that one failure does not fail the tests after it."""
    if rig.motion.getFallManagerState()["state"] != "Monitoring" or rig.pose_truth[0][2] < 0.25:
        rig.standing()
    yield


def no_alarm(rig):
    assert [e for e in rig.events if e[0] == "ALMotion/RobotIsFalling"] == [], rig.events
    assert rig.motion.getFallManagerState()["state"] == "Monitoring"


def test_walk_one_metre_forward(rig):
    ok, d, yaw = rig.walk_to(1.0, 0.0, 0.0)
    assert ok is True
    assert 0.85 < d[0] < 1.2 and abs(d[1]) < 0.15 and abs(yaw) < 0.25, (d, yaw)
    assert rig.motion.getRobotPosition(True)[0] == pytest.approx(1.0, abs=0.06)
    assert rig.pose_truth[0][2] > 0.28  # still up
    no_alarm(rig)


def test_walk_half_a_metre_sideways(rig):
    ok, d, yaw = rig.walk_to(0.0, 0.5, 0.0)
    assert ok is True, (rig.failed, rig.events, d, yaw)
    assert 0.35 < d[1] < 0.65 and abs(d[0]) < 0.15 and abs(yaw) < 0.3, (d, yaw)
    no_alarm(rig)


def test_turn_ninety_degrees(rig):
    ok, d, yaw = rig.walk_to(0.0, 0.0, math.pi / 2)
    assert ok is True
    assert 1.2 < yaw < 1.95 and np.hypot(*d) < 0.15, (d, yaw)
    no_alarm(rig)


def test_move_to_through_control_points_ends_at_the_last(rig):
    p0, yaw0 = rig.where()
    ok = rig.s.call("ALMotion", "moveTo", [[0.15, 0.0, 0.0], [0.15, 0.0, 0.5]], _timeout=180)
    p1, yaw1 = rig.where()
    c, s = math.cos(-yaw0), math.sin(-yaw0)
    d = p1 - p0
    d = np.array([c * d[0] - s * d[1], s * d[0] + c * d[1]])
    assert ok is True and 0.08 < d[0] < 0.25 and abs(d[1]) < 0.1, d
    assert 0.3 < math.remainder(yaw1 - yaw0, 2 * math.pi) < 0.7
    no_alarm(rig)


def test_move_along_a_composed_trajectory(rig):
    p0, yaw0 = rig.where()
    trajectory = ["Composed", ["Holonomic", ["Line", [0.08, 0.0]], 0.0, 2.0],
                  ["Holonomic", ["Line", [0.08, 0.0]], 0.0, 2.0]]
    assert rig.s.call("ALMotion", "moveAlong", trajectory, _timeout=180) is True
    d = rig.where()[0] - p0
    assert 0.1 < math.cos(yaw0) * d[0] + math.sin(yaw0) * d[1] < 0.25, d
    with pytest.raises(BadArgumentsError, match="a path is \\[\"Line\", \\[x, y\\]\\] or \\[\"Circle\""):
        rig.motion.moveAlong(["Holonomic", ["Spiral", [1, 2]], 0.0, 1.0])
    no_alarm(rig)


def test_a_move_config_shortens_the_planned_steps(rig):
    def longest_step(config):
        rig.motion.waitUntilMoveIsFinished()  # every step then planned with this config
        rig.motion.move(0.2, 0.0, 0.0, config)
        try:
            rig.wait(1200)
            now, fixed, changeable = rig.motion.getFootSteps()
            planned = fixed + changeable
            feet = {"LLeg": now[0], "RLeg": now[1]}
            gaps = []
            for leg, pose, _t in planned:  # each step measured from the other foot, along x
                other = feet["RLeg" if leg == "LLeg" else "LLeg"]
                gaps.append(abs(math.cos(other[2]) * (pose[0] - other[0]) + math.sin(other[2]) * (pose[1] - other[1])))
                feet[leg] = pose
            return max(gaps)
        finally:
            rig.motion.stopMove()
            rig.motion.waitUntilMoveIsFinished()
    short = longest_step([["MaxStepX", 0.015], ["StepHeight", 0.02]])
    assert short <= 0.016
    assert longest_step(None) > 0.03  # without a config, the defaults again (MaxStepX 0.04)
    no_alarm(rig)


def test_set_foot_steps_walks_the_steps_given(rig):
    rig.motion.waitUntilMoveIsFinished()
    p0, yaw0 = rig.where()
    steps = [[0.04, 0.1, 0.0], [0.04, -0.1, 0.0], [0.04, 0.1, 0.0], [0.04, -0.1, 0.0]]
    rig.motion.setFootSteps(["LLeg", "RLeg", "LLeg", "RLeg"], steps, [0.6, 1.2, 1.8, 2.4], True)
    assert rig.motion.moveIsActive() is True  # non-blocking
    rig.motion.waitUntilMoveIsFinished()
    d = rig.where()[0] - p0
    ahead = math.cos(yaw0) * d[0] + math.sin(yaw0) * d[1]
    assert 0.08 < ahead < 0.22, d
    with pytest.raises(BadArgumentsError, match="step 1: the legs must alternate"):
        rig.motion.setFootStepsWithSpeed(["LLeg", "LLeg"], steps[:2], [0.8], True)
    with pytest.raises(BadArgumentsError, match=r"step 0 \(RLeg at \[0.3, -0.1, 0.0\]\) is out of reach"):
        rig.motion.setFootSteps(["RLeg"], [[0.3, -0.1, 0.0]], [0.6], True)
    assert rig.motion.moveIsActive() is False
    no_alarm(rig)


def test_stop_move_gets_through_with_every_worker_blocked(rig):
    """Four blocking calls hold ALMotion's four RPC workers for the whole walk; stopMove has
    a lane of its own and stops the walk at once, which then lets the four return."""
    import time
    m = rig.motion
    m.move(0.05, 0.0, 0.0)
    waits = [m.post.waitUntilMoveIsFinished() for _ in range(4)]
    rig.wait(500)
    assert all(m.isRunning(w) for w in waits)  # (a plain call would queue behind them now)
    assert m.wait(waits[0], 10) is True  # NAOqi's wait: True, the time ran out with the call running
    t = time.monotonic()
    m.stopMove()
    assert time.monotonic() - t < 1.0  # not queued behind the four
    for w in waits:
        assert m.wait(w, 60000) is False  # NAOqi's wait: False, the call returned
    assert m.moveIsActive() is False
    no_alarm(rig)


def test_stop_on_request_mid_walk_ends_standing(rig):
    rig.motion.move(0.1, 0.0, 0.0)
    assert rig.motion.moveIsActive() is True
    rig.wait(1500)
    rig.motion.stopMove()
    rig.motion.waitUntilMoveIsFinished()
    assert rig.motion.moveIsActive() is False
    rig.wait(1000)
    assert rig.pose_truth[0][2] > 0.28 and rig.pose.getPosture() == "Stand"
    no_alarm(rig)


def _truth_in_start_frame(rig, p0, yaw0):
    p1, yaw1 = rig.where()
    c, s = math.cos(-yaw0), math.sin(-yaw0)
    d = p1 - p0
    return np.array([c * d[0] - s * d[1], s * d[0] + c * d[1]])


def test_a_full_reversal_while_walking_is_walked_through(rig):
    """Full speed forward, then at once full speed backward, then stopMove: the engine plans
    each step from the one under way (the ramp), the robot goes forward, then back, and stays up."""
    p0, yaw0 = rig.where()
    rig.motion.moveToward(1.0, 0.0, 0.0)
    rig.wait(3000)
    ahead = _truth_in_start_frame(rig, p0, yaw0)[0]
    rig.motion.moveToward(-1.0, 0.0, 0.0)
    rig.wait(2500)  # slowing down over steps, then backwards
    turned = _truth_in_start_frame(rig, p0, yaw0)[0]
    rig.wait(2500)
    back = _truth_in_start_frame(rig, p0, yaw0)[0]
    rig.motion.stopMove()
    rig.motion.waitUntilMoveIsFinished()
    assert ahead > 0.3 and back < turned - 0.15, (ahead, turned, back)  # 2.5 s backwards: over 6 cm/s
    assert rig.pose_truth[0][2] > 0.28
    no_alarm(rig)


@pytest.mark.parametrize("phase", [0.25, 0.75])
def test_stop_move_in_either_half_of_a_step_at_full_speed_ends_standing(rig, phase):
    rig.motion.moveToward(1.0, 0.0, 0.0)
    rig.wait(2500 + phase * 300)
    rig.motion.stopMove()
    rig.motion.waitUntilMoveIsFinished()
    rig.wait(1000)
    assert rig.pose_truth[0][2] > 0.28 and rig.pose.getPosture() == "Stand"
    no_alarm(rig)


def test_a_push_while_walking_is_walked_off_with_the_fall_manager_silent(rig):
    """1 N*s from the robot's left while it walks 0.15 m/s: the walk catches it."""
    rig.motion.move(0.15, 0.0, 0.0)
    rig.wait(2500)
    rig.dcm.injectFault("push", {"direction": 90.0 - math.degrees(rig.where()[1]), "impulse": 1.0})
    rig.wait(2500)
    rig.motion.stopMove()
    rig.motion.waitUntilMoveIsFinished()
    rig.wait(1000)
    assert rig.pose_truth[0][2] > 0.28
    no_alarm(rig)


def test_the_walk_owns_the_legs_a_leg_command_is_refused_and_killTask_ends_it(rig):
    """Joint claims: a leg setAngles or setStiffnesses while walking is refused, naming the walk's
    task; the arms stay free; getTaskList shows the walk and killTask stops it standing."""
    rig.motion.move(0.1, 0.0, 0.0)
    rig.wait(600)
    walk = [t for t in rig.motion.getTaskList() if t[0] == "move"]
    assert len(walk) == 1 and "LKneePitch/Position" in walk[0][4] and "LKneePitch/Stiffness" in walk[0][4]
    rig.wait_for(lambda: [t[1] for t in rig.mem.getData("ALMotion/Tasks")] == [walk[0][1]], 1000, "ALMotion/Tasks")
    knee = rig.motion.getAngles("LKneePitch", False)[0]
    with pytest.raises(MotionRefused, match=rf"LKneePitch in use by task {walk[0][1]} \(move\); stopMove or killTask"):
        rig.motion.setAngles("LKneePitch", knee + 0.4, 0.5)
    with pytest.raises(MotionRefused, match="in use by task"):
        rig.motion.setStiffnesses("RLeg", 0.0)
    rig.motion.setAngles("HeadYaw", 0.3, 0.2)  # not the walk's
    rig.wait(400)
    assert rig.motion.moveIsActive() is True
    assert rig.motion.getStiffnesses("RKneePitch")[0] == 1.0  # nothing reached the legs
    assert rig.motion.killTask(walk[0][1]) is True
    rig.motion.waitUntilMoveIsFinished()
    assert rig.motion.killTask(walk[0][1]) is False  # gone
    assert [t for t in rig.motion.getTaskList() if t[0] == "move"] == []
    rig.wait_for(lambda: not [t for t in rig.mem.getData("ALMotion/Tasks") if t[0] == "move"], 1000, "ALMotion/Tasks")
    rig.wait(1000)
    assert rig.pose_truth[0][2] > 0.28 and rig.pose.getPosture() == "Stand"
    rig.motion.setAngles("HeadYaw", 0.0, 0.2)
    no_alarm(rig)


def test_walk_refused_when_it_must_be_and_bad_arguments(rig):
    with pytest.raises(BadArgumentsError, match=r"in \[-1, 1\]"):
        rig.motion.moveToward(2.0, 0.0, 0.0)
    with pytest.raises(BadArgumentsError, match="theta must be in"):
        rig.motion.moveTo(0.0, 0.0, 4.0)
    names = [n for n, _ in rig.motion.getMoveConfig("Default")]
    assert names[:5] == ["MaxStepX", "MaxStepY", "MaxStepTheta", "MaxStepFrequency", "StepHeight"]
    assert dict(rig.motion.getMoveConfig("Max"))["MaxStepX"] == 0.08
    with pytest.raises(BadArgumentsError, match=r"MaxStepX must be in \(0, 0.08\]"):
        rig.motion.move(0.1, 0.0, 0.0, [["MaxStepX", 0.3]])
    with pytest.raises(BadArgumentsError, match="time-constrained"):
        rig.motion.moveTo(0.1, 0.0, 0.0, 5.0)
    assert rig.motion.moveIsActive() is False  # nothing started
    rig.motion.setStiffnesses("LLeg", 0.0)
    rig.wait(100)  # the DCM has it
    with pytest.raises(MotionRefused, match="limp"):
        rig.motion.move(0.1, 0.0, 0.0)
    rig.motion.wakeUp()


def test_naoqi_walk_and_resource_queries(rig):
    m = rig.motion
    m.moveInit()
    assert m.getRobotVelocity() == [0.0, 0.0, 0.0] and m.getFootSteps() == [[], [], []]
    x0 = m.getRobotPosition(True)
    task = m.post.moveTo(0.3, 0.0, 0.0)
    rig.wait_for(lambda: m.moveIsActive(), 5000, "walking")
    rig.wait(800)
    try:
        _walk_queries(rig, m, x0)
    finally:
        m.stopMove()  # a failed check must not leave the next test a walking robot
        m.waitUntilMoveIsFinished()
        m.wait(task, 10000)


def _walk_queries(rig, m, x0):
    assert m.getRobotVelocity()[0] > 0.0  # moveTo steers forward
    now, fixed, changeable = m.getFootSteps()  # NAOqi's three parts: the feet, steps under way, steps to come
    assert len(now) == 2 and all(len(f) == 3 for f in now) and len(fixed) <= 1 and changeable
    assert {p[0] for p in fixed + changeable} <= {"LLeg", "RLeg"}
    assert all(s[2] > fixed[0][2] for s in changeable) if fixed else True  # the fixed one ends first
    end = [x0[0] + 0.3 * math.cos(x0[2]), x0[1] + 0.3 * math.sin(x0[2])]  # 0.3 m ahead of where it began
    assert m.getNextRobotPosition()[:2] == pytest.approx(end, abs=0.02)
    assert m.areResourcesAvailable(["LLeg"]) is False and m.areResourcesAvailable(["Head"]) is True
    m.killTasksUsingResources(["LLeg"])
    m.waitUntilMoveIsFinished()
    assert m.moveIsActive() is False and m.areResourcesAvailable(["LLeg"]) is True
    assert m.getJointNames("LArm") == [
        "LShoulderPitch",
        "LShoulderRoll",
        "LElbowYaw",
        "LElbowRoll",
        "LWristYaw",
        "LHand",
    ]
    assert {"InertialSensor/AngleX", "LFoot/FSR/FrontLeft", "HeadYaw/Position"} <= set(m.getSensorNames())
    names, values = m.getRobotConfig()
    assert dict(zip(names, values))["Body Version"] == "V6"
    assert m.getMoveArmsEnabled("Arms") is False and m.getPushRecoveryEnabled() is False
    m.setMoveArmsEnabled(False, False)  # what the walk does: accepted
    with pytest.raises(BadArgumentsError, match="not supported: zenoqi's walk does not swing the arms"):
        m.setMoveArmsEnabled(True, True)
    with pytest.raises(BadArgumentsError, match="not supported"):
        m.setExternalCollisionProtectionEnabled("All", True)
    rig.wait(800)
    no_alarm(rig)


def test_naoqi_idioms_on_limp_joints_are_accepted(rig):
    """As NAOqi: setAngles on a limp joint is taken (it just does not move), and the common
    ``setStiffnesses`` then ``setAngles`` at once works although no frame shows the new
    stiffness yet."""
    rig.motion.setStiffnesses("Head", 0.0)
    rig.wait(100)
    rig.motion.setAngles("HeadPitch", 0.1, 0.1)  # limp: accepted
    rig.motion.setStiffnesses("Head", 1.0)
    rig.motion.setAngles("HeadYaw", 0.5, 0.3)  # right after: accepted
    rig.wait_for(lambda: abs(rig.motion.getAngles("HeadYaw", True)[0] - 0.5) < 0.05, 4000, "the head turned")
    with pytest.raises(BadArgumentsError, match="must be finite numbers"):
        rig.motion.setAngles("HeadYaw", float("nan"), 0.3)
    rig.motion.setAngles("Head", [0.0, 0.0], 0.3)
    rig.wait(1000)


def test_the_fall_reflex_preempts_the_walk(rig):
    rig.standing()
    result = {}
    t = threading.Thread(target=lambda: result.update(ok=rig.s.call("ALMotion", "moveTo", 1.0, 0.0, 0.0, _timeout=120)))
    t.start()
    rig.wait_for(lambda: rig.motion.moveIsActive(), 5000, "walking")
    rig.wait(1200)
    rig.dcm.injectFault("push", {"direction": 0, "impulse": 8.0})
    t.join(120)
    assert result.get("ok") is False  # moveTo says it did not get there
    rig.wait_for(lambda: rig.failed, 2000, "the MoveFailed event")  # events race the RPC reply
    assert any("fall manager" in f[0] for f in rig.failed), rig.failed
    rig.wait_for(lambda: any(e[0] == "ALMotion/RobotIsFalling" for e in rig.events), 2000, "the reflex")
    assert rig.motion.moveIsActive() is False
    with pytest.raises(MotionRefused, match="fall manager"):
        rig.motion.move(0.1, 0.0, 0.0)
    # NAOqi's notifications (on by default): a sentence for a person
    rig.wait_for(lambda: any(n["message"] == "I have fallen." for n in rig.notes), 3000, "the notification")
    assert rig.motion.areNotificationsEnabled() is True


def test_no_walk_with_the_feet_off_the_ground(rig):
    rig.dcm.injectFault("hold", {"on": True, "lift": 0.05})
    try:
        rig.wait(300)
        with pytest.raises(MotionRefused, match="the feet are not on the ground \\(foot contact protection"):
            rig.motion.move(0.1, 0.0, 0.0)
        assert rig.motion.moveIsActive() is False
        with pytest.raises(BadArgumentsError, match="unknown setting 'ENABLE_WINGS'"):
            rig.motion.setMotionConfig([["ENABLE_WINGS", True]])
        with pytest.raises(BadArgumentsError, match="takes true or false"):
            rig.motion.setMotionConfig([["ENABLE_FOOT_CONTACT_PROTECTION", 1.5]])
        rig.motion.setMotionConfig([["ENABLE_FOOT_CONTACT_PROTECTION", False]])
        rig.motion.setMotionConfig([["ENABLE_FOOT_CONTACT_PROTECTION", True]])
    finally:
        rig.dcm.injectFault("hold", {"on": False})
        rig.standing()


def test_stop_ends_a_posted_motion_as_naoqi_s_stop_does(rig):
    """NAOqi's post and stop: a posted call's id is its task's broker id in getTaskList
    ([name, motion id, broker id, priority, resources, removed on collision]) and
    ``stop(id)`` ends it at once; ``wait`` then says it returned. A posted walk stops standing."""
    m = rig.motion
    head = m.post.angleInterpolation("HeadYaw", 1.0, 4.0, True)
    rig.wait_for(lambda: any(t[2] == head for t in m.getTaskList()), 3000, "the head's task listed")
    row = next(t for t in m.getTaskList() if t[2] == head)
    assert row[0] == "angleInterpolation" and row[3] == 0 and "HeadYaw/Position" in row[4] and row[5] is False
    rig.wait(600)
    m.stop(head)
    assert m.wait(head, 5000) is False  # returned, 3 s before its motion would have ended
    with pytest.raises(MotionRefused, match="killed"):
        m.result(head)
    yaw = m.getAngles("HeadYaw", True)[0]
    rig.wait(1000)
    assert 0.02 < yaw < 0.6 and abs(m.getAngles("HeadYaw", True)[0] - yaw) < 0.05, yaw  # stopped where it was
    assert not any(t[2] == head for t in m.getTaskList())
    walk = m.post.moveTo(1.0, 0.0, 0.0)
    rig.wait_for(m.moveIsActive, 5000, "walking")
    rig.wait(800)
    x0 = m.getRobotPosition(True)[0]
    m.stop(walk)
    assert m.wait(walk, 30000) is False and m.moveIsActive() is False
    assert m.getRobotPosition(True)[0] - x0 < 0.3  # far short of the metre
    assert m.getFallManagerState()["state"] == "Monitoring"
    m.stop(walk)  # a call that ended: nothing to stop
    m.angleInterpolation("HeadYaw", 0.0, 1.0, True)


def test_chains_are_listed_as_naoqi_2_8_on_a_v6_and_their_lists_go_back_into_commands(rig):
    """getBodyNames / getJointNames / getAngles / getLimits list RHipYawPitch (it follows
    LHipYawPitch: one motor), so "RLeg" is 6 joints and "Body" 26; a script that passes those
    lists back (NAOqi's read-then-command pattern) is taken, the slaved value ignored."""
    m = rig.motion
    body = m.getBodyNames("Body")
    assert len(body) == 26 and "RHipYawPitch" in body and m.getJointNames("Body") == body
    assert m.getBodyNames("RLeg") == ["RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch",
                                      "RAnkleRoll"]
    angles = m.getAngles(body, True)
    assert len(angles) == 26  # the simulator measures RHipYawPitch, a mechanism's width from LHipYawPitch
    assert angles[body.index("RHipYawPitch")] == pytest.approx(angles[body.index("LHipYawPitch")], abs=0.01)
    assert len(m.getLimits("Body")) == 26 and len(m.getStiffnesses("RLeg")) == 6
    leg = m.getAngles("RLeg", False)
    m.setAngles("RLeg", leg, 0.1)  # its 6 values back: the robot holds its pose
    m.angleInterpolation(m.getJointNames("RLeg"), [[a] for a in leg], [[0.5]] * 6, True)
    m.setStiffnesses("Body", [1.0] * 26)
    m.setStiffnesses("Body", [1.0] * 25)  # one per motor, as before
    with pytest.raises(BadArgumentsError, match="6 joints but 4 angles|5 joints but 4 angles"):
        m.setAngles("RLeg", leg[:4], 0.1)
    rig.wait(300)
    assert m.getAngles("RLeg", True) == pytest.approx(leg, abs=0.05)
    assert m.getFallManagerState()["state"] == "Monitoring"
