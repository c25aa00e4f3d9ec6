"""A client's session with one robot: its services' calls (trusted only from the session that
holds a service's identity), their presence, ALMemory's data queryable and the sensor frames."""
from __future__ import annotations

import atexit
import logging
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
from .memory_proxy import ALMemoryProxy
from .proxy import BLOCKING_CALLS, BLOCKING_TIMEOUT_S, ServiceProxy
from .zconf import Keys, is_concrete, refuse_wide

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
             _post: int | None = None, **kwargs: Any) -> Any:
        """Call ``service.method(*args, **kwargs)`` remotely; raise its typed error on failure.

        A service not reachable yet (just started, or this session still learning the routes)
        is waited for, up to the call's timeout; a time-out error says how long was waited."""
        timeout = self.timeout if _timeout is None else _timeout
        if _timeout is None and method in BLOCKING_CALLS.get(service, ()):
            timeout = max(timeout, BLOCKING_TIMEOUT_S)
        # the deadline lets the service drop the call unrun if it waited in a queue past our time
        req = {"args": list(args), "kwargs": kwargs, "deadline": time.time() + timeout}
        if _post is not None:  # a posted call: its id, which the service's tasks carry (stop)
            req["post"] = _post
        payload = encode(req)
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
        expected = key_expr if is_concrete(key_expr) else None

        def on_sample(sample: zenoh.Sample) -> None:
            # a put on a wildcard over the key (nao/*/sensors, nao/**) reaches this subscriber
            # too: only the concrete key subscribed to, or concrete keys under a pattern, are taken
            if refuse_wide(str(sample.key_expr), expected):
                return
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
