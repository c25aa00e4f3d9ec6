"""Clocks the scheduler runs on: ``wall`` (real time) and ``sim`` (ticks from the DCM).

Both expose ``now()`` and ``sleep_until(t)`` so that :class:`~zenoqi.services.runtime.scheduler.Scheduler`
is the same code in either mode. The sim clock also tells the DCM when this service has
finished a tick, which is what lets a simulated run go faster than real time and stay
deterministic (the lockstep of ROS's use_sim_time with a synchronous simulator).
"""
from __future__ import annotations

import logging
import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Callable

log = logging.getLogger("zenoqi.clock")


class ClockStopped(Exception):
    """Raised from a wait when the clock has been stopped (service shutting down)."""


class Clock(ABC):
    @abstractmethod
    def now(self) -> float:
        """Current time in seconds on this clock."""

    @abstractmethod
    def sleep_until(self, t: float) -> None:
        """Block until ``now() >= t`` (or raise :class:`ClockStopped`)."""

    def stop(self) -> None:
        """Wake every waiter with :class:`ClockStopped`."""


class WallClock(Clock):
    """Monotonic real time; sleeps with an interruptible event wait."""

    def __init__(self) -> None:
        self._stopped = threading.Event()

    def now(self) -> float:
        return time.monotonic()

    def sleep_until(self, t: float) -> None:
        while True:
            remaining = t - time.monotonic()
            if remaining <= 0:
                return
            if self._stopped.wait(remaining):
                raise ClockStopped()

    def stop(self) -> None:
        self._stopped.set()


class FrameClock(Clock):
    """Wall time paced by a robot's frames: each sleep ends when the next frame arrives (at
    most half a period past its deadline: a missing frame still lets the cycle run, and say
    so; a whole period late, the scheduler would skip the cycle as an overrun).

    For a DCM locked to LoLA's 12 ms frames: one cycle per frame, whatever the phase between
    the robot's clock and this host's. ``wait_frame(timeout) -> bool`` is the backend's.
    """

    def __init__(self, wait_frame: Callable[[float], bool], period: float) -> None:
        self._wait_frame, self.period = wait_frame, period
        self._stopped = threading.Event()
        self.missed = 0

    def now(self) -> float:
        return time.monotonic()

    def sleep_until(self, t: float) -> None:
        if self._stopped.is_set():
            raise ClockStopped()
        if not self._wait_frame(max(0.0, t - time.monotonic()) + 0.5 * self.period):
            self.missed += 1
        if self._stopped.is_set():
            raise ClockStopped()

    def stop(self) -> None:
        self._stopped.set()


class SimClock(Clock):
    """Time is the DCM time carried by each sensor frame (tick).

    ``on_tick(cycle, t)`` is fed by the frame subscriber. When the scheduler asks to sleep,
    the service is done with every tick it has seen, so those are acknowledged through
    ``ack(cycle)``; then the clock waits for a tick at or past the deadline.
    """

    EPS = 1e-9

    def __init__(self, ack: Callable[[int], None], timeout: float | None = None) -> None:
        self._ack = ack
        self._timeout = timeout
        self._cond = threading.Condition()
        self._time: float | None = None
        self._cycle = -1
        self._acked = -1
        self._stopped = False
        #: bumped by :meth:`follow`: a sleep begun on the old clock ends
        self._epoch = 0

    def follow(self, cycle: int, t: float) -> None:
        """Take ``(cycle, t)`` as the time now, even behind the last tick: a DCM restarted on a
        clock of its own (from cycle 0) whose frames the frame judge now believes, or a cycle
        found stalled while frames arrive. A sleep under way ends (the scheduler starts its
        schedule again from here if time went back)."""
        with self._cond:
            self._cycle, self._time, self._acked = cycle, t, min(self._acked, cycle - 1)
            self._epoch += 1
            self._cond.notify_all()

    def on_tick(self, cycle: int, t: float) -> None:
        with self._cond:
            if cycle <= self._cycle:
                if cycle == self._cycle and cycle <= self._acked:
                    self._ack(cycle)  # the DCM resent a tick we acked: our ack was lost
                return  # duplicate or stale tick
            self._cycle, self._time = cycle, t
            self._cond.notify_all()

    def now(self) -> float:
        with self._cond:
            waited = 0.0
            while self._time is None:
                if self._stopped:
                    raise ClockStopped()
                if not self._cond.wait(self._timeout):
                    waited = self._stalled(waited, "no tick from the DCM yet: is it running with clock 'sim'?")
            return self._time

    def _stalled(self, waited: float, why: str) -> float:
        """Time stands still while the DCM does (paused, restarting, under a debugger): say so
        once and go on waiting, rather than end the service."""
        if waited == 0.0:
            log.warning("sim clock: %s (waiting; said once per stall)", why)
        return waited + (self._timeout or 0.0)

    def _ack_seen(self) -> None:
        if self._cycle > self._acked:
            self._acked = self._cycle
            self._ack(self._cycle)

    def sleep_until(self, t: float) -> None:
        with self._cond:
            waited, epoch = 0.0, self._epoch
            while True:
                if self._stopped:
                    raise ClockStopped()
                if self._epoch != epoch:  # followed a new clock: the deadline was the old one's
                    return
                # the tick that reaches the deadline is acknowledged at the next sleep, once
                # the step has run on it and sent its commands: acknowledging it before would
                # let the DCM step on without them (a load-dependent one-tick delay)
                if self._time is not None and self._time + self.EPS >= t:
                    return
                self._ack_seen()
                if not self._cond.wait(self._timeout):
                    waited = self._stalled(waited, f"no tick for {self._timeout:.0f} s (waiting for t={t:.3f} s, "
                                                   f"last {self._time}): is the DCM paused?")
                elif waited:
                    log.info("sim clock: ticks again after about %.0f s", waited)
                    waited = 0.0

    def stop(self) -> None:
        with self._cond:
            self._stopped = True
            self._cond.notify_all()
