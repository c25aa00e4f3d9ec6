"""NAOqi DCM timed commands: per-actuator timelines, update types, linear interpolation.

A command is ``[value, time]`` with ``time`` in DCM milliseconds. Each cycle the DCM sends
every actuator the value interpolated linearly between the last command whose time has
passed and the next pending one; with none pending it resends the last value.

Update types (``set([name, type, [[value, time], ...]])``):

=============  ===========================================================================
Merge          add the new commands; one at the same time as an old one replaces it
ClearAll       drop every pending command, then add
ClearAfter     drop pending commands later than the first new command's time, then add
ClearBefore    drop pending commands earlier than the last new command's time, then add
=============  ===========================================================================
"""
from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

from zenoqi.shared_memory import keys as K

UPDATE_TYPES = (K.MERGE, K.CLEAR_ALL, K.CLEAR_AFTER, K.CLEAR_BEFORE)
#: NAOqi's limit of pending commands per actuator
MAX_PENDING = 512


class CommandError(ValueError):
    """A malformed or impossible DCM command; the message says which part."""


@dataclass
class Timeline:
    """Pending commands of one actuator and the last value sent."""

    value: float
    time: float = 0.0  # when ``value`` was (or is) reached
    pending: list[tuple[float, float]] = field(default_factory=list)  # (time, value), sorted

    def add(self, update: str, commands: list[tuple[float, float]], now: float) -> None:
        if update not in UPDATE_TYPES:
            raise CommandError(f"unknown update type {update!r}; expected one of {', '.join(UPDATE_TYPES)}")
        new = sorted(commands)
        if not new:
            if update == K.CLEAR_ALL:
                self.pending.clear()
            return
        # interpolation starts from the value being sent now, not from a command long past
        if self.time < now:
            self.value, self.time = self.value_at(now), now
        if update == K.CLEAR_ALL:
            kept: list[tuple[float, float]] = []
        elif update == K.CLEAR_AFTER:
            kept = [c for c in self.pending if c[0] <= new[0][0]]
        elif update == K.CLEAR_BEFORE:
            kept = [c for c in self.pending if c[0] >= new[-1][0]]
        else:
            kept = list(self.pending)
        times = {t for t, _ in new}
        merged = sorted([c for c in kept if c[0] not in times] + new)
        if len(merged) > MAX_PENDING:
            raise CommandError(f"{len(merged)} pending commands on one actuator exceeds NAOqi's limit of {MAX_PENDING}")
        self.pending = merged

    def value_at(self, now: float) -> float:
        """The interpolated value at ``now`` (does not consume commands)."""
        t0, v0 = self.time, self.value
        i = bisect.bisect_right(self.pending, (now, float("inf")))
        if i > 0:
            t0, v0 = self.pending[i - 1]
        if i < len(self.pending):
            t1, v1 = self.pending[i]
            if t1 > t0 and now > t0:
                return v0 + (v1 - v0) * (now - t0) / (t1 - t0)
            return v0
        return v0

    def advance(self, now: float) -> float:
        """The value to send at ``now``; commands whose time has passed are consumed."""
        v = self.value_at(now)
        i = bisect.bisect_right(self.pending, (now, float("inf")))
        if i > 0:
            self.time, self.value = self.pending[i - 1]
            del self.pending[:i]
        if not self.pending:
            self.time, self.value = now, v
        return v


def parse_commands(raw: object, where: str) -> list[tuple[float, float]]:
    """``[[value, time(, importance)], ...]`` -> [(time, value)], with errors naming ``where``."""
    if not isinstance(raw, list):
        raise CommandError(f"{where}: commands must be a list of [value, time], got {type(raw).__name__}")
    out = []
    for i, c in enumerate(raw):
        if not isinstance(c, (list, tuple)) or len(c) not in (2, 3):
            raise CommandError(f"{where}: command {i} must be [value, time], got {c!r:.60}")
        v, t = c[0], c[1]
        if (
            isinstance(v, bool)
            or not isinstance(v, (int, float))
            or isinstance(t, bool)
            or not isinstance(t, (int, float))
        ):
            raise CommandError(f"{where}: command {i} must hold numbers, got {c!r:.60}")
        if not (math.isfinite(v) and math.isfinite(t)):
            raise CommandError(f"{where}: command {i} holds {'NaN' if v != v or t != t else 'infinity'}: "
                               f"a value and a time must be finite numbers, got {c!r:.60}")
        out.append((float(t), float(v)))
    return out
