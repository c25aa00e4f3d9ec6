r"""goToPosture's planner: the predefined postures as a graph, plans as lists of steps — pure.

The graph (``transitions.yaml``) has two kinds of edges:

- **interpolation** inside a group of postures (on the feet: Stand, StandInit, StandZero,
  Crouch; on the buttocks: Sit, SitRelax): one whole-body joint interpolation;
- **keyframed transitions** between groups (SitDown: Crouch to SitRelax, ...), each a list
  of timed whole-body targets tuned on the simulated robot.

A plan from the group the robot is in to a target posture is the shortest chain of
transitions (breadth-first over the groups), each preceded by an interpolation to its start
posture, then an interpolation to the target. :func:`keyframe_trajectory` turns a transition
into per-joint angle and time lists for ``angleInterpolation``.

Playing a transition on the simulator (a filmstrip, where each keyframe leaves the robot) is
the offline tools' job: ``lab/transitions.py``.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from zenoqi.robot_sim.description.postures import both_sides, postures
from zenoqi.robot_sim.description.table import joint_map

PATH = Path(__file__).resolve().parent / "transitions.yaml"


@dataclass(frozen=True)
class Expect:
    """Where the robot is when a keyframe ends, as its tuning run left it: the trunk's
    (AngleX, AngleY) [rad] and whether the feet carry the robot (FSRs)."""

    trunk: tuple[float, float]
    feet: bool | None = None

    def deviation(self, angle_x: float, angle_y: float, feet_kg: float) -> str | None:
        """Why the robot is not where this keyframe should leave it (None: it is). The trunk is
        compared by where the vertical points in it (roll and pitch are singular lying down)."""
        off = float(np.arccos(np.clip(np.dot(_up(angle_x, angle_y), _up(*self.trunk)), -1.0, 1.0)))
        if off > TRUNK_TOLERANCE:
            return (f"the trunk is {off:.2f} rad from where it should be (AngleX, AngleY ({angle_x:+.2f}, "
                    f"{angle_y:+.2f}), expected ({self.trunk[0]:+.2f}, {self.trunk[1]:+.2f}))")
        if self.feet and feet_kg < FEET_KG:
            return f"the feet carry {feet_kg:.1f} kg, expected the robot on them"
        return None


def _up(angle_x: float, angle_y: float) -> np.ndarray:
    """The vertical in the trunk's axes, from the inertial roll and pitch."""
    return np.array([-np.sin(angle_y), np.sin(angle_x) * np.cos(angle_y), np.cos(angle_x) * np.cos(angle_y)])


#: how far the trunk may be from a keyframe's expected attitude [rad], and what the feet must
#: carry when they are expected to carry the robot [kg] (it weighs 5.5)
TRUNK_TOLERANCE = 0.7
FEET_KG = 2.5
#: the tuning run expects the feet to carry the robot where they carried this much [kg]
FEET_ALL_KG = 4.0


@dataclass(frozen=True)
class Keyframe:
    duration: float            # s
    targets: dict[str, float]  # the joints that move in this keyframe (both sides)
    expect: Expect | None = None  # checked when it ends (IMU and FSRs)


@dataclass(frozen=True)
class Transition:
    name: str
    source: str
    target: str
    keyframes: tuple[Keyframe, ...]

    @property
    def duration(self) -> float:
        return sum(k.duration for k in self.keyframes)


@dataclass(frozen=True)
class Step:
    """One step of a plan: ``kind`` "interpolate" (to ``posture``) or "keyframes" (``transition``)."""

    kind: str
    posture: str
    transition: Transition | None = None


