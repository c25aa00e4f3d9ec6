"""NAO's joint motors: the table against the model, the torque-speed envelope, and the
simulated servos held to it."""
import numpy as np
import pytest

from zenoqi.robot_sim.description import table
from zenoqi.robot_sim.description.motors import joint_motor, torque_bounds
from zenoqi.robot_sim.sim import NaoSim


def test_no_load_speeds_are_the_model_velocity_limits():
    # the motor/gearbox table was written from the V3.x pages; the V6 model's velocity limits
    # agreeing joint by joint is what says the V6 kept them
    for j in table.joints():
        assert joint_motor(j.name).no_load_speed == pytest.approx(j.velocity, rel=0.005), j.name


def test_stall_torques_are_aldebarans_joint_figures():
    # Aldebaran's joint stall torques: 11.97 N*m (RE-Max 24, ratio 201.3), 7.78 (130.85),
    # 2.27 (RE-Max 17, 150.27), 2.61 (173.22)
    assert joint_motor("LHipRoll").stall_torque == pytest.approx(11.97, rel=0.002)
    assert joint_motor("RKneePitch").stall_torque == pytest.approx(7.78, rel=0.002)
    assert joint_motor("LShoulderPitch").stall_torque == pytest.approx(2.27, rel=0.002)
    assert joint_motor("HeadPitch").stall_torque == pytest.approx(2.61, rel=0.003)
    # the model's effort (NAOqi's getLimits maxTorque) is below stall everywhere
    for j in table.joints():
        assert j.effort < joint_motor(j.name).stall_torque, j.name


def test_unknown_joint_is_named():
    with pytest.raises(ValueError, match="no motor listed for joint 'LTail'"):
        joint_motor("LTail")


def test_torque_bounds_follow_the_torque_speed_line():
    stall, w0 = np.full(4, 2.0), np.full(4, 4.0)
    b = torque_bounds(stall, w0, np.array([0.0, 2.0, -2.0, 9.0]))
    # at rest: full torque both ways; at half speed: half along the motion, full against it;
    # past no-load speed: nothing along the motion
    assert b.tolist() == [[-2.0, 2.0], [-2.0, 1.0], [-1.0, 2.0], [-2.0, 0.0]]


def test_an_unloaded_joint_tops_out_at_its_no_load_speed():
    sim = NaoSim()
    sim.set_posture("StandInit")
    sim.hold(True, lift=0.3)
    i = sim.vadr["HeadYaw"]
    w0 = joint_motor("HeadYaw").no_load_speed
    sim.set_targets({"HeadYaw": 2.0})
    peak = 0.0
    for _ in range(60):
        sim.step(0.002)
        peak = max(peak, abs(float(sim.d.qvel[i])))
    assert 0.7 * w0 < peak <= 1.01 * w0  # the servo asks for far more; the motor gives this


def test_servo_torque_never_exceeds_stall_scaled_by_stiffness():
    sim = NaoSim()
    sim.set_posture("Crouch")
    sim.set_stiffness(0.5)
    stall = np.array([joint_motor(n).stall_torque for n in sim.actuators])
    sim.set_targets({"LKneePitch": 0.0, "RKneePitch": 0.0, "LHipPitch": 0.0, "RHipPitch": 0.0})
    worst = 0.0
    for _ in range(100):
        sim.step(0.01)
        worst = max(worst, float(np.max(np.abs(sim.d.actuator_force) / stall)))
    assert 0.45 < worst <= 0.5 + 1e-9  # saturated, and at half the stall torque
