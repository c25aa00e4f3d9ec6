"""ALMemory's proxy: NAOqi's getData and the events as signals (``subscriber``,
``subscribeToEvent``), read and heard straight from Zenoh."""
from __future__ import annotations

import queue
import threading
from collections.abc import Callable
from typing import Any

import zenoh

from .codec import CodecError, decode
from .posts import _POOL, _Task
from .proxy import Caller, ServiceProxy
from .store import KeyStore
from .zconf import refuse_wide


class Signal:
    """qi.Signal-like: ``connect(cb)`` returns a link id, ``disconnect(id)`` removes it."""

    def __init__(self) -> None:
        self._callbacks: dict[int, Callable[[Any], None]] = {}
        self._next = 1
        self._lock = threading.Lock()

    def connect(self, callback: Callable[[Any], None]) -> int:
        with self._lock:
            link, self._next = self._next, self._next + 1
            self._callbacks[link] = callback
        return link

    def disconnect(self, link: int) -> bool:
        with self._lock:
            return self._callbacks.pop(link, None) is not None

    def __call__(self, value: Any) -> None:
        with self._lock:
            callbacks = list(self._callbacks.values())
        for cb in callbacks:
            cb(value)


class Subscriber:
    """What ``ALMemory.subscriber(name)`` returns: a :class:`Signal` fed by the event key."""

    def __init__(self, proxy: ALMemoryProxy, name: str) -> None:
        self.name = name
        self.signal = Signal()
        self._proxy = proxy
        self._sub: zenoh.Subscriber | None = proxy._listen(name, lambda key, value, message: self.signal(value))

    def unsubscribe(self) -> None:
        if self._sub is not None:
            self._proxy._unlisten(self.name, self._sub)
            self._sub = None


class ALMemoryProxy(ServiceProxy):
    """ALMemory with its client-side event methods (callbacks run in this process).

    ``post.insertData`` is pipelined: posted inserts are sent together as one insertListData
    each time the call before has returned, in the order posted, each task ending when its
    batch was acknowledged (a batch ALMemory refuses is sent again one insert at a time, so each
    task gets its own answer); thousands of NAOqi-style posted inserts a second, not one round
    trip each."""

    #: most keys one pipelined insertListData carries
    BATCH = 2000

    def getData(self, key: str, *rest: Any) -> Any:
        """NAOqi's getData: read through ALMemory's data queryable (one round trip, no RPC
        dispatch); a key it does not answer for goes by RPC, for NAOqi's error."""
        if not rest and isinstance(key, str) and key:
            found, value = self._session.read_data(key)
            if found:
                return value
        return self._session.call(self._name, "getData", key, *rest)

    def __init__(self, session: Caller, name: str) -> None:
        super().__init__(session, name)
        self._subs: dict[str, list] = {}
        self._lock = threading.Lock()
        self._pending: list[tuple[str, Any, _Task]] = []
        self._flushing = False

    def _start(self, method: str, args: tuple, kwargs: dict) -> int:
        if method != "insertData" or kwargs or len(args) != 2:
            return super()._start(method, args, kwargs)
        task_id = self._new_id()
        self._prune()
        task = self._tasks[task_id] = _Task(None)
        with self._lock:
            self._pending.append((args[0], args[1], task))
            start = not self._flushing
            self._flushing = True
        if start:
            _POOL.submit(self._flush)
        return task_id

    def _flush(self) -> None:
        while True:
            with self._lock:
                batch, self._pending = self._pending[:self.BATCH], self._pending[self.BATCH:]
                if not batch:
                    self._flushing = False
                    return
            try:
                self._session.call(self._name, "insertListData", [[k, v] for k, v, _ in batch],
                                   _timeout=self.POST_TIMEOUT_S)
            except Exception:  # all or none: find out which insert was at fault, one by one
                for k, v, t in batch:
                    try:
                        t.finish(self._session.call(self._name, "insertData", k, v, _timeout=self.POST_TIMEOUT_S))
                    except Exception as exc:
                        t.finish(None, exc)
                continue
            for _, _, t in batch:
                t.finish()

    def _listen(self, name: str, callback: Callable[[str, Any, str], None], message: str = "") -> zenoh.Subscriber:
        KeyStore.check_key(name)  # a name, not a pattern: ALMemory's own rule, said before Zenoh sees it
        keys = self._session.keys

        def on_sample(sample: zenoh.Sample) -> None:
            if refuse_wide(str(sample.key_expr), keys.event(name)):  # a put on a wildcard over the event
                return
            try:
                value = decode(sample.payload.to_bytes())
            except CodecError:
                return
            callback(keys.strip_event(str(sample.key_expr)), value, message)

        # Declare first, then tell ALMemory so that data keys are forwarded on change.
        sub = self._session.z.declare_subscriber(keys.event(name), on_sample)
        self._session.call(self._name, "subscribeToEvent", name, message or "client")
        with self._lock:
            self._subs.setdefault(name, []).append(sub)
        return sub

    def _unlisten(self, name: str, sub: zenoh.Subscriber) -> None:
        with self._lock:
            subs = self._subs.get(name, [])
            if sub in subs:
                subs.remove(sub)
        sub.undeclare()
        try:
            self._session.call(self._name, "unsubscribeToEvent", name, "client")
        except Exception:
            pass  # ALMemory gone: nothing to unregister

    def getDataOnChange(self, key: str, deprecatedParameter: Any = 0) -> Any:
        """NAOqi 1.x's: block until ``key`` changes (its next insert, or the event's next raise)
        and return the new value; for ever, as NAOqi (subscribe to the key not to wait)."""
        got: queue.SimpleQueue = queue.SimpleQueue()
        sub = self._listen(key, lambda _key, value, _message: got.put(value))
        try:
            return got.get()
        finally:
            self._unlisten(key, sub)

    def subscriber(self, name: str) -> Subscriber:
        """``memory.subscriber("evt").signal.connect(cb)``: cb(value) on each raise/change."""
        return Subscriber(self, name)

    def subscribeToEvent(self, name: str, callback: Callable[[str, Any, str], None] | str,
                         method: str | None = None) -> None:
        """NAOqi's subscribeToEvent: here the callback is a callable(key, value, message)."""
        if not callable(callback):
            raise TypeError(
                "subscribeToEvent needs a callable(key, value, message) in zenoqi "
                f"(got module name {callback!r}); NAOqi's module callbacks have no remote objects here")
        takes_three(callback, "subscribeToEvent")
        self._listen(name, callback, message=method or "")

    def unsubscribeToEvent(self, name: str, *_: Any) -> None:
        with self._lock:
            subs = self._subs.pop(name, [])
        if not subs:
            raise ValueError(f"not subscribed to {name!r}")
        for sub in subs:
            self._unlisten(name, sub)

    def _close(self) -> None:
        with self._lock:
            subs = [s for lst in self._subs.values() for s in lst]
            self._subs.clear()
        for s in subs:
            try:
                s.undeclare()
            except Exception:
                pass


def takes_three(callback: Callable, what: str) -> None:
    """Refuse, now, a callback that cannot take (key, value, message): called later in one of
    Zenoh's threads, its TypeError would reach nobody."""
    import inspect
    try:
        inspect.signature(callback).bind("key", None, "message")
    except TypeError as exc:
        raise TypeError(f"{what}: the callback must take (key, value, message): {exc}") from None
    except ValueError:
        pass  # a builtin without a signature: taken as it is
