"""DCM: backends, aliases, faults, and DCM + ALMemory as processes moving a simulated joint."""
import time

import pytest

from zenoqi.services.dcm.backends import create
from zenoqi.services.dcm.service import DCM, DCMConfig
from zenoqi.services.runtime.config import StackConfig, load_model
from zenoqi.services.runtime.launcher import Supervisor
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.errors import BadArgumentsError


def offline_dcm(backend="mock"):
    """A DCM object with no Zenoh: its pure command path."""
    return DCM(DCMConfig(backend=backend), StackConfig())


def prime(dcm):
    from zenoqi.services.dcm.commands import Timeline
    from zenoqi.shared_memory import keys as K
    for j in K.MOTOR_JOINTS:
        dcm.timelines[K.joint_position_actuator(j)] = Timeline(0.0)
        dcm.timelines[K.joint_hardness_actuator(j)] = Timeline(0.0)


def test_mock_backend_mirrors_commands():
    b = create("mock")
    b.configure({})
    b.activate()
    b.write({"HeadYaw": 0.3, "LHipYawPitch": -0.2}, {"HeadYaw": 1.0})
    r = b.read()
    assert r[K.joint_position_sensor("HeadYaw")] == 0.3
    assert r[K.joint_position_sensor("RHipYawPitch")] == -0.2
    assert r[K.joint_hardness_actuator("HeadYaw")] == 1.0


def test_unknown_backend_and_params():
    with pytest.raises(ValueError, match="unknown DCM backend 'nao5'"):
        create("nao5")
    b = create("mujoco")
    with pytest.raises(ValueError, match="posture"):
        b.configure({"posture": "Handstand"})
    with pytest.raises(ValueError, match="seeed"):
        b.configure({"seeed": 1})


def test_set_clamps_and_rejects():
    dcm = offline_dcm()
    prime(dcm)
    notes = dcm.set(["HeadPitch/Position/Actuator/Value", "ClearAll", [[2.0, 100]]])
    assert notes and "clamped to 0.5149" in notes[0]
    assert dcm.timelines[K.joint_position_actuator("HeadPitch")].pending == [(100.0, 0.514872)]
    from zenoqi.services.dcm.commands import CommandError
    with pytest.raises(CommandError, match="unknown actuator 'Nose"):
        dcm.set(["Nose/Position/Actuator/Value", "ClearAll", [[0.0, 0]]])
    with pytest.raises(CommandError, match="update type"):
        dcm.set(["HeadYaw/Position/Actuator/Value", "Replace", [[0.0, 0]]])


def test_alias_forms():
    dcm = offline_dcm()
    prime(dcm)
    assert dcm.getPrefix() == "Device/SubDeviceList/"
    dcm.createAlias(["head", ["HeadYaw/Position/Actuator/Value", "HeadPitch/Position/Actuator/Value"]])
    dcm.setAlias(["head", "ClearAll", "time-separate", 0, [100, 200], [[0.1, 0.2], [0.3, 0.4]]])
    assert dcm.timelines[K.joint_position_actuator("HeadPitch")].pending == [(100.0, 0.3), (200.0, 0.4)]
    dcm.setAlias(["head", "ClearAll", "time-mixed", [[[0.5, 50]], [[-0.5, 60], [-0.6, 70]]]])
    assert dcm.timelines[K.joint_position_actuator("HeadYaw")].pending == [(50.0, 0.5)]
    assert len(dcm.timelines[K.joint_position_actuator("HeadPitch")].pending) == 2
    from zenoqi.services.dcm.commands import CommandError
    with pytest.raises(CommandError, match="2 values"):
        dcm.setAlias(["head", "ClearAll", "time-separate", 0, [1, 2], [[0.1], [0.2, 0.3]]])
    assert dcm.timelines[K.joint_position_actuator("HeadPitch")].pending[0] == (60.0, -0.5)  # untouched


