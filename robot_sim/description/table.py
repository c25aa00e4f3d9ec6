"""NAO V6 parameter table: joints, limits, masses, frames, FSR geometry, sole boxes.

The table (``data/nao_v6_model.yaml``, a copy of ``shared/data``) gives every joint's offset
from its parent, axis, limits, mass, centre of mass and inertia in torso-aligned axes at
q = 0, so bodies nest with a translation only. The MJCF is generated from it (``mjcf.py``).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import yaml

DATA = Path(__file__).resolve().parent / "data"
TABLE = DATA / "nao_v6_model.yaml"
#: sole box margins around the FSR and bumper points [m]
SOLE_MARGIN_X = 0.012
SOLE_MARGIN_Y = 0.008
SOLE_THICKNESS = 0.01


@dataclass(frozen=True)
class Joint:
    name: str
    parent: str
    offset: np.ndarray
    axis: np.ndarray
    lower: float
    upper: float
    velocity: float
    effort: float
    mass: float
    com: np.ndarray
    inertia: np.ndarray  # xx yy zz xy xz yz


@lru_cache(maxsize=1)
def load_table(path: Path = TABLE) -> dict:
    return yaml.safe_load(Path(path).read_text())


def fsr_positions(table: dict | None = None) -> dict[str, np.ndarray]:
    """Each foot's 4 FSR positions (FrontLeft, FrontRight, RearLeft, RearRight) in its ankle frame [m]."""
    t = table or load_table()
    frames = {f["name"]: f["pos"] for f in t["frames"]}
    return {
        foot: np.array([frames[f"{foot}/FSR/{p}"] for p in ("FrontLeft", "FrontRight", "RearLeft", "RearRight")], float)
        for foot in ("LFoot", "RFoot")
    }


def center_of_pressure(loads: np.ndarray, positions: np.ndarray) -> np.ndarray:
    r"""Centre of pressure of one foot, :math:`\sum_i f_i p_i / \sum_i f_i` (x, y), 0 when unloaded."""
    total = float(np.sum(loads))
    return (loads @ positions[:, :2]) / total if total > 1e-6 else np.zeros(2)


def joints(table: dict | None = None) -> list[Joint]:
    t = table or load_table()
    return [Joint(j["name"], j["parent"], np.array(j["offset"], float), np.array(j["axis"], float),
                  float(j["lower"]), float(j["upper"]), float(j["velocity"]), float(j["effort"]),
                  float(j["mass"]), np.array(j["com"], float), np.array(j["inertia_xx_yy_zz_xy_xz_yz"], float))
            for j in t["joints"]]


def joint_map() -> dict[str, Joint]:
    return {j.name: j for j in joints()}


def total_mass(table: dict | None = None) -> float:
    t = table or load_table()
    return float(t["torso"]["mass"] + sum(j["mass"] for j in t["joints"]))


def sole_box(table: dict, foot: str) -> tuple[np.ndarray, np.ndarray]:
    """Centre and half sizes of the sole box of ``foot`` ('L' or 'R') in the ankle-roll frame."""
    pts = np.array([f["pos"] for f in table["frames"]
                    if f["name"].startswith(f"{foot}Foot/FSR/") or f["name"].startswith(f"{foot}Foot/Bumper/")])
    sole_z = min(f["pos"][2] for f in table["frames"] if f["name"] == f"{foot}Leg")
    lo = pts[:, :2].min(0) - [SOLE_MARGIN_X, SOLE_MARGIN_Y]
    hi = pts[:, :2].max(0) + [SOLE_MARGIN_X, SOLE_MARGIN_Y]
    centre = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, sole_z + SOLE_THICKNESS / 2])
    half = np.array([(hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2, SOLE_THICKNESS / 2])
    return centre, half


#: NAO's hands: one actuator each, 0 (closed) to 1 (open), not joints of the kinematic table
HANDS: tuple[str, ...] = ("LHand", "RHand")
HAND_RANGE = (0.0, 1.0)
#: how fast a hand opens or closes [1/s]
HAND_SPEED = 2.0


@lru_cache(maxsize=1)
def joint_limits() -> dict[str, tuple[float, float, float, float]]:
    """Every body joint and hand: ``(lower, upper, max velocity, max torque)`` as ALMotion's
    getLimits gives them (a hand's torque is not modelled: 0)."""
    out = {j.name: (j.lower, j.upper, j.velocity, j.effort) for j in joints()}
    for h in HANDS:
        out[h] = (*HAND_RANGE, HAND_SPEED, 0.0)
    return out
