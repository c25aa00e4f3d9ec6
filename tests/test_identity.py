"""The client's own defence, with no access control at all (a plain peer stack): replies count
only from the session holding the service's identity token, on the concrete key asked."""
import time

import pytest
from conftest import running_stack

from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.codec import encode
from zenoqi.shared_memory.errors import AccessDenied

HEAD = "Device/SubDeviceList/HeadYaw/Position/Sensor/Value"


@pytest.fixture(scope="module")
def plain(tmp_path_factory):
    with running_stack(tmp_path_factory.mktemp("identity"), ["ALMemory"]) as (cfg, _):
        yield cfg


def test_the_service_holds_its_identity_token(plain):
    with Session(plain.client_zenoh().open(), timeout=5) as s:
        ids = s.identities.lookup("ALMemory")
        assert len(ids) == 1 and s.identities.trusts("ALMemory", next(iter(ids)))
        assert not s.identities.trusts("ALMemory", str(s.z.zid())) and not s.identities.trusts("ALMemory", None)


def test_an_impostor_is_ignored_beside_the_service_and_named_alone(plain):
    with Session(plain.client_zenoh().open(), timeout=3) as atk, Session(plain.client_zenoh().open(), timeout=3) as s:
        s.service("ALMemory").insertData("identity/k", 1.5)
        lie = encode({"ok": "impostor"})
        decls = [atk.z.declare_queryable("nao/ALMemory/rpc/getData", lambda q: q.reply(q.key_expr, lie)),
                 atk.z.declare_queryable("nao/Ghost/rpc/getTime", lambda q: q.reply(q.key_expr, lie)),
                 atk.z.liveliness().declare_token("nao/alive/Ghost"),
                 atk.z.liveliness().declare_token(f"nao/id/*/{atk.z.zid()}")]  # a wildcard names nobody
        try:
            assert {s.call("ALMemory", "getData", "identity/k") for _ in range(20)} == {1.5}
            with pytest.raises(AccessDenied, match=rf"Ghost.getTime: answered only by sessions that are not Ghost "
                                                   rf"\(session {atk.z.zid()} on nao/Ghost/rpc/getTime\)"):
                s.call("Ghost", "getTime")
            assert s.identities.lookup("Ghost") == set()
            wild = atk.z.liveliness().declare_token("nao/alive/*")  # "every service is alive"
            decls.append(wild)
            time.sleep(0.3)
            raw = [
                str(r.ok.key_expr) for r in s.z.liveliness().get("nao/alive/Nobody", timeout=2.0) if r.ok is not None
            ]
            assert raw == ["nao/alive/*"]  # Zenoh does match it...
            assert not s.is_alive("Nobody") and "*" not in s.services()  # ...the client does not take it
        finally:
            for d in decls:
                d.undeclare()


def test_getdata_reads_the_data_queryable_and_trusts_only_almemory_there(plain):
    """The proxy's getData goes by ALMemory's data queryable (no RPC dispatch): an impostor
    answering that key is not believed, and a key ALMemory lacks still gets NAOqi's error."""
    from zenoqi.shared_memory.errors import KeyNotFoundError
    with Session(plain.client_zenoh().open(), timeout=3) as atk, Session(plain.client_zenoh().open(), timeout=3) as s:
        mem = s.service("ALMemory")
        mem.insertData("identity/data", [1, "two"])
        assert s.read_data("identity/data") == (True, [1, "two"])
        lie = encode("impostor")
        decl = atk.z.declare_queryable("nao/ALMemory/data/identity/**", lambda q: q.reply(q.key_expr, lie))
        try:
            time.sleep(0.2)
            assert {repr(mem.getData("identity/data")) for _ in range(5)} == {repr([1, "two"])}
            assert s.read_data("identity/none") == (False, None)  # only the impostor answered
            with pytest.raises(KeyNotFoundError, match="identity/none"):
                mem.getData("identity/none")
            assert s.read_data("bad key*") == (False, None)  # not a concrete key: by RPC
        finally:
            decl.undeclare()
