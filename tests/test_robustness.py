"""Robustness with real processes: a killed ALMemory comes back with its data, the fall
manager does without ALMemory, and missing sensor frames put ALMotion in its safe state."""
import os
import signal
import threading
import time

import pytest

from zenoqi.services.runtime.config import StackConfig, load_model
from zenoqi.services.runtime.launcher import Supervisor
from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.errors import MotionRefused, ZenoqiError


def until(pred, timeout=30.0, what="condition"):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        try:
            if pred():
                return
        except ZenoqiError:
            pass
        time.sleep(0.05)
    raise AssertionError(f"{what} not met in {timeout} s")


def test_sigkilled_almemory_is_restarted_with_its_data(tmp_path, stack_factory):
    db = tmp_path / "mem.msgpack"
    path = stack_factory(["ALMemory"], service_configs={"ALMemory": {"persist_path": str(db), "persist_every_s": 0.2}})
    sup = Supervisor(path, log_dir=tmp_path / "logs")
    sup.start(wait_timeout=30)
    s = Session(load_model(path, StackConfig).client_zenoh().open(), timeout=5)
    try:
        m = s.service("ALMemory")
        m.insertData("calibration/offset", [0.01, -0.02])
        until(lambda: db.exists() and db.stat().st_size > 0, 5, "a scheduled save")
        time.sleep(0.5)  # one more save after the insert
        pid = sup.pids()["ALMemory"]
        os.kill(pid, signal.SIGKILL)  # no shutdown save: only the scheduled one can help
        until(lambda: sup.pids()["ALMemory"] not in (None, pid), 20, "a restart")
        sup.wait_alive(["ALMemory"], 30)
        until(lambda: m.getData("calibration/offset") == [0.01, -0.02], 20, "the data back")
        assert "status -9" in sup.children["ALMemory"].history[0]
    finally:
        s.close()
        sup.stop()


@pytest.mark.parametrize("journal", [True, False])
def test_a_kill_inside_the_snapshot_period_loses_no_acknowledged_write(tmp_path, stack_factory, journal):
    db = tmp_path / "mem.msgpack"
    path = stack_factory(["ALMemory"], service_configs={"ALMemory": {
        "persist_path": str(db), "persist_every_s": 60.0, "journal": journal}})
    sup = Supervisor(path, log_dir=tmp_path / "logs")
    sup.start(wait_timeout=30)
    s = Session(load_model(path, StackConfig).client_zenoh().open(), timeout=5)
    try:
        m = s.service("ALMemory")
        for i in range(300):
            m.insertData(f"calib/k{i}", i)  # each returned: acknowledged
        m.insertListData([["calib/pair", [1, 2]], ["calib/k0", "again"]])
        m.removeData("calib/k1")
        m.raiseEvent("calib/done", 300)
        pid = sup.kill("ALMemory")  # well inside the 60 s snapshot period
        until(lambda: sup.pids()["ALMemory"] not in (None, pid), 20, "a restart")
        sup.wait_alive(["ALMemory"], 30)
        keys = m.getDataList("calib/")
        if not journal:  # what the journal is for: the snapshot alone had none of them
            assert keys == []
            return
        assert len(keys) == 301 and "calib/k1" not in keys  # 299 inserted and kept, the pair, the event
        assert m.getData("calib/k0") == "again" and m.getData("calib/k299") == 299
        assert m.getData("calib/pair") == [1, 2] and m.getData("calib/done") == 300
    finally:
        s.close()
        sup.stop()


@pytest.fixture
def four(tmp_path, stack_factory):
    def make(clock, motion=None):
        path = stack_factory(["ALMemory", "DCM", "ALRobotPose", "ALMotion"], clock=clock,
                             service_configs={"DCM": {"backend_params": {"posture": "StandInit", "stiffness": 1.0}},
                                              "ALMotion": motion or {}})
        sup = Supervisor(path, log_dir=tmp_path / "logs", restart=False)
        sup.start(wait_timeout=60)
        s = Session(load_model(path, StackConfig).client_zenoh().open(), timeout=10)
        made.append((s, sup))
        return s, sup
    made = []
    yield make
    for s, sup in made:
        s.close()
        sup.stop()


