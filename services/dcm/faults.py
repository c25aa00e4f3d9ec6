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
from dataclasses import dataclass
from typing import Any

from shared_memory import keys as K
from shared_memory.errors import BadArgumentsError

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
    from robot_sim.description.postures import postures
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