class PostureGraph:
    """The postures, their groups and the transitions between them (validated on load)."""

    def __init__(self, groups: list[list[str]], transitions: list[Transition],
                 limits: dict[str, tuple[float, float]] | None = None, start_only: list[str] | None = None) -> None:
        """``start_only``: postures a plan may start from but goToPosture does not offer (a
        robot on its side: NAOqi's list has the eight others)."""
        known = postures()
        self.group_of: dict[str, int] = {}
        for i, g in enumerate(groups):
            for p in g:
                if p not in known:
                    raise ValueError(f"posture graph: unknown posture {p!r} in group {g}")
                if p in self.group_of:
                    raise ValueError(f"posture graph: posture {p!r} is in two groups")
                self.group_of[p] = i
        self.groups = [list(g) for g in groups]
        self.start_only = list(start_only or [])
        for p in self.start_only:
            if p not in self.group_of:
                raise ValueError(f"posture graph: start-only posture {p!r} is in no group")
        self.transitions = list(transitions)
        for t in self.transitions:
            for end in (t.source, t.target):
                if end not in self.group_of:
                    raise ValueError(f"posture graph: transition {t.name} uses {end!r}, which is in no group")
            if self.group_of[t.source] == self.group_of[t.target]:
                raise ValueError(f"posture graph: transition {t.name} stays inside one group")
            for i, k in enumerate(t.keyframes):
                if not k.duration > 0:
                    raise ValueError(f"posture graph: {t.name} keyframe {i} has duration {k.duration}, must be > 0")
                for j, a in k.targets.items():
                    if limits is not None and j in limits and not limits[j][0] - 1e-4 <= a <= limits[j][1] + 1e-4:
                        raise ValueError(f"posture graph: {t.name} keyframe {i}: {j} = {a} is outside "
                                         f"[{limits[j][0]}, {limits[j][1]}]")

    @property
    def postures(self) -> list[str]:
        """The postures goToPosture reaches (the start-only ones left out)."""
        return [p for g in self.groups for p in g if p not in self.start_only]

    def plan(self, start_group: int, target: str) -> list[Step]:
        """The steps from anywhere in group ``start_group`` to posture ``target``.

        Raises ``LookupError`` (naming what is missing) when no chain of transitions leads there.
        """
        if target not in self.group_of:
            raise KeyError(target)
        goal = self.group_of[target]
        prev: dict[int, Transition | None] = {start_group: None}
        queue = deque([start_group])
        while queue and goal not in prev:
            g = queue.popleft()
            for t in self.transitions:
                nxt = self.group_of[t.target]
                if self.group_of[t.source] == g and nxt not in prev:
                    prev[nxt] = t
                    queue.append(nxt)
        if goal not in prev:
            raise LookupError(f"no transition leads from {'/'.join(self.groups[start_group])} "
                              f"to {'/'.join(self.groups[goal])}")
        chain: list[Transition] = []
        g = goal
        while (link := prev[g]) is not None:
            chain.append(link)
            g = self.group_of[link.source]
        steps: list[Step] = []
        for t in reversed(chain):
            steps += [Step("interpolate", t.source), Step("keyframes", t.target, t)]
        if not steps or steps[-1].posture != target:
            steps.append(Step("interpolate", target))
        return steps


def keyframe_trajectory(start: dict[str, float], transition: Transition,
                        joints: list[str]) -> tuple[list[list[float]], list[list[float]]]:
    """Angle and time lists [rad, s] of ``joints`` for ``transition`` from ``start``: every
    joint gets a point per keyframe (holding its last target where a keyframe does not name it)."""
    current = {j: start[j] for j in joints}
    angles: list[list[float]] = [[] for _ in joints]
    times: list[list[float]] = [[] for _ in joints]
    t = 0.0
    for k in transition.keyframes:
        t += k.duration
        current.update({j: a for j, a in k.targets.items() if j in current})
        for i, j in enumerate(joints):
            angles[i].append(current[j])
            times[i].append(round(t, 6))
    return angles, times


def _expect(raw: Any) -> Expect:
    if not isinstance(raw, dict) or set(raw) - {"trunk", "feet"} or "trunk" not in raw:
        raise ValueError(f"expect is {{trunk: [AngleX, AngleY], feet: true|false}}, got {raw!r}")
    tx, ty = (float(v) for v in raw["trunk"])
    return Expect((tx, ty), None if raw.get("feet") is None else bool(raw["feet"]))


def _keyframe(name: str, i: int, raw: dict) -> Keyframe:
    extra = set(raw) - {"t", "joints", "posture", "expect"}
    if extra:
        raise ValueError(f"posture graph: {name} keyframe {i}: unknown fields {sorted(extra)}")
    targets: dict[str, float] = {}
    if "posture" in raw:
        p = postures().get(raw["posture"])
        if p is None:
            raise ValueError(f"posture graph: {name} keyframe {i}: unknown posture {raw['posture']!r}")
        targets.update(p.angles)
    try:
        targets.update(both_sides(raw.get("joints") or {}))
        return Keyframe(float(raw["t"]), targets, _expect(raw["expect"]) if "expect" in raw else None)
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"posture graph: {name} keyframe {i}: {exc}") from None


def load(path: Path = PATH, limits: dict[str, tuple[float, float]] | None = None) -> PostureGraph:
    raw = yaml.safe_load(Path(path).read_text())
    transitions = []
    for t in raw.get("transitions", []):
        name = t.get("name", "?")
        kfs = tuple(_keyframe(name, i, k) for i, k in enumerate(t.get("keyframes") or []))
        if not kfs:
            raise ValueError(f"posture graph: transition {name} has no keyframes")
        transitions.append(Transition(name, t["from"], t["to"], kfs))
    return PostureGraph(raw["interpolate"], transitions, limits, raw.get("start_only"))


@lru_cache(maxsize=1)
def default_graph() -> PostureGraph:
    return load(limits={n: (j.lower, j.upper) for n, j in joint_map().items()})
