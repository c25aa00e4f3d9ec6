r"""Posture classification by minimum distance to reference postures (patent claim 6, Figs. 9-10).

A sample is a vector of data: the legs' joint angles (not the arms' nor the head's: what
carries the robot tells its posture), the two feet's loads (each foot's FSR total as a share of ``full_kg``,
capped at 1: a foot flat under a standing robot is 1, toes touching while lying a fraction;
graded, so a load near any threshold is no coin toss between 0 and 1) and
the inertial unit's AngleX and AngleY, taken as the gravity direction they give in the torso
frame (three components: unlike the angles it has no gimbal lock when lying). Its distance to a reference
:math:`r` is the
patent's sum of relative differences, weighted:

.. math:: D(x, r) = \sum_i w_i \frac{|x_i - r_i|}{s_i}

with :math:`s_i` the scale of datum :math:`i` (what counts as "one unit" of difference).
The nearest reference wins if :math:`D < \tau \sum_i w_i`: the threshold grows with the
number of data compared (and their weights). Otherwise the posture is ``Unknown``.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from zenoqi.services.motion.fall_manager.support import imu_vertical
from zenoqi.shared_memory import keys as K

#: the joints compared: the legs' and the pelvis's, what carries the robot. The arms and the head
#: are left out: a standing robot waving an arm is standing (with them, the arm that NAOqi's
#: almotion_move example raises made a robot on both flat feet Unknown, and the fall manager's
#: pre-filter blind); the trunk's attitude comes from the inertial unit
JOINTS: tuple[str, ...] = tuple(j for j in K.CHAINS["Legs"] if j != "RHipYawPitch")
CONTACTS: tuple[str, ...] = ("LFoot", "RFoot")
IMU: tuple[str, ...] = ("UpX", "UpY", "UpZ")
DATA: tuple[str, ...] = JOINTS + tuple(f"contact:{f}" for f in CONTACTS) + tuple(f"imu:{a}" for a in IMU)


@dataclass(frozen=True)
class Reference:
    """A reference posture: its class (the patent's name), NAOqi pose and family, and data."""

    name: str
    pose: str
    family: str
    vector: np.ndarray


@dataclass(frozen=True)
class Weights:
    joint: float = 1.0
    contact: float = 6.0
    imu: float = 3.0
    joint_scale: float = 0.35     # rad
    contact_scale: float = 1.0
    imu_scale: float = 0.3        # of the unit gravity vector (~17 deg)

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        nj, nc, ni = len(JOINTS), len(CONTACTS), len(IMU)
        w = np.concatenate([np.full(nj, self.joint), np.full(nc, self.contact), np.full(ni, self.imu)])
        s = np.concatenate(
            [np.full(nj, self.joint_scale), np.full(nc, self.contact_scale), np.full(ni, self.imu_scale)]
        )
        if np.any(w < 0) or np.any(s <= 0):
            raise ValueError("weights must be >= 0 and scales > 0")
        return w, s


def contact_share(kg: float, full_kg: float) -> float:
    """A foot's load as a share of ``full_kg``, in [0, 1]."""
    return min(max(float(kg) / full_kg, 0.0), 1.0)


def sample(joints: Mapping[str, float], contacts: Mapping[str, bool | float],
           angle_x: float, angle_y: float) -> np.ndarray:
    """The data vector of one observation: ``contacts`` each foot's load share (see
    :func:`contact_share`; True is 1). Missing joints are an error, named."""
    try:
        q = [float(joints[j]) for j in JOINTS]
    except KeyError as exc:
        raise ValueError(f"sample lacks joint {exc.args[0]!r}") from None
    c = [min(max(float(contacts.get(f, 0.0)), 0.0), 1.0) for f in CONTACTS]
    return np.concatenate([q, c, imu_vertical(float(angle_x), float(angle_y))])


class Classifier:
    """Nearest reference under a threshold proportional to the total weight."""

    def __init__(self, references: Sequence[Reference], weights: Weights = Weights(),
                 threshold: float = 0.2) -> None:
        if not references:
            raise ValueError("at least one reference posture is needed")
        if threshold <= 0:
            raise ValueError(f"threshold must be > 0, got {threshold}")
        self.refs = list(references)
        self.R = np.stack([r.vector for r in self.refs])
        if self.R.shape[1] != len(DATA):
            raise ValueError(f"reference vectors have {self.R.shape[1]} data, expected {len(DATA)}")
        self.w, self.s = weights.arrays()
        self.threshold = threshold
        self.limit = threshold * float(self.w.sum())

    def distances(self, x: np.ndarray) -> np.ndarray:
        """:math:`D(x, r)` to every reference."""
        return (np.abs(self.R - x) / self.s) @ self.w

    def classify(self, x: np.ndarray) -> tuple[Reference | None, float]:
        """The matching reference (None: Unknown) and its distance, normalised by the limit."""
        d = self.distances(x)
        i = int(np.argmin(d))
        ratio = float(d[i] / self.limit)
        return (self.refs[i] if ratio < 1.0 else None), ratio


def load_references(path: str | Path) -> list[Reference]:
    """Read the reference file (see ``configs/robot_pose_references.yaml``); errors name the entry."""
    raw = yaml.safe_load(Path(path).read_text())
    if not isinstance(raw, dict) or not isinstance(raw.get("references"), list):
        raise ValueError(f"{path}: expected a mapping with a 'references' list")
    out = []
    for i, e in enumerate(raw["references"]):
        try:
            vec = sample(e["joints"], e["contacts"], e["imu"]["AngleX"], e["imu"]["AngleY"])
            out.append(Reference(str(e["name"]), str(e["pose"]), str(e["family"]), vec))
        except (KeyError, TypeError, ValueError) as exc:
            raise ValueError(
                f"{path}: reference {i} ({e.get('name', '?') if isinstance(e, dict) else e!r}): {exc}"
            ) from None
    return out
