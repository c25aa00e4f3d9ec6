"""ALRobotPosture's getPosture: the predefined posture nearest the joints, within the pose."""
from zenoqi.robot_sim.description.postures import get
from zenoqi.services.motion.postures.robot_posture import closest_posture


def test_the_nearest_posture_of_the_pose_is_named():
    init = dict(get("StandInit").angles)
    assert closest_posture("Stand", init) == "StandInit"
    assert closest_posture("Stand", dict(init, LKneePitch=0.0, RKneePitch=0.0, LHipPitch=0.0, RHipPitch=0.0,
                                         LAnklePitch=0.0, RAnklePitch=0.0)) in ("Stand", "StandZero")
    assert closest_posture("Stand", get("StandZero").angles) == "StandZero"
    assert closest_posture("Sit", get("SitRelax").angles) == "SitRelax"
    assert closest_posture("Sit", get("Sit").angles) == "Sit"
    assert closest_posture("Back", {}) == "LyingBack"


def test_poses_without_a_predefined_posture_are_unknown():
    assert closest_posture("Knee", get("Knee").angles) == "Unknown"
    assert closest_posture(None, {}) == "Unknown"
    assert closest_posture("Unknown", get("Stand").angles) == "Unknown"
