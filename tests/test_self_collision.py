"""The arms' self-collision model, pure: capsule distances, the predefined postures free of
new contacts, an arm driven into the torso found and refused, a resting contact allowed."""
import numpy as np
import pytest

from zenoqi.robot_sim.description.postures import get, postures
from zenoqi.services.motion.self_collision import CollisionProtection, SelfCollision, segment_distance
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import BadArgumentsError, MotionRefused

STAND = dict(get("StandInit").angles)
INTO_TORSO = {"LShoulderPitch": 0.8, "LShoulderRoll": -0.31, "LElbowYaw": 0.0, "LElbowRoll": -1.54}


def test_segment_distance():
    o, x = np.zeros(3), np.array([1.0, 0, 0])
    assert segment_distance(o, x, np.array([0.5, 1, 0]), np.array([0.5, 2, 0])) == pytest.approx(1.0)
    assert segment_distance(o, x, np.array([2.0, 0, 0]), np.array([3.0, 0, 0])) == pytest.approx(1.0)  # collinear
    assert segment_distance(o, o, np.array([0, 3.0, 4.0]), np.array([0, 3.0, 4.0])) == pytest.approx(5.0)
    assert segment_distance(o, x, np.array([0.5, -1, 1]), np.array([0.5, 1, 1])) == pytest.approx(1.0)  # crossing


def test_the_standing_postures_touch_nothing_and_an_arm_across_the_body_does():
    sc = SelfCollision()
    for name in ("StandInit", "Stand", "StandZero", "Crouch", "LyingBelly"):
        assert sc.collisions(postures()[name].angles) == [], name
    assert sc.collisions(dict(STAND, **INTO_TORSO)) == ["LArm:Torso"]
    assert sc.collisions(dict(STAND, **INTO_TORSO), arms=["RArm"]) == []


def _cmds(target, t_ms=1000.0):
    return [K.position_command(j, [[STAND[j], 0.0], [v, t_ms]]) for j, v in target.items()]


def test_protection_refuses_a_new_contact_and_allows_a_resting_one():
    p = CollisionProtection()
    with pytest.raises(MotionRefused, match=r"LArm:Torso into contact; setCollisionProtectionEnabled\('LArm', False\)"):
        p.check(_cmds(INTO_TORSO), STAND, "setAngles")
    p.check(_cmds({"LShoulderPitch": 1.2}), STAND, "setAngles")  # free space: fine
    sit = dict(postures()["Sit"].angles)  # the hands rest beside the thighs: touching already
    p.check([K.position_command("LWristYaw", [[sit["LWristYaw"], 0.0], [0.3, 500.0]])], sit, "setAngles")
    assert p.set("LArm", False) is True and p.get("LArm") is False and p.get("RArm") is True
    p.check(_cmds(INTO_TORSO), STAND, "setAngles")  # off: allowed
    assert p.state("Arms", dict(STAND, **INTO_TORSO)) == "LArm:Torso" and p.state("RArm", STAND) == "none"
    with pytest.raises(BadArgumentsError, match="chain must be Arms, LArm or RArm"):
        p.set("Head", True)
