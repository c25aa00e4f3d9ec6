"""Fidelity of the simulated NAO: mass, height, MuJoCo/Pinocchio agreement, standing, falls."""
import mujoco
import numpy as np
import pinocchio as pin
import pytest

from zenoqi.robot_sim import scenarios
from zenoqi.robot_sim.description import mjcf, motors, table
from zenoqi.robot_sim.description.postures import postures
from zenoqi.robot_sim.sim import NaoSim, rpy_from_quat
from zenoqi.shared_memory import keys as K

SHARED = table.Path(__file__).resolve().parents[2] / "shared" / "data" / "nao_v6_model.yaml"


def test_generated_mjcf_is_up_to_date():
    assert mjcf.MJCF.read_text() == mjcf.generate_mjcf(), "run: python -m zenoqi.robot_sim.description.mjcf"


@pytest.mark.skipif(not SHARED.exists(), reason="shared/ not beside the checkout")
def test_table_copy_matches_shared():
    assert table.TABLE.read_text() == SHARED.read_text()


def test_mass_and_joints():
    s = NaoSim()
    assert sum(s.m.body_mass) == pytest.approx(5.36, rel=0.01)
    assert len(s.hinges) == 24 and len(s.actuators) == 23  # + 2 hands = 26 names, 25 motors
    assert set(s.hinges) | {"LHand", "RHand"} == set(K.BODY_JOINTS)
    assert s.m.eq("RHipYawPitchMimic") is not None


def test_standing_height():
    s = NaoSim()
    s.set_joint_angles({})
    s.place_on_floor(clearance=0.0)
    top = max(
        s.d.geom_xpos[g][2] + s.m.geom_size[g][0] for g in range(s.m.ngeom) if s.m.geom(g).name.startswith("Head")
    )
    assert top == pytest.approx(0.574, rel=0.02)


def test_mujoco_and_pinocchio_agree_on_frames_and_com():
    s = NaoSim()
    pm = pin.buildModelFromMJCF(str(mjcf.MJCF))
    pd = pm.createData()
    rng = np.random.default_rng(3)
    sites = [s.m.site(i).name for i in range(s.m.nsite)]
    for _ in range(5):
        angles = {
            n: rng.uniform(s.m.jnt_range[s.m.joint(n).id][0], s.m.jnt_range[s.m.joint(n).id][1]) for n in s.hinges
        }
        s.set_joint_angles(angles)
        s.d.qpos[:3] = rng.normal(0, 0.1, 3)
        mujoco.mj_forward(s.m, s.d)
        q = pin.neutral(pm)
        q[:3] = s.d.qpos[:3]
        w, x, y, z = s.d.qpos[3:7]
        q[3:7] = [x, y, z, w]  # Pinocchio's free-flyer quaternion is xyzw
        for n in s.hinges:
            q[pm.joints[pm.getJointId(n)].idx_q] = angles[n] if n != "RHipYawPitch" else s.d.qpos[s.qadr[n]]
        pin.forwardKinematics(pm, pd, q)
        pin.updateFramePlacements(pm, pd)
        for name in sites:
            fid = pm.getFrameId(name)
            assert np.allclose(pd.oMf[fid].translation, s.d.site(name).xpos, atol=1e-6), name
        assert np.allclose(pin.centerOfMass(pm, pd, q), s.com(), atol=1e-6)


def test_stands_with_stiffness_and_fsr_weigh_the_robot():
    s = NaoSim()
    s.set_posture("StandInit", settle=1.0)
    r = s.read_sensors()
    total = r[K.fsr_total("LFoot")] + r[K.fsr_total("RFoot")]
    assert total == pytest.approx(5.36, rel=0.05)
    assert sum(r[K.fsr(f, p)] for f in K.FEET for p in K.FSR_POINTS) == pytest.approx(total)
    for foot in ("LLeg", "RLeg"):
        assert abs(s.d.site(foot).xpos[2]) < 0.004  # soles flat at floor height
    assert r[K.inertial("AccelerometerZ")] == pytest.approx(-9.81, abs=0.6)
    s.step(10.0)
    assert s.d.qpos[2] > 0.28 and set(s.floor_contacts()) == {"LAnkleRoll", "RAnkleRoll"}


