"""ALMemory as a real process, used from the client over Zenoh on loopback."""
import threading
import time

import msgpack
import pytest
from conftest import wait_for

from zenoqi.shared_memory.codec import encode
from zenoqi.shared_memory.errors import (
    BadArgumentsError,
    KeyNotFoundError,
    UnknownMethodError,
    UnknownServiceError,
)


def test_naoqi_surface(almemory):
    _, s, _ = almemory
    m = s.service("ALMemory")
    m.insertData("myKey", 0.1)
    assert m.getData("myKey") == 0.1 and m.getType("myKey") == "float"
    m.insertListData([["a/x", 1], ["a/y", "two"], ["b", [1, 2.5]]])
    assert m.getListData(["a/x", "a/y", "b"]) == [1, "two", [1, 2.5]]
    assert m.getDataList("a/") == ["a/x", "a/y"]
    assert {"myKey", "a/x", "b"} <= set(m.getDataListName())
    value, sec, usec = m.getTimestamp("myKey")
    assert value == 0.1 and abs(sec + usec * 1e-6 - time.time()) < 60
    m.removeData("b")
    with pytest.raises(KeyNotFoundError, match="'b'"):
        m.getData("b")
    m.declareEvent("zEvent")
    assert "zEvent" in m.getEventList()
    for i in range(3):
        m.raiseEvent("zEvent", i)
    assert [v for v, _ in m.getEventHistory("zEvent")] == [0, 1, 2]
    assert "ALMemory/KeyAdded" in m.getEventList()
    m.setDescription("myKey", "a float of mine")
    assert m.getDescriptionList(["myKey", "a/y"]) == [["myKey", "float", "a float of mine"], ["a/y", "string", ""]]
    with pytest.raises(KeyNotFoundError, match="'nope'"):
        m.setDescription("nope", "x")
    m.removeEvent("zEvent")
    assert "zEvent" not in m.getEventList()
    with pytest.raises(KeyNotFoundError, match="no event 'zEvent'"):
        m.getEventHistory("zEvent")
    with pytest.raises(KeyNotFoundError, match="no event 'zEvent'"):
        m.removeMicroEvent("zEvent")
    # NAOqi's remote subscription bookkeeping (a module and its callback's name), micro events alike
    s.call("ALMemory", "subscribeToEvent", "zOther", "MyModule", "onOther")
    s.call("ALMemory", "subscribeToMicroEvent", "zOther", "OtherModule", "", "onOther")
    assert m.getSubscribers("zOther") == 2
    s.call("ALMemory", "unsubscribeToEvent", "zOther", "MyModule")
    s.call("ALMemory", "unsubscribeToMicroEvent", "zOther", "OtherModule")
    assert m.getSubscribers("zOther") == 0
    m.raiseMicroEvent("zMicro", 1)
    assert "zMicro" in m.getMicroEventList()


def test_events_and_data_subscriptions(almemory):
    _, s, _ = almemory
    m = s.service("ALMemory")
    got, raw = [], []
    sub = m.subscriber("touched")
    sub.signal.connect(got.append)
    m.subscribeToEvent("someData", lambda k, v, msg: raw.append((k, v)))
    with pytest.raises(TypeError, match=r"the callback must take \(key, value, message\)"):
        m.subscribeToEvent("someData", lambda value: None)  # told now, not later in a Zenoh thread
    m.raiseEvent("touched", {"where": "head"})
    m.insertData("someData", 7)
    added = []
    m.subscriber("ALMemory/KeyAdded").signal.connect(added.append)
    m.insertData("brandNew", 1)
    assert wait_for(lambda: got and raw and "brandNew" in added)
    assert got == [{"where": "head"}] and raw == [("someData", 7)]
    sub.unsubscribe()
    m.raiseEvent("touched", 2)
    time.sleep(0.2)
    assert got == [{"where": "head"}]


def test_wildcard_queries_and_puts(almemory):
    _, s, _ = almemory
    m = s.service("ALMemory")
    m.insertListData([["Device/SubDeviceList/HeadYaw/Position/Sensor/Value", 0.1],
                      ["Device/SubDeviceList/HeadPitch/Position/Sensor/Value", -0.2],
                      ["Device/SubDeviceList/HeadYaw/Hardness/Actuator/Value", 1.0]])
    replies = s.z.get("nao/ALMemory/data/Device/SubDeviceList/*/Position/Sensor/Value", timeout=3)
    got = {str(r.ok.key_expr): msgpack.unpackb(r.ok.payload.to_bytes()) for r in replies}
    assert got == {"nao/ALMemory/data/Device/SubDeviceList/HeadYaw/Position/Sensor/Value": 0.1,
                   "nao/ALMemory/data/Device/SubDeviceList/HeadPitch/Position/Sensor/Value": -0.2}
    s.z.put("nao/ALMemory/data/put/key", encode([1, 2]))
    assert wait_for(lambda: "put/key" in m.getDataList("put/"))
    assert m.getData("put/key") == [1, 2]


