"""RPC over Zenoh queryables: ``<ns>/<Service>/rpc/<method>``.

Request payload: msgpack ``{"args": [...], "kwargs": {...}, "deadline": epoch s, "post": id}`` (a
bare list is taken as args; the deadline, optional, is when the caller gives up; post, optional,
the id of a posted call, which the tasks it starts carry: ``stop(id)``).
Reply: ``{"ok": result}``, or an error reply ``{"type": ..., "message": ...}``. Arguments are
validated against the method's type hints (pydantic ``validate_call``) before it runs.
"""
from __future__ import annotations

import functools
import inspect
import logging
import math
import threading
import time
from collections.abc import Callable, Iterable, Mapping
from concurrent.futures import ThreadPoolExecutor
from contextvars import ContextVar
from typing import Any

import zenoh
from pydantic import ConfigDict, ValidationError, validate_call

from zenoqi.shared_memory.codec import CodecError, decode, encode
from zenoqi.shared_memory.errors import (
    AccessDenied,
    BadArgumentsError,
    BadPayloadError,
    CallTimeoutError,
    RemoteException,
    UnknownMethodError,
    ZenoqiError,
)
from zenoqi.shared_memory.zconf import is_concrete

#: the id of the posted call being served (NAOqi's broker task id; 0: a call not posted): the
#: motion tasks it starts carry it, so that the caller's ``stop(id)`` finds them
POSTED: ContextVar[int] = ContextVar("posted", default=0)

log = logging.getLogger(__name__)


def rpc(fn: Callable) -> Callable:
    """Mark a method as remotely callable under its own (NAOqi) name; it runs holding the
    service's lock (the one its cycle takes)."""
    setattr(fn, "__zenoqi_rpc__", True)  # noqa: B010 (a mark on a function; mypy knows no such attribute)
    return fn


def rpc_unlocked(fn: Callable) -> Callable:
    """:func:`rpc` for a method that does long work (inverse kinematics) and takes the
    service's lock itself, only around what touches the cycle's state: its work never
    holds up a cycle."""
    setattr(fn, "__zenoqi_rpc__", True)  # noqa: B010
    setattr(fn, "__zenoqi_unlocked__", True)  # noqa: B010
    return fn


def rpc_methods(obj: object) -> dict[str, Callable]:
    """The bound methods of ``obj`` marked with :func:`rpc`, wrapped with type validation."""
    out = {}
    for name in dir(type(obj)):
        attr = getattr(type(obj), name, None)
        if callable(attr) and getattr(attr, "__zenoqi_rpc__", False):
            out[name] = validated(getattr(obj, name))
    return out


def _int_for_bool(err: Any) -> bool:
    return err["type"] == "bool_type" and type(err.get("input")) is int and err["input"] in (0, 1)


def validated(bound: Callable) -> Callable:
    """``bound`` with its arguments checked against its type hints, strictly: a string is
    never taken for a number or a flag (``"0.5"``, ``"yes"``), a float never for an integer.
    The one conversion kept is NAOqi's (libqi's) 0 and 1 for a flag, as ported scripts pass them."""
    strict = validate_call(config=ConfigDict(strict=True))(bound)
    lax = validate_call(bound)

    @functools.wraps(bound)
    def call(*args: Any, **kwargs: Any) -> Any:
        try:
            return strict(*args, **kwargs)
        except ValidationError as exc:
            # the method's own arguments (not a model validated inside it), refused only for 0/1 flags
            if exc.title.rsplit(".", 1)[-1] != bound.__name__ or not all(map(_int_for_bool, exc.errors())):
                raise
        return lax(*args, **kwargs)
    return call


def _explain(method: str, exc: ValidationError, params: list[str]) -> str:
    parts = []
    for err in exc.errors():
        loc_parts = list(err["loc"])
        if loc_parts and isinstance(loc_parts[0], int) and loc_parts[0] < len(params):
            loc_parts[0] = params[loc_parts[0]]  # name the parameter, not its position
        loc = ".".join(str(p) for p in loc_parts)
        got = err.get("input")
        got_s = f" (got {type(got).__name__} {got!r:.60})" if err["type"] not in {"missing_argument"} else ""
        parts.append(f"argument {loc}: {err['msg']}{got_s}")
    return f"{method}: " + "; ".join(parts)


