"""The parameters of ``DCM.injectFault``, checked at the boundary.

Each fault names its parameters with their type, range and default; a call is refused before
anything is applied when a parameter is missing, unknown, of the wrong type (no string is
taken for a number, no number for a flag), not finite, or out of range, and the error names
the fault, the parameter, the value and what was expected. What reaches the simulator is
therefore always finite (a NaN push reset MuJoCo's state; a NaN encoder fault put a NaN in
every later frame).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any

from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import BadArgumentsError

_REQUIRED = object()


@dataclass(frozen=True)
class Num:
    lo: float
    hi: float
    default: Any = _REQUIRED
    integer: bool = False

    def check(self, value: Any) -> float | int:
        kind = "an integer" if self.integer else "a number"
        if isinstance(value, bool) or not isinstance(value, int if self.integer else (int, float)):
            raise ValueError(f"{kind} in [{self.lo:g}, {self.hi:g}], got {value!r} ({type(value).__name__})")
        if not math.isfinite(value) or not self.lo <= value <= self.hi:
            raise ValueError(f"{kind} in [{self.lo:g}, {self.hi:g}], got {value!r}")
        return int(value) if self.integer else float(value)


@dataclass(frozen=True)
class OneOf:
    choices: tuple[str, ...]
    default: Any = _REQUIRED

    def check(self, value: Any) -> str:
        if value not in self.choices or not isinstance(value, str):
            shown = ", ".join(self.choices) if len(self.choices) <= 8 else ", ".join(self.choices[:8]) + ", ..."
            raise ValueError(f"one of {shown}; got {value!r}")
        return value


@dataclass(frozen=True)
class Flag:
    default: Any = _REQUIRED

    def check(self, value: Any) -> bool:
        if not isinstance(value, bool):
            raise ValueError(f"true or false, got {value!r} ({type(value).__name__})")
        return value


def _postures() -> tuple[str, ...]:
    from zenoqi.robot_sim.description.postures import postures
    return tuple(postures())


#: every fault and scenario event, with its parameters
FAULTS: dict[str, dict[str, Any]] = {
    "clear": {},
    "fsr_dropout": {"foot": OneOf(tuple(K.FEET)), "point": OneOf(tuple(K.FSR_POINTS), None)},
    "inertial_spike": {"sensor": OneOf(tuple(K.INERTIAL)), "value": Num(-50.0, 50.0, 10.0),
                       "cycles": Num(1, 10_000, 1, integer=True)},
    "drop_frames": {"count": Num(1, 100_000, 1, integer=True)},
    "late_frame": {"ms": Num(0.0, 1000.0, 5.0)},
    # the backend's (mujoco; lola through sim lola's control channel)
    "push": {"direction": Num(-360.0, 360.0), "impulse": Num(0.0, 50.0), "duration": Num(0.001, 1.0, 0.05)},
    "encoder": {"joint": OneOf(tuple(K.MOTOR_JOINTS)), "mode": OneOf(("drift", "jump"), "drift"),
                "amount": Num(-1.0, 1.0)},
    "hold": {"on": Flag(True), "lift": Num(0.0, 1.0, 0.0)},
    "posture": {"name": None, "settle": Num(0.0, 10.0, 1.0)},
}


def fault_params(kind: Any, params: Any) -> dict[str, Any]:
    """``params`` of fault ``kind`` checked and completed with the defaults, or a
    BadArgumentsError that names what was wrong."""
    if not isinstance(kind, str) or kind not in FAULTS:
        raise BadArgumentsError(f"injectFault: unknown fault {kind!r}; the faults are {', '.join(FAULTS)}")
    if params is None:
        params = {}
    if not isinstance(params, dict):
        raise BadArgumentsError(
            f"injectFault({kind}): params must be a map of name -> value, got {type(params).__name__}"
        )
    spec = dict(FAULTS[kind])
    if kind == "posture":
        spec["name"] = OneOf(_postures())
    unknown = sorted(set(params) - set(spec), key=str)
    if unknown:
        raise BadArgumentsError(f"injectFault({kind}): unknown parameter {unknown[0]!r}; "
                                f"it takes {', '.join(spec) or 'none'}")
    out: dict[str, Any] = {}
    for name, check in spec.items():
        if name not in params:
            if check.default is _REQUIRED:
                raise BadArgumentsError(f"injectFault({kind}): missing parameter {name!r}; it takes {', '.join(spec)}")
            if check.default is not None:
                out[name] = check.default
            continue
        try:
            out[name] = check.check(params[name])
        except ValueError as exc:
            raise BadArgumentsError(f"injectFault({kind}): {name} must be {exc}") from None
    return out


#: the faults the DCM applies to its own frames; every other kind is the backend's
FRAME_FAULTS = ("clear", "fsr_dropout", "inertial_spike", "drop_frames", "late_frame")


class FrameFaults:
    """The DCM-level faults each frame goes through before it is published (parameters checked
    by :func:`fault_params`): zeroed FSRs, an inertial spike for some cycles, dropped frames,
    one late frame."""

    def __init__(self) -> None:
        self.active: dict[str, Any] = {}

    def add(self, kind: str, params: dict[str, Any]) -> None:
        if kind == "clear":
            self.active.clear()
        elif kind == "fsr_dropout":
            pts = [params["point"]] if "point" in params else list(K.FSR_POINTS)
            self.active[f"fsr_dropout:{params['foot']}"] = pts
        elif kind == "inertial_spike":
            self.active["inertial_spike"] = [params["sensor"], params["value"], params["cycles"]]
        elif kind == "drop_frames":
            self.active["drop_frames"] = params["count"]
        elif kind == "late_frame":
            self.active["late_frame"] = params["ms"]
        else:
            raise ValueError(f"not a frame fault: {kind!r} (one of {', '.join(FRAME_FAULTS)})")

    def apply(self, values: dict[str, Any]) -> bool:
        """Apply the faults to a frame's ``values`` in place; False when the frame is dropped."""
        for name, pts in list(self.active.items()):
            if name.startswith("fsr_dropout:"):
                foot = name.split(":", 1)[1]
                for p in pts:
                    values[K.fsr(foot, p)] = 0.0
                values[K.fsr_total(foot)] = sum(values.get(K.fsr(foot, p), 0.0) for p in K.FSR_POINTS)
        spike = self.active.get("inertial_spike")
        if spike:
            values[K.inertial(spike[0])] = values.get(K.inertial(spike[0]), 0.0) + spike[1]
            spike[2] -= 1
            if spike[2] <= 0:
                del self.active["inertial_spike"]
        if "late_frame" in self.active:
            time.sleep(self.active.pop("late_frame") / 1000.0)
        if self.active.get("drop_frames", 0) > 0:
            self.active["drop_frames"] -= 1
            return False
        return True
