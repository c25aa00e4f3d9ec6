"""NAOqi's whole-body balancer (wb*) through the four real processes, on the simulated NAO:
the torso example of NAOqi's documentation tips the robot without it and not with it, an arm
reaching out is balanced, the CoM goes over one foot and back, the balancer yields to a walk,
and bad calls are clear errors."""
import pytest

from zenoqi import motion
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import BadArgumentsError, MotionRefused

#: NAOqi's documented Cartesian torso example: the torso to 25 cm over the feet
TORSO_EXAMPLE = ("Torso", motion.FRAME_ROBOT, [0.0, 0.0, 0.25, 0.0, 0.0, 0.0], 0.2, motion.AXIS_MASK_ALL)


@pytest.fixture(scope="module")
def rig(bench_rig):
    return bench_rig


@pytest.fixture
def balancer(rig):
    rig.reset(True)
    m = rig.motion
    m.wbEnable(True)
    m.wbFootState("Fixed", "Legs")
    m.wbEnableBalanceConstraint(True, "Legs")
    rig.wait(500)
    try:
        yield m
    finally:
        m.wbEnable(False)


def _memory(rig, key):
    return rig.s.service("ALMemory").getData(key)


def test_the_torso_example_tips_the_robot_without_the_balancer_and_not_with_it(rig):
    rig.reset(True)
    rig.motion.setPositions(*TORSO_EXAMPLE)
    rig.wait(3000)
    assert rig.motion.getFallManagerState()["state"] != "Monitoring", "the example did not tip the robot"
    rig.reset(True)
    m = rig.motion
    m.wbEnable(True)
    m.wbFootState("Fixed", "Legs")
    m.wbEnableBalanceConstraint(True, "Legs")
    try:
        rig.wait(500)
        assert _memory(rig, K.WB_BALANCING) is True
        m.setPositions(*TORSO_EXAMPLE)
        rig.wait(4000)
        assert m.getFallManagerState()["state"] == "Monitoring" and rig.torso_z > 0.2
        assert m.getPosition("Torso", motion.FRAME_ROBOT, True)[2] == pytest.approx(0.25, abs=0.01)
        assert _memory(rig, K.WB_COM_MARGIN) > 0.02 and _memory(rig, K.WB_BALANCE_ERROR) < 0.005
        assert rig.first.get("xcom") is None  # the fall manager saw nothing to fear
    finally:
        m.wbEnable(False)


def test_an_arm_reaching_out_is_balanced_and_goes_as_near_as_it_can(rig, balancer):
    m = balancer
    with pytest.raises(MotionRefused, match="not under whole-body control"):
        m.wbSetEffectorControl("LArm", [0.15, 0.1, 0.3])
    m.wbEnableEffectorControl("LArm", True)
    p = m.getPosition("LArm", motion.FRAME_ROBOT, True)
    far = [p[0] + 0.12, p[1], p[2] + 0.12]
    m.wbEnableEffectorOptimization("LArm", True)
    m.wbSetEffectorControl("LArm", far)  # out of reach: as near as the arm can (hard or soft)
    rig.wait(2000)
    q = m.getPosition("LArm", motion.FRAME_ROBOT, True)
    assert q[0] - p[0] > 0.06 and q[2] - p[2] > 0.08
    assert _memory(rig, K.WB_COM_MARGIN) > 0.02 and _memory(rig, K.WB_BALANCE_ERROR) < 0.01
    # a target within reach, then the torso 4 cm down under the balancer: the hand is held there
    near = [q[0] - 0.03, q[1], q[2] - 0.03]
    m.wbSetEffectorControl("LArm", near)
    rig.wait(1500)
    # commanded there (the IK's reach tolerance); measured, the arm's servos sag up to about 1 cm
    assert m.getPosition("LArm", motion.FRAME_ROBOT, False)[:3] == pytest.approx(near, abs=0.006)
    q = m.getPosition("LArm", motion.FRAME_ROBOT, True)
    assert q[:3] == pytest.approx(near, abs=0.015)
    z = m.getPosition("Torso", motion.FRAME_ROBOT, True)[2]
    m.setPositions("Torso", motion.FRAME_ROBOT, [0.0, 0.0, z - 0.04, 0.0, 0.0, 0.0], 0.2, motion.AXIS_MASK_ALL)
    rig.wait(3000)
    assert m.getPosition("Torso", motion.FRAME_ROBOT, True)[2] == pytest.approx(z - 0.04, abs=0.01)
    held = m.getPosition("LArm", motion.FRAME_ROBOT, True)
    assert held[:3] == pytest.approx(q[:3], abs=0.015), (held, q)
    assert m.getFallManagerState()["state"] == "Monitoring"


