"""Which Zenoh session *is* a service: the client's defence against an impostor that answers
calls under a service's name.

Every service declares, beside its ``alive`` token, an identity token
``<ns>/id/<Service>/<zid>`` naming its own Zenoh session (:meth:`.zconf.Keys.identity`); on a
secured stack only the service's login may declare it (``services/runtime/security.py``). Zenoh
replies carry the replier's session id end to end, through routers, so a client keeps a reply
only when it comes from a session holding the service's identity token, on the concrete key it
asked. Anything else is ignored and said (logged, and an :class:`AccessDenied` when nothing
trusted answered).
"""
from __future__ import annotations

import threading
import time

import zenoh

from .zconf import Keys, is_concrete


def replier_of(reply: zenoh.Reply) -> str | None:
    """The Zenoh session id of the session that sent ``reply`` (None for one made locally, such
    as a time-out)."""
    rid = reply.replier_id
    return str(rid.zid) if rid is not None else None


class Identities:
    """The sessions holding each service's identity token, looked up once and again only when
    an unknown session answers (a restarted service has a new session)."""

    def __init__(self, z: zenoh.Session, keys: Keys, timeout: float = 2.0) -> None:
        self.z, self.keys, self.timeout = z, keys, timeout
        self._known: dict[str, set[str]] = {}
        self._lock = threading.Lock()

    def lookup(self, service: str) -> set[str]:
        prefix = self.keys.identities(service)[:-1]
        found = set()
        for reply in self.z.liveliness().get(self.keys.identities(service), timeout=self.timeout):
            if reply.ok is not None:
                key = str(reply.ok.key_expr)
                if is_concrete(key) and key.startswith(prefix):  # a wildcard token names nobody
                    found.add(key[len(prefix):])
        with self._lock:
            self._known[service] = found
        return found

    def trusts(self, service: str, zid: str | None, grace_s: float = 0.5) -> bool:
        """Whether ``zid`` holds ``service``'s identity token; an unknown session is looked up
        again for ``grace_s`` (a token can reach this session a moment after a reply does)."""
        if zid is None:
            return False
        with self._lock:
            if zid in self._known.get(service, ()):
                return True
        end = time.monotonic() + grace_s
        while True:
            if zid in self.lookup(service):
                return True
            if time.monotonic() >= end:
                return False
            time.sleep(0.05)
