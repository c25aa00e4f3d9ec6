"""ALRobotPose: references from the simulator, perturbations, Unknown, debouncing, the process."""
import time

import numpy as np
import pytest
from conftest import CONFIGS, write_stack

from zenoqi.robot_sim.sim import NaoSim
from zenoqi.services.robotpose.classifier import JOINTS, Classifier, Reference, load_references, sample
from zenoqi.services.robotpose.config import RobotPoseConfig
from zenoqi.services.robotpose.estimator import PoseEstimator, PoseTracker
from zenoqi.services.robotpose.references import CLASSES, record, rest_references
from zenoqi.services.runtime.config import StackConfig, load_model
from zenoqi.services.runtime.launcher import Supervisor
from zenoqi.shared_memory.client import Session

REFS = CONFIGS / "robot_pose_references.yaml"


@pytest.fixture(scope="module")
def pose_service():
    return PoseEstimator(RobotPoseConfig(), CONFIGS)


def test_reference_file_is_what_the_script_records():
    refs = {r.name: r for r in load_references(REFS)}

    def posture(n):  # "Sit#3" a variant set off, "Sit~3" one with the limbs anywhere
        return n.split("#")[0].split("~")[0]

    assert {posture(n) for n in refs} == set(CLASSES) | {"CrouchRest"}  # and the Crouch rest() leaves
    assert all(refs[n].pose == CLASSES[posture(n)][1] for n in refs if not n.startswith("CrouchRest"))
    assert all(refs[n].pose == "Crouch" for n in refs if n.startswith("CrouchRest"))
    again = record("Crouch")
    assert np.allclose(sample(again["joints"], again["contacts"], again["imu"]["AngleX"], again["imu"]["AngleY"]),
                       refs["Crouch"].vector, atol=2e-3)
    rest = rest_references(np.random.default_rng(0), count=0)[0]
    assert np.allclose(sample(rest["joints"], rest["contacts"], rest["imu"]["AngleX"], rest["imu"]["AngleY"]),
                       refs["CrouchRest"].vector, atol=2e-3)


@pytest.mark.parametrize("name", list(CLASSES))
def test_every_reference_posture_is_recognised_in_the_simulator(name, pose_service):
    sim = NaoSim(seed=1)
    sim.set_posture(name, settle=2.0)
    pose, ratio, _ = pose_service.classify_frame(sim.read_sensors())
    assert pose == CLASSES[name][1], f"{name}: {pose} ({ratio:.2f})"


def test_perturbed_postures_near_are_recognised_far_are_unknown():
    refs = load_references(REFS)
    c = Classifier(refs)
    rng = np.random.default_rng(7)
    nj = len(JOINTS)
    for r in refs:
        near = r.vector.copy()
        near[:nj] += rng.normal(0, 0.03, nj)
        ref, _ = c.classify(near)
        assert ref is not None and ref.pose == r.pose
        far = r.vector.copy()
        far[:nj] += rng.choice([-1, 1], nj) * 0.6
        assert c.classify(far)[0] is None


def test_held_robot_is_unknown(pose_service):
    sim = NaoSim()
    sim.set_posture("StandInit")
    sim.hold(True, lift=0.2)
    sim.step(0.5)
    assert pose_service.classify_frame(sim.read_sensors())[0] == "Unknown"


def test_tracker_reports_a_change_once_after_the_stable_time():
    t = PoseTracker(500)
    assert t.update("Stand", 0)  # first classification at once
    changes = [t.update(p, ms) for p, ms in [("Unknown", 20), ("Stand", 40), ("Sit", 60), ("Sit", 300),
                                            ("Sit", 559), ("Sit", 560), ("Sit", 580)]]
    assert changes == [False, False, False, False, False, True, False]
    assert t.pose == "Sit" and t.since_ms == 60


def test_bad_classifier_input():
    with pytest.raises(ValueError, match="lacks joint 'LHipYawPitch'"):
        sample({}, {}, 0, 0)
    with pytest.raises(ValueError, match="threshold"):
        Classifier([Reference("a", "Stand", "Standing", np.zeros(28))], threshold=0)


def test_robotpose_process_events_once(tmp_path):
    """DCM + ALMemory + ALRobotPose: the robot is moved from Crouch to LyingBack; one event each."""
    path = write_stack(tmp_path, ["ALMemory", "DCM", "ALRobotPose"])
    sup = Supervisor(path, log_dir=tmp_path / "logs", restart=False)
    sup.start(wait_timeout=60)
    s = Session(load_model(path, StackConfig).client_zenoh().open(), timeout=10)
    try:
        mem, dcm, rp = s.service("ALMemory"), s.service("DCM"), s.service("ALRobotPose")
        deadline = time.monotonic() + 20
        while rp.getPosture() != "Crouch" and time.monotonic() < deadline:
            time.sleep(0.05)
        assert rp.getPosture() == "Crouch" and rp.getPostureFamily() == "Crouching"
        got = []
        mem.subscriber("robotPoseChanged").signal.connect(lambda v: got.append(("pose", v)))
        mem.subscriber("PostureFamilyChanged").signal.connect(lambda v: got.append(("family", v)))
        time.sleep(0.3)
        dcm.injectFault("posture", {"name": "LyingBack"})
        t0 = dcm.getTime()
        while dcm.getTime() < t0 + 1500:
            time.sleep(0.05)
        assert rp.getActualPoseAndTime()[0] == "Back"
        assert mem.getData("robotPose") == "Back"
        assert got.count(("pose", "Back")) == 1 and got.count(("family", "LyingBack")) == 1
        assert "Sit" in rp.getPostureList() and "Unknown" in rp.getPostureList()
    finally:
        s.close()
        sup.stop()


def test_the_arms_and_the_head_do_not_change_the_posture(pose_service):
    """What carries the robot tells its posture: the arm NAOqi's almotion_move example raises,
    and the head and arms anywhere in their range (a few seeded draws a posture, as `bench pose`
    draws more), leave every posture the legs and the trunk say."""
    import math

    from zenoqi.services.bench.pose import limbs_anywhere
    sim = NaoSim(seed=1)
    sim.set_posture("StandInit")
    sim.set_targets({"LShoulderPitch": math.radians(-40), "LShoulderRoll": math.radians(25), "LElbowYaw": 0.0,
                     "LElbowRoll": math.radians(-40)})
    sim.step(1.0)
    assert pose_service.classify_frame(sim.read_sensors())[0] == "Stand"
    names, labels, M, _left = limbs_anywhere(pose_service, per_posture=4, seed=3)
    for i, name in enumerate(names):
        assert M[i].sum() == 4 and M[i, labels.index(CLASSES[name][1])] == 4, (name, dict(zip(labels, M[i])))
