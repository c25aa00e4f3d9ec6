"""LoLA backend: the protocol, the backend against a fake LoLA process, and DCM + ALMemory on it."""
import contextlib
import json
import subprocess
import sys
import time
from pathlib import Path

import fake_lola
import msgpack
import pytest
from conftest import wait_for, write_stack

from zenoqi.robot_sim.description import lola as P
from zenoqi.services.dcm.backends import BackendError, create
from zenoqi.services.runtime.config import StackConfig, load_model
from zenoqi.services.runtime.launcher import Supervisor
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.client import Session

FAKE = Path(__file__).with_name("fake_lola.py")


def full_frame(**over):
    f = fake_lola.Robot().frame(["a", "b", "c", "d"])
    f.update(over)
    return f


def test_normalise_reads_fields_by_name_and_names_a_bad_field():
    raw = msgpack.unpackb(fake_lola.pack(full_frame()), raw=True)
    assert all(isinstance(k, bytes) for k in raw)  # old spec: keys come back as raw bytes
    frame = P.normalise(dict(reversed(list(raw.items()))))  # order must not matter
    v = P.to_naoqi(frame, {})
    for i, j in enumerate(fake_lola.JOINTS):
        assert v[K.joint_position_sensor(j)] == pytest.approx(fake_lola.START[i], abs=1e-6)
    assert v[K.joint_position_sensor("RHipYawPitch")] == v[K.joint_position_sensor("LHipYawPitch")]
    assert v[K.inertial("AccelerometerZ")] == pytest.approx(-9.8, abs=1e-5)
    assert v[K.fsr_total("LFoot")] == pytest.approx(2.6, abs=1e-5)
    assert v[K.touch("RHand/Touch/Right")] == 1.0 and v[K.touch("ChestBoard/Button")] == 0.0
    assert v[K.BATTERY_CHARGE] == pytest.approx(0.87, abs=1e-6) and v[K.SONAR_RIGHT] == pytest.approx(2.5)
    # the loads are symmetric left-right: the centre of pressure is near the foot axis
    assert abs(v[K.fsr_cop("LFoot", "Y")]) < 0.05
    with pytest.raises(P.ProtocolError, match="'FSR': 8 values expected"):
        P.normalise({b"FSR": [0.0] * 7, **{k.encode(): v for k, v in full_frame().items() if k != "FSR"}})
    with pytest.raises(P.ProtocolError, match=r"lacks field\(s\) \['Gyroscope'\]"):
        P.normalise({k: v for k, v in full_frame().items() if k != "Gyroscope"})
    with pytest.raises(P.ProtocolError, match="must be a map"):
        P.normalise([1, 2])
    flipped = P.to_naoqi(frame, {}, acc_signs=(1.0, -1.0, -1.0))
    assert flipped[K.inertial("AccelerometerZ")] == pytest.approx(9.8, abs=1e-5)


def test_command_map_is_old_spec_float32_in_lola_order():
    cmd = P.command_map({"HeadPitch": 0.25, "RHand": 0.5}, {"HeadPitch": 1.0},
                        {K.led("ChestBoard/Led/Green"): 1.0})
    data = P.pack(cmd)
    assert fake_lola.check_reply(data, msgpack.unpackb(data, raw=True)) is None
    back = msgpack.unpackb(data, raw=False)
    assert back["Position"][fake_lola.JOINTS.index("HeadPitch")] == 0.25
    assert back["Position"][fake_lola.JOINTS.index("RHand")] == 0.5
    assert back["Stiffness"][fake_lola.JOINTS.index("HeadPitch")] == 1.0
    assert back["Chest"] == [0.0, 1.0, 0.0]
    assert 700 < len(data) < 1000  # "about 800 bytes"
    assert fake_lola.check_reply(msgpack.packb(cmd), cmd) is not None  # float64 is caught


@pytest.fixture
def peer(tmp_path):
    procs = []

    def start(*extra):
        sock, stats = tmp_path / f"robocup{len(procs)}", tmp_path / f"stats{len(procs)}.json"
        p = subprocess.Popen([sys.executable, str(FAKE), "--socket", str(sock), "--stats", str(stats), *extra])
        procs.append(p)
        end = time.monotonic() + 10
        while not stats.exists() and time.monotonic() < end:
            time.sleep(0.02)
        return sock, stats, p

    yield start
    for p in procs:
        p.terminate()
        p.wait(5)


def read_stats(path):
    return json.loads(Path(path).read_text())


def wait(pred, timeout=10.0):
    return wait_for(pred, timeout)


def test_backend_against_the_fake_lola(peer):
    sock, stats_path, proc = peer()
    b = create("lola")
    b.configure({"socket": str(sock), "connect_timeout_s": 5})
    b.activate()
    try:
        v = b.read()
        assert v[K.joint_position_sensor("LKneePitch")] == pytest.approx(fake_lola.START[10], abs=1e-6)
        assert b.stats()["robot_config"][0] == "P0000074A05S93P00001"
        b.write({"LKneePitch": 1.0, "HeadYaw": -0.4}, {"LKneePitch": 0.8, "HeadYaw": 0.0})
        b.write_leds({K.led("Face/Led/Blue/Left/0Deg"): 0.5})
        assert wait(lambda: b.read()[K.joint_position_sensor("LKneePitch")] > 0.95)
        assert b.read()[K.joint_position_sensor("HeadYaw")] == pytest.approx(fake_lola.START[0], abs=1e-6)  # limp
        time.sleep(0.3)
        s = read_stats(stats_path)
        assert s["frame_bytes"][0] == 896 and set(s["frame_bytes"]) == {896}
        assert s["violations"] == [] and s["extra_replies"] == 0
        assert s["replies"] >= s["frames"] - 1 > 20  # one command map per frame
        assert s["last_command"]["LKneePitch"] == pytest.approx([1.0, 0.8], abs=1e-6)
        assert s["last_command"]["HeadYaw"][0] == pytest.approx(-0.4, abs=1e-6)
        assert s["leds"]["LEye"][16] == 0.5  # planar RGB: blue starts at 16
        assert b.stats()["frames"] >= s["frames"] - 1
        # the robot goes away: a clear error, not a hang or stale values
        proc.terminate()
        proc.wait(5)
        assert wait(lambda: _raises(b.read), timeout=2.0)
        with pytest.raises(BackendError, match="closed the socket|no frame from LoLA"):
            b.read()
    finally:
        b.deactivate()


