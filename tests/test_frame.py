"""The packed sensor frame (shared_memory/frame.py): pure round trips, and through the DCM and
ALMemory as processes: at most 2 KB on the wire, the values and their types as they were, a
client that joins late reads them, a forged schema cannot take the real one's place."""
from __future__ import annotations

import threading
import time

import pytest

from conftest import running_stack, wait_for
from robot_sim.sim import NaoSim
from shared_memory import keys as K
from shared_memory.client import Session
from shared_memory.codec import decode, encode
from shared_memory.frame import FrameError, FrameReader, Schema, UnknownSchema, pack_frame


@pytest.fixture(scope="module")
def values():
    return NaoSim(seed=0).read_sensors()


def test_a_frame_round_trips_exactly_and_fits_in_2_kb(values):
    schema = Schema.of(values)
    wire = encode(pack_frame(7, 0.07, values, schema))
    assert len(wire) <= 2048 < len(encode({"cycle": 7, "time": 0.07, "values": values}))
    reader = FrameReader()
    reader.add_wire(decode(encode(schema.to_wire())))
    frame = reader.read(decode(wire))
    assert frame["cycle"] == 7 and frame["time"] == 0.07
    assert frame["values"] == values and list(frame["values"]) == list(values)
    assert all(type(frame["values"][k]) is type(v) for k, v in values.items())  # ints stay ints


def test_schema_ids_follow_the_content_and_a_forged_one_is_refused(values):
    a = Schema.of(values)
    assert Schema.of(dict(reversed(list(values.items())))).id != a.id
    assert not a.fits(dict(list(values.items())[:-1]))
    forged = {**a.to_wire(), "keys": list(reversed(a.keys))}
    with pytest.raises(FrameError, match="does not match its content"):
        Schema.from_wire(forged)
    with pytest.raises(FrameError, match="duplicate keys"):
        Schema(("a", "a"))
    with pytest.raises(FrameError, match="bytes, the schema needs"):
        a.unpack(b"\0" * 8)


def test_an_unknown_schema_is_asked_for_once_a_second_and_refused_meanwhile(values):
    asked = []
    reader = FrameReader(request=lambda: asked.append(time.monotonic()))
    msg = decode(encode(pack_frame(1, 0.01, values, Schema.of(values))))
    for _ in range(3):
        with pytest.raises(UnknownSchema):
            reader.read(msg)
    assert len(asked) == 1
    with pytest.raises(FrameError, match="needs 'values', or 'schema'"):
        reader.read({"cycle": 1, "time": 0.0, "schema": "x"})
    old = {"cycle": 1, "time": 0.0, "values": {"a": 1.0}}  # an old recording's form
    assert reader.read(old) is old


def test_frames_through_the_processes(tmp_path):
    with running_stack(tmp_path, ["ALMemory", "DCM"], clock="wall") as (stack, _sup):
        z = stack.client_zenoh().open()
        sizes, lock = [], threading.Lock()

        def tap(sample):
            with lock:
                sizes.append(len(sample.payload.to_bytes()))
        raw = z.declare_subscriber("nao/DCM/sensors", tap)
        late = Session(stack.client_zenoh().open(), timeout=5.0)  # joins with the DCM long up
        try:
            frames = []
            sub = late.subscribe("nao/DCM/sensors", lambda _k, f: frames.append(f))
            assert wait_for(lambda: len(frames) >= 5, 5.0), "a late client read no frame"
            v = frames[-1]["values"]
            assert isinstance(v[K.joint_temperature_status("LKneePitch")], int)
            assert abs(v[K.fsr_total("LFoot")] + v[K.fsr_total("RFoot")]) >= 0.0
            mem = late.service("ALMemory")  # ALMemory unpacks the frames too
            assert wait_for(lambda: mem.getData("DCM/Cycle") >= frames[-1]["cycle"] - 5, 3.0)
            assert mem.getData(K.joint_temperature(("HeadYaw"))) == 30.0
            with lock:
                assert sizes and max(sizes) <= 2048, max(sizes)
            sub.undeclare()
        finally:
            raw.undeclare()
            late.close()
            z.close()
