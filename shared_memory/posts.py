"""NAOqi's ``post``: a call started now and followed by its id (``wait``, ``isRunning``,
``result``), run on a small pool of daemon threads."""
from __future__ import annotations

import queue
import threading
from collections.abc import Callable
from typing import Any


class _PostPool:
    """Where posted calls run: at most ``workers`` daemon threads, started as needed (a
    script ending with a posted call in flight still ends, as a NAOqi script does)."""

    def __init__(self, workers: int = 16) -> None:
        self._q: queue.SimpleQueue = queue.SimpleQueue()
        self._max, self._threads, self._idle = workers, 0, 0
        self._lock = threading.Lock()

    def submit(self, fn: Callable[[], None]) -> None:
        with self._lock:
            self._q.put(fn)
            if self._idle == 0 and self._threads < self._max:
                self._threads += 1
                threading.Thread(target=self._work, daemon=True, name="zenoqi-post").start()

    def _work(self) -> None:
        while True:
            with self._lock:
                self._idle += 1
            fn = self._q.get()
            with self._lock:
                self._idle -= 1
            fn()


_POOL = _PostPool()


class _Task:
    """A call started by ``proxy.post``: runs on the posted calls' pool (or, ``fn`` None,
    is finished by whoever runs it: a batch of posted inserts)."""

    def __init__(self, fn: Callable[[], Any] | None) -> None:
        self.done = threading.Event()
        self.value: Any = None
        self.error: BaseException | None = None
        if fn is None:
            return

        def run() -> None:
            try:
                self.value = fn()
            except BaseException as exc:  # kept for result()
                self.error = exc
            finally:
                self.done.set()
        _POOL.submit(run)

    def finish(self, value: Any = None, error: BaseException | None = None) -> None:
        self.value, self.error = value, error
        self.done.set()


class _Post:
    """``proxy.post.method(*args)``: start the call, return a task id at once (NAOqi's post).
    ``start(method, args, kwargs)`` starts one and gives its id (the proxy's)."""

    def __init__(self, start: Callable[[str, tuple, dict], int]) -> None:
        self._start = start

    def __getattr__(self, method: str) -> Callable[..., int]:
        if method.startswith("_"):
            raise AttributeError(method)
        begin = self._start

        def start(*args: Any, **kwargs: Any) -> int:
            return begin(method, args, kwargs)

        start.__name__ = method
        return start