def dispatch(service: str, methods: dict[str, Callable], method: str, payload: bytes | None,
             max_bytes: int, lock: threading.RLock | None = None, not_served: Mapping[str, str] | None = None) -> Any:
    """Decode, validate and run one call; raise a typed :class:`ZenoqiError` on failure.
    ``not_served``: NAOqi's names this service does not serve, each with why."""
    fn = methods.get(method)
    if fn is None and not_served and method in not_served:
        raise UnknownMethodError(f"{service}.{method}: NAOqi's, not served by zenoqi: {not_served[method]}")
    if fn is None:
        raise UnknownMethodError(
            f"{service} has no method {method!r} (methods: {', '.join(sorted(methods))})")
    args: list = []
    kwargs: dict = {}
    post = 0
    if payload:
        try:
            req = decode(payload, max_bytes)
        except CodecError as exc:
            raise BadPayloadError(f"{service}.{method}: {exc}") from None
        if isinstance(req, list):
            args = req
        elif isinstance(req, dict):
            if unknown := sorted(map(str, set(req) - {"args", "kwargs", "deadline", "post"})):
                raise BadPayloadError(f"{service}.{method}: unknown request field(s) {', '.join(map(repr, unknown))}; "
                                      f"a request is a map {{args, kwargs, deadline, post}} or a list of arguments")
            post = req.get("post", 0)
            if isinstance(post, bool) or not isinstance(post, int) or not 0 <= post < 2 ** 63:
                raise BadPayloadError(f"{service}.{method}: 'post' must be a posted call's id (an integer in "
                                      f"[0, 2**63)), got {post!r}")
            args = req.get("args", [])
            kwargs = req.get("kwargs", {})
            deadline = req.get("deadline")
            if deadline is not None and (isinstance(deadline, bool) or not isinstance(deadline, (int, float))
                                         or not math.isfinite(deadline)):
                raise BadPayloadError(f"{service}.{method}: 'deadline' must be a finite time in seconds since the "
                                      f"epoch, got {deadline!r}")
            if deadline is not None and time.time() > deadline:
                # the caller has given up: running it now would move the robot for nobody
                raise CallTimeoutError(f"{service}.{method}: dropped unrun, its caller's time was up "
                                       f"{time.time() - deadline:.2f} s before it could start")
            if not isinstance(args, list) or not isinstance(kwargs, dict):
                raise BadPayloadError(f"{service}.{method}: 'args' must be a list and 'kwargs' a map")
            if not all(isinstance(k, str) for k in kwargs):
                raise BadPayloadError(f"{service}.{method}: keyword names must be strings")
        else:
            raise BadPayloadError(
                f"{service}.{method}: request must be a map {{args, kwargs}} or a list of arguments")
    token = POSTED.set(post)
    try:
        if lock is None or getattr(fn, "__zenoqi_unlocked__", False):
            return fn(*args, **kwargs)
        with lock:
            return fn(*args, **kwargs)
    except ValidationError as exc:
        # validate_call titles its errors with the method's name; others came from inside
        if exc.title.rsplit(".", 1)[-1] == method:
            params = list(inspect.signature(fn).parameters)
            raise BadArgumentsError(_explain(f"{service}.{method}", exc, params)) from None
        raise RemoteException(f"{service}.{method}: {exc}") from None
    except ZenoqiError:
        raise
    except (ValueError, TypeError) as exc:
        raise BadArgumentsError(f"{service}.{method}: {exc}") from None
    except Exception as exc:
        log.exception("%s.%s raised", service, method)
        raise RemoteException(f"{service}.{method} raised {type(exc).__name__}: {exc}") from None
    finally:
        POSTED.reset(token)


class RpcServer:
    """Answers the queryable of one service with a small thread pool.

    The pool keeps a slow (blocking) method from holding Zenoh's own threads. ``urgent``
    methods (stop and safety calls) have a lane of their own, so that blocking calls filling
    the pool never delay them; a call whose caller's deadline has passed is dropped unrun.
    """

    def __init__(self, session: zenoh.Session, key_expr: str, service: str,
                 methods: dict[str, Callable], lock: threading.RLock | None = None,
                 workers: int = 4, max_bytes: int = 4 * 1024 * 1024, urgent: Iterable[str] = (),
                 not_served: Mapping[str, str] | None = None) -> None:
        self.service = service
        self._not_served = dict(not_served or {})
        self._urgent = frozenset(urgent) & set(methods)
        self._urgent_pool = ThreadPoolExecutor(max_workers=2, thread_name_prefix=f"{service}-urgent") \
            if self._urgent else None
        self.methods = methods
        self._lock = lock
        self._max = max_bytes
        self._pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix=f"{service}-rpc")
        #: the concrete keys a call may come on: ``<ns>/<Service>/rpc/<method>``
        self._prefix = key_expr[:-1] if key_expr.endswith("/*") else key_expr + "/"
        self._queryable = session.declare_queryable(key_expr, self._on_query)

    def _on_query(self, query: zenoh.Query) -> None:
        urgent = str(query.key_expr).rsplit("/", 1)[-1] in self._urgent
        try:
            pool = self._urgent_pool if urgent and self._urgent_pool is not None else self._pool
            pool.submit(self._answer, query)
        except RuntimeError:
            pass  # shutting down

    def method_of(self, key_expr: str) -> str:
        """The method a query's key names; a key that is not one concrete method key of this
        service (a wildcard such as ``nao/*/rpc/set`` or ``**``, another prefix) is refused:
        access rules name concrete keys, so a wider query must never reach a method."""
        method = key_expr[len(self._prefix):] if key_expr.startswith(self._prefix) else ""
        if not method or "/" in method or not is_concrete(key_expr):
            raise AccessDenied(f"{self.service}: refused a query on {key_expr!r}: a call must name one method "
                               f"on its concrete key ({self._prefix}<method>), without wildcards")
        return method

    def _answer(self, query: zenoh.Query) -> None:
        key = str(query.key_expr)
        method = key.rsplit("/", 1)[-1]
        payload = query.payload.to_bytes() if query.payload is not None else None
        try:
            method = self.method_of(key)
            result = dispatch(self.service, self.methods, method, payload, self._max, self._lock, self._not_served)
            body = encode({"ok": result})
        except ZenoqiError as exc:
            query.reply_err(encode(exc.to_wire()))
            query.drop()
            return
        except CodecError as exc:
            query.reply_err(encode(RemoteException(f"{self.service}.{method}: result {exc}").to_wire()))
            query.drop()
            return
        query.reply(query.key_expr, body)
        query.drop()

    def close(self) -> None:
        self._queryable.undeclare()
        for pool in (self._pool, self._urgent_pool):
            if pool is not None:
                pool.shutdown(wait=False, cancel_futures=True)