@pytest.mark.parametrize("posture", ["Crouch", "Sit"])
def test_a_limp_crouch_or_sit_holds_on_its_gear_friction(posture, monkeypatch):
    """NAOqi's rest(): crouched (the arms laid down first, as rest() does) or sitting, then
    limp; the geared joints keep the posture. Without the gear train's friction (the servos'
    own only) the same Crouch folds."""
    from zenoqi.robot_sim.description.postures import LIMP_ARMS, get

    def limp(share):
        monkeypatch.setattr(motors, "BACKDRIVE_SHARE", share)
        s = NaoSim(seed=0)
        s.set_posture(posture, settle=1.5, stiffness=1.0)
        if posture == "Crouch":
            s.set_targets(dict(get("Crouch").angles, **LIMP_ARMS))
            s.settle(1.0)
        z0 = s.d.qpos[2]
        legs0 = {k: v for k, v in s.joint_angles().items() if k[1:] in ("HipPitch", "KneePitch")}
        s.set_stiffness(0.0)
        s.settle(8.0)
        legs = s.joint_angles()
        return abs(s.d.qpos[2] - z0), max(abs(legs[k] - v) for k, v in legs0.items())
    dz, dq = limp(motors.BACKDRIVE_SHARE)
    assert dz < 0.005 and dq < 0.05, (dz, dq)
    if posture == "Crouch":
        assert limp(0.0)[0] > 0.05


def test_limp_robot_collapses():
    s = scenarios.run(scenarios.build("limp", {"duration": 3.0}))
    assert s.d.qpos[2] < 0.2
    assert set(s.floor_contacts()) - {"LAnkleRoll", "RAnkleRoll"}


@pytest.mark.parametrize("direction,axis,sign", [(0, 0, 1), (180, 0, -1), (90, 1, -1), (-90, 1, 1)])
def test_push_falls_in_its_direction(direction, axis, sign):
    impulse = 3.0 if direction in (0, 180) else 6.0
    s = scenarios.run(scenarios.build("push", {"direction": direction, "impulse": impulse, "duration": 2.5}))
    assert s.d.qpos[2] < 0.2, "did not fall"
    disp = s.com()[axis] - 0.0
    assert sign * disp > 0.05


def test_held_robot_reads_no_fsr_load():
    s = scenarios.run(scenarios.build("held", {"duration": 1.0}))
    r = s.read_sensors()
    assert r[K.fsr_total("LFoot")] == 0.0 and r[K.fsr_total("RFoot")] == 0.0
    assert s.floor_contacts() == {}


@pytest.mark.parametrize(
    "name", ["Crouch", "Knee", "SitRelax", "LyingBack", "LyingBelly", "LyingLeft", "LyingRight", "Frog"]
)
def test_postures_are_at_rest(name):
    s = NaoSim()
    s.set_posture(name, settle=2.0)
    before = s.d.qpos.copy()
    s.step(1.0)
    assert np.abs(s.d.qpos[:3] - before[:3]).max() < 0.01
    roll, pitch, _ = rpy_from_quat(s.d.qpos[3:7])
    p = postures()[name]
    if name.startswith("Lying") and name in ("LyingLeft", "LyingRight"):
        assert roll == pytest.approx(p.torso_roll, abs=0.3)


def test_encoder_fault_moves_the_joint_the_other_way():
    s = NaoSim()
    s.set_posture("StandInit", settle=0.5)
    true0 = s.joint_angles()["HeadYaw"]
    s.add_encoder_fault("HeadYaw", "jump", 0.3)
    s.step(0.5)
    r = s.read_sensors()
    assert r[K.joint_position_sensor("HeadYaw")] == pytest.approx(true0, abs=0.03)  # reading looks right
    assert s.joint_angles()["HeadYaw"] == pytest.approx(true0 - 0.3, abs=0.03)      # the joint moved


@pytest.mark.parametrize("call,msg", [
    (lambda: scenarios.build("dance"), "unknown scenario 'dance'"),
    (lambda: scenarios.build("push", {"impulse": 500}), "impulse"),
    (lambda: scenarios.build("posture:Headstand"), "unknown posture"),
    (lambda: NaoSim().set_targets({"Tail": 1.0}), "unknown joint 'Tail'"),
    (lambda: NaoSim().set_stiffness(1.5), r"\[0, 1\]"),
    (lambda: NaoSim().add_encoder_fault("HeadYaw", "melt", 1.0), "drift"),
])
def test_bad_input(call, msg):
    with pytest.raises(ValueError, match=msg):
        call()


def test_targets_are_clamped_and_reported():
    s = NaoSim()
    assert s.set_targets({"HeadPitch": 3.0}) == {"HeadPitch": pytest.approx(0.514872)}
