"""Named postures: joint angles (left side given, right mirrored) and a torso attitude."""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import yaml

from zenoqi.shared_memory.keys import BODY_JOINTS

PATH = Path(__file__).resolve().parent / "data" / "postures.yaml"
#: joints whose angle changes sign between the left and right side
_MIRROR_SIGN = ("ShoulderRoll", "ElbowYaw", "ElbowRoll", "WristYaw", "HipRoll", "AnkleRoll")


@dataclass(frozen=True)
class Posture:
    name: str
    family: str
    torso_roll: float
    torso_pitch: float
    angles: dict[str, float]  # all 26 body joints but the hands


def both_sides(left: dict[str, float]) -> dict[str, float]:
    """The joints named, each left one with its right-side mirror unless that is named too."""
    known = [j for j in BODY_JOINTS if j not in ("LHand", "RHand")]
    out: dict[str, float] = {}
    for name, v in left.items():
        if name not in known:
            raise ValueError(f"unknown joint {name!r} in a posture")
        out[name] = float(v)
        if name.startswith("L"):
            r = "R" + name[1:]
            sign = -1.0 if name.endswith(_MIRROR_SIGN) else 1.0
            if r not in left:
                out[r] = sign * float(v)
    return out


def mirror(left: dict[str, float]) -> dict[str, float]:
    """Complete a left-side joint map with its right-side mirror (and zeros elsewhere)."""
    out = {j: 0.0 for j in BODY_JOINTS if j not in ("LHand", "RHand")}
    out.update(both_sides(left))
    return out


def swap_sides(angles: dict[str, float]) -> dict[str, float]:
    """The left-right mirror image of a full joint map."""
    out = {}
    for name, v in angles.items():
        other = {"L": "R", "R": "L"}.get(name[0], "") + name[1:] if name[0] in "LR" else name
        sign = -1.0 if name.endswith(_MIRROR_SIGN) else 1.0
        out[other] = sign * v
    return out


@lru_cache(maxsize=1)
def postures() -> dict[str, Posture]:
    raw = yaml.safe_load(PATH.read_text())["postures"]
    out: dict[str, Posture] = {}
    for name, p in raw.items():
        if "mirror_of" in p:
            src = raw[p["mirror_of"]]
            out[name] = Posture(name, p["family"], -float(src["torso"][0]), float(src["torso"][1]),
                                swap_sides(mirror(src["joints"])))
        else:
            out[name] = Posture(name, p["family"], float(p["torso"][0]), float(p["torso"][1]), mirror(p["joints"]))
    return out


def get(name: str) -> Posture:
    ps = postures()
    if name not in ps:
        raise ValueError(f"unknown posture {name!r}; known: {', '.join(ps)}")
    return ps[name]


#: the pose ALRobotPose calls each posture (NAOqi's robotPose names): several postures share one
POSES: dict[str, str] = {
    "StandInit": "Stand", "Stand": "Stand", "StandZero": "Stand", "Crouch": "Crouch", "Frog": "Frog",
    "Knee": "Knee", "Sit": "Sit", "SitRelax": "Sit", "LyingBack": "Back", "LyingBelly": "Belly",
    "LyingLeft": "Left", "LyingRight": "Right",
}


def of_pose(pose: str | None) -> tuple[str, ...]:
    """The postures ALRobotPose calls ``pose``, in the table's order (none for Unknown)."""
    return tuple(n for n, p in POSES.items() if p == pose)


#: where a NAO's arms hang when limp in a crouch: straight down beside the knees. rest() lays
#: them there before it lets go, so that they do not drop (the simulated arms pass through the
#: legs, where a real NAO's forearms would come to lie on its thighs)
LIMP_ARMS: dict[str, float] = both_sides({"LShoulderPitch": 1.5, "LShoulderRoll": 0.25, "LElbowYaw": -1.2,
                                          "LElbowRoll": -0.1, "LWristYaw": 0.0})


def lying_pose(angle_x: float, angle_y: float) -> str | None:
    """``Back`` or ``Belly`` for a trunk lying that way by the inertial unit alone (pitch
    beyond 0.5 rad, back when negative), else ``Left`` or ``Right`` for a trunk on its side
    (its left or right axis within 45 degrees of straight down), None otherwise: a get-up's
    start when the pose classifier, thrown by where the limbs came to rest, says Unknown."""
    if abs(angle_y) >= 0.5 and (abs(angle_x) >= 1.0 or abs(angle_y) >= 1.0):
        return "Back" if angle_y < 0 else "Belly"
    side = math.sin(angle_x) * math.cos(angle_y)  # the trunk's left axis, down when negative
    if abs(side) >= math.sqrt(0.5):
        return "Left" if side < 0 else "Right"
    return None
