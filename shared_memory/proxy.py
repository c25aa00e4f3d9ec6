"""The generic service proxy: attribute access becomes a remote call, and NAOqi's ``post``."""
from __future__ import annotations

import secrets
import time
from collections.abc import Callable
from typing import Any, Protocol

import zenoh

from .errors import CallTimeoutError
from .posts import _Post, _Task
from .zconf import Keys


class Caller(Protocol):
    """What a proxy needs of its session (:class:`zenoqi.shared_memory.session.Session`)."""

    keys: Keys
    z: zenoh.Session

    def call(self, service: str, method: str, *args: Any, _timeout: float | None = None, **kwargs: Any) -> Any: ...

    def read_data(self, key: str) -> tuple[bool, Any]: ...


#: NAOqi's blocking calls: they return when the motion has ended, however long it takes (a
#: walk of metres, a get-up), so the session's timeout, meant for a service that does not
#: answer, would end them early: on a busy machine (a slow sim clock) a 10 cm walk took over
#: 5 s. They wait up to ``BLOCKING_TIMEOUT_S`` instead (NAOqi waits for ever); ``_timeout=``
#: still sets a call's own.
BLOCKING_CALLS: dict[str, frozenset[str]] = {
    "ALMotion": frozenset({
        "angleInterpolation", "angleInterpolationWithSpeed", "angleInterpolationBezier",
        "stiffnessInterpolation", "positionInterpolation", "positionInterpolations",
        "transformInterpolation", "transformInterpolations", "moveTo", "walkTo", "moveInit",
        "walkInit", "waitUntilMoveIsFinished", "waitUntilWalkIsFinished", "wakeUp", "rest",
        "openHand", "closeHand", "setFootStepsWithSpeed", "goToPosture", "applyPosture",
        "wbGoToBalance"}),
    "ALRobotPosture": frozenset({"goToPosture", "applyPosture"}),
}
BLOCKING_TIMEOUT_S = 600.0
#: the services whose posted calls run as ALMotion's motion tasks (``stop(id)`` ends them)
MOTION_SERVICES = frozenset({"ALMotion", "ALRobotPosture"})


class ServiceProxy:
    """Attribute access becomes a remote call: ``proxy.getData("k")``. As NAOqi's ALProxy:
    ``proxy.post.moveTo(1, 0, 0)`` starts a call and returns its id at once;
    ``proxy.wait(id, timeout_ms)`` and ``proxy.isRunning(id)`` follow it, ``proxy.stop(id)`` asks
    it to stop, and (zenoqi's own)
    ``proxy.result(id)`` gives its value or raises its error. ``wait`` answers as NAOqi's does:
    True when the time ran out with the call still running, False once it has returned, so a
    ported ``while motion.wait(task, 100): ...`` loop runs while the call does."""

    #: how long a posted call may run [s] (blocking motion calls take a while)
    POST_TIMEOUT_S = 600.0

    def __init__(self, session: Caller, name: str) -> None:
        self._session = session
        self._name = name
        self._tasks: dict[int, _Task] = {}
        #: how many tasks there may be before the next post scans for finished ones
        self._scan_at = 0

    @property
    def post(self) -> _Post:
        return _Post(self._start)

    #: finished posted calls kept for wait/result; older ones are pruned
    KEEP_DONE = 256

    def _new_id(self) -> int:
        """A posted call's id. It goes with the call (NAOqi's broker task id, in getTaskList's
        rows), so it is drawn at random: unique across clients, whose motion tasks ALMotion lists
        together."""
        task_id = secrets.randbelow(2 ** 31 - 1) + 1
        while task_id in self._tasks:
            task_id = secrets.randbelow(2 ** 31 - 1) + 1
        return task_id

    def _start(self, method: str, args: tuple, kwargs: dict) -> int:
        task_id = self._new_id()
        self._prune()
        self._tasks[task_id] = _Task(lambda: self._session.call(self._name, method, *args, _post=task_id,
                                                                _timeout=self.POST_TIMEOUT_S, **kwargs))
        return task_id

    def _prune(self, force: bool = False) -> None:
        """Forget the oldest finished tasks beyond ``KEEP_DONE``. A post scans only once
        ``KEEP_DONE`` tasks more have been started since the last scan (a scan per post made
        thousands of pipelined inserts quadratic); ``wait`` always scans."""
        if not force and len(self._tasks) < self._scan_at:
            return
        done = [i for i, t in list(self._tasks.items()) if t.done.is_set()]
        for i in done[: max(0, len(done) - self.KEEP_DONE)]:
            self._tasks.pop(i, None)
        self._scan_at = len(self._tasks) + self.KEEP_DONE

    def _task(self, task_id: int) -> _Task:
        try:
            return self._tasks[task_id]
        except KeyError:
            raise ValueError(f"{self._name}: no posted task {task_id!r}") from None

    def wait(self, task_id: int, timeout_ms: int = 0) -> bool:
        """NAOqi's ``wait``: wait for the posted call to end, at most ``timeout_ms`` (0: for
        ever); True if the time ran out first (the call still runs), False once it has returned."""
        ended = self._ended(task_id, timeout_ms)
        self._prune(force=True)
        return not ended

    def _ended(self, task_id: int, timeout_ms: int) -> bool:
        return self._task(task_id).done.wait(None if timeout_ms <= 0 else timeout_ms / 1000.0)

    def stop(self, task_id: int) -> None:
        """NAOqi's ``stop``: ask the posted call to stop, without waiting for it to end (at most
        a second while a call just posted books its task). A motion call stops as ``killTask``
        stops its tasks (the walk in double support); a call that started no motion task has
        nothing to stop (NAOqi: no stop callback), and runs on."""
        task = self._task(task_id)
        if self._name not in MOTION_SERVICES:
            return
        end = time.monotonic() + 1.0  # a call just posted may not have booked its task yet
        while not task.done.is_set():
            rows = [r for r in self._session.call("ALMotion", "getTaskList") if r[2] == task_id]
            for row in rows:
                self._session.call("ALMotion", "killTask", row[1])
            if rows or time.monotonic() > end or task.done.wait(0.02):
                return

    def isRunning(self, task_id: int) -> bool:
        return not self._task(task_id).done.is_set()

    def result(self, task_id: int, timeout_ms: int = 0) -> Any:
        """The posted call's return value, waiting for it; its remote error is raised here."""
        t = self._task(task_id)
        if not self._ended(task_id, timeout_ms):
            raise CallTimeoutError(f"{self._name}: task {task_id} still running after {timeout_ms} ms")
        if t.error is not None:
            raise t.error
        return t.value

    def __getattr__(self, method: str) -> Callable[..., Any]:
        if method.startswith("_"):
            raise AttributeError(method)

        def call(*args: Any, **kwargs: Any) -> Any:
            return self._session.call(self._name, method, *args, **kwargs)

        call.__name__ = method
        return call

    def _close(self) -> None:
        pass

    def __repr__(self) -> str:
        return f"<ServiceProxy {self._name}>"
