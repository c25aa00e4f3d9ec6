"""Cartesian control's pure parts: NAOqi's pose formats and spaces, the effectors' FK, and
the IK that reaches targets, honours axis masks, couples the hips and says how far it fell
short."""
import numpy as np
import pytest

from zenoqi.robot_sim.description.postures import get
from zenoqi.services.motion.cartesian import frames as F
from zenoqi.services.motion.cartesian.effectors import EFFECTORS, effector
from zenoqi.services.motion.cartesian.ik import EffectorModel, Task, mask_rows
from zenoqi.shared_memory.errors import BadArgumentsError

STAND = get("StandInit").angles


@pytest.fixture
def model():
    m = EffectorModel()
    m.set(STAND)
    return m


def test_position6d_and_transforms_round_trip():
    rng = np.random.default_rng(3)
    for _ in range(50):
        p6 = np.concatenate([rng.uniform(-1, 1, 3), rng.uniform(-3, 3, 1), rng.uniform(-1.5, 1.5, 1),
                             rng.uniform(-3, 3, 1)])
        T = F.transform_of(p6)
        assert F.position6d(T) == pytest.approx(p6.tolist(), abs=1e-9)
        assert F.transform_from_list(F.transform_list(T)) == pytest.approx(T)
        assert F.inverse(T) @ T == pytest.approx(np.eye(4))
    # NAOqi's order: R = Rz(wz) Ry(wy) Rx(wx)
    assert F.rotation_rpy(0.3, 0, 0) @ [0, 1, 0] == pytest.approx([0, np.cos(0.3), np.sin(0.3)])
    with pytest.raises(ValueError, match="12 or 16 numbers"):
        F.transform_from_list([1, 2, 3])
    with pytest.raises(ValueError, match="not a rotation"):
        F.transform_from_list([2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0])


def test_effectors_sit_where_naoqi_puts_them(model):
    assert F.position6d(model.transform("Head"))[:3] == pytest.approx([0, 0, 0.1265])
    assert model.transform("Torso") == pytest.approx(np.eye(4))
    left, right = model.transform("LLeg"), model.transform("RLeg")
    assert left[1, 3] == pytest.approx(0.05, abs=1e-3) and right[1, 3] == pytest.approx(-0.05, abs=1e-3)
    assert F.position6d(model.transform("LArm"))[1] == pytest.approx(
        -F.position6d(model.transform("RArm"))[1], abs=1e-5
    )
    with pytest.raises(BadArgumentsError, match="unknown effector 'LHand'; effectors are Head, LArm"):
        effector("LHand", "getPosition")
    assert model.mass() == pytest.approx(5.36, abs=0.01)
    assert model.mass(EFFECTORS["LArm"].joints) == pytest.approx(0.578, abs=0.01)


def test_the_robot_frame_is_under_the_feet_with_z_vertical(model):
    lfoot, rfoot = model.transform("LLeg"), model.transform("RLeg")
    robot = F.robot_from_torso(lfoot, rfoot, lfoot[:3, 2] + rfoot[:3, 2])
    for foot, y in ((lfoot, 0.05), (rfoot, -0.05)):
        assert (robot @ foot)[:3, 3] == pytest.approx([0.0, y, 0.0], abs=2e-3)
    torso = robot[:3, 3]
    assert 0.3 < torso[2] < 0.35 and abs(torso[0]) < 0.05  # StandInit: torso about 0.32 m up
    # a tilted torso (the IMU's vertical) leaves the ground frame level
    up = np.array([-np.sin(0.2), 0.0, np.cos(0.2)])
    tilted = F.robot_from_torso(lfoot, rfoot, up)
    assert (tilted[:3, :3] @ up) == pytest.approx([0, 0, 1])
    world = F.world_from_robot([1.0, 2.0, np.pi / 2]) @ robot
    assert (world @ lfoot)[:3, 3] == pytest.approx([1.0 - 0.05, 2.0, 0.0], abs=2e-3)


def test_a_reachable_target_is_reached_on_the_masked_axes_only(model):
    start = model.transform("LArm")
    target = start.copy()
    target[:3, 3] += [0.03, 0.02, 0.05]
    sol = model.solve([Task(EFFECTORS["LArm"], target, 7)])
    assert sol.left["LArm"][0] < 1e-4
    assert model.transform("LArm")[:3, 3] == pytest.approx(target[:3, 3], abs=1e-4)
    assert set(sol.angles) == set(EFFECTORS["LArm"].joints)
    # only z (mask 4): x and y are free, and the solver need not keep them
    model.set(STAND)
    up = start.copy()
    up[2, 3] += 0.08
    sol = model.solve([Task(EFFECTORS["LArm"], up, 4)])
    assert sol.left["LArm"][0] < 1e-4 and model.transform("LArm")[2, 3] == pytest.approx(up[2, 3], abs=1e-4)


def test_an_unreachable_target_says_how_far_it_fell_short(model):
    start = model.transform("LArm")
    far = start.copy()
    far[0, 3] += 0.5  # the arm is about 0.22 m long
    sol = model.solve([Task(EFFECTORS["LArm"], far, 7)])
    assert 0.25 < sol.left["LArm"][0] < 0.5


def test_hip_yaw_pitch_is_one_motor(model):
    target = model.transform("LLeg")
    target[:3, :3] = F.rotation_rpy(0, 0, 0.3) @ target[:3, :3]  # the foot turned out
    sol = model.solve([Task(EFFECTORS["LLeg"], target, 63)])
    assert abs(sol.angles["LHipYawPitch"]) > 0.05
    assert model.angles(["RHipYawPitch"])["RHipYawPitch"] == pytest.approx(sol.angles["LHipYawPitch"])
    assert sol.left["LLeg"][0] < 1e-4 and sol.left["LLeg"][1] < 1e-4


def test_mask_rows_names_a_bad_mask():
    assert mask_rows(7).tolist() == [0, 1, 2] and mask_rows(56).tolist() == [3, 4, 5]
    for bad in (0, 64, 1.5, True, "7"):
        with pytest.raises(ValueError, match="axis mask is an integer in 1..63"):
            mask_rows(bad)
