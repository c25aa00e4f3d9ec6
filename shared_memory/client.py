"""The qi-style client: ``connect()`` -> ``session.service("ALMemory").getData(key)``.

A NAOqi user's ALMemory code ports by changing the import and the connect line::

    from shared_memory import connect
    session = connect("tcp/127.0.0.1:7447")
    memory = session.service("ALMemory")
    memory.insertData("myKey", 42)
    sub = memory.subscriber("myEvent")
    sub.signal.connect(lambda value: print(value))
"""
from __future__ import annotations

import atexit
import logging
import queue
import threading
import time
import weakref
from collections.abc import Callable
from typing import Any

import zenoh

from .codec import CodecError, decode, encode
from .errors import AccessDenied, BadPayloadError, CallTimeoutError, ServiceLostError, UnknownServiceError, from_wire
from .frame import FrameError, FrameReader, follow_schemas
from .identity import Identities, replier_of
from .zconf import Keys, ZenohSettings, is_concrete

log = logging.getLogger("zenoqi.client")
#: the error reply Zenoh makes itself when a query's time is up
ZENOH_TIMEOUT = b"Timeout"
#: sessions still open: closed at interpreter exit, so that a script that subscribed ends (a
#: NAOqi script never closes its session). zenoh-python runs each Python callback in a thread
#: of its own, not a daemon, that ends only when its subscriber is undeclared; Python joins
#: such threads *before* atexit handlers, so the closing is hooked in before that join, as
#: concurrent.futures does.
_OPEN: weakref.WeakSet[Session] = weakref.WeakSet()


def _close_all() -> None:
    for s in list(_OPEN):
        try:
            s.close()
        except Exception:
            pass


try:
    threading._register_atexit(_close_all)  # type: ignore[attr-defined]
except (AttributeError, RuntimeError):  # not CPython >= 3.9, or already shutting down
    atexit.register(_close_all)


class _Get:
    """A plain get with a querier's face."""

    def __init__(self, z: zenoh.Session, key: str, opts: dict) -> None:
        self.z, self.key, self.opts = z, key, opts

    def get(self, payload: bytes):
        return self.z.get(self.key, payload=payload, **self.opts)