def test_fall_manager_works_with_almemory_dead(four):
    s, sup = four("sim")
    motion, dcm = s.service("ALMotion"), s.service("DCM")
    motion.wakeUp()
    cut, events = threading.Event(), []

    def on_act(_k, cmds):
        if isinstance(cmds, list) and any(isinstance(c, list) and c and c[0] == "LKneePitch/Hardness/Actuator/Value"
                                          and c[2][-1][0] == 0.0 for c in cmds):
            cut.set()
    subs = [s.subscribe("nao/DCM/actuators", on_act),
            s.subscribe("nao/ALMemory/event/ALMotion/RobotIsFalling", lambda _k, v: events.append(v))]
    try:
        os.kill(sup.pids()["ALMemory"], signal.SIGKILL)
        until(lambda: not s.is_alive("ALMemory"), 10, "ALMemory gone")
        dcm.injectFault("push", {"direction": 0, "impulse": 6.0})
        assert cut.wait(20), "no leg stiffness cut with ALMemory down"
        until(lambda: events, 5, "RobotIsFalling raised")
        assert events[0]["sector"] == "Forward"
        assert motion.getFallManagerState()["state"] in ("Falling", "Fallen")
    finally:
        for sub in subs:
            sub.undeclare()


def test_lost_sensor_frames_put_almotion_in_its_safe_state_and_back(four):
    s, _ = four("wall")
    motion, dcm, mem = s.service("ALMotion"), s.service("DCM"), s.service("ALMemory")
    lost, back = [], []
    mem.subscriber("ALMotion/SensorFramesLost").signal.connect(lost.append)
    mem.subscriber("ALMotion/SensorFramesResumed").signal.connect(back.append)
    until(lambda: motion.getAngles("HeadYaw", True) is not None, 20, "ALMotion has frames")
    motion.setStiffnesses("Head", 1.0)
    dcm.injectFault("drop_frames", {"count": 60})  # 600 ms without a frame
    until(lambda: mem.getData("ALMotion/SafeState").startswith("no sensor frame"), 5, "the safe state")
    with pytest.raises(MotionRefused, match="safe state: no sensor frame from the DCM"):
        motion.setAngles("HeadYaw", 0.3, 0.2)
    until(lambda: mem.getData("ALMotion/SafeState") == "", 5, "frames back")
    until(lambda: lost and back, 5, "both events delivered")  # events come asynchronously
    assert lost[0]["gap_ms"] > 100 and back == [True]
    motion.setAngles("HeadYaw", 0.3, 0.2)  # moves again
    until(lambda: abs(motion.getAngles("HeadYaw", True)[0] - 0.3) < 0.05, 10, "HeadYaw moved")


def test_the_safe_state_ends_a_walk_and_says_so(four):
    """Frames lost mid-walk: the walk ends, moveTo returns False, ALMotion/MoveFailed says why
    and ALMotion/Walk/Active goes False (before, moveTo returned True with the key left True)."""
    s, _ = four("wall")
    motion, dcm, mem = s.service("ALMotion"), s.service("DCM"), s.service("ALMemory")
    failed = []
    mem.subscriber("ALMotion/MoveFailed").signal.connect(failed.append)
    dcm.injectFault("posture", {"name": "StandInit"})
    until(lambda: motion.getFallManagerState()["state"] == "Monitoring"
          and s.service("ALRobotPose").getActualPoseAndTime()[0] == "Stand", 20, "standing")
    motion.wakeUp()
    task = motion.post.moveTo(1.0, 0.0, 0.0)
    until(lambda: motion.moveIsActive(), 10, "walking")
    dcm.injectFault("drop_frames", {"count": 60})
    assert motion.wait(task, 30000) is False and motion.result(task) is False  # NAOqi's: False, it returned
    until(lambda: failed, 5, "MoveFailed")
    assert failed[0][0].startswith("safe state: no sensor frame")
    until(lambda: mem.getData("ALMotion/Walk/Active") is False, 5, "the walk key cleared")
