"""The RPC server's lanes, on real Zenoh sessions: a stop call gets through while blocking calls
fill every worker, and a call whose caller has given up is dropped, never run late."""
import threading
import time

import pytest
from conftest import free_ports

from zenoqi.services.runtime.rpc import RpcServer, rpc, rpc_methods
from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.errors import CallTimeoutError
from zenoqi.shared_memory.zconf import Keys, ZenohSettings


class Busy:
    def __init__(self) -> None:
        self.ran: list[tuple[str, float]] = []

    @rpc
    def moveTo(self, seconds: float) -> bool:
        self.ran.append(("moveTo", time.monotonic()))
        time.sleep(seconds)
        return True

    @rpc
    def setAngles(self, tag: str) -> str:
        self.ran.append((tag, time.monotonic()))
        return tag

    @rpc
    def stopMove(self) -> str:
        self.ran.append(("stopMove", time.monotonic()))
        return "stopped"


@pytest.fixture
def busy():
    port = free_ports(1)[0]
    keys = Keys()
    server_z = ZenohSettings(mode="peer", listen=[f"tcp/127.0.0.1:{port}"]).open()
    svc = Busy()
    srv = RpcServer(server_z, keys.rpc("Busy"), "Busy", rpc_methods(svc), workers=4, urgent=("stopMove",))
    toks = [server_z.liveliness().declare_token(keys.identity("Busy", str(server_z.zid()))),
            server_z.liveliness().declare_token(keys.alive("Busy"))]
    client = Session(ZenohSettings(mode="peer", connect=[f"tcp/127.0.0.1:{port}"]).open(), timeout=10)
    try:
        yield svc, client
    finally:
        client.close()
        srv.close()
        for t in toks:
            t.undeclare()
        server_z.close()


def _fill(client, seconds: float) -> list[threading.Thread]:
    """Four blocking calls in flight: every worker of the pool held."""
    client.call("Busy", "setAngles", "warm-up")
    threads = [threading.Thread(target=client.call, args=("Busy", "moveTo", seconds)) for _ in range(4)]
    for t in threads:
        t.start()
    time.sleep(0.3)
    return threads


def test_stop_gets_through_four_blocking_calls(busy):
    svc, client = busy
    threads = _fill(client, 2.0)
    assert sum(1 for n, _ in svc.ran if n == "moveTo") == 4  # every worker is held
    t0 = time.monotonic()
    assert client.call("Busy", "stopMove", _timeout=1.0) == "stopped"
    assert time.monotonic() - t0 < 0.5
    for t in threads:
        t.join(10)


def test_a_call_whose_caller_gave_up_is_dropped_unrun(busy):
    svc, client = busy
    threads = _fill(client, 1.5)
    with pytest.raises(CallTimeoutError, match="within 0.5 s"):
        client.call("Busy", "setAngles", "late", _timeout=0.5)  # queued behind the four
    for t in threads:
        t.join(10)
    time.sleep(0.3)
    assert "late" not in [n for n, _ in svc.ran]  # the pool reached it after its caller's time: not run


def test_posted_calls_share_a_bounded_pool_and_finished_ones_are_pruned(busy):
    svc, client = busy
    proxy = client.service("Busy")
    ids = [proxy.post.setAngles(f"p{i}") for i in range(300)]
    assert proxy.result(ids[-1], 10000) == "p299"
    for i in ids[-20:]:
        assert proxy.wait(i, 10000) is False  # ended
    assert 1 <= sum(t.name == "zenoqi-post" for t in threading.enumerate()) <= 16  # not a thread per call
    assert len(proxy._tasks) <= proxy.KEEP_DONE + 20
    with pytest.raises(ValueError, match="no posted task"):
        proxy.wait(ids[0])  # pruned long ago
