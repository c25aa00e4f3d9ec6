"""An RPC server answers only its own concrete method keys: a wildcard query (``nao/*/rpc/...``,
``**``, ``$*``) is refused with an error naming the key, and the DCM takes actuator commands
only on its concrete key. Through real processes."""
import time

import pytest
from conftest import running_stack

from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.codec import decode, encode
from zenoqi.shared_memory.errors import AccessDenied, KeyNotFoundError

HEAD = "Device/SubDeviceList/HeadYaw/Position/Actuator/Value"


@pytest.fixture(scope="module")
def dcm_stack(tmp_path_factory):
    with running_stack(tmp_path_factory.mktemp("rpckeys"), ["ALMemory", "DCM"]) as (cfg, _):
        with Session(cfg.client_zenoh().open(), timeout=10.0) as s:
            yield s


def _replies(s: Session, key: str, payload) -> list:
    out = []
    for r in s.z.get(key, payload=encode(payload), timeout=3.0):
        if r.ok is not None:
            out.append(("ok", decode(r.ok.payload.to_bytes())))
        elif r.err is not None:
            out.append(("err", decode(r.err.payload.to_bytes())))
    return out


@pytest.mark.parametrize("key", ["nao/*/rpc/set", "nao/DCM/rpc/*", "nao/**", "nao/DCM/rpc/$*et", "nao/D$*/rpc/set"])
def test_a_wildcard_query_never_reaches_a_method(dcm_stack, key):
    s = dcm_stack
    dcm = s.service("DCM")
    before = len(dcm.getCommandTrace(512))
    start = dcm.getTime()
    replies = _replies(s, key, [[HEAD, "ClearAll", [[0.6, start]]]])
    mine = [body for kind, body in replies if kind == "err" and "refused a query" in str(body)]
    assert mine, replies  # the DCM's (and ALMemory's) server said no, naming the key
    # no method answered (an RPC's success is {"ok": result}; ALMemory's wildcard data reads may answer)
    assert not any(kind == "ok" and isinstance(body, dict) and "ok" in body for kind, body in replies), replies
    assert key in str(mine[0]) and "without wildcards" in str(mine[0])
    time.sleep(0.1)
    assert len(dcm.getCommandTrace(512)) == before  # nothing was commanded


def test_concrete_calls_still_work_and_the_error_is_typed(dcm_stack):
    s = dcm_stack
    assert isinstance(s.service("DCM").getTime(), (int, float))
    from zenoqi.services.runtime.rpc import RpcServer
    srv = RpcServer.__new__(RpcServer)
    srv.service, srv._prefix = "DCM", "nao/DCM/rpc/"
    assert srv.method_of("nao/DCM/rpc/set") == "set"
    for bad in ("nao/DCM/rpc/*", "nao/DCM/rpc/a/b", "nao/ALMemory/rpc/getData", "nao/DCM/rpc/"):
        with pytest.raises(AccessDenied, match="refused a query"):
            srv.method_of(bad)


def _last_error(mem) -> str:
    try:
        return str(mem.getData("DCM/LastError"))
    except KeyNotFoundError:
        return ""


def test_the_dcm_takes_actuator_puts_on_its_concrete_key_only(dcm_stack):
    s = dcm_stack
    dcm, mem = s.service("DCM"), s.service("ALMemory")
    before = len(dcm.getCommandTrace(512))
    s.z.put("nao/*/actuators", encode([HEAD, "ClearAll", [[0.5, dcm.getTime()]]]))
    deadline = time.monotonic() + 3
    while "refused a put" not in _last_error(mem) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert "nao/*/actuators" in _last_error(mem)
    assert len(dcm.getCommandTrace(512)) == before
    s.z.put("nao/DCM/actuators", encode([HEAD, "ClearAll", [[0.1, dcm.getTime()]]]))  # the concrete key works
    deadline = time.monotonic() + 3
    while len(dcm.getCommandTrace(512)) == before and time.monotonic() < deadline:
        time.sleep(0.05)
    assert len(dcm.getCommandTrace(512)) == before + 1
