"""The clock owner's side of the sim clock: advance only when every participant is done."""
from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable

from .clock import Clock, ClockStopped

log = logging.getLogger("zenoqi.lockstep")


class LockstepClock(Clock):
    """Sim time that jumps to each deadline once all participants acknowledged the last tick."""

    def __init__(self, participants: list[str], ack_timeout: float = 5.0,
                 resend: Callable[[], None] | None = None, resend_every: float = 0.1) -> None:
        self.t = 0.0
        #: called while acks are missing: a tick (or its ack) lost before the routes were up
        self.resend = resend
        self.resend_every = resend_every
        self.resends = 0
        self.participants = list(participants)
        self.ack_timeout = ack_timeout
        self.expected = -1
        self.acks = {p: -1 for p in participants}
        #: participants whose liveliness token is gone: not waited for until they are back
        self.gone: set[str] = set()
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

    def set_alive(self, service: str, alive: bool) -> None:
        """A participant that died is not waited for (time goes on without it: the DCM's
        watchdog needs time to act); one that comes back is waited for from its next ack on.
        Every participant counts as alive until told otherwise, so that the first ticks wait
        for every one of them (determinism)."""
        if service not in self.acks:
            return
        with self._cond:
            if alive:
                self.gone.discard(service)
            else:
                self.gone.add(service)
                log.warning("sim participant %s is gone: time goes on without it", service)
            self._cond.notify_all()

    def waiting_for(self) -> list[str]:
        return [p for p, c in self.acks.items() if c < self.expected and p not in self.gone]

    def sleep_until(self, t: float) -> None:
        with self._cond:
            done = lambda: self._stopped or not self.waiting_for()  # noqa: E731
            deadline = time.monotonic() + self.ack_timeout
            ok = self._cond.wait_for(done, min(self.resend_every, self.ack_timeout))
            while not ok and self.resend is not None and time.monotonic() < deadline:
                self.resends += 1
                self._cond.release()
                try:
                    self.resend()
                finally:
                    self._cond.acquire()
                ok = self._cond.wait_for(done, min(self.resend_every, max(0.0, deadline - time.monotonic())))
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