def _raises(f):
    try:
        f()
    except BackendError:
        return True
    return False


def test_lola_errors_are_clear(peer, tmp_path):
    b = create("lola")
    with pytest.raises(ValueError, match="accelerometer_signs must be three of 1 or -1"):
        b.configure({"accelerometer_signs": [1, 2, 1]})
    with pytest.raises(ValueError, match="lola backend: sockett: Extra inputs"):
        b.configure({"sockett": "/tmp/x"})
    b.configure({"socket": str(tmp_path / "nothing"), "connect_timeout_s": 0.2})
    with pytest.raises(BackendError, match="cannot connect to .*nothing"):
        b.activate()
    sock, _, _ = peer("--garble-at", "5")
    b.configure({"socket": str(sock)})
    b.activate()
    assert wait(lambda: _raises(b.read), timeout=3.0)
    with pytest.raises(BackendError, match=r"bad frame: LoLA frame lacks field\(s\)"):
        b.read()
    b.deactivate()


def test_lola_needs_the_wall_clock(tmp_path):
    from zenoqi.services.dcm.service import DCM, DCMConfig
    with pytest.raises(ValueError, match="clock: wall"):
        DCM(DCMConfig(backend="lola"), StackConfig(clock="sim"))


@contextlib.contextmanager
def lola_stack(sock, tmp_path):
    """ALMemory and a DCM on the lola backend at ``sock``, as processes; yields a session."""
    path = write_stack(tmp_path, ["ALMemory", "DCM"], clock="wall",
                       service_configs={"DCM": {"backend": "lola", "backend_params": {"socket": str(sock)}}})
    sup = Supervisor(path, log_dir=tmp_path / "logs", restart=False)
    sup.start(wait_timeout=60)
    s = Session(load_model(path, StackConfig).client_zenoh().open(), timeout=10)
    try:
        yield s
    finally:
        s.close()
        sup.stop()


def test_dcm_and_almemory_processes_on_the_fake_lola(peer, tmp_path):
    sock, stats_path, proc = peer()
    with lola_stack(sock, tmp_path) as s:
        dcm, mem = s.service("DCM"), s.service("ALMemory")
        errors = []
        mem.subscriber("DCM/BackendError").signal.connect(errors.append)
        key = K.joint_position_sensor("HeadPitch")
        assert wait(lambda: _get(mem, key) is not None)
        assert mem.getData(key) == pytest.approx(fake_lola.START[1], abs=1e-6)
        t = dcm.getTime()
        dcm.set(["HeadPitch/Hardness/Actuator/Value", "ClearAll", [[1.0, t]]])
        dcm.set(["HeadPitch/Position/Actuator/Value", "ClearAll", [[-0.3, t + 400]]])
        dcm.set(["ChestBoard/Led/Red/Actuator/Value", "ClearAll", [[1.0, t + 100]]])
        assert wait(lambda: abs(_get(mem, key) + 0.3) < 0.01), _get(mem, key)
        assert dcm.getStatus()["backend_stats"]["replies"] > 30
        st = read_stats(stats_path)
        assert st["leds"]["Chest"][0] == 1.0 and st["violations"] == []
        proc.terminate()
        proc.wait(5)
        assert wait(lambda: str(_get(mem, "DCM/Status")).startswith("error"))
        assert "lola backend" in mem.getData("DCM/Status")
        assert wait(lambda: errors) and "lola backend" in errors[0]
        assert dcm.getStatus()["status"].startswith("error")  # up, answering, and saying why
        from zenoqi.shared_memory.errors import ZenoqiError
        with pytest.raises(ZenoqiError, match="error state .*command refused"):  # the safe state
            dcm.set(["HeadPitch/Position/Actuator/Value", "ClearAll", [[0.2, 0]]])


def test_the_dcm_recovers_when_lola_frames_come_back(peer, tmp_path):
    """A gap in LoLA's frames (the robot's side stopped for 0.5 s) puts the DCM in its error
    state; when the frames come back on the same socket it recovers by itself and says so,
    and takes commands again (before, one gap latched the error until a restart)."""
    import os
    import signal
    sock, _stats, proc = peer()
    with lola_stack(sock, tmp_path) as s:
        dcm, mem = s.service("DCM"), s.service("ALMemory")
        back = []
        mem.subscriber("DCM/BackendRecovered").signal.connect(back.append)
        assert wait(lambda: _get(mem, "DCM/Status") == "ok")
        os.kill(proc.pid, signal.SIGSTOP)
        try:
            assert wait(lambda: dcm.getStatus()["status"].startswith("error: lola backend: no frame"))
        finally:
            os.kill(proc.pid, signal.SIGCONT)
        assert wait(lambda: dcm.getStatus()["status"] == "ok")
        assert wait(lambda: back) and back[0].startswith("error: lola backend: no frame")
        t = dcm.getTime()
        dcm.set(["HeadPitch/Hardness/Actuator/Value", "ClearAll", [[1.0, t]]])  # taken again


def _get(mem, key):
    try:
        return mem.getData(key)
    except Exception:
        return None
