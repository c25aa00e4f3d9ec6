"""Named, parameterised, seeded scenarios on the simulated NAO.

A scenario sets the robot up (posture, stiffness) and schedules events (a push, being
picked up, an encoder fault) at given times; :func:`run` steps it and hands every 10 ms
state to a callback. Unknown names and out-of-range parameters are clear errors.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from .description.postures import postures
from .sim import NaoSim


@dataclass
class Scenario:
    name: str
    posture: str
    duration: float
    events: list[tuple[float, str, dict[str, Any]]] = field(default_factory=list)
    stiffness: float = 1.0


def _push(p: dict[str, Any]) -> Scenario:
    direction = float(p.get("direction", 0.0))
    impulse = float(p.get("impulse", 3.0))
    at = float(p.get("at", 0.5))
    if not -360 <= direction <= 360:
        raise ValueError(f"push direction must be in [-360, 360] deg, got {direction}")
    if not 0 <= impulse <= 50:
        raise ValueError(f"push impulse must be in [0, 50] N*s, got {impulse}")
    if not 0 <= at <= 60:
        raise ValueError(f"push time must be in [0, 60] s, got {at}")
    return Scenario("push", p.get("posture", "StandInit"), float(p.get("duration", at + 2.0)),
                    [(at, "push", {"direction": direction, "impulse": impulse})])


def _encoder(p: dict[str, Any]) -> Scenario:
    joint = str(p.get("joint", "LAnklePitch"))
    mode = str(p.get("mode", "drift"))
    amount = float(p.get("amount", 0.6))
    return Scenario("encoder_fault", "StandInit", float(p.get("duration", 3.0)),
                    [(float(p.get("at", 0.5)), "encoder", {"joint": joint, "mode": mode, "amount": amount})])


BUILDERS: dict[str, Callable[[dict[str, Any]], Scenario]] = {
    "stand": lambda p: Scenario("stand", p.get("posture", "StandInit"), float(p.get("duration", 10.0))),
    "push": _push,
    "held": lambda p: Scenario(
        "held",
        "StandInit",
        float(p.get("duration", 2.0)),
        [(0.0, "hold", {"on": True, "lift": float(p.get("lift", 0.2))})],
    ),
    "lying_back": lambda p: Scenario("lying_back", "LyingBack", float(p.get("duration", 2.0))),
    "lying_belly": lambda p: Scenario("lying_belly", "LyingBelly", float(p.get("duration", 2.0))),
    "lying_side": lambda p: Scenario("lying_side", "LyingLeft", float(p.get("duration", 2.0))),
    "limp": lambda p: Scenario(
        "limp", "StandInit", float(p.get("duration", 3.0)), [(0.2, "stiffness", {"value": 0.0})]
    ),
    "encoder_fault": _encoder,
}


def names() -> list[str]:
    return sorted(BUILDERS) + [f"posture:{n}" for n in postures()]


def build(name: str, params: dict[str, Any] | None = None) -> Scenario:
    params = dict(params or {})
    if name.startswith("posture:"):
        posture = name.split(":", 1)[1]
        if posture not in postures():
            raise ValueError(f"unknown posture {posture!r}; known: {', '.join(postures())}")
        return Scenario(name, posture, float(params.get("duration", 2.0)))
    if name not in BUILDERS:
        raise ValueError(f"unknown scenario {name!r}; known: {', '.join(names())}")
    sc = BUILDERS[name](params)
    if not 0 < sc.duration <= 600:
        raise ValueError(f"duration must be in (0, 600] s, got {sc.duration}")
    return sc


def apply_event(sim: NaoSim, kind: str, params: dict[str, Any]) -> None:
    if kind == "push":
        sim.push(params["direction"], params["impulse"])
    elif kind == "hold":
        sim.hold(params["on"], params.get("lift", 0.0))
    elif kind == "encoder":
        sim.add_encoder_fault(params["joint"], params["mode"], params["amount"])
    elif kind == "stiffness":
        sim.set_stiffness(params["value"])
    else:
        raise ValueError(f"unknown scenario event {kind!r}")


def run(sc: Scenario, seed: int = 0, on_step: Callable[[NaoSim], None] | None = None,
        dt: float = 0.01, sim: NaoSim | None = None) -> NaoSim:
    """Run a scenario from its posture; ``on_step(sim)`` after each ``dt``."""
    sim = sim or NaoSim(seed=seed)
    sim.set_posture(sc.posture, stiffness=sc.stiffness)
    pending = sorted(sc.events, key=lambda e: e[0])
    while sim.time < sc.duration - 1e-9:
        while pending and pending[0][0] <= sim.time + 1e-9:
            _, kind, params = pending.pop(0)
            apply_event(sim, kind, params)
        sim.step(dt)
        if on_step is not None:
            on_step(sim)
    return sim