def test_dcm_level_faults():
    with pytest.raises(BadArgumentsError, match="fault injection is off"):  # off unless configured
        offline_dcm().injectFault("drop_frames", {"count": 1})
    dcm = DCM(DCMConfig(backend="mock", fault_injection=True), StackConfig())
    dcm.injectFault("fsr_dropout", {"foot": "LFoot"})
    dcm.injectFault("drop_frames", {"count": 1})
    v = {K.fsr("LFoot", p): 1.0 for p in K.FSR_POINTS}
    assert dcm.faults.apply(v) is False and v[K.fsr_total("LFoot")] == 0.0
    assert dcm.faults.apply(dict(v)) is True
    with pytest.raises(BadArgumentsError, match="foot"):
        dcm.injectFault("fsr_dropout", {"foot": "Tail"})


@pytest.fixture
def stack(tmp_path, stack_factory):
    path = stack_factory(["ALMemory", "DCM"], clock="sim")
    sup = Supervisor(path, log_dir=tmp_path / "logs", restart=False)
    sup.start(wait_timeout=60)
    s = Session(load_model(path, StackConfig).client_zenoh().open(), timeout=10)
    try:
        yield s, sup
    finally:
        s.close()
        sup.stop()


def wait_value(mem, key, pred, timeout=20.0):
    end = time.monotonic() + timeout
    v = None
    while time.monotonic() < end:
        try:
            v = mem.getData(key)
            if pred(v):
                return v
        except Exception:
            pass
        time.sleep(0.05)
    raise AssertionError(f"{key} never satisfied the condition (last {v!r})")


def test_set_moves_simulated_joint_seen_through_almemory(stack):
    s, _ = stack
    dcm, mem = s.service("DCM"), s.service("ALMemory")
    key = K.joint_position_sensor("HeadYaw")
    wait_value(mem, key, lambda v: v is not None)
    t = dcm.getTime()
    dcm.set(["HeadYaw/Hardness/Actuator/Value", "ClearAll", [[1.0, t]]])
    # long enough that the poll sees the middle: with no participant the sim runs ~15x real time
    dcm.set(["HeadYaw/Position/Actuator/Value", "ClearAll", [[0.8, t + 20000]]])
    mid = wait_value(mem, key, lambda v: 0.2 < v < 0.6)  # passes through the interpolation
    final = wait_value(mem, key, lambda v: abs(v - 0.8) < 0.04)  # P servo: small steady error
    assert mid < final
    assert dcm.getTime() > t + 18000  # 0.76 is reached at 95% of the ramp
    assert mem.getData("DCM/Status") == "ok"
    assert mem.getData("DCM/CycleStats/Count") > 50


def test_bad_actuator_payload_keeps_dcm_up(stack):
    s, sup = stack
    s.z.put("nao/DCM/actuators", b"\xc1garbage")
    from zenoqi.shared_memory.codec import encode
    s.z.put("nao/DCM/actuators", encode(["Nose/Position/Actuator/Value", "ClearAll", [[0, 0]]]))
    mem = s.service("ALMemory")
    v = wait_value(mem, "DCM/LastError", lambda v: "Nose" in v)
    assert "unknown actuator" in v
    assert s.service("DCM").getStatus()["status"] == "ok"
    assert all(c.proc.poll() is None for c in sup.children.values())


def test_command_trace_stamps_arrival_and_backend_write(stack):
    s, _ = stack
    dcm = s.service("DCM")
    before = time.monotonic()
    dcm.set(["HeadYaw/Position/Actuator/Value", "ClearAll", [[0.1, 0]]])
    dcm.createAlias(["neck", ["HeadYaw/Position/Actuator/Value", "HeadPitch/Position/Actuator/Value"]])
    dcm.setAlias(["neck", "Merge", "time-separate", 0, [dcm.getTime(100)], [[0.2], [0.1]]])
    trace = wait_for_trace(dcm, 3)
    assert [k for k, _a, _w in trace] == ["HeadYaw/Position/Actuator/Value", "HeadYaw/Position/Actuator/Value",
                                          "HeadPitch/Position/Actuator/Value"]
    for _k, arrival, written in trace:
        assert before < arrival <= written < time.monotonic()  # one clock for every process
    from zenoqi.shared_memory.errors import ZenoqiError
    with pytest.raises(ZenoqiError, match="count must be an int in 1..1024"):
        dcm.getCommandTrace(0)


