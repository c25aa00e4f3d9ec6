"""Cartesian control through the real processes (sim clock): the effectors where the
simulator's truth has them, setPositions and positionInterpolations reaching their targets on
the simulated NAO, the torso lowered over fixed feet, an arm's target out of reach gone to as near
as it can (and said), a torso's refused, and malformed targets refused with what was wrong."""
import math

import numpy as np
import pytest
from test_fall_manager_process import Rig, started

from zenoqi import motion
from zenoqi.services.motion.cartesian import frames as F
from zenoqi.shared_memory.errors import BadArgumentsError, MotionRefused


class CartesianRig(Rig):
    def __init__(self, tmp):
        super().__init__(tmp)
        self.truth = None
        self._truth2 = self.s.subscribe("nao/sim/truth", lambda _k, gt: setattr(self, "truth", gt))


@pytest.fixture(scope="module")
def rig(tmp_path_factory):
    r = started(CartesianRig, tmp_path_factory.mktemp("cartesian"), standing=True)
    try:
        yield r
    finally:
        r.close()


def measured(rig, name, space=motion.FRAME_TORSO):
    return np.array(rig.motion.getPosition(name, space, True))


def test_effectors_are_where_the_simulator_has_them(rig):
    m = rig.motion
    head = measured(rig, "Head", motion.FRAME_ROBOT)
    assert head[2] == pytest.approx(rig.truth["bodies"]["HeadPitch"][2], abs=0.015)
    for foot in ("LLeg", "RLeg"):
        assert measured(rig, foot, motion.FRAME_ROBOT)[2] == pytest.approx(0.0, abs=0.005)
    T = np.array(m.getTransform("LArm", motion.FRAME_TORSO, True)).reshape(4, 4)
    assert T == pytest.approx(F.transform_of(measured(rig, "LArm")), abs=1e-6)
    com_robot = m.getCOM("Body", motion.FRAME_ROBOT, True)
    com_world = m.getCOM("Body", motion.FRAME_WORLD, True)
    assert len(com_world) == 3 and com_world[2] == pytest.approx(com_robot[2], abs=1e-3)  # (two frames apart)
    assert 0.2 < com_robot[2] < 0.35
    assert m.getMass("Body") == pytest.approx(5.36, abs=0.01) and m.getMotionCycleTime() == 20
    # as NAOqi, a joint's or a sensor's frame too: the top camera above the neck, the knee below the hip
    camera, neck = measured(rig, "CameraTop", motion.FRAME_ROBOT), measured(rig, "Head", motion.FRAME_ROBOT)
    assert camera[2] > neck[2] + 0.05 and measured(rig, "LKneePitch")[2] < measured(rig, "LHipPitch")[2]
    with pytest.raises(BadArgumentsError, match="'Tail' is no effector \\(Head, LArm"):
        m.getPosition("Tail", motion.FRAME_TORSO, True)


def test_set_positions_moves_an_arm_to_its_target(rig):
    start = measured(rig, "LArm")
    target = start + [0.03, 0.0, 0.05, 0, 0, 0]
    rig.motion.setPositions("LArm", motion.FRAME_TORSO, target.tolist(), 0.4, motion.AXIS_MASK_VEL)
    rig.wait(1500)
    assert measured(rig, "LArm")[:3] == pytest.approx(target[:3], abs=0.01)
    rig.motion.changePosition("LArm", motion.FRAME_TORSO, [-0.03, 0.0, -0.05, 0, 0, 0], 0.4, motion.AXIS_MASK_VEL)
    rig.wait(1500)
    assert measured(rig, "LArm")[:3] == pytest.approx(start[:3], abs=0.01)
    # NAOqi's deprecated names, mapped to their successors as NAOqi did
    rig.motion.setPosition("LArm", motion.FRAME_TORSO, target.tolist(), 0.4, motion.AXIS_MASK_VEL)
    rig.wait(1500)
    assert measured(rig, "LArm")[:3] == pytest.approx(target[:3], abs=0.01)
    back = F.transform_of(start.tolist()).reshape(-1)[:12].tolist()
    rig.motion.setTransform("LArm", motion.FRAME_TORSO, back, 0.4, motion.AXIS_MASK_VEL)
    rig.wait(1500)
    assert measured(rig, "LArm")[:3] == pytest.approx(start[:3], abs=0.01)
    assert rig.motion.getFootGaitConfig("Max") == rig.motion.getMoveConfig("Max")


def test_position_interpolations_follow_both_arms_paths_and_block(rig):
    m = rig.motion
    starts = [measured(rig, n, motion.FRAME_ROBOT) for n in ("LArm", "RArm")]
    paths = [[(s + [0.02, 0, 0.04, 0, 0, 0]).tolist(), (s + [0.0, 0, 0.02, 0, 0, 0]).tolist()] for s in starts]
    t0 = rig.dcm.getTime()
    m.positionInterpolations(["LArm", "RArm"], motion.FRAME_ROBOT, paths, motion.AXIS_MASK_VEL,
                             [[1.0, 2.0], [1.0, 2.0]])
    assert rig.dcm.getTime() - t0 >= 1900  # blocking until the end
    rig.wait(300)
    for n, p in zip(("LArm", "RArm"), paths):
        assert measured(rig, n, motion.FRAME_ROBOT)[:3] == pytest.approx(p[-1][:3], abs=0.012)
    assert m.getFallManagerState()["state"] == "Monitoring"


