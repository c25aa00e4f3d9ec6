"""``zenoqi router``: a Zenoh router for a stack spread over several hosts.

Services of a stack whose file names a ``router`` endpoint are Zenoh clients of it: every
message goes through the router, which is where TLS and access control (``zenoh_extra`` in
the stack file) are applied. Any standard Zenoh router (``zenohd``) with the same settings
does the same job; this one needs nothing beyond the Python package.
"""
from __future__ import annotations

import logging
import signal
import threading

from shared_memory.zconf import ZenohSettings

log = logging.getLogger("zenoqi.router")


def serve(settings: ZenohSettings, stop: threading.Event) -> None:
    """Run a router with ``settings`` until ``stop`` is set."""
    session = settings.open()
    try:
        log.warning("router %s listening on %s", session.zid(), ", ".join(settings.listen))
        print(f"router up: {', '.join(settings.listen)}", flush=True)
        stop.wait()
    finally:
        session.close()


def run(stack, listen: list[str] | None) -> int:
    stop = threading.Event()
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    serve(stack.router_zenoh(listen or None), stop)
    return 0