class Session:
    """A connection to one robot's services over Zenoh."""

    def __init__(self, zsession: zenoh.Session, namespace: str = "nao", timeout: float = 5.0,
                 owns: bool = True) -> None:
        self.z = zsession
        self.keys = Keys(namespace)
        self.timeout = timeout
        self._owns = owns
        self._proxies: dict[str, ServiceProxy] = {}
        self.identities = Identities(zsession, self.keys)
        #: per service: [alive now, times it went away], from its liveliness token; what tells a
        #: call that went unanswered because its service died from one nobody heard yet
        self._presence: dict[str, list] = {}
        self._presence_cond = threading.Condition()
        self._frames: FrameReader | None = None
        self._frames_sub = None
        #: (rpc key, timeout) -> its declared querier
        self._queriers: dict[tuple[str, float], Any] = {}
        self._queriers_lock = threading.Lock()
        self._presence_sub = zsession.liveliness().declare_subscriber(self.keys.alive_all(), self._on_alive,
                                                                      history=True)
        self._closed = False
        _OPEN.add(self)

    # -- services -------------------------------------------------------------------------
    def service(self, name: str) -> ServiceProxy:
        """A proxy exposing the service's NAOqi methods (checked alive at first use)."""
        if name not in self._proxies:
            cls = ALMemoryProxy if name == "ALMemory" else ServiceProxy
            self._proxies[name] = cls(self, name)
        return self._proxies[name]

    def services(self) -> list[str]:
        """Names of the services whose liveliness token is up."""
        names = set()
        for reply in self.z.liveliness().get(self.keys.alive_all(), timeout=min(self.timeout, 2.0)):
            if reply.ok is not None and is_concrete(str(reply.ok.key_expr)):
                names.add(str(reply.ok.key_expr).rsplit("/", 1)[-1])
        # right after connecting, a liveliness query through a router can end before the
        # tokens are known (while this session's token subscription is set up): the
        # subscription's own view is waited for, briefly, and counts too
        if not names:
            with self._presence_cond:
                self._presence_cond.wait_for(lambda: any(p[0] for p in self._presence.values()),
                                             min(self.timeout, 2.0))
            self._presence_settled()
            for reply in self.z.liveliness().get(self.keys.alive_all(), timeout=min(self.timeout, 2.0)):
                if reply.ok is not None and is_concrete(str(reply.ok.key_expr)):
                    names.add(str(reply.ok.key_expr).rsplit("/", 1)[-1])
        with self._presence_cond:
            names |= {n for n, p in self._presence.items() if p[0]}
        return sorted(names)

    def _presence_settled(self, quiet: float = 0.1, limit: float = 1.0) -> None:
        """Wait until the token subscription has heard nothing new for ``quiet`` s (its first
        answer comes as a burst: one token first, the others a moment later), ``limit`` at most."""
        end = time.monotonic() + limit
        with self._presence_cond:
            seen = len(self._presence)
            while time.monotonic() < end:
                self._presence_cond.wait(quiet)
                if len(self._presence) == seen:
                    return
                seen = len(self._presence)

    def is_alive(self, name: str) -> bool:
        for reply in self.z.liveliness().get(self.keys.alive(name), timeout=min(self.timeout, 2.0)):
            if reply.ok is not None and str(reply.ok.key_expr) == self.keys.alive(name):  # not a wildcard token
                return True
        with self._presence_cond:
            return self._presence.get(name, [False])[0]

    def _on_alive(self, sample: zenoh.Sample) -> None:
        key = str(sample.key_expr)
        if not is_concrete(key):
            return
        with self._presence_cond:
            p = self._presence.setdefault(key.rsplit("/", 1)[-1], [False, 0])
            if sample.kind == zenoh.SampleKind.PUT:
                p[0] = True
            else:
                p[0], p[1] = False, p[1] + 1
            self._presence_cond.notify_all()

    def _went_away(self, service: str, before: list, grace: float) -> bool:
        """Did ``service``, alive with ``before[1]`` departures when a call was sent, go away
        since? Its token's removal may trail the query's end a little: waited up to ``grace``."""
        if not before[0]:
            return False  # not known alive when sent: nobody heard the call
        with self._presence_cond:
            return self._presence_cond.wait_for(lambda: self._presence[service][1] != before[1], grace)

    def call(self, service: str, method: str, *args: Any, _timeout: float | None = None,
             **kwargs: Any) -> Any:
        """Call ``service.method(*args, **kwargs)`` remotely; raise its typed error on failure.

        A service not reachable yet (just started, or this session still learning the routes)
        is waited for, up to the call's timeout; a time-out error says how long was waited."""
        timeout = self.timeout if _timeout is None else _timeout
        if _timeout is None and method in BLOCKING_CALLS.get(service, ()):
            timeout = max(timeout, BLOCKING_TIMEOUT_S)
        # the deadline lets the service drop the call unrun if it waited in a queue past our time
        payload = encode({"args": list(args), "kwargs": kwargs, "deadline": time.time() + timeout})
        key = self.keys.rpc(service, method)
        t0 = time.monotonic()
        first = True
        while True:
            # the first try with the call's own timeout: the declared querier of that key
            left = timeout if first else max(0.01, timeout - (time.monotonic() - t0))
            declared, first = first, False
            sent = time.monotonic()
            with self._presence_cond:
                before = list(self._presence.get(service, [False, 0]))
            answered, value = self._ask(service, method, key, payload, left, declared)
            if answered:
                return value
            waited = time.monotonic() - t0
            # a call its service heard and then died in is not sent again (a moveTo would walk
            # the restarted robot): the caller is told, and decides
            if self._went_away(service, before, min(0.2, max(0.0, timeout - waited))):
                raise ServiceLostError(f"{service}.{method}: {service} went away during the call (or just "
                                       f"before it), after {time.monotonic() - sent:.1f} s; not sent again "
                                       f"(it may have run in part)")
            # Zenoh ends a query at once when no queryable matches: nobody heard it, so wait
            # for the service and ask again while the call's time lasts
            if time.monotonic() - sent < 0.9 * left and waited < timeout:
                time.sleep(min(0.02, max(0.0, timeout - waited)))
                continue
            with self._presence_cond:  # what the token subscription knows: no more queries past the timeout
                alive = sorted(n for n, p in self._presence.items() if p[0])
            if service not in alive:
                raise UnknownServiceError(f"no live service named {service!r} after waiting {waited:.1f} s "
                                          f"(alive: {', '.join(alive) or 'none'})")
            raise CallTimeoutError(f"{service}.{method} did not answer within {waited:.1f} s")

    def _querier(self, key: str, timeout: float, declared: bool):
        """The declared querier of a method and timeout (Zenoh resolves its routes once, not at
        every call); a plain get for a retry's remaining time, or past 512 of them."""
        opts: dict[str, Any] = {
            "target": zenoh.QueryTarget.ALL,
            "consolidation": zenoh.ConsolidationMode.NONE,
            "timeout": timeout,
        }
        if not declared:
            return _Get(self.z, key, opts)
        with self._queriers_lock:
            q = self._queriers.get((key, timeout))
            if q is None:
                if len(self._queriers) >= 512:
                    return _Get(self.z, key, opts)
                q = self._queriers[(key, timeout)] = self.z.declare_querier(key, **opts)
        return q

    def read_data(self, key: str) -> tuple[bool, Any]:
        """One ALMemory key through its data queryable, no RPC: (True, value), or (False, None)
        when it did not answer with that key (not there, not a valid key expression, or no
        ALMemory yet: the caller asks by RPC, which says why). Only ALMemory's own reply counts."""
        data_key = self.keys.data(key)
        if not is_concrete(data_key):
            return False, None
        try:
            replies = self._querier(data_key, self.timeout, True).get(payload=None)
        except zenoh.ZError:
            return False, None
        for reply in replies:
            if (reply.ok is not None and str(reply.ok.key_expr) == data_key
                    and self.identities.trusts("ALMemory", replier_of(reply))):
                try:
                    return True, decode(reply.ok.payload.to_bytes())
                except CodecError:
                    return False, None
        return False, None

    def _ask(self, service: str, method: str, key: str, payload: bytes, timeout: float,
             declared: bool = False) -> tuple[bool, Any]:
        """One query: (True, value) on a trusted reply; raises its error; (False, None) when none came."""
        ignored: list[str] = []
        # every queryable on the key gets the call and no reply is merged away, so that an
        # impostor answering first cannot hide the service's own answer
        for reply in self._querier(key, timeout, declared).get(payload=payload):
            who = replier_of(reply)
            if reply.ok is None and reply.err.payload.to_bytes() == ZENOH_TIMEOUT:
                # Zenoh's own time-out (the services' errors are msgpack maps): not the service's error
                raise CallTimeoutError(f"{service}.{method}: the service is there but did not answer within "
                                       f"{timeout:.1f} s")
            answered_on = str(reply.ok.key_expr) if reply.ok is not None else key
            if answered_on != key or not self.identities.trusts(service, who):
                ignored.append(f"session {who or '?'} on {answered_on}")
                log.warning("%s.%s: ignored a reply from %s, which does not hold %s's identity token",
                            service, method, ignored[-1], service)
                continue
            if reply.ok is not None:
                try:
                    body = decode(reply.ok.payload.to_bytes())
                except CodecError as exc:
                    raise BadPayloadError(f"{service}.{method}: bad reply: {exc}") from None
                return True, body.get("ok") if isinstance(body, dict) else body
            try:
                err = decode(reply.err.payload.to_bytes())
            except CodecError:
                err = {"type": "RemoteException", "message": repr(reply.err.payload.to_bytes()[:200])}
            raise from_wire(err)
        if ignored:
            raise AccessDenied(f"{service}.{method}: answered only by sessions that are not {service} "
                               f"({'; '.join(ignored)}); their replies were ignored")
        return False, None

    # -- plain pub/sub ----------------------------------------------------------------------
    def subscribe(self, key_expr: str, callback: Callable[[str, Any], None]) -> zenoh.Subscriber:
        """Subscribe to a raw Zenoh key; callback(key, decoded value). The DCM's sensor frames
        come unpacked, as ``{"cycle", "time", "values"}`` (on the wire they are packed with a
        key schema: shared_memory/frame.py)."""
        frames = self._frame_reader() if key_expr == self.keys.sensors() else None

        def on_sample(sample: zenoh.Sample) -> None:
            try:
                value = decode(sample.payload.to_bytes())
                if frames is not None:
                    value = frames.read(value)
            except (CodecError, FrameError):
                return
            callback(str(sample.key_expr), value)
        return self.z.declare_subscriber(key_expr, on_sample)

    def _frame_reader(self) -> FrameReader:
        """One reader of the DCM's frame schema per session, set up at the first frame subscription."""
        if self._frames is None:
            self._frames = FrameReader()
            self._frames_sub = follow_schemas(self.z, self.keys.frame_schema(), self._frames)
        return self._frames

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        _OPEN.discard(self)
        for p in self._proxies.values():
            p._close()
        for sub in (self._presence_sub, self._frames_sub, *self._queriers.values()):
            try:
                if sub is not None:
                    sub.undeclare()
            except Exception:
                pass
        if self._owns:
            self.z.close()

    def __enter__(self) -> Session:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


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
    """``proxy.post.method(*args)``: start the call, return a task id at once (NAOqi's post)."""

    def __init__(self, proxy: ServiceProxy) -> None:
        self._proxy = proxy

    def __getattr__(self, method: str) -> Callable[..., int]:
        if method.startswith("_"):
            raise AttributeError(method)
        proxy = self._proxy

        def start(*args: Any, **kwargs: Any) -> int:
            return proxy._start(method, args, kwargs)

        start.__name__ = method
        return start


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


