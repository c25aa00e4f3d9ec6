r"""Self-collision of the arms with the body: NAOqi's spheres-and-capsules model, pure.

Each part of the NAO is approximated as NAOqi's self-collision avoidance does: spheres for the
torso, hips and head-end shapes, capsules (a segment with a radius) for the forearms, thighs,
shins and head, from the model table's collision shapes (``robot_sim/description``), plus a
sphere for each hand. Two shapes collide when the distance between their cores (points or
segments) is less than the sum of their radii:

.. math:: d(s_1, s_2) - (r_1 + r_2) < m

with a margin :math:`m`. An arm is tested against every other part (the torso, the head, the
legs and the other arm), not against itself.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pinocchio as pin

from zenoqi.robot_sim.description.table import load_table
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import BadArgumentsError, MotionRefused

from .cartesian.ik import EffectorModel

#: the collision shapes' bodies, by part
PARTS = {"Torso": ("Torso",), "Head": ("HeadPitch",),
         "LArm": ("LElbowRoll", "LWristYaw"), "RArm": ("RElbowRoll", "RWristYaw"),
         "LLeg": ("LHipYawPitch", "LHipPitch", "LKneePitch", "LAnklePitch"),
         "RLeg": ("RHipYawPitch", "RHipPitch", "RKneePitch", "RAnklePitch")}
ARMS = ("LArm", "RArm")
#: the hand (a box in the simulator) as a sphere on the wrist
HAND = ((0.045, 0.0, -0.005), 0.03)


@dataclass(frozen=True)
class Shape:
    name: str
    part: str
    body: str
    a: tuple[float, float, float]  # core segment ends in the body's frame (equal for a sphere)
    b: tuple[float, float, float]
    radius: float


@lru_cache(maxsize=1)
def shapes() -> tuple[Shape, ...]:
    part_of = {b: p for p, bodies in PARTS.items() for b in bodies}
    out = []
    for c in load_table()["collision"]:
        part = part_of.get(c["on"])
        if part is None:
            continue
        pos = np.array(c["pos"], float)
        if c["type"] == "cylinder":  # the capsule as long as the cylinder, end caps included
            r = c["params"]["radius"]
            half = np.array(c["z_axis"], float) * max(0.0, c["params"]["length"] / 2 - r)
            a, b = pos - half, pos + half
        else:
            a = b = pos
        out.append(Shape(c["name"], part, c["on"], tuple(a), tuple(b), float(c["params"]["radius"])))
    for side in "LR":
        out.append(Shape(f"{side}Hand", f"{side}Arm", f"{side}WristYaw", HAND[0], HAND[0], HAND[1]))
    return tuple(out)


def segment_distance(p1: np.ndarray, q1: np.ndarray, p2: np.ndarray, q2: np.ndarray) -> float:
    """The shortest distance between segments p1q1 and p2q2 (points when an end pair is equal)."""
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a, e, f = float(d1 @ d1), float(d2 @ d2), float(d2 @ r)
    if a < 1e-12 and e < 1e-12:
        return float(np.linalg.norm(r))
    if a < 1e-12:
        s, t = 0.0, float(np.clip(f / e, 0.0, 1.0))
    else:
        c = float(d1 @ r)
        if e < 1e-12:
            s, t = float(np.clip(-c / a, 0.0, 1.0)), 0.0
        else:
            b = float(d1 @ d2)
            den = a * e - b * b
            s = float(np.clip((b * f - c * e) / den, 0.0, 1.0)) if den > 1e-12 else 0.0
            t = (b * s + f) / e
            if t < 0.0:
                s, t = float(np.clip(-c / a, 0.0, 1.0)), 0.0
            elif t > 1.0:
                s, t = float(np.clip((b - c) / a, 0.0, 1.0)), 1.0
    return float(np.linalg.norm((p1 + d1 * s) - (p2 + d2 * t)))


class SelfCollision:
    """Which arms touch the rest of the body, on an :class:`EffectorModel` of its own."""

    def __init__(self, margin: float = 0.0) -> None:
        self.model = EffectorModel()
        self.margin = margin
        m = self.model.model
        self._fid = {s.body: m.getFrameId(s.body, pin.FrameType.BODY) for s in shapes()}

    def _world(self) -> dict[str, tuple[np.ndarray, np.ndarray, float, str]]:
        out = {}
        for s in shapes():
            M = self.model.data.oMf[self._fid[s.body]]
            out[s.name] = (M.act(np.array(s.a)), M.act(np.array(s.b)), s.radius, s.part)
        return out

    def collisions(self, angles: Mapping[str, float], arms: Sequence[str] = ARMS) -> list[str]:
        """``"LArm:Torso"``-style names of the parts each arm touches at ``angles`` (sorted)."""
        self.model.set(angles)
        w = self._world()
        found = set()
        for arm in arms:
            mine = [v for v in w.values() if v[3] == arm]
            for a1, b1, r1, _ in mine:
                for a2, b2, r2, part in w.values():
                    if part == arm or f"{arm}:{part}" in found:
                        continue
                    if segment_distance(a1, b1, a2, b2) - (r1 + r2) < self.margin:
                        found.add(f"{arm}:{part}")
        return sorted(found)

    def new_collisions(self, start: Mapping[str, float], path: Sequence[Mapping[str, float]],
                       arms: Sequence[str] = ARMS) -> list[str]:
        """The contacts a motion from ``start`` through ``path`` makes that ``start`` has not (an
        arm resting on a thigh may stay there; it may not be driven into the torso)."""
        already = set(self.collisions(start, arms))
        new: set[str] = set()
        for q in path:
            new |= set(self.collisions(q, arms)) - already
        return sorted(new)


class CollisionProtection:
    """NAOqi's self-collision protection of the arms, as a check of planned joint motions:
    where NAOqi bends an arm's motion around the body, zenoqi refuses a motion that would drive
    an arm into a part it is not already touching, naming them (on by default, as in NAOqi)."""

    CHAINS = {"Arms": ARMS, "LArm": ("LArm",), "RArm": ("RArm",)}

    def __init__(self) -> None:
        self.detector = SelfCollision()
        self.enabled = {a: True for a in ARMS}
        self._joint_of: dict[str, str] = {}

    def arms(self, chain: object, what: str) -> tuple[str, ...]:
        if chain not in self.CHAINS:
            raise BadArgumentsError(f"ALMotion.{what}: chain must be Arms, LArm or RArm, got {chain!r}")
        return self.CHAINS[chain]

    def set(self, chain: object, enable: bool) -> bool:
        for a in self.arms(chain, "setCollisionProtectionEnabled"):
            self.enabled[a] = bool(enable)
        return True

    def get(self, chain: object) -> bool:
        return all(self.enabled[a] for a in self.arms(chain, "getCollisionProtectionEnabled"))

    def state(self, chain: object, angles: Mapping[str, float]) -> str:
        """isCollision: "none", or the contacts of the chain's arms ("LArm:Torso, ...")."""
        found = self.detector.collisions(angles, self.arms(chain, "isCollision"))
        return ", ".join(found) if found else "none"

    def check(self, cmds: Sequence[list], current: Mapping[str, float], what: str) -> None:
        """Raise :class:`MotionRefused` when timed position commands ``cmds`` would bring a
        protected arm into a new contact, at any of their points."""
        arms = [a for a in ARMS if self.enabled[a]]
        if not arms or not cmds:
            return
        if not self._joint_of:
            self._joint_of = {K.position_command(j, [])[0]: j for j in K.BODY_JOINTS}
        tracks = {self._joint_of[c[0]]: c[2] for c in cmds if c[0] in self._joint_of}
        t0 = min(p[1] for pts in tracks.values() for p in pts)
        times = sorted({p[1] for pts in tracks.values() for p in pts if p[1] > t0})
        path = []
        for t in times:
            q = dict(current)
            for j, pts in tracks.items():
                q[j] = float(np.interp(t, [p[1] for p in pts], [p[0] for p in pts]))
            path.append(q)
        new = self.detector.new_collisions(current, path, arms)
        if new:
            arms_hit = sorted({n.split(":")[0] for n in new})
            raise MotionRefused(f"ALMotion.{what}: self-collision protection: the motion would bring "
                                f"{', '.join(new)} into contact; setCollisionProtectionEnabled("
                                f"{arms_hit[0]!r}, False) allows it")
