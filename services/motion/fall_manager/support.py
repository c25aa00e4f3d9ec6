r"""Support polygons and the CoM projection (patent claims 1-5 and 7), pure numpy.

Inputs are the FK points of the extremities in the torso frame, the feet in contact, the
true vertical and the CoM. The **ground frame** G has its z along the projection axis
:math:`u`, its x along the torso's x projected on the ground (egocentric, x forward) and its
origin under the support sole(s); the ground level is the lowest corner of a sole in contact.

- first polygon: :math:`\mathrm{hull}(\{\text{sole corners of the feet in contact}\})`;
- near contact: an extremity whose lowest point :math:`z_G - r` is under :math:`h_0`;
- virtual polygon: the hull of the first polygon and the ground projections of the
  near-contact extremities (every corner for a foot);
- CoM projection: :math:`\Pi_G(c)` along :math:`u`.

With no foot in contact (a robot on its knees, on all fours) there is no sole to stand the
frame on: :func:`analyse_floor` takes the inertial vertical as the axis and the lowest
extremity as the ground level; what touches it (within ``touch_m``) is the first polygon.

Claim 7: with a foot not flat on the ground the trunk-foot chain no longer gives the
vertical; when the inertial unit's vertical and the sole's normal differ by more than a
tolerance, the projection axis is the inertial vertical.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field

import numpy as np

from zenoqi.robot_sim.description.geometry import convex_hull

FEET = ("LFoot", "RFoot")


def imu_vertical(angle_x: float, angle_y: float) -> np.ndarray:
    r"""The up direction in the torso frame from NAOqi's AngleX (roll) and AngleY (pitch).

    With :math:`R = R_y(\theta) R_x(\phi)` the torso's attitude, :math:`u = R^T e_z
    = (-\sin\theta,\ \sin\phi\cos\theta,\ \cos\phi\cos\theta)`.
    """
    sp, cp = np.sin(angle_x), np.cos(angle_x)
    st, ct = np.sin(angle_y), np.cos(angle_y)
    return np.array([-st, sp * ct, cp * ct])


def angle_between(a: np.ndarray, b: np.ndarray) -> float:
    c = float(np.dot(a, b) / (np.linalg.norm(a) * np.linalg.norm(b)))
    return float(np.arccos(np.clip(c, -1.0, 1.0)))


def projection_axis(sole_normal: np.ndarray, imu_up: np.ndarray | None, tolerance: float) -> tuple[np.ndarray, float]:
    """Claim 7: the axis to project along and the sole/IMU disagreement angle [rad].

    The sole normal (the foot assumed flat) unless the inertial vertical differs from it by
    more than ``tolerance``; without an inertial unit (``None``) always the sole normal.
    """
    n = np.asarray(sole_normal, float) / np.linalg.norm(sole_normal)
    if imu_up is None:
        return n, 0.0
    u = np.asarray(imu_up, float) / np.linalg.norm(imu_up)
    tilt = angle_between(n, u)
    return (u if tilt > tolerance else n), tilt


def ground_rotation(up: np.ndarray) -> np.ndarray:
    """Columns x, y, z of the ground frame in torso coordinates (z = ``up``, x = torso x on the ground)."""
    z = np.asarray(up, float) / np.linalg.norm(up)
    x = np.array([1.0, 0.0, 0.0]) - z[0] * z
    if np.linalg.norm(x) < 1e-6:  # trunk horizontal, facing the ground or the sky
        x = np.array([0.0, 0.0, -np.sign(z[0]) or 1.0]) - z[2] * z
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def inertial_offset(com: np.ndarray, points: Mapping[str, np.ndarray], up: np.ndarray | None) -> np.ndarray | None:
    """The CoM less the middle of both soles (torso frame), on the ground along the inertial
    vertical ``up``: :math:`(R_g^T (c - m))_{xy}` with :math:`R_g` = :func:`ground_rotation` of
    ``up``. None without ``up`` or either foot's points."""
    if up is None or "LFoot" not in points or "RFoot" not in points:
        return None
    centre = (np.mean(points["LFoot"], axis=0) + np.mean(points["RFoot"], axis=0)) / 2.0
    return ((np.asarray(com, float) - centre) @ ground_rotation(up))[:2]


@dataclass
class Support:
    """One cycle's support geometry, in the ground frame (metres)."""

    contact_feet: list[str]
    first_polygon: np.ndarray
    virtual_polygon: np.ndarray
    com: np.ndarray                       # CoM projection on the ground (2,)
    com_height: float
    heights: dict[str, float]             # lowest point of each tested extremity above the ground
    near: list[str]                       # tested extremities within h0 of the ground
    tilt: float                           # sole normal vs inertial vertical [rad]
    axis: np.ndarray = field(repr=False)  # projection axis in the torso frame
    #: the middle of both soles on the ground, in contact or not (xy): a point that does not jump
    #: when the feet in contact (the frame's origin) change; None without both feet's points
    feet_centre: np.ndarray | None = field(default=None, repr=False)
    #: the ground frame in the torso frame (4x4, origin at ground level): ``p_torso = T @ [x, y, 0, 1]``
    to_torso: np.ndarray | None = field(default=None, repr=False)
    #: the CoM less the middle of both soles along the inertial vertical (xy; None without an
    #: inertial unit): it moves as soon as the body tips over a sole's edge, which the sole's own
    #: frame shows only once the tilt passes the tolerance of claim 7
    com_inertial: np.ndarray | None = field(default=None, repr=False)

    def to_dict(self) -> dict:
        return {"contactFeet": self.contact_feet, "firstPolygon": self.first_polygon.tolist(),
                "virtualPolygon": self.virtual_polygon.tolist(), "com": self.com.tolist(),
                "comHeight": self.com_height, "near": self.near, "tilt": self.tilt,
                "heights": self.heights}


def analyse(points: Mapping[str, np.ndarray], radii: Mapping[str, float], com: np.ndarray,
            contact_feet: Iterable[str], up: np.ndarray, tested: Iterable[str], h0: float) -> Support | None:
    """Build the first and virtual polygons and project the CoM (None with no foot in contact).

    ``points``: extremity name -> (k, 3) torso-frame points (``LFoot``/``RFoot`` are sole
    corners); ``tested``: the extremities that may join the virtual polygon.
    """
    feet = [f for f in FEET if f in set(contact_feet)]
    if not feet:
        return None
    R = ground_rotation(up)
    support_pts = np.vstack([points[f] for f in feet])
    origin = support_pts.mean(axis=0)
    ground = lambda p: (np.asarray(p, float) - origin) @ R  # noqa: E731 - torso -> ground frame
    sole_g = ground(support_pts)
    level = float(sole_g[:, 2].min())
    first = convex_hull(sole_g[:, :2])
    heights: dict[str, float] = {}
    near: list[str] = []
    extra = []
    names = [n for n in tested if n not in feet]
    if names:  # every tested point to the ground frame in one product
        counts = [len(points[n]) for n in names]
        allg = ground(np.vstack([points[n] for n in names]))
        start = 0
        for name, c in zip(names, counts):
            pg = allg[start:start + c]
            start += c
            h = float(pg[:, 2].min() - radii.get(name, 0.0) - level)
            heights[name] = h
            if h < h0:
                near.append(name)
                extra.append(pg[:, :2])
    virtual = convex_hull(np.vstack([first] + extra)) if extra else first
    cg = ground(com)
    centre = None
    if "LFoot" in points and "RFoot" in points:
        centre = ground((np.mean(points["LFoot"], axis=0) + np.mean(points["RFoot"], axis=0)) / 2.0)[:2]
    to_torso = np.eye(4)
    to_torso[:3, :3], to_torso[:3, 3] = R, origin + R[:, 2] * level
    return Support(feet, first, virtual, cg[:2], float(cg[2] - level), heights, near,
                   0.0, R[:, 2], centre, to_torso)


def analyse_floor(points: Mapping[str, np.ndarray], radii: Mapping[str, float], com: np.ndarray,
                  up: np.ndarray, tested: Iterable[str], h0: float, touch_m: float) -> Support | None:
    r"""The support of a robot carried by other extremities than its feet (None without ``tested``).

    No sole gives the vertical or the ground level, so both come from the body: the axis is the
    inertial vertical ``up`` and the ground level :math:`z_0` is the lowest point of the tested
    extremities (the robot rests on the floor: lifted, it is judged on what hangs lowest).

    - first polygon: the hull of the extremities within ``touch_m`` of :math:`z_0`, what carries
      the robot (knees and insteps when kneeling; a sole counts with its corners);
    - virtual polygon: the first one and the extremities within ``h0`` (a seated robot's
      buttocks), but for a sole that does not touch: its FSRs say it carries nothing, and the
      soles' rims 3 cm up beside a kneeling robot's insteps are no support to come (pushed
      sideways it rolls past them; with them the decision came 180 ms later).
    """
    names = [n for n in dict.fromkeys(tested) if n in points]
    if not names:
        return None
    R = ground_rotation(up)
    counts = [len(points[n]) for n in names]
    allg = np.vstack([points[n] for n in names]) @ R  # torso -> ground axes (origin set below)
    parts, start = {}, 0
    for name, c in zip(names, counts):
        parts[name] = allg[start:start + c]
        start += c
    lows = {n: float(p[:, 2].min() - radii.get(n, 0.0)) for n, p in parts.items()}
    level = min(lows.values())
    heights = {n: v - level for n, v in lows.items()}
    touching = [n for n in names if heights[n] <= touch_m]
    near = touching + [n for n in names if n not in touching and n not in FEET and heights[n] < h0]
    origin = np.mean(np.vstack([parts[n] for n in touching]), axis=0)
    origin[2] = level
    first = convex_hull(np.vstack([parts[n][:, :2] for n in touching]) - origin[:2])
    virtual = convex_hull(np.vstack([parts[n][:, :2] for n in near]) - origin[:2])
    cg = np.asarray(com, float) @ R - origin
    centre = None
    if "LFoot" in points and "RFoot" in points:
        mid = (np.mean(points["LFoot"], axis=0) + np.mean(points["RFoot"], axis=0)) / 2.0
        centre = (mid @ R - origin)[:2]
    to_torso = np.eye(4)
    to_torso[:3, :3], to_torso[:3, 3] = R, R @ origin
    return Support([], first, virtual, cg[:2], float(cg[2]), heights, near, 0.0, R[:, 2], centre, to_torso)
