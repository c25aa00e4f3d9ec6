"""The clock owner's side of the sim clock: advance only when every participant is done."""
from __future__ import annotations

import logging
import threading

from .clock import Clock, ClockStopped

log = logging.getLogger("zenoqi.lockstep")


class LockstepClock(Clock):
    """Sim time that jumps to each deadline once all participants acknowledged the last tick."""

    def __init__(self, participants: list[str], ack_timeout: float = 5.0) -> None:
        self.t = 0.0
        self.participants = list(participants)
        self.ack_timeout = ack_timeout
        self.expected = -1
        self.acks = {p: -1 for p in participants}
        self.timeouts = 0
        self._cond = threading.Condition()
        self._stopped = False

    def now(self) -> float:
        return self.t

    def published(self, cycle: int) -> None:
        with self._cond:
            self.expected = cycle

    def on_ack(self, service: str, cycle: int) -> None:
        with self._cond:
            if service in self.acks and cycle > self.acks[service]:
                self.acks[service] = cycle
                self._cond.notify_all()

    def waiting_for(self) -> list[str]:
        return [p for p, c in self.acks.items() if c < self.expected]

    def sleep_until(self, t: float) -> None:
        with self._cond:
            ok = self._cond.wait_for(lambda: self._stopped or not self.waiting_for(), self.ack_timeout)
            if self._stopped:
                raise ClockStopped()
            if not ok:
                self.timeouts += 1
                log.warning("tick %d: no ack from %s within %.1f s; going on",
                            self.expected, self.waiting_for(), self.ack_timeout)
            self.t = max(self.t, t)

    def stop(self) -> None:
        with self._cond:
            self._stopped = True
            self._cond.notify_all()
