"""``zenoqi sim lola``: the MuJoCo NAO behind LoLA's socket, and the whole stack closed-loop
through it (wall clock: LoLA runs on the robot's own 12 ms frames)."""
from __future__ import annotations

import math
import os
import signal
import socket
import sys
import threading
import time
from pathlib import Path

import msgpack
import pytest
from conftest import wait_for, write_stack

from zenoqi.robot_sim.description import lola as P
from zenoqi.robot_sim.lola_server import FRAME_BYTES, encode_frame, parse_command, sensor_fields
from zenoqi.robot_sim.sim import NaoSim
from zenoqi.services.bench.harness import SUPPORT_BODIES
from zenoqi.services.bench.lola import SimLolaProcess
from zenoqi.services.runtime.config import StackConfig, load_model
from zenoqi.services.runtime.launcher import Supervisor
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.client import Session

PY = sys.executable
#: the leg joints the fall reflex cuts at once (the pelvis, LHipYawPitch, follows 300 ms later)
LEGS = [j for j in K.MOTOR_JOINTS if j in K.CHAINS["LLeg"] + K.CHAINS["RLeg"] and j != "LHipYawPitch"]


def test_a_frame_is_896_bytes_of_every_lola_field_and_reads_back_as_the_simulator_saw_it():
    sim = NaoSim(seed=0)
    sim.set_posture("StandInit", settle=0.3)
    values = sim.read_sensors()
    raw = encode_frame(sensor_fields(values, [1.0] * 25), ["a", "b", "c", "d"])
    assert len(raw) == FRAME_BYTES
    frame = P.normalise(msgpack.unpackb(raw, raw=True, strict_map_key=False))
    assert set(frame) == set(P.SENSOR_FIELDS)  # every field, RobotConfig, Battery, Touch, Sonar, Status too
    back = P.to_naoqi(frame, {})
    for key in (K.joint_position_sensor("LKneePitch"), K.inertial("AngleY"), K.fsr("RFoot", "FrontLeft")):
        assert back[key] == pytest.approx(values[key], abs=1e-5)  # float32 on the wire


def test_a_command_map_is_checked_field_by_field():
    cmd = P.command_map({"HeadYaw": 0.3}, {"HeadYaw": 1.0}, {})
    pos, stiff, leds = parse_command(msgpack.unpackb(P.pack(cmd), raw=True))
    assert pos[0] == pytest.approx(0.3) and stiff[0] == 1.0 and set(leds) == set(K.LEDS)
    with pytest.raises(ValueError, match="'Position': 25 numbers"):
        parse_command({"Position": [0.0] * 24, "Stiffness": [0.0] * 25})
    with pytest.raises(ValueError, match="in \\[0, 1\\]"):
        parse_command({"Position": [0.0] * 25, "Stiffness": [2.0] * 25})


@pytest.fixture
def sim_lola(tmp_path):
    made = []

    def make(**kw):
        made.append(SimLolaProcess(tmp_path, **kw))
        return made[-1]
    yield make
    for s in made:
        if s.proc.poll() is None:
            s.close()


def test_a_client_that_goes_silent_leaves_the_robot_holding_its_last_command(sim_lola):
    robot = sim_lola()
    c = socket.socket(socket.AF_UNIX)
    c.connect(robot.socket)
    unpack = P.unpacker()
    frames = []
    target = {j: v for j, v in zip(K.MOTOR_JOINTS, [0.0] * 25)}
    target["HeadYaw"] = 0.5
    cmd = P.pack(P.command_map(target, {j: 1.0 for j in K.MOTOR_JOINTS}, {}))
    sizes = []
    while len(frames) < 40:  # answer 40 frames, as a client does
        data = c.recv(4096)
        unpack.feed(data)
        for raw in unpack:
            frames.append(P.normalise(raw))
            sizes.append(len(P.pack(raw)))
            c.sendall(cmd)
    time.sleep(0.6)  # then silence: 50 frames unanswered
    st = robot.ask(op="stats")
    assert st["commands"] >= 40 and st["late"] >= 40 and st["malformed"] == 0
    truth = robot.ask(op="truth")["truth"]
    assert truth["torso_pos"][2] > 0.28  # on its feet
    c.close()
    frame, end = None, time.monotonic() + 10
    while frame is None and time.monotonic() < end:  # a new client reads where the robot is
        c = socket.socket(socket.AF_UNIX)  # (turned away while the old one is not yet dropped)
        c.connect(robot.socket)
        c.settimeout(1.0)
        unpack = P.unpacker()
        try:
            while frame is None and (data := c.recv(4096)):
                unpack.feed(data)
                frame = next(iter(unpack), None)
        except OSError:
            pass
        c.close()
    assert frame is not None, "no frame for a new client"
    head = P.normalise(frame)["Position"][K.MOTOR_JOINTS.index("HeadYaw")]
    assert head == pytest.approx(0.5, abs=0.05)  # the last command, held through the silence
    log = robot.close()
    assert "frames sent" in log and "late replies" in log
    assert all(s == FRAME_BYTES for s in sizes[:5])


