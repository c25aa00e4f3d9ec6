"""Build the reference posture file from the simulated robot at rest in each posture.

``python -m zenoqi.services.robotpose.references`` rewrites ``configs/robot_pose_references.yaml``:
for each posture of ``robot_sim/description/data/postures.yaml`` the robot is put down, left to settle,
checked to be at rest, and its legs' joint angles, the feet's loads (shares of the full load) and
inertial angles recorded.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import yaml

from zenoqi.robot_sim.description.postures import POSES
from zenoqi.shared_memory import keys as K

from ..runtime.config import config_dir
from .classifier import JOINTS, contact_share
from .config import RobotPoseConfig

#: the patent's Fig. 9 class of each posture of the simulator
FIG9: dict[str, str] = {
    "StandInit": "standing", "Stand": "standing", "StandZero": "standing", "Crouch": "crouching", "Frog": "frog",
    "Knee": "kneeling", "Sit": "sitting arms in front", "SitRelax": "sitting arms behind",
    "LyingBack": "lying on the back", "LyingBelly": "lying on the belly", "LyingLeft": "lying on the side",
    "LyingRight": "lying on the side",
}
#: posture of the simulator -> (the patent's Fig. 9 class, NAOqi pose)
CLASSES: dict[str, tuple[str, str]] = {name: (FIG9[name], pose) for name, pose in POSES.items()}
#: NAOqi families of the poses
FAMILIES: dict[str, str] = {"Stand": "Standing", "Crouch": "Crouching", "Frog": "Sitting", "Knee": "Kneeling",
                            "Sit": "Sitting", "Back": "LyingBack", "Belly": "LyingBelly", "Left": "LyingLeft",
                            "Right": "LyingRight", "Unknown": "Unknown"}
PATH_NAME = "robot_pose_references.yaml"
REST_TOLERANCE = 0.03  # rad (and m) of motion over the last second that still counts as at rest


#: extra references per posture: the posture set a little off (joints, torso) and settled, so
#: that the spread a real robot shows (feet touching or not, a limb resting elsewhere) is covered
VARIANTS = 16
VARIANT_JOINT_SD = 0.05   # rad
VARIANT_TORSO_SD = 0.03   # rad
#: a variant whose torso ends farther than this from the nominal attitude left the posture
VARIANT_MAX_TILT = 0.35   # rad
SEED = 100
#: extra references per posture with the head and the arms anywhere in their range: the arms
#: are not compared, but where they rest moves the trunk (a lying robot propped on an elbow)
#: and the feet's loads (a seated robot leaning on its hands lifts a heel)
LIMB_VARIANTS = 12
#: the joints a limb variant sets anywhere: the head's and the arms' (not the hands)
FREE_JOINTS: tuple[str, ...] = K.CHAINS["Head"] + tuple(j for j in K.CHAINS["Arms"] if j not in ("LHand", "RHand"))
#: the loads are recorded as shares of the shipped configuration's full load
FULL_KG = RobotPoseConfig().contact_full_kg


def move_limbs(sim, goal: dict[str, float], seconds: float = 1.0, hold: float = 0.5) -> None:
    """Drive joints to ``goal`` as a user's move does: position targets ramped over ``seconds``,
    then held ``hold`` s (set at once, an arm in the floor would throw the robot)."""
    start = sim.joint_angles()
    steps = max(1, round(seconds / 0.02))
    for k in range(1, steps + 1):
        sim.set_targets({j: start[j] + (goal[j] - start[j]) * k / steps for j in goal})
        sim.step(0.02)
    sim.step(hold)


def random_limbs(rng: np.random.Generator) -> dict[str, float]:
    """The head and the arms at angles drawn uniformly over their whole range."""
    from zenoqi.robot_sim.description.table import joint_limits
    limits = joint_limits()
    return {j: float(rng.uniform(limits[j][0], limits[j][1])) for j in FREE_JOINTS}


def record(name: str, settle: float = 2.0, offsets: tuple[dict[str, float], float, float] | None = None,
           label: str | None = None, limp: bool = False, limbs: dict[str, float] | None = None) -> dict:
    """One reference entry, from the simulator at rest in posture ``name`` (optionally set off by
    ``offsets`` = (joint offsets, torso roll offset, torso pitch offset), left limp, or with the
    head and arms then moved to ``limbs``)."""
    from zenoqi.robot_sim.description.postures import Posture, get
    from zenoqi.robot_sim.sim import NaoSim
    sim = NaoSim()
    p = get(name)
    if offsets is not None:
        dj, dr, dp = offsets
        p = Posture(name, p.family, p.torso_roll + dr, p.torso_pitch + dp,
                    {j: a + dj.get(j, 0.0) for j, a in p.angles.items()})
    sim.set_posture(p, settle=settle)
    if limp:
        sim.set_stiffness(0.0)
        sim.settle(settle)
    if limbs is not None:
        move_limbs(sim, limbs)
    before = sim.d.qpos.copy()
    sim.step(1.0)
    moved = float(np.abs(sim.d.qpos - before).max())
    if moved > REST_TOLERANCE:
        raise RuntimeError(f"posture {label or name} is not at rest in the simulator (moved {moved:.3f} in 1 s)")
    r = sim.read_sensors()
    cls, pose = CLASSES[name]
    return {
        "name": label or name, "class": cls, "pose": pose, "family": FAMILIES[pose],
        "joints": {j: round(r[K.joint_position_sensor(j)], 4) for j in JOINTS},
        "contacts": {f: round(contact_share(r[K.fsr_total(f)], FULL_KG), 3) for f in K.FEET},
        "imu": {a: round(r[K.inertial(a)], 4) for a in ("AngleX", "AngleY")},
    }


def variants(name: str, nominal: dict, rng: np.random.Generator, count: int = VARIANTS,
             base: dict[str, float] | None = None, limp: bool = False, label: str | None = None) -> list[dict]:
    """Up to ``count`` perturbed settles of ``name`` (its joints first set off by ``base``) that
    stayed in the posture (a few tries each)."""
    from zenoqi.robot_sim.description.postures import get
    out: list = []
    joints = list(get(name).angles)
    for _attempt in range(3 * count):
        if len(out) == count:
            break
        offsets = ({j: float(rng.normal(0, VARIANT_JOINT_SD)) + (base or {}).get(j, 0.0) for j in joints},
                   float(rng.normal(0, VARIANT_TORSO_SD)), float(rng.normal(0, VARIANT_TORSO_SD)))
        try:
            e = record(name, offsets=offsets, label=f"{label or name}#{len(out) + 1}", limp=limp)
        except RuntimeError:
            continue
        tilt = max(abs(e["imu"][a] - nominal["imu"][a]) for a in ("AngleX", "AngleY"))
        if tilt <= VARIANT_MAX_TILT:
            out.append(e)
    return out


def limb_variants(name: str, nominal: dict, rng: np.random.Generator, count: int = LIMB_VARIANTS) -> list[dict]:
    """Up to ``count`` settles of ``name`` with the head and arms anywhere (a few tries each)
    that stayed in the posture."""
    from zenoqi.services.motion.fall_manager.support import imu_vertical
    up0 = imu_vertical(nominal["imu"]["AngleX"], nominal["imu"]["AngleY"])
    out: list = []
    for _attempt in range(4 * count):
        if len(out) == count:
            break
        try:
            e = record(name, limbs=random_limbs(rng), label=f"{name}~{len(out) + 1}")
        except RuntimeError:
            continue
        up = imu_vertical(e["imu"]["AngleX"], e["imu"]["AngleY"])
        if np.arccos(np.clip(float(np.dot(up, up0)), -1.0, 1.0)) <= VARIANT_MAX_TILT:
            out.append(e)
    return out


def rest_references(rng: np.random.Generator, count: int = VARIANTS) -> list[dict]:
    """The Crouch rest() leaves: the arms laid down by the knees, every joint limp."""
    from zenoqi.robot_sim.description.postures import LIMP_ARMS, get
    arms = {j: a - get("Crouch").angles[j] for j, a in LIMP_ARMS.items()}
    nominal = record("Crouch", offsets=(arms, 0.0, 0.0), label="CrouchRest", limp=True)
    return [nominal] + variants("Crouch", nominal, rng, count, base=arms, limp=True, label="CrouchRest")


def build(names: list[str] | None = None, count: int = VARIANTS, progress=None) -> dict:
    rng = np.random.default_rng(SEED)
    limbs_rng = np.random.default_rng(SEED + 1)  # its own draws: the variants above stay as they were
    refs = []
    for n in names or list(CLASSES):
        nominal = record(n)
        refs.append(nominal)
        refs += variants(n, nominal, rng, count)
        refs += limb_variants(n, nominal, limbs_rng)
        if n == "Crouch":
            refs += rest_references(rng, count)
        if progress:
            progress(n)
    return {"references": refs}


def write(path: Path | None = None) -> Path:
    path = path or config_dir() / PATH_NAME
    header = (
        "# Reference postures of ALRobotPose, recorded from the simulated NAO at rest: each posture,\n"
        f"# then {VARIANTS} variants set a little off (joints N(0, {VARIANT_JOINT_SD}), torso N(0, "
        f"{VARIANT_TORSO_SD}) rad, seed {SEED}) and settled.\n"
        f"# Then {LIMB_VARIANTS} with the head and arms anywhere in their range (seed {SEED + 1}), moved there\n"
        "# and settled.\n"
        "# Regenerate with: python -m zenoqi.services.robotpose.references\n"
    )
    data = build(progress=lambda n: print(f"  recorded {n}", flush=True))
    body = ["references:"]
    for e in data["references"]:  # one line per datum group: reviewable and diffable
        body.append(f"- name: {e['name']}\n  class: {e['class']}\n  pose: {e['pose']}\n  family: {e['family']}")
        for k in ("joints", "contacts", "imu"):
            body.append(
                f"  {k}: " + yaml.safe_dump(e[k], default_flow_style=True, width=10000, sort_keys=False).strip()
            )
    path.write_text(header + "\n".join(body) + "\n")
    return path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description="Regenerate the reference posture file from the simulator.")
    p.add_argument("--out", type=Path, help=f"output (default configs/{PATH_NAME})")
    args = p.parse_args(argv)
    print(write(args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