def test_the_torso_goes_down_over_fixed_feet(rig):
    z0 = rig.truth["torso_pos"][2]
    feet0 = [measured(rig, f, motion.FRAME_ROBOT) for f in ("LLeg", "RLeg")]
    rig.motion.positionInterpolation("Torso", motion.FRAME_ROBOT, [0.0, 0.0, -0.03, 0, 0, 0],
                                     motion.AXIS_MASK_ALL, 1.5, False)
    rig.wait(500)
    assert rig.truth["torso_pos"][2] == pytest.approx(z0 - 0.03, abs=0.01)
    for f, p0 in zip(("LLeg", "RLeg"), feet0):
        assert measured(rig, f, motion.FRAME_ROBOT)[:2] == pytest.approx(p0[:2], abs=0.01)
    assert rig.motion.getFallManagerState()["state"] == "Monitoring"
    rig.motion.positionInterpolation("Torso", motion.FRAME_ROBOT, [0.0, 0.0, 0.03, 0, 0, 0],
                                     motion.AXIS_MASK_ALL, 1.5, False)


def test_self_collision_protection_refuses_an_arm_driven_into_the_torso(rig):
    m = rig.motion
    assert m.isCollision("Arms") == "none" and m.getCollisionProtectionEnabled("Arms") is True
    into = (["LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll"], [0.8, -0.31, 0.0, -1.54])
    before = m.getAngles("LArm", False)
    with pytest.raises(
        MotionRefused, match="self-collision protection: the motion would bring LArm:Torso into contact"
    ):
        m.angleInterpolation(*into, [[1.0]] * 4, True)
    assert m.getAngles("LArm", False) == pytest.approx(before)  # nothing sent
    m.setCollisionProtectionEnabled("LArm", False)
    try:
        m.angleInterpolation(*into, [[1.0]] * 4, True)
        rig.wait(300)
        assert "LArm:Torso" in m.isCollision("LArm")
    finally:
        m.setCollisionProtectionEnabled("LArm", True)
        m.angleInterpolation(["LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw"],
                             [[b] for b in before[:5]], [[1.0]] * 5, True)


def test_unreachable_and_malformed_targets_are_refused_with_what_was_wrong(rig):
    m = rig.motion
    # an arm's target out of reach: as NAOqi, it goes as near as it can, and that is said
    arm = m.getAngles("RArm", False)
    heard = []
    sub = rig.mem.subscriber("ALMotion/Cartesian/OutOfReach")
    sub.signal.connect(heard.append)
    start = measured(rig, "RArm")
    far = (start + [0.5, 0, 0, 0, 0, 0]).tolist()
    m.setPositions("RArm", motion.FRAME_TORSO, far, 0.5, motion.AXIS_MASK_VEL)
    rig.wait(2000)
    now = measured(rig, "RArm")
    assert now[0] > start[0] + 0.02 and now[0] < far[0] - 0.2, (start, now)  # towards it, as far as it goes
    rig.wait_for(lambda: heard, 2000, "the out-of-reach event")
    said = heard[0]
    assert said["effector"] == "RArm" and said["method"] == "setPositions" and 0.2 < said["distanceLeft"] < 0.5
    # a torso target out of reach is refused: part of the way might tip the robot over
    before = m.getAngles("Body", False)
    with pytest.raises(MotionRefused, match=r"Torso cannot reach its target: 0\.\d\d\d m"):
        m.setPositions("Torso", motion.FRAME_ROBOT, [0.0, 0.0, 0.6, 0, 0, 0], 0.3, 63)
    assert m.getAngles("Body", False) == pytest.approx(before)  # nothing sent
    m.angleInterpolation("RArm", [[a] for a in arm], [[1.0]] * len(arm), True)
    cases = [
        (("LArm", 5, [0] * 6, 0.5, 7), "space must be 0 \\(FRAME_TORSO\\), 1 \\(FRAME_WORLD\\) or 2"),
        (("LArm", 0, [0] * 6, 0.5, 0), "axis mask is an integer in 1..63"),
        (("LArm", 0, [0, 0, math.nan, 0, 0, 0], 0.5, 7), "must be finite numbers"),
        (("LHand", 0, [0] * 6, 0.5, 7), "unknown effector 'LHand'"),
        ((["LArm", "RArm"], 0, [0] * 6, 0.5, 7), "2 effectors but 6 values"),
        (("LArm", 0, [1, 2, 3], 0.5, 7), "a target is a Position6D \\(6 numbers\\) or a transform"),
    ]
    for args, msg in cases:
        with pytest.raises(BadArgumentsError, match=msg):
            m.setPositions(*args)
    with pytest.raises(BadArgumentsError, match="LLeg and Torso both move LHipYawPitch; give them in two calls"):
        m.positionInterpolations(["Torso", "LLeg"], 2, [[0] * 6, [0] * 6], 63, [1.0, 1.0])
    assert m.getFallManagerState()["state"] == "Monitoring"  # still up and watching