class ServiceProxy:
    """Attribute access becomes a remote call: ``proxy.getData("k")``. As NAOqi's ALProxy:
    ``proxy.post.moveTo(1, 0, 0)`` starts a call and returns its id at once;
    ``proxy.wait(id, timeout_ms)`` and ``proxy.isRunning(id)`` follow it, and (zenoqi's own)
    ``proxy.result(id)`` gives its value or raises its error."""

    #: how long a posted call may run [s] (blocking motion calls take a while)
    POST_TIMEOUT_S = 600.0

    def __init__(self, session: Session, name: str) -> None:
        self._session = session
        self._name = name
        self._tasks: dict[int, _Task] = {}
        self._next_id = 1
        #: how many tasks there may be before the next post scans for finished ones
        self._scan_at = 0

    @property
    def post(self) -> _Post:
        return _Post(self)

    #: finished posted calls kept for wait/result; older ones are pruned
    KEEP_DONE = 256

    def _start(self, method: str, args: tuple, kwargs: dict) -> int:
        task_id = self._next_id
        self._next_id += 1
        self._prune()
        self._tasks[task_id] = _Task(lambda: self._session.call(self._name, method, *args,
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
        """True once the posted call has ended; ``timeout_ms`` 0 waits for ever (NAOqi)."""
        ended = self._task(task_id).done.wait(None if timeout_ms <= 0 else timeout_ms / 1000.0)
        self._prune(force=True)
        return ended

    def isRunning(self, task_id: int) -> bool:
        return not self._task(task_id).done.is_set()

    def result(self, task_id: int, timeout_ms: int = 0) -> Any:
        """The posted call's return value, waiting for it; its remote error is raised here."""
        t = self._task(task_id)
        if not self.wait(task_id, timeout_ms):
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

    def __init__(self, session: Session, name: str) -> None:
        super().__init__(session, name)
        self._subs: dict[str, list] = {}
        self._lock = threading.Lock()
        self._pending: list[tuple[str, Any, _Task]] = []
        self._flushing = False

    def _start(self, method: str, args: tuple, kwargs: dict) -> int:
        if method != "insertData" or kwargs or len(args) != 2:
            return super()._start(method, args, kwargs)
        task_id = self._next_id
        self._next_id += 1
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
        keys = self._session.keys

        def on_sample(sample: zenoh.Sample) -> None:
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


def connect(url: str = "tcp/127.0.0.1:7447", namespace: str = "nao", timeout: float = 5.0,
            settings: ZenohSettings | None = None) -> Session:
    """Open a session to the robot whose Zenoh endpoint is ``url``."""
    if settings is None:
        settings = ZenohSettings(mode="peer", connect=[url])
    return Session(settings.open(), namespace=namespace, timeout=timeout)