def test_sensor_frames_are_judged_then_ingested(almemory):
    """A DCM frame (packed with its schema) is ingested; one that goes back, jumps a billion
    cycles ahead, holds a NaN or only some of the schema's keys is refused, counted and said in
    ALMemory/LastError, and changes no key."""
    from zenoqi.shared_memory.frame import Schema, pack_frame
    _, s, _ = almemory
    m = s.service("ALMemory")
    fsr, angle = (
        "Device/SubDeviceList/LFoot/FSR/TotalWeight/Sensor/Value",
        "Device/SubDeviceList/InertialSensor/AngleY/Sensor/Value",
    )
    values = {fsr: 2.5, angle: 0.01}
    schema = Schema.of(values)
    s.z.put("nao/DCM/schema", encode(schema.to_wire()))
    time.sleep(0.3)
    s.z.put("nao/DCM/sensors", encode(pack_frame(12, 0.12, values, schema)))
    assert wait_for(lambda: "DCM/Cycle" in m.getDataList("DCM/"))
    assert m.getData(fsr) == 2.5 and m.getData("DCM/Cycle") == 12
    forged = [({"cycle": 13, "time": 0.13, "values": {angle: 1.4}}, "lacks 1 of the schema's 2 keys"),
              (pack_frame(10 ** 9, 1e7, {fsr: 9.0, angle: 1.4}, schema), "jumps"),
              (pack_frame(11, 0.11, {fsr: 9.0, angle: 1.4}, schema), "goes back"),
              (pack_frame(13, 0.13, {fsr: float("nan"), angle: 1.4}, schema), "not a finite number")]
    for i, (f, why) in enumerate(forged):
        time.sleep(1.05)  # LastError says one refusal a second
        s.z.put("nao/DCM/sensors", encode(f))
        assert wait_for(lambda i=i: m.getData("ALMemory/FramesRefused") == i + 1), why
        assert wait_for(lambda why=why: why in m.getData("ALMemory/LastError")), (why, m.getData("ALMemory/LastError"))
    assert m.getData(fsr) == 2.5 and m.getData(angle) == 0.01 and m.getData("DCM/Cycle") == 12
    s.z.put("nao/DCM/sensors", encode(pack_frame(13, 0.13, {fsr: 3.0, angle: 0.02}, schema)))
    assert wait_for(lambda: m.getData("DCM/Cycle") == 13) and m.getData(fsr) == 3.0


def test_bad_input_gets_clear_errors_and_nothing_is_lost(almemory):
    _, s, sup = almemory
    m = s.service("ALMemory")
    m.insertData("keep", "me")
    with pytest.raises(BadArgumentsError, match="key"):
        m.getData(42)
    with pytest.raises(BadArgumentsError, match="missing|required"):
        m.insertData("only-key")
    with pytest.raises(UnknownMethodError, match="getDta"):
        m.getDta("keep")
    with pytest.raises(BadArgumentsError, match=r"item 1 must be \[key, value\]"):
        m.insertListData([["ok", 1], ["broken"]])
    assert "ok" not in m.getDataList("ok")  # all-or-nothing
    with pytest.raises(UnknownServiceError, match="NoSuchService"):
        s.service("NoSuchService").getData("x")
    # raw malformed and oversized payloads straight on the queryable
    for payload, pattern in [(b"\xc1\xc1", "malformed"), (encode({"bogus": 1}), "unknown request field(s) 'bogus'"),
                             (encode({"args": "x"}), "'args' must be a list")]:
        replies = list(s.z.get("nao/ALMemory/rpc/getData", payload=payload, timeout=3))
        assert replies and replies[0].err is not None
        err = msgpack.unpackb(replies[0].err.payload.to_bytes())
        assert err["type"] == "BadPayloadError" and pattern in err["message"]
    big = encode({"args": ["k", "x" * (5 * 1024 * 1024)]})
    replies = list(s.z.get("nao/ALMemory/rpc/insertData", payload=big, timeout=5))
    assert "exceeds the limit" in msgpack.unpackb(replies[0].err.payload.to_bytes())["message"]
    # garbage on the fire-and-forget paths is reported in a key, never a crash
    s.z.put("nao/ALMemory/insert", b"\xc1")
    s.z.put("nao/DCM/sensors", encode({"no": "values"}))
    assert wait_for(lambda: "ALMemory/LastError" in m.getDataList("LastError"))
    assert m.getData("keep") == "me"
    assert all(c.proc.poll() is None for c in sup.children.values())


