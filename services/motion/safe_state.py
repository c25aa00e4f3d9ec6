"""ALMotion's safe state: no sensor frames, no motion.

Entered when the DCM's frames stop for longer than ``sensor_timeout_ms`` (the wall clock; under
the sim clock time stands still without them) or when the DCM's liveliness goes (either
clock): the walk is aborted, every task ended with the reason (blocking callers are answered)
and every joint held where it is; ``ALMotion/SafeState`` says why, and
``ALMotion/SensorFramesLost`` is raised. Left when frames come again
(``ALMotion/SensorFramesResumed``). Every motion is refused meanwhile (``MotionBus.refuse_if_blind``).
"""
from __future__ import annotations

import logging
from collections.abc import Callable

from zenoqi.shared_memory import keys as K

from .bus import MotionBus

log = logging.getLogger("zenoqi.motion")


class SafeState:
    def __init__(self, bus: MotionBus, abort_walk: Callable[[str], None], timeout_ms: float) -> None:
        self.bus, self.abort_walk, self.timeout_ms = bus, abort_walk, timeout_ms
        #: why the robot is in the safe state, or None (one attribute: the frame thread reads it)
        self.why: str | None = None

    def watch(self, gap_ms: float) -> bool:
        """The wall clock's check, each cycle, of the time since the last frame; True when in
        the safe state."""
        if gap_ms > self.timeout_ms:
            self.enter(f"no sensor frame from the DCM for {gap_ms:.0f} ms", gap_ms)
            return True
        self.leave()
        return False

    def enter(self, why: str, gap_ms: float | None = None) -> None:
        if self.why is not None:
            return
        self.why = why
        log.error("safe state: %s; motion stopped", why)
        self.abort_walk(f"safe state: {why}")  # no frames, no balance: no walk
        self.bus.stop_all(f"safe state: {why}")
        self.bus.insert({K.MOTION_SAFE_STATE: why})
        self.bus.event(K.EV_SENSOR_FRAMES_LOST, {"gap_ms": gap_ms, "why": why})

    def leave(self) -> None:
        if self.why is not None:
            log.warning("sensor frames are back after the safe state (%s)", self.why)
            self.why = None
            self.bus.insert({K.MOTION_SAFE_STATE: ""})
            self.bus.event(K.EV_SENSOR_FRAMES_RESUMED, True)
