"""Recorder and replay backend: record-then-replay reproduces the same frames."""
import time

import pytest
from conftest import write_stack

from zenoqi.robot_sim.sim import NaoSim
from zenoqi.services.dcm.backends import BackendError, create
from zenoqi.services.dcm.recorder import Recorder, read_commands, read_frames
from zenoqi.services.runtime.config import StackConfig, load_model
from zenoqi.services.runtime.launcher import Supervisor
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.client import Session


def test_recorder_then_replay_backend_gives_back_every_frame(tmp_path):
    sim = NaoSim(seed=3)
    sim.set_posture("StandInit", settle=0.2)
    rec = Recorder(tmp_path / "log.mcap")
    recorded = []
    for k in range(30):
        v = sim.read_sensors()
        recorded.append(v)
        rec.frame(k, k * 0.01, v)
        sim.step(0.01)
    rec.command(0.1, ["HeadYaw/Position/Actuator/Value", "ClearAll", [[0.2, 300.0]]])
    rec.close()
    assert [f["cycle"] for f in read_frames(tmp_path / "log.mcap")] == list(range(30))
    assert read_commands(tmp_path / "log.mcap")[0]["command"][0] == "HeadYaw/Position/Actuator/Value"
    b = create("replay")
    b.configure({"path": str(tmp_path / "log.mcap")})
    b.activate()
    for k in range(30):
        assert b.read() == recorded[k]
        b.write({"HeadYaw": 0.1}, {"HeadYaw": 1.0})  # accepted, moves nothing
        if k < 29:
            b.step(0.01)
    with pytest.raises(BackendError, match="end of log after 30 frames"):
        b.step(0.01)
    b.configure({"path": str(tmp_path / "log.mcap"), "loop": True})
    b.activate()
    for _ in range(30):
        b.step(0.01)
    assert b.read() == recorded[0]


def test_replay_bad_params(tmp_path):
    b = create("replay")
    with pytest.raises(ValueError, match="no log file"):
        b.configure({"path": str(tmp_path / "missing.mcap")})
    with pytest.raises(ValueError, match="path: Field required"):
        b.configure({})
    (tmp_path / "junk.mcap").write_bytes(b"not an mcap file")
    b.configure({"path": str(tmp_path / "junk.mcap")})
    with pytest.raises(BackendError, match="cannot read"):
        b.activate()


def _run_stack(tmp, dcm_cfg, seconds_sim, action=None):
    path = write_stack(tmp, ["ALMemory", "DCM"], service_configs={"DCM": dcm_cfg})
    sup = Supervisor(path, log_dir=tmp / "logs", restart=False)
    sup.start(wait_timeout=60)
    s = Session(load_model(path, StackConfig).client_zenoh().open(), timeout=10)
    frames = {}
    sub = s.subscribe("nao/DCM/sensors", lambda _k, f: frames.setdefault(f["cycle"], f["values"]))
    try:
        dcm = s.service("DCM")
        if action:
            action(dcm)
        end = time.monotonic() + 20
        while (dcm.getTime() < seconds_sim * 1000 or len(frames) < 50) and time.monotonic() < end:
            time.sleep(0.02)
        status = dcm.getStatus()
    finally:
        sub.undeclare()
        s.close()
        sup.stop()
    return frames, status


def test_dcm_records_a_run_and_replays_it_through_the_processes(tmp_path):
    log = tmp_path / "run.mcap"
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    live, _ = _run_stack(tmp_path / "a", {"record": str(log)}, 1.0,
                         lambda dcm: dcm.set(["HeadYaw/Position/Actuator/Value", "ClearAll", [[0.6, 500]]]))
    recorded = list(read_frames(log))
    assert len(recorded) >= 100
    assert any(c["command"][0] == "HeadYaw/Position/Actuator/Value" for c in read_commands(log))
    replayed, status = _run_stack(
        tmp_path / "b", {"backend": "replay", "backend_params": {"path": str(log), "loop": True}}, 0.8
    )
    assert status["backend"] == "replay" and status["status"] == "ok"
    # the sim clock runs the log as fast as the DCM can (no participants): with loop on, DCM
    # cycle c is the recorded frame c mod N, whichever window the subscriber caught
    assert len(replayed) >= 20
    n = len(recorded)
    for c, values in replayed.items():
        assert values == recorded[c % n]["values"], f"replayed cycle {c} differs from recorded frame {c % n}"
    key = K.joint_position_sensor("HeadYaw")
    assert max(f["values"][key] for f in recorded) > 0.3  # the commanded motion is in the log