def test_persistence_across_restart(tmp_path, stack_factory):
    from zenoqi.services.runtime.config import StackConfig, load_model
    from zenoqi.services.runtime.launcher import Supervisor
    from zenoqi.shared_memory.client import Session

    db = tmp_path / "mem.msgpack"
    path = stack_factory(["ALMemory"], service_configs={"ALMemory": {"persist_path": str(db)}})
    stack = load_model(path, StackConfig)
    for round_ in range(2):
        sup = Supervisor(path, restart=False)
        sup.start(wait_timeout=30)
        s = Session(stack.client_zenoh().open())
        try:
            m = s.service("ALMemory")
            if round_ == 0:
                m.insertData("persisted", {"a": 1})
                m.raiseEvent("evt", 1)
            else:
                assert m.getData("persisted") == {"a": 1}
                assert "evt" in m.getEventList()
        finally:
            s.close()
            sup.stop()


def test_post_wait_isrunning_and_result(almemory):
    _, s, _ = almemory
    m = s.service("ALMemory")
    m.insertData("posted", [1, 2])
    ok = m.post.getData("posted")
    bad = m.post.getData("never/inserted")
    assert isinstance(ok, int) and ok != bad
    assert m.wait(ok, 5000) is False and m.isRunning(ok) is False  # NAOqi's wait: False, it returned
    assert m.result(ok) == [1, 2]
    from zenoqi.shared_memory.errors import KeyNotFoundError
    with pytest.raises(KeyNotFoundError, match="never/inserted"):
        m.result(bad, 5000)
    with pytest.raises(ValueError, match="no posted task 999"):
        m.wait(999)


def test_get_data_on_change_blocks_until_the_key_changes(almemory):
    """NAOqi 1.x's getDataOnChange: the caller waits for the key's next value."""
    _, s, _ = almemory
    m = s.service("ALMemory")
    m.insertData("changing", 1)
    timer = threading.Timer(0.5, lambda: m.insertData("changing", 2))
    t = time.monotonic()
    timer.start()
    try:
        assert m.getDataOnChange("changing", 0) == 2 and time.monotonic() - t >= 0.45
    finally:
        timer.cancel()


def test_posted_inserts_are_pipelined_in_order_and_each_gets_its_answer(almemory):
    _, s, _ = almemory
    m = s.service("ALMemory")
    ids = [m.post.insertData(f"pipe/k{i % 50}", i) for i in range(3000)]
    assert m.wait(ids[-1], 30000) is False
    assert all(m.result(i, 10000) is None for i in ids[-200:])  # (older finished tasks are pruned, KEEP_DONE)
    assert m.getListData([f"pipe/k{i}" for i in range(50)]) == list(range(2950, 3000))  # the last of each, in order
    good, bad = m.post.insertData("pipe/ok", 1), m.post.insertData("", 2)  # an empty key: refused
    from zenoqi.shared_memory.errors import ZenoqiError
    with pytest.raises(ZenoqiError, match="key"):
        m.result(bad, 10000)
    assert m.result(good, 10000) is None and m.getData("pipe/ok") == 1  # its batch-mate went in


def test_wait_answers_as_naoqi_false_once_the_call_returned(almemory):
    """NAOqi's ``wait(id, timeout)``: True when the time ran out with the call still running
    (``tests/test_walk_process.py`` waits on a walk that way), False once it returned; and the
    ``motion`` module's TO_RAD, TO_DEG and older space names."""
    _, s, _ = almemory
    m = s.service("ALMemory")
    m.insertData("slowly", 1)
    task = m.post.getData("slowly")
    assert m.wait(task, 0) is False  # 0: for ever, and it returned
    from zenoqi import motion
    assert motion.TO_RAD * 180 == pytest.approx(3.141592653589793) and motion.TO_DEG * motion.TO_RAD == 1.0
    assert motion.SPACE_NAO == motion.FRAME_ROBOT and motion.FRAMES == (0, 1, 2)
    assert (motion.MVT_RELATIVE, motion.MVT_ABSOLUTE, motion.COMMANDS, motion.SENSORS) == (0, 1, 0, 1)
    assert (motion.INTERPOLATION_LINEAR, motion.INTERPOLATION_SMOOTH) == (0, 1)
