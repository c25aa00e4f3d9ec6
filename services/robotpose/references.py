"""Build the reference posture file from the simulated robot at rest in each posture.

``python -m services.robotpose.references`` rewrites ``configs/robot_pose_references.yaml``:
for each posture of ``robot_sim/data/postures.yaml`` the robot is put down, left to settle,
checked to be at rest, and its joint angles, foot contacts and inertial angles recorded.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import yaml

from shared_memory import keys as K

from ..runtime.config import config_dir
from .classifier import JOINTS

#: posture of the simulator -> (the patent's Fig. 9 class, NAOqi pose)
CLASSES: dict[str, tuple[str, str]] = {
    "StandInit": ("standing", "Stand"), "Stand": ("standing", "Stand"), "StandZero": ("standing", "Stand"),
    "Crouch": ("crouching", "Crouch"), "Frog": ("frog", "Frog"), "Knee": ("kneeling", "Knee"),
    "Sit": ("sitting arms in front", "Sit"), "SitRelax": ("sitting arms behind", "Sit"),
    "LyingBack": ("lying on the back", "Back"), "LyingBelly": ("lying on the belly", "Belly"),
    "LyingLeft": ("lying on the side", "Left"), "LyingRight": ("lying on the side", "Right"),
}
#: NAOqi families of the poses
FAMILIES: dict[str, str] = {"Stand": "Standing", "Crouch": "Crouching", "Frog": "Sitting", "Knee": "Kneeling",
                            "Sit": "Sitting", "Back": "LyingBack", "Belly": "LyingBelly", "Left": "LyingLeft",
                            "Right": "LyingRight", "Unknown": "Unknown"}
PATH_NAME = "robot_pose_references.yaml"
REST_TOLERANCE = 0.03  # rad (and m) of motion over the last second that still counts as at rest
CONTACT_KG = 0.3


def record(name: str, settle: float = 2.0) -> dict:
    """One posture's reference entry, from the simulator at rest."""
    from robot_sim.sim import NaoSim
    sim = NaoSim()
    sim.set_posture(name, settle=settle)
    before = sim.d.qpos.copy()
    sim.step(1.0)
    moved = float(np.abs(sim.d.qpos - before).max())
    if moved > REST_TOLERANCE:
        raise RuntimeError(f"posture {name} is not at rest in the simulator (moved {moved:.3f} in 1 s)")
    r = sim.read_sensors()
    cls, pose = CLASSES[name]
    return {
        "name": name, "class": cls, "pose": pose, "family": FAMILIES[pose],
        "joints": {j: round(r[K.joint_position_sensor(j)], 4) for j in JOINTS},
        "contacts": {f: bool(r[K.fsr_total(f)] > CONTACT_KG) for f in K.FEET},
        "imu": {a: round(r[K.inertial(a)], 4) for a in ("AngleX", "AngleY")},
    }


def build(names: list[str] | None = None) -> dict:
    return {"references": [record(n) for n in (names or list(CLASSES))]}


def write(path: Path | None = None) -> Path:
    path = path or config_dir() / PATH_NAME
    header = ("# Reference postures of ALRobotPose, recorded from the simulated NAO at rest.\n"
              "# Regenerate with: python -m services.robotpose.references\n")
    path.write_text(header + yaml.safe_dump(build(), sort_keys=False, width=110))
    return path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description="Regenerate the reference posture file from the simulator.")
    p.add_argument("--out", type=Path, help=f"output (default configs/{PATH_NAME})")
    args = p.parse_args(argv)
    print(write(args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