def wait_for_trace(dcm, n, timeout=10.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        trace = dcm.getCommandTrace(n)
        if len(trace) == n and all(w is not None for _k, _a, w in trace):
            return trace
        time.sleep(0.02)
    raise AssertionError(f"trace never complete: {trace}")


def test_a_posture_placement_settles_over_the_dcm_cycles_not_inside_the_call(stack):
    s, _ = stack
    dcm, frames = s.service("DCM"), []
    sub = s.subscribe("nao/DCM/sensors", lambda _k, f: frames.append(f["time"]))
    try:
        assert wait_for_frames(frames)
        start = frames[-1]
        dcm.injectFault("posture", {"name": "StandInit", "settle": 1.0})
        during = [t for t in frames if t > start]
        # the call returned once a second of DCM time had passed, every 10 ms cycle published
        assert during[-1] - start >= 0.99 and len(during) >= 95
        assert all(b - a < 0.0101 for a, b in zip(during, during[1:]))
        mem = s.service("ALMemory")
        knee = mem.getData(K.joint_position_sensor("LKneePitch"))
        assert abs(knee - 0.7) < 0.15  # StandInit's knees, held
        with pytest.raises(BadArgumentsError, match=r"settle must be a number in \[0, 10\], got 60"):
            dcm.injectFault("posture", {"name": "StandInit", "settle": 60})
    finally:
        sub.undeclare()


def wait_for_frames(frames, timeout=20.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end and not frames:
        time.sleep(0.02)
    return bool(frames)


def test_under_the_sim_clock_a_command_sent_before_the_ack_is_applied_in_the_next_cycle(tmp_path):
    """A sim participant (this test) answers each tick with a command, then its ack, as ALMotion
    sends the fall's cut and then acknowledges: the DCM applies every command in the cycle right
    after that tick, never later. The command and the ack come over one link in that order, and
    the DCM takes both on the thread that reads the link (with a Python thread per subscriber,
    the ack could be counted first and the command wait a cycle or more: seen under a flood)."""
    import zenoh
    from conftest import running_stack

    from zenoqi.services.dcm.recorder import read_commands
    from zenoqi.shared_memory.codec import decode, encode
    from zenoqi.shared_memory.zconf import Keys
    rec, n = tmp_path / "rec.mcap", 300
    with running_stack(tmp_path, ["DCM"], clock="sim", overrides={"sim_participants": ["Tester"]},
                       service_configs={"DCM": {"backend": "mock", "backend_params": {}, "record": str(rec),
                                                "watchdog": {"enabled": False}, "ack_timeout_s": 2.0,
                                                # it starts before this test's participant is up
                                                "wait_participants_s": 0.5}}) as (cfg, _):
        k = Keys(cfg.namespace)
        z = cfg.client_zenoh().open()
        try:
            token = z.liveliness().declare_token(k.alive("Tester"))
            ticks: dict[int, float] = {}
            done = __import__("threading").Event()

            def on_frame(sample):  # on Zenoh's thread, as fast as the DCM ticks
                f = decode(sample.payload.to_bytes())
                c = int(f["cycle"])
                if done.is_set():  # acked on, so that the DCM writes the last command before it stops
                    z.put(k.tick_done("Tester"), encode(c))
                    return
                if c in ticks:
                    return
                ticks[c] = float(f["time"])
                z.put(k.actuators(), encode(["HeadYaw/Position/Actuator/Value", "ClearAll", [[c * 1e-4, 0]]]),
                      priority=zenoh.Priority.REAL_TIME, express=True, congestion_control=zenoh.CongestionControl.BLOCK)
                z.put(k.tick_done("Tester"), encode(c))
                if len(ticks) >= n:
                    done.set()

            sub = z.declare_subscriber(k.sensors(), zenoh.handlers.Callback(on_frame, indirect=False))
            assert done.wait(60), f"only {len(ticks)} ticks"
            time.sleep(0.2)  # a few more ticks: the last command's cycle is recorded
            sub.undeclare()
            token.undeclare()
        finally:
            z.close()
    applied = {round(c["command"][2][0][0] * 1e4): c["time"] for c in read_commands(rec)
               if c["command"][0] == "HeadYaw/Position/Actuator/Value"}
    late = {
        c: round((applied[c] - t) * 1000)
        for c, t in ticks.items()
        if c in applied and abs(applied[c] - (t + 0.010)) > 1e-6
    }
    assert len(applied) >= n - 1 and not late, (
        f"{len(late)} of {len(ticks)} commands applied late (cycle: ms after its tick): {dict(list(late.items())[:10])}"
    )


def test_a_frame_that_is_not_finite_puts_the_dcm_in_its_error_state_until_the_backend_is_sound():
    """An unstable simulator (or a broken sensor) reads NaN: that frame is never published, the
    DCM says why in its status, and it is ok again only once a frame is finite (a reset)."""
    dcm = offline_dcm()
    dcm.backend.configure({})
    dcm.backend.activate()
    prime(dcm)
    sound = dcm.backend.read
    broken = {"on": True}

    def read():
        values = sound()
        if broken["on"]:
            values[K.inertial("AngleY")] = float("nan")
        return values
    dcm.backend.read = read
    dcm.step(0, 0.0)
    assert dcm.status.startswith("error") and "nan" in dcm.status and "AngleY" in dcm.status, dcm.status
    dcm.step(1, 0.01)
    assert dcm.status.startswith("error")  # still broken: not "recovered" each cycle
    broken["on"] = False
    dcm.step(2, 0.02)
    assert dcm.status == "ok"


def test_a_simulator_that_goes_unstable_is_the_dcms_error_state_until_the_robot_is_placed_again(tmp_path, monkeypatch):
    """MuJoCo resets a simulation whose velocities blow up and goes on from the model's rest
    pose: finite frames of a robot that jumped. The backend says so at that step and refuses to
    read until the robot is placed again, so the DCM stays in its error state (not "ok"),
    publishing nothing and taking no command, until then."""
    from zenoqi.services.dcm.backends.base import BackendError
    from zenoqi.services.dcm.commands import CommandError
    monkeypatch.chdir(tmp_path)  # MuJoCo writes its warning to MUJOCO_LOG.TXT in the working directory
    dcm = DCM(DCMConfig(backend="mujoco", backend_params={"posture": "StandInit", "settle_s": 0.2}), StackConfig())
    b = dcm.backend
    b.configure(dcm.config.backend_params)
    b.activate()
    prime(dcm)
    b.step(0.01)
    assert b.read()  # sound
    b.sim.d.qvel[6] = 1e12  # a joint's velocity blown up
    with pytest.raises(BackendError, match="simulator unstable: MuJoCo reset its state"):
        b.step(0.01)
    with pytest.raises(BackendError, match="place the simulated robot again"):
        b.read()  # finite again (MuJoCo's rest pose), but not a robot's
    dcm._set_status("error: simulator unstable")  # as the cycle sets it on that BackendError
    for c in (2, 3):
        dcm.step(c, c * 0.01)
        assert dcm.status.startswith("error")  # not recovered: no frame is read
    with pytest.raises(CommandError, match="error state"):
        dcm._apply(K.joint_position_actuator("HeadYaw"), "Merge", [(0.1, 0.0)], 0.0)
    dcm._inject("posture", {"name": "StandInit"})
    dcm.step(4, 0.04)
    assert dcm.status == "ok"


def test_inject_fault_is_refused_on_a_real_robot_whatever_the_config_says():
    """LoLA with no simulator's control channel is a real NAO: injectFault is refused by name,
    fault_injection on or not; the simulators (and a recording, a mock) take it."""
    dcm = DCM(DCMConfig(backend="lola", fault_injection=True), StackConfig())
    dcm.backend.configure({})
    assert not dcm.backend.simulated
    with pytest.raises(BadArgumentsError, match="the lola backend drives a real robot"):
        dcm.injectFault("push", {"direction": 0.0, "impulse": 1.0})
    dcm.backend.configure({"control_socket": "/tmp/nao.control"})
    assert dcm.backend.simulated  # the simulated NAO behind LoLA's socket
    for name in ("mujoco", "mock", "replay"):
        assert create(name).simulated, name
