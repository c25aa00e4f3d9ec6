"""goToPosture through the four real processes, in the simulator, with the fall manager on.

The robot sits down from standing with its forearms braking (the patent's Fig. 1e), sits up
straight, lies back, lies on its belly; every move is physically run by the DCM's MuJoCo NAO.
The acting fall manager (behind the pre-filter, which lets ALMotion's own moves to the floor go) must stay silent
throughout, while the prior-art feet-polygon detector, in shadow mode, does take the sit-down
for a fall. (What silences the acting one here is the pre-filter: see docs/POSTURES.md.)
"""
import pytest

from zenoqi.shared_memory import keys as K


@pytest.fixture(scope="module")
def rig(bench_rig):
    return bench_rig


def _settled(rig, pose, ms=3000):
    assert rig.wait_for(lambda: rig.pose.getPosture() == pose, ms), \
        f"pose {rig.pose.getActualPoseAndTime()} instead of {pose}"


def test_every_posture_on_the_feet_is_reached_from_stand_and_back(rig):
    rig.reset(True)
    posture = rig.s.service("ALRobotPosture")  # NAOqi's posture service, answered by ALMotion
    assert len(posture.getPostureList()) == 8
    for name, pose in [("StandZero", "Stand"), ("Crouch", "Crouch"), ("Stand", "Stand"), ("StandInit", "Stand")]:
        assert posture.goToPosture(name, 0.8) is True
        _settled(rig, pose)
        assert posture.getPosture() == name
    assert posture.getPostureFamily() == "Standing"
    assert rig.first == {}  # no detector took any of it for a fall
    assert rig.motion.getFallManagerState()["state"] == "Monitoring"


def test_sitting_down_with_a_hand_brake_is_a_fall_only_for_the_prior_art(rig):
    rig.reset(True)
    assert rig.motion.goToPosture("Sit", 0.8) is True
    _settled(rig, "Sit")
    assert rig.pose.getPostureFamily() == "Sitting"
    assert rig.torso_z < 0.2  # on the floor, not on the feet
    assert "virtual" not in rig.first, f"the virtual polygon took the sit-down for a fall: {rig.first}"
    assert "prior_art" in rig.first  # the CoM left the feet's polygon: Figs. 1-2's false alarm
    assert rig.motion.getFallManagerState()["state"] == "Monitoring"
    # the other sitting posture, then on the back; still no fall for the acting detector
    posture = rig.s.service("ALRobotPosture")
    assert posture.getPosture() == "Sit"
    rig.motion.goToPosture("SitRelax", 0.8)
    _settled(rig, "Sit")
    assert posture.getPosture() == "SitRelax"
    rig.motion.goToPosture("LyingBack", 0.8)
    _settled(rig, "Back")
    assert rig.pose.getPostureFamily() == "LyingBack"
    assert "virtual" not in rig.first and rig.impact_ms is not None  # it is on the floor, gently
    assert rig.head_impact_speed is None  # the head never touched
    _up_again(rig)  # rolled onto the belly, up from the belly into Crouch, then Stand


def test_lying_down_on_the_belly_raises_no_alarm_and_it_gets_up_from_limp(rig):
    rig.reset(True)
    assert rig.motion.goToPosture("LyingBelly", 0.8) is True
    _settled(rig, "Belly")
    assert rig.pose.getPostureFamily() == "LyingBelly"
    assert "virtual" not in rig.first
    assert rig.motion.getFallManagerState()["state"] == "Monitoring"
    # rest from the floor: every joint limp, without trying to crouch first
    rig.motion.rest()
    assert rig.motion.robotIsWakeUp() is False
    assert max(rig.motion.getStiffnesses("Body")) == 0.0  # rest() returns once the DCM says limp
    _up_again(rig)  # goToPosture stiffens the joints, then StandUpFromBelly, then Crouch to Stand


def _up_again(rig):
    """goToPosture("Stand") from the floor reaches it, and no detector but the prior art's
    took any of it for a fall."""
    assert rig.motion.goToPosture("Stand", 0.8) is True
    _settled(rig, "Stand")
    assert rig.torso_z > 0.28 and "virtual" not in rig.first
    assert rig.motion.getFallManagerState()["state"] == "Monitoring"


def test_from_either_side_it_rolls_onto_its_back_and_gets_up(rig):
    """The robot placed on its left side, then on its right side (a push of -100.6 degrees,
    7.3 N*s, left it on its left side in `bench getup` before the protection's redesign): the pose classifier
    says Unknown or a side, the trunk says
    which side; goToPosture("Stand") straightens the body, which rolls it onto its back, then
    rolls onto the belly and stands up (before the side transitions it was refused: no plan
    from Unknown)."""
    from zenoqi.robot_sim.description.postures import lying_pose
    from zenoqi.shared_memory import keys as K
    rig.reset(False)  # placed on a side: where a push lands depends on the reflex of the day
    rig.dcm.injectFault("posture", {"name": "LyingLeft"})
    rig.wait(1000)
    assert rig.torso_z < 0.2
    assert lying_pose(rig.values[K.inertial("AngleX")], rig.values[K.inertial("AngleY")]) == "Left"
    assert rig.s.call("ALMotion", "goToPosture", "Stand", 0.8, _timeout=120) is True
    _settled(rig, "Stand")
    assert rig.torso_z > 0.28
    rig.reset(False)  # placed, not fallen: no reflex (the acting XCoM saw the placement's drop
    rig.dcm.injectFault("posture", {"name": "LyingRight"})  # as a backward fall, and squatted)
    rig.wait(1000)
    assert lying_pose(rig.values[K.inertial("AngleX")], rig.values[K.inertial("AngleY")]) == "Right"
    assert rig.s.call("ALMotion", "goToPosture", "Stand", 0.8, _timeout=120) is True
    _settled(rig, "Stand")
    assert rig.torso_z > 0.28


def test_a_get_up_phase_that_ends_elsewhere_is_stopped_and_the_next_try_gets_up(rig):
    """The inertial unit reads the robot on its back for the first second of StandUpFromBelly:
    the first keyframe's check stops the move, says why, and the next try stands it up."""
    rig.reset(True)
    stopped = []
    sub = rig.s.subscribe(rig.stack.keys.event(K.EV_POSTURE_PHASE_FAILED), lambda _k, v: stopped.append(v))
    try:
        assert rig.motion.goToPosture("LyingBelly", 0.8) is True
        _settled(rig, "Belly")
        rig.dcm.injectFault("inertial_spike", {"sensor": "AngleY", "value": -1.5, "cycles": 100})
        assert rig.motion.goToPosture("Stand", 0.8) is True
    finally:
        sub.undeclare()
    assert stopped and stopped[0][:2] == ["StandUpFromBelly", 0] and "from where it should be" in stopped[0][2]
    _settled(rig, "Stand")
    assert rig.torso_z > 0.28
