"""Every RPC method and every subscribed key of the running stack, fed hostile input
(property-based, seeded): typed errors, no crash, nothing corrupted."""
import time

import msgpack
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from zenoqi.services.almemory.service import ALMemory
from zenoqi.services.dcm.service import DCM
from zenoqi.services.motion.service import ALMotion
from zenoqi.services.robotpose.service import ALRobotPose
from zenoqi.services.runtime.config import StackConfig, load_model
from zenoqi.services.runtime.launcher import Supervisor
from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.codec import encode
from zenoqi.shared_memory.errors import RemoteException, ZenoqiError

CLASSES = {"ALMemory": ALMemory, "DCM": DCM, "ALRobotPose": ALRobotPose, "ALMotion": ALMotion}
METHODS = sorted((svc, name) for svc, cls in CLASSES.items() for name in dir(cls)
                 if getattr(getattr(cls, name), "__zenoqi_rpc__", False))
SENTINEL = ("fuzz/sentinel", {"kept": [1, 2.5, "three"]})

scalars = (st.none() | st.booleans() | st.integers(-2**63, 2**64 - 1) | st.floats(allow_nan=True, allow_infinity=True)
           | st.text(max_size=40) | st.binary(max_size=40)
           | st.sampled_from(["Body", "HeadYaw", "Stand", "Sit", "push", "posture", "ClearAll", "time-mixed",
                              "Device/SubDeviceList/HeadYaw/Position/Actuator/Value", "", "*", "**", "../x"]))
hostile = st.recursive(scalars, lambda inner: st.lists(inner, max_size=5)
                       | st.dictionaries(st.text(max_size=10), inner, max_size=5), max_leaves=20)
RUN = settings(max_examples=150, deadline=None, derandomize=True,
               suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])


@pytest.fixture(scope="module")
def stack(tmp_path_factory):
    from conftest import write_stack
    tmp = tmp_path_factory.mktemp("fuzz")
    path = write_stack(tmp, list(CLASSES), clock="wall",
                       service_configs={"DCM": {"backend_params": {"posture": "StandInit", "stiffness": 1.0}}})
    sup = Supervisor(path, log_dir=tmp / "logs", restart=False)
    sup.start(wait_timeout=60)
    s = Session(load_model(path, StackConfig).client_zenoh().open(), timeout=3)
    s.service("ALMemory").insertData(*SENTINEL)
    yield s, sup
    s.close()
    sup.stop()


def assert_healthy(s, sup):
    dead = {n: c.proc.poll() for n, c in sup.children.items() if c.proc.poll() is not None}
    assert not dead, f"services exited: {dead}"
    mem = s.service("ALMemory")
    assert mem.getData(SENTINEL[0]) == SENTINEL[1]
    assert s.service("DCM").getStatus()["status"] == "ok"
    assert isinstance(mem.getData("Device/SubDeviceList/HeadYaw/Position/Sensor/Value"), float)
    assert s.service("ALRobotPose").getPosture() in {"Stand", "Crouch", "Unknown"}
    assert s.service("ALMotion").getFallManagerState()["state"] in {"Monitoring", "Falling", "Fallen"}


@RUN
@given(call=st.tuples(st.sampled_from(METHODS), st.lists(hostile, min_size=1, max_size=4)))
def test_rpc_methods_answer_hostile_arguments_with_typed_errors(stack, call):
    s, _ = stack
    (svc, method), args = call
    if (svc, method) == ("ALMemory", "removeData") and args[0] == SENTINEL[0]:
        return  # removing a key is allowed; it is not corruption
    try:
        s.call(svc, method, *args, _timeout=3)
    except RemoteException as exc:  # an exception the service did not turn into a clear error
        pytest.fail(f"{svc}.{method}{tuple(args)!r:.200}: unexplained error: {exc}")
    except ZenoqiError:
        pass


@RUN
@given(payload=st.binary(max_size=200) | hostile.map(lambda v: msgpack.packb(v, use_bin_type=True)),
       method=st.sampled_from(METHODS))
def test_raw_rpc_payloads_are_refused_cleanly(stack, payload, method):
    s, _ = stack
    svc, name = method
    replies = s.z.get(f"nao/{svc}/rpc/{name}", payload=payload, timeout=3)
    for r in replies:
        if r.ok is None:
            err = msgpack.unpackb(r.err.payload.to_bytes())
            assert err["type"] != "RemoteException", err


TOPICS = ["nao/DCM/actuators", "nao/ALMemory/insert", "nao/ALRobotPose/state", "nao/DCM/sensors", "nao/DCM/schema",
          "nao/ALMemory/event/fuzzEvent", "nao/ALMemory/data/fuzz/put", "nao/clock/done/ALMotion"]


def hostile_frame():
    # mostly well-formed headers, so that the junk gets past them to the values (a map, or a
    # packed array naming a schema: shared_memory/frame.py)
    header = {"cycle": st.integers(0, 10**6) | hostile, "time": st.floats(0, 1e4) | hostile}
    return st.fixed_dictionaries({**header, "values": st.dictionaries(st.sampled_from(
        ["Device/SubDeviceList/HeadYaw/Position/Sensor/Value",
         "Device/SubDeviceList/LFoot/FSR/TotalWeight/Sensor/Value"]), hostile)}) | st.fixed_dictionaries(
        {**header, "schema": st.integers(0, 2**64 - 1) | hostile, "packed": st.binary(max_size=64) | hostile})


@RUN
@given(topic=st.sampled_from(TOPICS),
       payload=st.binary(max_size=200) | hostile.map(encode) | hostile_frame().map(encode))
def test_subscribed_keys_survive_hostile_puts(stack, topic, payload):
    s, sup = stack
    s.z.put(topic, payload)
    dead = [n for n, c in sup.children.items() if c.proc.poll() is not None]
    assert not dead, f"{dead} exited after a put on {topic}"


def test_after_the_fuzzing_everything_still_works(stack):
    s, sup = stack
    time.sleep(0.5)
    assert_healthy(s, sup)
