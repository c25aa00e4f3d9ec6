"""The read-only gateway in one process, without the stack: a slow or silent upstream holds at
most ``per_target`` of its workers; more calls to it are refused at once, and calls to the
others are answered meanwhile."""
from __future__ import annotations

import threading
import time

from conftest import free_ports

from zenoqi.services.runtime.gateway import Gateway
from zenoqi.shared_memory.codec import decode, encode
from zenoqi.shared_memory.zconf import ZenohSettings


def test_a_silent_upstream_ties_up_two_workers_and_no_more():
    public_port, up_port = free_ports(2)
    upstream_router = ZenohSettings(mode="router", listen=[f"tcp/127.0.0.1:{up_port}"]).open()
    upstream = ZenohSettings(mode="client", connect=[f"tcp/127.0.0.1:{up_port}"]).open()
    service = ZenohSettings(mode="client", connect=[f"tcp/127.0.0.1:{up_port}"]).open()
    public = ZenohSettings(mode="router", listen=[f"tcp/127.0.0.1:{public_port}"]).open()
    client = ZenohSettings(mode="client", connect=[f"tcp/127.0.0.1:{public_port}"]).open()
    held: list = []
    silent = service.declare_queryable("nao/Evil/rpc/getNothing", held.append)  # never answers
    data = service.declare_queryable("nao/ALMemory/data/k", lambda q: q.reply(q.key_expr, encode(7)))
    gw = Gateway(public, upstream, timeout_s=2.0, workers=4, per_target=2)
    try:
        time.sleep(0.5)
        answers: list[tuple[float, bytes]] = []

        def call() -> None:
            t = time.monotonic()
            for r in client.get("nao/Evil/rpc/getNothing", timeout=5.0):
                answers.append((time.monotonic() - t, (r.ok or r.err).payload.to_bytes()))
        callers = [threading.Thread(target=call) for _ in range(6)]
        for c in callers:
            c.start()
        time.sleep(0.3)
        t = time.monotonic()
        got = [decode(r.ok.payload.to_bytes()) for r in client.get("nao/ALMemory/data/k", timeout=5.0) if r.ok]
        assert got == [7] and time.monotonic() - t < 1.0  # answered while the silent one waits
        for c in callers:
            c.join(10)
        busy = [a for a in answers if b"calls to Evil waiting" in a[1]]
        assert len(busy) == 4 and all(dt < 1.0 for dt, _ in busy), answers  # refused at once
        assert gw.refused_busy == 4 and len(held) == 2  # two reached the silent service
    finally:
        gw.close()
        silent.undeclare()
        data.undeclare()
        for s in (client, public, service, upstream, upstream_router):
            s.close()
