"""The client as a script writer meets it: the first call after connect works, a service that
starts later is waited for, a script that subscribed ends, and a slow service is told apart
from a failing one. Real processes and real sessions."""
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest
from conftest import running_stack

from zenoqi import connect
from zenoqi.shared_memory.codec import encode
from zenoqi.shared_memory.errors import CallTimeoutError, UnknownServiceError
from zenoqi.shared_memory.zconf import Keys

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def stack(tmp_path_factory):
    with running_stack(tmp_path_factory.mktemp("client"), ["ALMemory", "DCM"]) as (cfg, _):
        yield f"tcp/127.0.0.1:{cfg.ports['ALMemory']}"


def test_fifty_fresh_sessions_each_call_right_after_connect(stack):
    for i in range(50):
        with connect(stack) as s:
            assert isinstance(s.service("DCM").getTime(), (int, float)), i


def test_a_service_that_starts_later_is_waited_for_and_an_absent_one_named(stack):
    with connect(stack, timeout=6.0) as s, connect(stack) as other:
        keys = Keys()

        held = []  # a Zenoh declaration lives as long as its object

        def start_later():
            time.sleep(2.0)
            held.append(other.z.liveliness().declare_token(keys.identity("Late", str(other.z.zid()))))
            held.append(other.z.declare_queryable(keys.rpc("Late", "getAnswer"),
                                                  lambda q: q.reply(q.key_expr, encode({"ok": 42}))))
            held.append(other.z.liveliness().declare_token(keys.alive("Late")))

        threading.Thread(target=start_later, daemon=True).start()
        t = time.monotonic()
        assert s.call("Late", "getAnswer") == 42
        assert 1.9 < time.monotonic() - t < 5.0
        t = time.monotonic()
        with pytest.raises(UnknownServiceError, match=r"no live service named 'Nobody' after waiting 1\.\d s"):
            s.call("Nobody", "getTime", _timeout=1.5)
        assert time.monotonic() - t >= 1.4


def test_a_slow_service_is_a_timeout_saying_how_long(stack):
    with connect(stack) as s, connect(stack) as other:
        keys = Keys()

        def slow(q):
            time.sleep(1.5)
            q.reply(q.key_expr, encode({"ok": 1}))

        toks = [
            other.z.liveliness().declare_token(keys.identity("Slow", str(other.z.zid()))),
            other.z.declare_queryable(
                keys.rpc("Slow", "getIt"), lambda q: threading.Thread(target=slow, args=(q,)).start()
            ),
            other.z.liveliness().declare_token(keys.alive("Slow")),
        ]
        time.sleep(0.3)
        t = time.monotonic()
        with pytest.raises(
            CallTimeoutError, match=r"Slow.getIt: the service is there but did not answer within 0\.5 s"
        ):
            s.call("Slow", "getIt", _timeout=0.5)
        assert time.monotonic() - t < 1.2
        for d in toks:
            d.undeclare()


def test_a_script_that_subscribes_ends_by_itself(stack):
    script = textwrap.dedent(f"""
        import time
        from zenoqi import connect
        session = connect({stack!r})
        memory = session.service("ALMemory")
        got = []
        memory.subscriber("clientTestEvent").signal.connect(got.append)
        memory.raiseEvent("clientTestEvent", {{"hello": "world"}})
        t = time.monotonic()
        while not got and time.monotonic() - t < 5:
            time.sleep(0.01)
        print("received", got)
    """)  # no close: NAOqi scripts never close their session
    t = time.monotonic()
    r = subprocess.run([sys.executable, "-c", script], cwd=ROOT, capture_output=True, text=True, timeout=30)
    assert r.returncode == 0, r.stderr
    assert "received [{'hello': 'world'}]" in r.stdout
    assert time.monotonic() - t < 10


def test_fast_access_mirrors_frames_and_inserts_in_the_client(stack):
    from zenoqi import ALMemoryFastAccess
    from zenoqi.shared_memory import keys as K
    from zenoqi.shared_memory.errors import KeyNotFoundError
    angle, count = K.inertial("AngleX"), "DCM/CycleStats/Count"
    with connect(stack) as s:
        mem = s.service("ALMemory")
        end = time.monotonic() + 10
        while count not in mem.getDataList("CycleStats/Count") and time.monotonic() < end:
            time.sleep(0.1)
        fast = ALMemoryFastAccess(s)
        fast.connectToVariables([angle, count])
        first = fast.getValues()
        assert isinstance(first[0], float) and first[1] >= 1
        end = time.monotonic() + 5
        while fast.getValues()[1] == first[1] and time.monotonic() < end:
            time.sleep(0.05)
        assert fast.getValues()[1] > first[1]  # fed by the DCM's inserts, no call made
        assert abs(fast.getValues()[0] - mem.getData(angle)) < 0.01
        with pytest.raises(KeyNotFoundError, match="no key 'Nope/Key'"):
            fast.connectToVariables(["Nope/Key"])
        fast.connectToVariables(["Nope/Key"], allowMissing=True)
        assert fast.getValues() == [None]
        fast.close()
