"""``zenoqi bench pose``: ALRobotPose's confusion matrices over perturbed postures, and its cost per cycle."""
from __future__ import annotations

import time

import numpy as np

from zenoqi.robot_sim.description.postures import Posture, get
from zenoqi.robot_sim.sim import NaoSim
from zenoqi.services.robotpose.config import RobotPoseConfig
from zenoqi.services.robotpose.estimator import PoseEstimator
from zenoqi.services.robotpose.references import CLASSES, move_limbs, random_limbs
from zenoqi.shared_memory import keys as K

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


#: a sample whose trunk ended farther than this from the posture's own vertical left it [rad]
LEFT_RAD = 0.35


def _up(v: dict) -> np.ndarray:
    from zenoqi.services.motion.fall_manager.support import imu_vertical
    return imu_vertical(v[K.inertial("AngleX")], v[K.inertial("AngleY")])


def limbs_anywhere(svc: PoseEstimator, per_posture: int = 100, seed: int = 1, max_tries: int = 20,
                   progress=None) -> tuple[list[str], list[str], np.ndarray, dict[str, int]]:
    """(c): in each reference posture, the head and the arms driven (position control, over
    1 s, as a user's move) to angles drawn uniformly over their whole range, held 0.5 s, and
    the frame classified. Samples whose trunk the arms pushed over (more than ``LEFT_RAD`` from
    the posture's vertical: a lying robot rolled by its own arms, a kneeling one tipped) left
    the posture and are counted apart; draws go on until ``per_posture`` stayed, or
    ``max_tries`` times that many were drawn. Returns postures, labels, the confusion matrix
    (rows postures, columns labels) and the count that left, per posture."""
    names = list(CLASSES)
    labels = sorted({CLASSES[n][1] for n in names}) + ["Unknown"]
    M = np.zeros((len(names), len(labels)), int)
    left = {n: 0 for n in names}
    rng = np.random.default_rng(seed)
    sim = NaoSim(seed=seed, encoder_noise=0.005, fsr_noise=0.02)
    for i, name in enumerate(names):
        kept = tries = 0
        while kept < per_posture and tries < max_tries * per_posture:
            tries += 1
            sim.set_posture(name, settle=1.0)
            up0 = _up(sim.read_sensors())
            move_limbs(sim, random_limbs(rng))
            v = sim.read_sensors()
            if np.arccos(np.clip(float(np.dot(_up(v), up0)), -1.0, 1.0)) > LEFT_RAD:
                left[name] += 1
                continue
            M[i, labels.index(svc.classify_frame(v)[0])] += 1
            kept += 1
        if progress:
            progress(i, name)
    return names, labels, M, left


def bench_pose(per_posture: int = 40, limbs_per_posture: int = 100) -> None:
    """ALRobotPose confusion matrices over perturbed postures, and the cost per cycle.

    (a) sensor perturbation: the robot at rest in the posture, its readings perturbed (joint
    offsets N(0, 0.05 rad), inertial angles N(0, 0.05 rad), FSR noise); (b) physical
    perturbation: the posture set with joints N(0, 0.05 rad) and torso N(0, 0.03 rad) off and
    let settle; samples where the robot ended elsewhere (torso attitude over 0.35 rad from the
    unperturbed settle: it fell or rolled) are counted apart, not labelled; (c) the head and
    the arms anywhere in their range (:func:`limbs_anywhere`).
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
    def step(i: int, n: str) -> None:
        print(f"  (c) [{i + 1}/{len(names)}] {n}", flush=True)

    names, labels, C, gone = limbs_anywhere(svc, limbs_per_posture, progress=step)
    _confusion("(c) the head and the arms anywhere in their range, in each posture", names, labels, C, truth)
    print(f"{'posture':12s} {'right':>7s} {'of':>4s} {'share':>7s} {'left the posture':>17s}")
    for i, name in enumerate(names):
        n = int(C[i].sum())
        ok = int(C[i, labels.index(truth[name])])
        print(f"{name:12s} {ok:7d} {n:4d} {100 * ok / max(n, 1):6.1f}% {gone[name]:17d}")
    worst = min(C[i, labels.index(truth[n])] / max(1, C[i].sum()) for i, n in enumerate(names))
    print(f"(c) lowest share right in a posture: {100 * worst:.1f}% (target >= 99 % in each)")
