"""``zenoqi bench pose``: ALRobotPose's confusion matrices over perturbed postures, and its cost per cycle."""
from __future__ import annotations

import time

import numpy as np

from robot_sim.description.postures import Posture, get
from robot_sim.sim import NaoSim
from services.robotpose.config import RobotPoseConfig
from services.robotpose.estimator import PoseEstimator
from services.robotpose.references import CLASSES
from shared_memory import keys as K

from ..runtime.config import config_dir
from .rig import pct


def _confusion(title: str, names: list[str], labels: list[str], M: np.ndarray, truth: dict[str, str]) -> None:
    print(title)
    print(f"{'':12s}" + "".join(f"{lab[:7]:>8s}" for lab in labels))
    correct = wrong_standing = 0
    for i, name in enumerate(names):
        print(f"{name:12s}" + "".join(f"{x:8d}" for x in M[i]))
        correct += M[i, labels.index(truth[name])]
        if truth[name] not in ("Stand", "Crouch"):
            wrong_standing += M[i, labels.index("Stand")] + M[i, labels.index("Crouch")]
    total = max(1, int(M.sum()))
    print(
        f"correct {correct}/{total} ({100 * correct / total:.1f}%), non-standing labelled Stand/Crouch: "
        f"{wrong_standing}"
    )


def bench_pose(per_posture: int = 40) -> None:
    """ALRobotPose confusion matrices over perturbed postures, and the cost per cycle.

    (a) sensor perturbation: the robot at rest in the posture, its readings perturbed (joint
    offsets N(0, 0.05 rad), inertial angles N(0, 0.05 rad), FSR noise); (b) physical
    perturbation: the posture set with joints N(0, 0.05 rad) and torso N(0, 0.03 rad) off and
    let settle; samples where the robot ended elsewhere (torso attitude over 0.35 rad from the
    unperturbed settle: it fell or rolled) are counted apart, not labelled.
    """
    svc = PoseEstimator(RobotPoseConfig(), config_dir())
    names = list(CLASSES)
    truth = {n: CLASSES[n][1] for n in names}
    labels = sorted(set(truth.values())) + ["Unknown"]
    A = np.zeros((len(names), len(labels)), int)
    B = np.zeros_like(A)
    left = {n: 0 for n in names}
    rng = np.random.default_rng(0)
    costs = []
    sim = NaoSim(seed=0, encoder_noise=0.005, fsr_noise=0.02)
    joint_keys = [K.joint_position_sensor(j) for j in K.BODY_JOINTS]
    imu_keys = [K.inertial("AngleX"), K.inertial("AngleY")]

    def classify(v: dict) -> str:
        svc.contacts.state = {f: False for f in svc.contacts.state}
        t0 = time.perf_counter()
        pose = svc.classify_frame(v)[0]
        costs.append(time.perf_counter() - t0)
        return pose

    for i, name in enumerate(names):
        p = get(name)
        sim.set_posture(name, settle=2.0)
        rest = sim.read_sensors()
        up0 = np.array([rest[k] for k in imu_keys])
        for _ in range(per_posture):
            v = dict(rest)
            for k in joint_keys:
                v[k] += rng.normal(0, 0.05)
            for k in imu_keys:
                v[k] += rng.normal(0, 0.05)
            for f in K.FEET:
                v[K.fsr_total(f)] = max(0.0, v[K.fsr_total(f)] + rng.normal(0, 0.05))
            A[i, labels.index(classify(v))] += 1
        for _ in range(per_posture):
            angles = {j: a + rng.normal(0, 0.05) for j, a in p.angles.items()}
            sim.set_posture(Posture(name, p.family, p.torso_roll + rng.normal(0, 0.03),
                                    p.torso_pitch + rng.normal(0, 0.03), angles), settle=1.0)
            v = sim.read_sensors()
            if np.abs(np.array([v[k] for k in imu_keys]) - up0).max() > 0.35:
                left[name] += 1
                continue
            B[i, labels.index(classify(v))] += 1
        print(f"  [{i + 1}/{len(names)}] {name}", flush=True)
    _confusion("(a) sensor perturbation (rows: posture, columns: ALRobotPose's pose)", names, labels, A, truth)
    _confusion("(b) physical perturbation, settled in the posture", names, labels, B, truth)
    print("(b) samples that left the posture while settling: "
          + ", ".join(f"{n} {c}" for n, c in left.items() if c) + f" (of {per_posture} each)")
    print(f"classification per cycle: {pct(costs)}")
