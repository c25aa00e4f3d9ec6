"""The packed sensor frame (shared_memory/frame.py): pure round trips, and through the DCM and
ALMemory as processes: at most 2 KB on the wire, the values and their types as they were, a
client that joins late reads them, a forged schema cannot take the real one's place."""
from __future__ import annotations

import threading
import time

import pytest
from conftest import cli, running_stack, wait_for

from zenoqi.robot_sim.sim import NaoSim
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.codec import decode, encode
from zenoqi.shared_memory.frame import FrameError, FrameReader, Schema, UnknownSchema, pack_frame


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
    old = {"cycle": 1, "time": 0.0, "values": {"a": 1.0}}  # the map form: only beside a known schema
    with pytest.raises(FrameError, match="no schema known yet"):
        reader.read(old)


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
            assert mem.getData(K.joint_temperature("HeadYaw")) == 30.0
            with lock:
                assert sizes and max(sizes) <= 2048, max(sizes)
            sub.undeclare()
        finally:
            raw.undeclare()
            late.close()
            z.close()


def frame(c: int, t: float, **values) -> dict:
    return {"cycle": c, "time": t, "values": values or {"a": 1.0}}


def test_the_judge_believes_a_dcm_stream_and_refuses_jumps_stale_frames_and_nan():
    from zenoqi.shared_memory.frame import FrameJudge
    j = FrameJudge()
    assert j.judge(frame(10, 0.10), now=0.0) is None
    assert j.judge(frame(11, 0.11), now=0.01) is None
    assert j.judge(frame(11, 0.11), now=0.011) == "again"  # a resent tick: neither refused nor believed
    assert "jumps" in j.judge(frame(10 ** 9, 1e7), now=0.02)  # the forgery that stalled the sim clocks
    assert "goes back" in j.judge(frame(5, 0.05), now=0.02)
    assert "ms a cycle" in j.judge(frame(12, 5.0), now=0.02)  # 4.9 s in one cycle
    assert "not a finite number" in j.judge(frame(12, 0.12, AngleY=float("nan")), now=0.02)
    assert "not a finite number" in j.judge(frame(12, 0.12, AngleY=float("inf")), now=0.02)
    assert "not a cycle number" in j.judge({"cycle": "12", "time": 0.12, "values": {}}, now=0.02)
    assert "not a cycle number" in j.judge({"cycle": True, "time": 0.12, "values": {}}, now=0.02)
    assert "not a DCM time" in j.judge(frame(12, float("nan")), now=0.02)
    assert j.refused == 8 and "DCM time" in j.last_refusal
    assert j.judge(frame(12, 0.12), now=0.02) is None  # the real stream goes on, untouched
    assert j.last[:2] == (12, 0.12)
    # a LoLA-paced DCM catching up on buffered frames: cycles 0.75 ms apart are believed
    assert [j.judge(frame(13 + n, 0.13 + n * 0.00075), now=0.13) for n in range(4)] == [None] * 4
    assert "ms a cycle" in j.judge(frame(10 ** 6, 0.14), now=0.14)  # not a cycle count far ahead


def test_the_judge_lets_a_stalled_dcm_go_on_and_follows_a_restarted_one():
    from zenoqi.shared_memory.frame import FrameJudge
    j = FrameJudge(resync_after=25)
    assert j.judge(frame(100, 1.0), now=0.0) is None
    # stopped for 3 s: its next frame is 300 cycles and 3 s on, after as long a wait
    assert j.judge(frame(400, 4.0), now=3.0) is None
    # restarted with no memory of its clock: cycles from 0; followed once 25 frames agree
    verdicts = [j.judge(frame(c, c * 0.01), now=3.0 + c * 0.01) for c in range(1, 27)]
    assert all("goes back" in v for v in verdicts[:24]) and verdicts[24] is None and verdicts[25] is None
    assert j.last[:2] == (26, 0.26)
    # under the sim clock a restarted DCM's ticks come one an ack timeout: followed after 3 and a quiet second
    j3 = FrameJudge()
    assert j3.judge(frame(500, 5.0), now=0.0) is None
    assert [j3.judge(frame(c, c * 0.01), now=5.0 * c) is None for c in (1, 2, 3, 4)] == [False, False, True, True]
    # one forged frame between real ones never starts a new clock: the run of refusals is broken
    j2 = FrameJudge(resync_after=3)
    assert j2.judge(frame(1, 0.01), now=0.0) is None
    for c in range(2, 10):
        assert j2.judge(frame(c, c * 0.01), now=c * 0.01) is None
        assert j2.judge(frame(10 ** 6 + c * 7, 1e4 + c), now=c * 0.01) is not None