class LolaStack:
    """sim lola + the four services on the wall clock, the DCM on ``backend: lola``."""

    def __init__(self, tmp: Path, robot: SimLolaProcess) -> None:
        self.robot = robot
        path = write_stack(tmp, ["ALMemory", "DCM", "ALRobotPose", "ALMotion"], clock="wall", service_configs={
            "DCM": {"backend": "lola", "publish_truth": True, "record": None,
                    "backend_params": robot.backend_params()}})
        self.sup = Supervisor(path, log_dir=tmp / "logs", restart=False)
        self.sup.start(wait_timeout=60)
        self.s = Session(load_model(path, StackConfig).client_zenoh().open(), timeout=30)
        self.lock = threading.Lock()
        self.events: list[tuple[str, object]] = []
        self.legs_limp_at: float | None = None
        #: the reflex reaching the legs: their rolls are cut at once in every sector (a backward
        #: fall's knees, hips and ankles squat first and go limp 400 ms later)
        self.rolls_cut_at: float | None = None
        self.impact_at: float | None = None
        self.torso: list[float] = [0.0, 0.0, 1.0]
        self.now = self.yaw = 0.0
        self.subs = [
            self.s.subscribe("nao/ALMemory/event/**", lambda k, v: self.events.append((k.split("/event/", 1)[1], v))),
            self.s.subscribe("nao/DCM/sensors", self._frame),
            self.s.subscribe("nao/sim/truth", self._truth),
        ]

    def _frame(self, _k, f) -> None:
        self.now = f["time"]
        self.yaw = f["values"][K.inertial("AngleZ")]
        if self.legs_limp_at is None and max(f["values"][K.joint_hardness_actuator(j)] for j in LEGS) == 0.0:
            self.legs_limp_at = f["time"]
        if self.rolls_cut_at is None and max(f["values"][K.joint_hardness_actuator(j)]
                                             for j in ("LHipRoll", "RHipRoll", "LAnkleRoll", "RAnkleRoll")) == 0.0:
            self.rolls_cut_at = f["time"]

    def _truth(self, _k, gt) -> None:
        self.torso = gt["torso_pos"]
        touching = {b for b, f in gt["contacts"].items() if f > 1.0}
        if self.impact_at is None and touching - SUPPORT_BODIES and self.torso[2] < 0.25:
            self.impact_at = self.now

    def close(self) -> None:
        self.s.close()
        self.sup.stop()


def test_through_lola_the_robot_wakes_stands_walks_and_a_push_is_caught(sim_lola, tmp_path):
    robot = sim_lola(posture="Crouch")
    st = LolaStack(tmp_path, robot)
    try:
        motion, dcm = st.s.service("ALMotion"), st.s.service("DCM")
        assert dcm.getStatus()["backend"] == "lola"
        motion.wakeUp()
        assert motion.goToPosture("Stand", 0.8) is True
        x0 = st.torso[0]
        assert motion.moveTo(0.5, 0.0, 0.0) is True
        walked = st.torso[0] - x0
        assert walked > 0.4, f"walked {walked:.2f} m of 0.5 m"
        yaw0 = st.yaw
        assert motion.moveTo(0.0, 0.0, 1.0) is True  # a turn ends: LoLA has no yaw, the backend integrates it
        assert abs(st.yaw - yaw0 - 1.0) < 0.25, f"AngleZ turned {st.yaw - yaw0:.2f} rad of 1.0"
        assert [e for e, _ in st.events if e == "ALMotion/RobotIsFalling"] == []  # no false alarm walking
        st.legs_limp_at = st.rolls_cut_at = None
        # from the front, against the robot's heading (pushes are in the world's frame, clockwise)
        back = 180.0 - math.degrees(st.yaw)
        dcm.injectFault("push", {"direction": back, "impulse": 6.0})  # through the control channel
        assert wait_for(lambda: any(e == "robotHasFallen" for e, _ in st.events), 10)
        falling = [v for e, v in st.events if e == "ALMotion/RobotIsFalling"]
        assert len(falling) == 1 and falling[0]["sector"] == "Back"
        assert wait_for(lambda: st.impact_at is not None, 5)
        assert st.rolls_cut_at is not None and st.rolls_cut_at < st.impact_at, (
            "the reflex reached the legs after impact"
        )
        assert wait_for(lambda: st.legs_limp_at is not None, 5), "the legs never went limp"
        stats = dcm.getStatus()["backend_stats"]
        assert (
            stats["frames"] > 500 and stats["frames"] - 1 <= stats["replies"] <= stats["frames"]
        )  # one may be in flight
    finally:
        st.close()
    log = robot.close()
    assert "commands received" in log


def test_the_dcm_goes_to_its_error_state_when_the_robot_stops_and_comes_back(sim_lola, tmp_path):
    robot = sim_lola()
    st = LolaStack(tmp_path, robot)
    try:
        os.kill(robot.proc.pid, signal.SIGSTOP)  # the robot's frames stop
        try:
            assert wait_for(lambda: any(e == "DCM/BackendError" for e, _ in st.events), 5)
        finally:
            os.kill(robot.proc.pid, signal.SIGCONT)
        assert wait_for(lambda: any(e == "DCM/BackendRecovered" for e, _ in st.events), 5)
        assert st.s.service("DCM").getStatus()["status"] == "ok"
    finally:
        st.close()
