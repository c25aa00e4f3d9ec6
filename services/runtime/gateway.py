"""The read-only gateway: what clients without a login may see of a secured stack.

Two Zenoh sessions and nothing between them but this class: a router that anonymous
clients connect to (``public``), and a client of the main router logged in as ``gateway``
(``upstream``), whose access-control rights are read-only. The gateway forwards data one
way (every publication under the namespace, and the services' liveliness, upstream ->
public) and answers queries by asking upstream, for the read methods only. Publications
from anonymous clients go nowhere: there is no path back, whatever the ACL says.
"""
from __future__ import annotations

import logging
import threading
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import zenoh

from zenoqi.shared_memory.codec import encode
from zenoqi.shared_memory.errors import AccessDenied, CallTimeoutError
from zenoqi.shared_memory.identity import Identities, replier_of
from zenoqi.shared_memory.zconf import Keys, is_concrete

from .security import READ_METHODS

log = logging.getLogger("zenoqi.gateway")


def readable(ns: str, key: str) -> bool:
    """Whether a query on ``key`` only reads: an ALMemory data read, the frames' schema or a
    get* / read method."""
    if Keys(ns).is_data(key) or key == Keys(ns).frame_schema():
        return True
    if not is_concrete(key):  # a call names one method; a wildcard would reach others
        return False
    parts = key.split("/")
    return len(parts) == 4 and parts[0] == ns and parts[2] == "rpc" and (
        parts[3].startswith("get") or parts[3] in READ_METHODS)


class Gateway:
    """``per_target``: the calls forwarded at once to one service (or to ALMemory's data), each
    waiting at most ``timeout_s`` upstream; one more is refused at once, saying so. So a slow or
    silent upstream holds at most that many of the ``workers``, and the others keep answering."""

    def __init__(
        self, public: zenoh.Session, upstream: zenoh.Session, ns: str = "nao", timeout_s: float = 10.0,
        workers: int = 8, per_target: int = 2,
    ) -> None:
        self.public, self.upstream, self.ns, self.timeout_s = public, upstream, ns, timeout_s
        self.tokens: dict[str, list] = {}
        self.keys = Keys(ns)
        #: the gateway answers for the services on the public side, so it is who its clients trust
        self._me = str(public.zid())
        self.identities = Identities(upstream, self.keys)
        self.forwarded = self.denied = 0
        self._pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="gateway")
        self.per_target = per_target
        self._busy: dict[str, int] = {}
        self._busy_lock = threading.Lock()
        self.refused_busy = 0
        self._decl: list[Any] = [
            upstream.declare_subscriber(self.keys.everything(), self._forward),
            upstream.liveliness().declare_subscriber(self.keys.alive_any(), self._on_token, history=True),
            public.declare_queryable(self.keys.everything(), self._admit),
        ]

    @staticmethod
    def target_of(key: str) -> str:
        """What a query's in-flight calls are counted against: the service it names."""
        parts = key.split("/")
        return parts[1] if len(parts) > 1 else key

    def _admit(self, query: zenoh.Query) -> None:
        """On Zenoh's thread: a query whose target already has ``per_target`` calls in flight is
        refused now (no worker taken); any other goes to a worker."""
        key = str(query.key_expr)
        target = self.target_of(key)
        with self._busy_lock:
            n = self._busy.get(target, 0)
            if n < self.per_target:
                self._busy[target] = n + 1
        if n >= self.per_target:
            self.refused_busy += 1
            try:
                query.reply_err(encode(CallTimeoutError(
                    f"{key}: the gateway already has {n} calls to {target} waiting on it; try again").to_wire()))
            finally:
                query.drop()
            return
        try:
            self._pool.submit(self._answer_counted, query, target)
        except RuntimeError:  # shutting down
            self._done(target)

    def _done(self, target: str) -> None:
        with self._busy_lock:
            self._busy[target] -= 1

    def _answer_counted(self, query: zenoh.Query, target: str) -> None:
        try:
            self._answer(query)
        finally:
            self._done(target)

    def _forward(self, sample: zenoh.Sample) -> None:
        if sample.kind == zenoh.SampleKind.PUT:
            self.public.put(sample.key_expr, sample.payload)
        else:
            self.public.delete(sample.key_expr)
        self.forwarded += 1

    def _on_token(self, sample: zenoh.Sample) -> None:
        key = str(sample.key_expr)
        if not is_concrete(key):
            return
        if sample.kind == zenoh.SampleKind.PUT:
            if key not in self.tokens:
                name = key.rsplit("/", 1)[-1]
                self.tokens[key] = [self.public.liveliness().declare_token(key),
                                    self.public.liveliness().declare_token(self.keys.identity(name, self._me))]
        else:
            for tok in self.tokens.pop(key, []):
                tok.undeclare()

    def _answer(self, query: zenoh.Query) -> None:
        key = str(query.key_expr)
        try:
            if not readable(self.ns, key):
                self.denied += 1
                what = ".".join(key.split("/")[1:4:2]) if "/rpc/" in key else key
                query.reply_err(encode(AccessDenied(
                    f"{what}: the read-only gateway only forwards reads; log in to the router to call it").to_wire()))
                return
            payload = query.payload.to_bytes() if query.payload is not None else None
            service = key.split("/")[1]
            rpc = "/rpc/" in key
            all_of: dict[str, Any] = (
                {"target": zenoh.QueryTarget.ALL, "consolidation": zenoh.ConsolidationMode.NONE} if rpc else {}
            )
            for r in self.upstream.get(query.selector, payload=payload, timeout=self.timeout_s, **all_of):
                if rpc and not self._trusted(service, key, r):
                    continue
                if r.ok is not None:
                    query.reply(r.ok.key_expr, r.ok.payload)
                elif r.err is not None:
                    query.reply_err(r.err.payload)
        except Exception as exc:  # a client gone mid-answer must not take the gateway down
            log.warning("gateway: query on %s failed: %s", key, exc)
        finally:
            query.drop()

    def _trusted(self, service: str, key: str, r: zenoh.Reply) -> bool:
        """An upstream reply to a call is passed on only from the service itself (as a client would)."""
        who = replier_of(r)
        if r.ok is None and r.err is not None and r.err.payload.to_bytes() == b"Timeout":
            return True  # made by Zenoh (a time-out), passed on as such
        ok = (r.ok is None or str(r.ok.key_expr) == key) and self.identities.trusts(service, who)
        if not ok:
            log.warning("gateway: ignored a reply to %s from session %s, which is not %s", key, who, service)
        return ok

    def close(self) -> None:
        for d in self._decl:
            try:
                d.undeclare()
            except Exception:
                pass
        for toks in self.tokens.values():
            for tok in toks:
                tok.undeclare()
        self._pool.shutdown(wait=False, cancel_futures=True)
