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

``python -m services.motion.postures.graph --film SitDown`` renders a transition in the
simulator (a filmstrip PNG), the way the keyframes were tuned.
"""
from __future__ import annotations

import argparse
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from robot_sim.description.postures import both_sides, postures
from robot_sim.description.table import joint_map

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


def run_open_loop(sim, transition: Transition, after: float = 1.0, dt: float = 0.01,
                  on_step: Callable[[object], None] | None = None) -> None:
    """Play ``transition`` on a :class:`robot_sim.sim.NaoSim` as the DCM would (targets
    interpolated linearly between keyframes), then ``after`` seconds more."""
    joints = list(sim.actuators)
    angles, times = keyframe_trajectory(sim.joint_angles(), transition, joints)
    start = sim.joint_angles()
    for step in range(int(round((transition.duration + after) / dt))):
        now = (step + 1) * dt
        sim.set_targets({j: float(np.interp(now, [0.0] + times[i], [start[j]] + angles[i]))
                         for i, j in enumerate(joints)})
        sim.step(dt)
        if on_step is not None:
            on_step(sim)


def film(name: str, out: str, every: float = 0.25) -> Path:
    """Run one transition open-loop in the simulator from its start posture; save a filmstrip."""
    import os
    os.environ.setdefault("MUJOCO_GL", "osmesa")
    from robot_sim.render import Renderer, filmstrip, save_png
    from robot_sim.sim import NaoSim
    g = default_graph()
    t = next((t for t in g.transitions if t.name == name), None)
    if t is None:
        raise SystemExit(f"unknown transition {name!r}; known: {', '.join(x.name for x in g.transitions)}")
    sim = NaoSim()
    sim.set_posture(t.source)
    r = Renderer(sim, 240, 200, azimuth=90, elevation=-5, distance=0.9)
    frames: list = []
    stride = int(round(every / 0.01))

    def grab(s) -> None:
        if round(s.time / 0.01) % stride == 0:
            frames.append(r.render())

    run_open_loop(sim, t, on_step=grab)
    r.close()
    return save_png(filmstrip(frames, columns=8), out)


def expectations(name: str) -> list[Expect]:
    """Play one transition open-loop on the simulator from its start posture; where each
    keyframe leaves the robot (what its ``expect`` records)."""
    from robot_sim.sim import NaoSim
    from shared_memory import keys as K
    t = next((t for t in default_graph().transitions if t.name == name), None)
    if t is None:
        raise SystemExit(f"unknown transition {name!r}")
    sim = NaoSim()
    sim.set_posture(t.source)
    ends = np.cumsum([k.duration for k in t.keyframes])
    out: list[Expect] = []

    def look(s) -> None:
        if len(out) < len(ends) and s.time >= ends[len(out)] - 1e-6:
            v = s.read_sensors()
            kg = v[K.fsr_total("LFoot")] + v[K.fsr_total("RFoot")]
            out.append(
                Expect((round(v[K.inertial("AngleX")], 2), round(v[K.inertial("AngleY")], 2)), kg >= FEET_ALL_KG)
            )

    run_open_loop(sim, t, after=0.0, on_step=look)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--film", metavar="TRANSITION", help="render this transition to a PNG filmstrip")
    ap.add_argument("--expect", metavar="TRANSITION", help="print where each keyframe leaves the robot (its expect)")
    ap.add_argument("--out", default=None, help="PNG path (default out/transition_<name>.png)")
    a = ap.parse_args()
    g = default_graph()
    if a.film:
        print(film(a.film, a.out or f"out/transition_{a.film}.png"))
        return
    if a.expect:
        for i, e in enumerate(expectations(a.expect)):
            print(f"keyframe {i}: expect: {{trunk: [{e.trunk[0]}, {e.trunk[1]}], feet: {str(e.feet).lower()}}}")
        return
    for i, grp in enumerate(g.groups):
        print(f"group {i}: {', '.join(grp)}")
    for t in g.transitions:
        print(f"{t.name}: {t.source} -> {t.target}, {len(t.keyframes)} keyframes, {t.duration:.1f} s")


if __name__ == "__main__":
    main()
