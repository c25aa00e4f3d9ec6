"""The walk's closed loop, pure: what a frame's sensors turn into at the ankles."""
import numpy as np
import pytest

from zenoqi.services.motion.walk.feedback import FLAT_LIMIT, Balance, Sensed
from zenoqi.services.motion.walk.move_config import MoveConfig
from zenoqi.shared_memory import keys as K

LEGS = {
    f"{s}{j}": 0.0 for s in "LR" for j in ("HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")
}


def sensed(tilt=(0.0, 0.0), gyro=(0.0, 0.0), left=(2.7, 0.02, 0.0), right=(2.7, 0.02, 0.0), yaw_rate=0.0):
    return Sensed(gyro, tilt, {"LFoot": left, "RFoot": right}, yaw_rate)


def test_sensed_reads_naoqi_keys_and_shares_the_weight():
    values = {K.inertial("GyroscopeX"): 0.1, K.inertial("GyroscopeY"): 0.2, K.inertial("GyroscopeZ"): 0.3,
              K.inertial("AngleX"): 0.01, K.inertial("AngleY"): 0.12}
    for f, kg in (("LFoot", 4.0), ("RFoot", 1.0)):
        values |= {K.fsr_total(f): kg, K.fsr_cop(f, "X"): 0.03, K.fsr_cop(f, "Y"): -0.01}
    s = Sensed.from_values(values.__getitem__)
    assert s.gyro == (0.1, 0.2) and s.tilt == (0.01, 0.12) and s.yaw_rate == 0.3
    assert s.feet["LFoot"] == (4.0, 0.03, -0.01)
    assert s.share("LFoot") == pytest.approx(0.8) and s.share("RFoot") == pytest.approx(0.2)
    assert sensed(left=(0, 0, 0), right=(0, 0, 0)).share("LFoot") == 0.5  # in the air: no one's


def test_tilt_is_taken_from_where_the_walk_began_and_the_gyro_damps():
    cfg = MoveConfig(tilt_pitch_gain=0.5, tilt_roll_gain=0.25, gyro_pitch_gain=0.1, gyro_roll_gain=0.2, cop_roll_gain=0,
                     gyro_hip_pitch_gain=0.05, gyro_hip_roll_gain=-0.1)
    b = Balance(0.01)
    legs = dict(LEGS)
    b.apply(legs, sensed(tilt=(0.02, 0.13)), 0.02, cfg)  # the first frame: the reference, no offset
    assert legs == LEGS
    legs = dict(LEGS)
    b.apply(legs, sensed(tilt=(0.06, 0.23), gyro=(0.5, -1.0)), 0.02, cfg)
    assert legs["LAnklePitch"] == pytest.approx(0.5 * 0.1 + 0.1 * -1.0)
    assert legs["RAnkleRoll"] == pytest.approx(0.25 * 0.04 + 0.2 * 0.5)
    assert legs["RHipPitch"] == pytest.approx(0.05 * -1.0) and legs["LHipRoll"] == pytest.approx(-0.1 * 0.5)
    assert legs["LKneePitch"] == 0.0


def test_foot_damping_yields_towards_the_edge_a_loaded_foot_presses_and_returns():
    cfg = MoveConfig(cop_roll_gain=50.0, cop_decay_s=0.2, gyro_pitch_gain=0, gyro_roll_gain=0)
    b = Balance(0.01)
    rolls = []
    for _ in range(100):  # the left foot carries the robot on its outer (+y) edge
        legs = dict(LEGS)
        b.apply(legs, sensed(left=(5.0, 0.02, 0.03), right=(0.2, 0.02, -0.03)), 0.02, cfg)
        rolls.append(legs["LAnkleRoll"])
        assert legs["RAnkleRoll"] == pytest.approx(0.0, abs=1e-12)  # unloaded: not steered
    assert rolls[0] > 0 and np.all(np.diff(rolls) >= -1e-12)
    # steady state: rate = share * k * err = theta / tau
    share = 5.0 / 5.2
    assert rolls[-1] == pytest.approx(min(FLAT_LIMIT, share * 50.0 * 0.03 * 0.2), rel=0.02)
    for _ in range(100):  # the pressure back in the middle: the offset decays
        legs = dict(LEGS)
        b.apply(legs, sensed(left=(5.0, 0.02, 0.0)), 0.02, cfg)
    assert abs(legs["LAnkleRoll"]) < 0.01 * rolls[-1]


def test_lead_on_the_swing_leg_only_by_default():
    cfg = MoveConfig(lead_s=0.05, lead_support_s=0.0)
    b = Balance(0.01)
    b.lead(dict(LEGS), "LFoot", cfg)
    moved = {n: 0.01 for n in LEGS}  # every joint 0.01 rad in 10 ms: 1 rad/s
    out = b.lead(moved, "LFoot", cfg)
    assert out["LKneePitch"] == pytest.approx(0.01 + 0.05 * 1.0)
    assert out["RKneePitch"] == pytest.approx(0.01)
    out = b.lead({n: 0.01 for n in LEGS}, None, cfg)  # double support: nothing swings, nothing moved
    assert out["LKneePitch"] == pytest.approx(0.01)


def test_capture_offset_points_where_the_body_tips():
    b = Balance(0.01)
    assert b.capture_offset(sensed(), 0.28) == pytest.approx([0.0, 0.0])  # no reference yet
    b.apply(dict(LEGS), sensed(tilt=(0.0, 0.1)), 0.02, MoveConfig())
    fwd = b.capture_offset(sensed(tilt=(0.0, 0.15), gyro=(0.0, 0.5)), 0.28)
    w = np.sqrt(9.81 / 0.28)
    assert fwd == pytest.approx([0.28 * (0.05 + 0.5 / w), 0.0])
    right = b.capture_offset(sensed(tilt=(0.05, 0.1)), 0.28)  # rolled right: the CoM to -y
    assert right[0] == pytest.approx(0.0) and right[1] < 0


def test_bad_dt_is_refused():
    with pytest.raises(ValueError, match="dt must be positive"):
        Balance(0.0)
