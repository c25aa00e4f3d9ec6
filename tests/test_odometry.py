"""Sensor odometry: support-foot anchoring across steps, heading from the IMU or the legs."""
import math

import numpy as np
import pytest

from zenoqi.services.motion.walk.odometry import LegOdometry, support_foot


def H(x, y, yaw=0.0, z=-0.3):
    M = np.eye(4)
    c, s = math.cos(yaw), math.sin(yaw)
    M[:2, :2] = [[c, -s], [s, c]]
    M[:3, 3] = [x, y, z]
    return M


def test_two_steps_forward_move_the_robot_by_their_length():
    odo = LegOdometry(np.zeros(3))
    odo.update({"LFoot": H(0.02, 0.05), "RFoot": H(0.02, -0.05)}, 0, 0, 0.0, "RFoot")
    # the torso moves 2 cm over the right foot while the left foot swings 4 cm ahead of it
    odo.update({"LFoot": H(0.04, 0.05), "RFoot": H(0.0, -0.05)}, 0, 0, 0.0, "RFoot")
    odo.update({"LFoot": H(0.04, 0.05), "RFoot": H(0.0, -0.05)}, 0, 0, 0.0, "LFoot")  # left lands
    # then the right foot comes beside it, the torso over the middle again
    p = odo.update({"LFoot": H(0.02, 0.05), "RFoot": H(0.02, -0.05)}, 0, 0, 0.0, "LFoot")
    assert p == pytest.approx([0.04, 0.0, 0.0], abs=1e-9)


def test_heading_from_the_imu_or_through_the_legs():
    feet = {"LFoot": H(0.0, 0.05), "RFoot": H(0.0, -0.05)}
    imu = LegOdometry(np.array([1.0, 2.0, 0.5]))
    imu.update(feet, 0, 0, 0.3, "LFoot")
    assert imu.update(feet, 0, 0, 0.4, "LFoot")[2] == pytest.approx(0.6)  # the robot turned 0.1 on its foot
    legs = LegOdometry(np.array([1.0, 2.0, 0.5]), imu_heading=False)
    legs.update(feet, 0, 0, 0.3, "LFoot")
    turned = {"LFoot": H(0.0, 0.05, -0.1), "RFoot": H(0.0, -0.05, -0.1)}  # torso turned +0.1 over the foot
    assert legs.update(turned, 0, 0, 0.3, "LFoot")[2] == pytest.approx(0.5)  # feet unmoved: robot frame too


def test_the_anchor_moves_only_once_the_other_foot_carries_most_of_the_weight():
    assert support_foot(None, {"LFoot": 1.0, "RFoot": 2.0}) == "RFoot"
    assert support_foot("RFoot", {"LFoot": 2.0, "RFoot": 1.0}) == "RFoot"  # landing, not yet loaded
    assert support_foot("RFoot", {"LFoot": 2.5, "RFoot": 0.5}) == "LFoot"  # 83 % on the left
    assert support_foot("LFoot", {"LFoot": 0.0, "RFoot": 0.0}) == "LFoot"  # off the ground: kept