def test_a_frame_as_a_map_must_hold_the_schema_keys(values):
    reader = FrameReader()
    with pytest.raises(FrameError, match="no schema known yet"):
        reader.read({"cycle": 1, "time": 0.01, "values": {"AngleY": 1.4}})
    schema = Schema.of(values)
    reader.add(schema)
    reader.read(pack_frame(1, 0.01, values, schema))
    with pytest.raises(FrameError, match=f"lacks {len(values) - 1} of the schema's {len(values)} keys"):
        reader.read({"cycle": 2, "time": 0.02, "values": {next(iter(values)): 1.4}})
    assert reader.read({"cycle": 2, "time": 0.02, "values": dict(values)})["values"] == values


def test_a_forged_frame_stalls_no_cycle_through_the_processes(tmp_path):
    """Frames a billion cycles ahead, going back, or holding a NaN, put on the sensor topic of a
    sim-clock stack: ALMotion and ALRobotPose refuse and count them, their cycles go on (a
    setAngles still moves the head), and the DCM's time keeps its pace."""
    from zenoqi.shared_memory.frame import follow_schemas
    with running_stack(tmp_path, ["ALMemory", "DCM", "ALRobotPose", "ALMotion"], clock="sim",
                       service_configs={n: {"stats_every_s": 0.2} for n in ("ALMotion", "ALRobotPose")}) as (stack, _):
        z = stack.client_zenoh().open()
        reader, got = FrameReader(), []
        subs = [follow_schemas(z, "nao/DCM/schema", reader),
                z.declare_subscriber("nao/DCM/sensors", lambda smp: got.append(decode(smp.payload.to_bytes())))]
        s = Session(stack.client_zenoh().open(), timeout=10.0)
        try:
            motion, mem, dcm = s.service("ALMotion"), s.service("ALMemory"), s.service("DCM")
            def readable() -> bool:
                try:
                    return bool(got) and reader.read(got[-1]) is not None
                except UnknownSchema:
                    return False
            assert wait_for(readable, 10.0)
            real = reader.read(got[-1])
            schema, c, t = reader.latest, real["cycle"], real["time"]
            nan = dict(real["values"], **{next(iter(real["values"])): float("nan")})
            for f in (
                pack_frame(10**9, 1e7, real["values"], schema),
                pack_frame(max(c - 50, 0), t - 0.5, real["values"], schema),
                pack_frame(c + 1, t + 0.01, nan, schema),
            ):
                z.put("nao/DCM/sensors", encode(f))
            motion.setStiffnesses("Head", 1.0)
            t0 = dcm.getTime()
            motion.setAngles("HeadYaw", 0.4, 0.3)
            assert wait_for(lambda: abs(motion.getAngles("HeadYaw", True)[0] - 0.4) < 0.05, 30.0), (
                "the head never moved"
            )
            assert dcm.getTime() - t0 < 10_000  # the DCM's ms: nothing waited a billion cycles
            for svc in ("ALMotion", "ALRobotPose"):
                assert wait_for(lambda svc=svc: (mem.getData(f"{svc}/CycleStats/FramesRefused") or 0) >= 2, 10.0), svc
            assert mem.getData("ALMemory/FramesRefused") >= 2
            listed = cli("services", stack=tmp_path / "stack.yaml").stdout  # and a person is told
            motion = next(ln for ln in listed.splitlines() if ln.startswith("ALMotion"))
            assert "sensor frames refused (last:" in motion, listed
        finally:
            for sub in subs:
                sub.undeclare()
            s.close()
            z.close()


