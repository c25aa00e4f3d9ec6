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

from zenoqi.shared_memory.zconf import ZenohSettings

from .gateway import Gateway

log = logging.getLogger("zenoqi.router")


def serve(settings: ZenohSettings, stop: threading.Event,
          gateway: tuple[ZenohSettings, ZenohSettings] | None = None, namespace: str = "nao") -> None:
    """Run a router with ``settings`` (and the read-only gateway) until ``stop`` is set."""
    sessions = [settings.open()]
    gw = None
    try:
        secured = "access_control" in settings.extra
        print(f"router up: {', '.join(settings.listen)}{' (TLS, logins, access control)' if secured else ''}",
              flush=True)
        if gateway is not None:
            public, upstream = gateway
            sessions += [upstream.open(), public.open()]
            gw = Gateway(sessions[2], sessions[1], namespace)
            print(f"read-only gateway up: {', '.join(public.listen)}", flush=True)
        stop.wait()
    finally:
        if gw is not None:
            gw.close()
        for s in reversed(sessions):
            s.close()


def run(stack, listen: list[str] | None) -> int:
    stop = threading.Event()
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    serve(stack.router_zenoh(listen or None), stop, stack.gateway_zenoh(), stack.namespace)
    return 0