def test_the_com_goes_over_one_foot_and_back(rig, balancer):
    m = balancer
    for leg in ("LLeg", "Legs", "RLeg"):
        m.wbGoToBalance(leg, 2.0)
        rig.wait(600)  # the legs' servos follow the last of the ramp
        com = m.getCOM("Body", motion.FRAME_ROBOT, True)
        feet = [m.getPosition(f, motion.FRAME_ROBOT, True) for f in ("LLeg", "RLeg")]
        want = feet[0][1] if leg == "LLeg" else feet[1][1] if leg == "RLeg" else (feet[0][1] + feet[1][1]) / 2
        assert com[1] == pytest.approx(want, abs=0.008), (leg, com, feet)
        assert _memory(rig, K.WB_COM_MARGIN) > 0.01
    # NAOqi 2.8's undocumented speed form: the same shift, timed by a fraction of the fastest
    m.wbGoToBalance("Legs", 2.0)
    m.wbGoToBalanceWithSpeed("LLeg", 0.5)
    rig.wait(600)
    com, left = m.getCOM("Body", motion.FRAME_ROBOT, True), m.getPosition("LLeg", motion.FRAME_ROBOT, True)
    assert com[1] == pytest.approx(left[1], abs=0.008)
    m.wbGoToBalance("Legs", 2.0)
    with pytest.raises(BadArgumentsError, match=r"fractionMaxSpeed must be in \(0, 1\]"):
        m.wbGoToBalanceWithSpeed("LLeg", 0.0)
    assert m.getFallManagerState()["state"] == "Monitoring" and rig.torso_z > 0.25


def test_the_balancer_yields_to_a_walk_and_bad_calls_are_clear(rig, balancer):
    m = balancer
    assert m.moveTo(0.1, 0.0, 0.0) is True  # the walk takes the legs; the balancer leaves them
    rig.wait(500)
    assert _memory(rig, K.WB_BALANCING) is True  # and takes them back
    # one call for the torso and an arm: the torso's target to the balancer, the arm's to the IK
    z = m.getPosition("Torso", motion.FRAME_ROBOT, True)[2]
    p = m.getPosition("LArm", motion.FRAME_ROBOT, True)
    arm = [p[0] + 0.03, p[1], p[2] + 0.03, 0.0, 0.0, 0.0]
    m.setPositions(["Torso", "LArm"], motion.FRAME_ROBOT, [[0.0, 0.0, z - 0.02, 0.0, 0.0, 0.0], arm], 0.3,
                   [motion.AXIS_MASK_ALL, motion.AXIS_MASK_VEL])
    rig.wait(2500)
    assert m.getPosition("Torso", motion.FRAME_ROBOT, True)[2] == pytest.approx(z - 0.02, abs=0.01)
    assert m.getPosition("LArm", motion.FRAME_ROBOT, False)[:3] == pytest.approx(arm[:3], abs=0.006)
    with pytest.raises(BadArgumentsError, match="2 effectors but 1 values"):
        m.setPositions(["Torso", "LArm"], motion.FRAME_ROBOT, [arm], 0.3, motion.AXIS_MASK_VEL)
    with pytest.raises(MotionRefused, match="'Free' is not supported"):
        m.wbFootState("Free", "LLeg")
    with pytest.raises(BadArgumentsError, match="unknown support leg 'Arms'"):
        m.wbFootState("Fixed", "Arms")
    with pytest.raises(BadArgumentsError, match="unknown state 'Glued'"):
        m.wbFootState("Glued", "Legs")
    with pytest.raises(BadArgumentsError, match="a duration in"):
        m.wbGoToBalance("LLeg", -1.0)
    with pytest.raises(BadArgumentsError, match="unknown effector 'Tail'"):
        m.wbEnableEffectorControl("Tail", True)
    m.wbEnableEffectorControl("Head", True)
    with pytest.raises(BadArgumentsError, match=r"takes 3 numbers \(\[wx, wy, wz\]\)"):
        m.wbSetEffectorControl("Head", [0.0, 0.1])
    with pytest.raises(BadArgumentsError, match="Torso target is in FRAME_ROBOT"):
        m.setPositions("Torso", motion.FRAME_TORSO, [0.0, 0.0, 0.25, 0.0, 0.0, 0.0], 0.2, 63)
    m.wbEnable(False)
    with pytest.raises(MotionRefused, match="the balancer is off"):
        m.wbGoToBalance("LLeg", 1.0)
    rig.wait(100)
    assert _memory(rig, K.WB_ENABLED) is False