def test_a_dcm_restarted_on_its_own_zero_is_followed_and_no_cycle_stalls(tmp_path):
    """The DCM and ALMemory killed, ALMemory back empty, the DCM started again: its time
    starts from 0, behind what ALMotion last saw. ALMotion's frame judge follows the new clock
    and so do its sim clock and its schedule (before, the cycle waited for the old clock's
    next deadline for good while the new frames came): the head still moves, and the restart
    of the schedule is counted."""
    with running_stack(tmp_path, ["ALMemory", "DCM", "ALMotion"], clock="sim",
                       service_configs={"ALMotion": {"stats_every_s": 0.2}}) as (stack, sup):
        s = Session(stack.client_zenoh().open(), timeout=10.0)
        try:
            motion, mem, dcm = s.service("ALMotion"), s.service("ALMemory"), s.service("DCM")
            assert wait_for(lambda: dcm.getTime() > 3000, 30.0)  # well past what the new clock starts from
            sup.kill("DCM")
            sup.kill("ALMemory")  # no persistence: it comes back empty, with no record of the clock
            sup.respawn("ALMemory")
            sup.wait_alive(["ALMemory"], 60)
            sup.respawn("DCM")
            assert wait_for(lambda: 0 < (dcm.getTime() or 0) < 3000, 30.0)  # the new DCM, from 0
            assert wait_for(lambda: mem.getData(K.MOTION_SAFE_STATE) == "", 30.0), (
                f"ALMotion's cycle is stalled: still in the safe state ({mem.getData(K.MOTION_SAFE_STATE)})"
            )
            motion.setStiffnesses("Head", 1.0)
            motion.setAngles("HeadYaw", 0.4, 0.3)
            assert wait_for(lambda: abs(motion.getAngles("HeadYaw", True)[0] - 0.4) < 0.05, 30.0), (
                "the head never moved: ALMotion's cycle is stalled"
            )
            assert wait_for(lambda: (mem.getData("ALMotion/CycleStats/ClockRestarts") or 0) >= 1, 10.0)
        finally:
            s.close()


def test_the_schema_cache_keeps_a_few_and_never_the_dcms_own_out():
    """Anyone may put a schema (content-addressed: a forged one misreads no frame); a reader keeps
    the few used or added last, and the one the DCM's frames use stays."""
    reader = FrameReader()
    own = Schema.of({"a": 1.0, "b": 2.0})
    reader.add(own)
    reader.read(pack_frame(1, 0.01, {"a": 1.0, "b": 2.0}, own))  # in use
    for i in range(100):
        reader.add(Schema.of({f"forged{i}/{j}": 0.0 for j in range(30)}))
    assert len(reader._schemas) == reader.max_schemas
    assert reader.read(pack_frame(2, 0.02, {"a": 1.5, "b": 2.5}, own))["values"] == {"a": 1.5, "b": 2.5}


def test_a_client_takes_no_frame_or_event_put_on_a_wildcard_over_its_key(tmp_path):
    """The services refused samples on a wildcard over their keys; the client's subscribers
    (Session.subscribe: the view's live source, the bench rig, users' scripts) and its event
    callbacks took them. Forged frames on nao/*/sensors and nao/DCM/sens$*, and an event on a
    wildcard over its name, reach none of them; the real ones still come."""
    with running_stack(tmp_path, ["ALMemory", "DCM"], clock="wall") as (stack, _):
        s = Session(stack.client_zenoh().open(), timeout=10.0)
        forger = stack.client_zenoh().open()
        try:
            frames: list[dict] = []
            heard: list = []
            sub = s.subscribe(s.keys.sensors(), lambda _k, f: frames.append(f))
            mem = s.service("ALMemory")
            mem.subscribeToEvent("forge/ev", lambda k, v, m: heard.append(v))
            assert wait_for(lambda: len(frames) > 5, 20.0)
            reader = s._frames
            assert reader is not None and reader.latest is not None
            real = frames[-1]
            for i in range(50):
                forged = encode(pack_frame(10**9 + i, 1e7 + i, real["values"], reader.latest))
                forger.put("nao/*/sensors", forged)
                forger.put("nao/DCM/sens$*", forged)
            forger.put("nao/ALMemory/event/forge/*", encode("forged"))
            forger.put("nao/ALMemory/event/**", encode("forged"))
            mem.raiseEvent("forge/ev", "real")
            assert wait_for(lambda: "real" in heard, 10.0)
            n = len(frames)
            assert wait_for(lambda: len(frames) > n + 5, 10.0)  # real frames still come
            assert not [f for f in frames if f["cycle"] >= 10**9], "a forged frame was taken"
            assert heard == ["real"]
            sub.undeclare()
        finally:
            forger.close()
            s.close()
