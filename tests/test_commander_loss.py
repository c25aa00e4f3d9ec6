"""ALMotion dies mid-motion (SIGKILL), through the four real processes on the sim clock: the
DCM's watchdog takes the joints within two cycles and says so, a client blocked in moveTo is
told at once, and a restarted ALMotion reports the state the robot is really in."""
import os
import signal
import threading
import time

import pytest
from conftest import wait_for, write_stack

from zenoqi.robot_sim.description.geometry import trunk_tilt
from zenoqi.services.runtime.config import StackConfig, load_model
from zenoqi.services.runtime.launcher import Supervisor
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.errors import ServiceLostError

LEGS = [j for j in K.MOTOR_JOINTS if j in K.CHAINS["LLeg"] + K.CHAINS["RLeg"]]


class Watch:
    """The four processes (no restart by the launcher: the test respawns), a session, and what
    the robot said: sensor frames and events."""

    def __init__(self, tmp_path, dcm: dict | None = None, others: dict | None = None, clock: str = "sim") -> None:
        path = write_stack(tmp_path, ["ALMemory", "DCM", "ALRobotPose", "ALMotion"], clock=clock, service_configs={
            "DCM": {"backend_params": {"posture": "StandInit", "stiffness": 1.0}, **(dcm or {})}, **(others or {})})
        self.sup = Supervisor(path, log_dir=tmp_path / "logs", restart=False)
        self.sup.start(wait_timeout=60)
        self.s = Session(load_model(path, StackConfig).client_zenoh().open(), timeout=15)
        self.frames: list[dict] = []
        self.events: list[tuple[str, object]] = []
        self.subs = [self.s.subscribe("nao/DCM/sensors", lambda _k, f: self.frames.append(f)),
                     self.s.subscribe("nao/ALMemory/event/**",
                                      lambda k, v: self.events.append((k.split("/event/", 1)[1], v)))]
        self.motion, self.dcm, self.memory = (
            self.s.service("ALMotion"),
            self.s.service("DCM"),
            self.s.service("ALMemory"),
        )

    def close(self) -> None:
        self.s.close()
        self.sup.stop()

    def now(self) -> float:
        return self.frames[-1]["time"] if self.frames else 0.0

    def sim_sleep(self, seconds: float) -> None:
        end = self.now() + seconds
        assert wait_for(lambda: self.now() >= end, 60), "sim time stands still"

    def event(self, name: str, timeout: float = 20.0):
        assert wait_for(lambda: any(e == name for e, _ in self.events), timeout), \
            f"no {name}; events: {[e for e, _ in self.events]}"
        return [v for e, v in self.events if e == name]

    def frame_at(self, t: float) -> dict:
        return next(f["values"] for f in self.frames if f["time"] >= t - 1e-6)

    def respawn_motion(self) -> None:
        self.sup.respawn("ALMotion")
        self.sup.wait_alive(["ALMotion"], 60)


@pytest.fixture
def watch(tmp_path):
    made = []

    def make(**kw):
        made.append(Watch(tmp_path, **kw))
        return made[-1]
    yield make
    for w in made:
        w.close()


def test_almotion_killed_mid_walk_the_dcm_crouches_the_robot_and_the_caller_is_told(watch):
    w = watch()
    w.motion.wakeUp()
    result: dict = {}

    def walk():
        try:
            result["value"] = w.motion.moveTo(1.0, 0.0, 0.0)
        except Exception as exc:  # noqa: BLE001 - what the caller gets is the point
            result["error"], result["at"] = exc, time.monotonic()
    caller = threading.Thread(target=walk)
    caller.start()
    w.sim_sleep(3.0)
    assert w.memory.getData(K.WALK_ACTIVE) is True
    killed = time.monotonic()
    w.sup.kill("ALMotion")
    caller.join(10)
    assert isinstance(result.get("error"), ServiceLostError), result
    assert "went away during the call" in str(result["error"]) and result["at"] - killed < 2.0

    lost = w.event("DCM/CommanderLost")[0]
    assert lost["commander"] == "ALMotion" and lost["action"] == "crouch"
    assert lost["time"] - lost["noticed"] <= 0.02 + 1e-9  # the safe action within two 10 ms cycles
    w.sim_sleep(3.0)
    assert w.memory.getData("DCM/Commander") == "lost"
    soft = w.frame_at(lost["time"] + 0.2)
    assert max(soft[K.joint_hardness_actuator(j)] for j in LEGS) == pytest.approx(0.6)
    late = w.frames[-1]["values"]
    knee = late[K.joint_position_sensor("LKneePitch")]
    assert knee > 1.5, "not crouched"  # Crouch bends the knees to ~2.1 rad; the walk's are ~0.9
    tilt = trunk_tilt(late[K.inertial("AngleX")], late[K.inertial("AngleY")])
    assert tilt < 0.3, f"the robot did not stay up (trunk tilt {tilt:.2f} rad)"

    w.respawn_motion()
    w.event("DCM/CommanderReturned")
    failed = w.event("ALMotion/MoveFailed")
    assert any(v[0] == "ALMotion restarted during moveTo" for v in failed), failed
    assert wait_for(lambda: w.memory.getData(K.FM_STATE) == "Monitoring", 10)
    assert w.memory.getData(K.WALK_ACTIVE) is False
    assert "robotHasFallen" not in [e for e, _ in w.events]
    assert w.motion.goToPosture("Stand", 0.8) is True


def test_almotion_restarted_on_a_fallen_robot_says_fallen_and_gets_it_up(watch):
    w = watch(dcm={"watchdog": {"action": "hold"}})
    w.motion.wakeUp()
    w.sup.kill("ALMotion")
    lost = w.event("DCM/CommanderLost")[0]
    assert lost["action"] == "hold"
    w.dcm.injectFault("push", {"direction": 180, "impulse": 6.0})  # nobody catches this one...
    assert wait_for(lambda: w.memory.getData("DCM/Commander") == "limp", 20)  # ...but the DCM
    w.sim_sleep(2.0)
    limp = next(f for f in w.frames if f["time"] > lost["time"]
                and max(f["values"][K.joint_hardness_actuator(j)] for j in LEGS) == 0.0)
    tilt_at_cut = trunk_tilt(limp["values"][K.inertial("AngleX")], limp["values"][K.inertial("AngleY")])
    assert 0.5 < tilt_at_cut < 0.9, "the legs went limp before the robot reached the floor"
    lying = w.frames[-1]["values"]
    assert trunk_tilt(lying[K.inertial("AngleX")], lying[K.inertial("AngleY")]) > 1.2  # on its back

    w.respawn_motion()
    fallen = w.event("robotHasFallen")
    assert len(fallen) == 1 and fallen[0]["found"] == "at start"
    assert w.memory.getData(K.FM_STATE) == "Fallen"
    assert w.motion.robotIsWakeUp() is False
    assert w.motion.goToPosture("Stand", 0.8) is True
    assert wait_for(lambda: w.memory.getData(K.FM_STATE) == "Monitoring", 20)
    assert len(w.event("robotHasFallen")) == 1  # said once


def test_the_dcm_killed_mid_walk_ends_the_walk_and_its_time_goes_on_after_the_restart(watch):
    w = watch()
    w.motion.wakeUp()
    result: dict = {}
    caller = threading.Thread(target=lambda: result.update(value=w.motion.moveTo(1.0, 0.0, 0.0)))
    caller.start()
    w.sim_sleep(2.0)
    before = w.frames[-1]
    w.sup.kill("DCM")
    caller.join(10)  # under the sim clock DCM time stands still: only the DCM's liveliness can end it
    assert result == {"value": False}
    failed = w.event("ALMotion/MoveFailed")
    assert failed[-1][0] == "safe state: the DCM is gone"
    assert w.event("ALMotion/SensorFramesLost")[-1]["why"] == "the DCM is gone"
    seen = len(w.frames)
    w.sup.respawn("DCM")
    w.sup.wait_alive(["DCM"], 60)
    w.event("ALMotion/SensorFramesResumed")
    assert wait_for(lambda: len(w.frames) > seen + 50, 30)
    after = w.frames[seen:]
    # DCM time and cycles never go back: they go on from the last frame ALMemory saw
    assert after[0]["time"] > before["time"] and after[0]["cycle"] > before["cycle"]
    assert all(b["cycle"] > a["cycle"] for a, b in zip(after, after[1:]))
    assert w.dcm.getTime(0) / 1000.0 >= after[0]["time"]
    assert w.motion.goToPosture("Stand", 0.8) is True  # the restarted simulator stands it up again


def test_a_paused_dcm_is_waited_out_and_the_stack_goes_on(watch):
    """SIGSTOP: the DCM is alive (its token stays) but sends no tick for longer than the
    services' sim_tick_timeout_s; they say so and wait, and go on when it does."""
    quick = {"sim_tick_timeout_s": 0.5}
    w = watch(others={"ALMotion": quick, "ALRobotPose": quick})
    w.motion.wakeUp()
    pid = w.sup.pids()["DCM"]
    os.kill(pid, signal.SIGSTOP)
    try:
        time.sleep(3.0)
        assert all(c.proc.poll() is None for c in w.sup.children.values())  # nobody ended
    finally:
        os.kill(pid, signal.SIGCONT)
    seen = len(w.frames)
    assert wait_for(lambda: len(w.frames) > seen + 20, 20)
    assert w.motion.goToPosture("StandInit", 0.8) is True
    log = (w.sup.log_dir / "ALMotion.log").read_text()
    assert "is the DCM paused?" in log and log.count("is the DCM paused?") == 1  # said once


def test_a_wedged_almotion_keeps_its_token_but_its_silent_heartbeat_is_a_commander_loss(watch):
    """Wall clock, ALMotion stopped (SIGSTOP): alive for Zenoh until its lease runs out, but its
    cycle's heartbeat stops; the watchdog takes the joints, and hands them back when it beats."""
    w = watch(clock="wall")
    w.motion.wakeUp()
    pid = w.sup.pids()["ALMotion"]
    os.kill(pid, signal.SIGSTOP)
    stopped = time.monotonic()
    try:
        lost = w.event("DCM/CommanderLost", timeout=5)[0]
        took = time.monotonic() - stopped
    finally:
        os.kill(pid, signal.SIGCONT)
    assert lost["why"].startswith("no heartbeat for") and lost["action"] == "crouch"
    assert took < 2.0, f"noticed {took:.1f} s after the stop"
    w.event("DCM/CommanderReturned", timeout=5)
    assert w.dcm.getStatus()["commander"] == "commanded"


@pytest.mark.parametrize("forged", ["nao/heartbeat/*", "nao/heartbeat/ALM$*", "nao/**"])
def test_a_heartbeat_put_on_a_wildcard_does_not_hide_a_wedged_almotion(watch, forged):
    """As the wedged ALMotion above, while someone puts an empty payload every 5 ms on a
    wildcard key over the heartbeat's: it reached the DCM's subscriber and kept the stopped
    ALMotion "commanded". Only the commander's own concrete key counts now."""
    w = watch(clock="wall")
    w.motion.wakeUp()
    stop = threading.Event()

    def forge():
        while not stop.is_set():
            w.s.z.put(forged, b"")
            time.sleep(0.005)
    forger = threading.Thread(target=forge, daemon=True)
    forger.start()
    pid = w.sup.pids()["ALMotion"]
    os.kill(pid, signal.SIGSTOP)
    try:
        lost = w.event("DCM/CommanderLost", timeout=5)[0]
    finally:
        os.kill(pid, signal.SIGCONT)
        stop.set()
        forger.join(2)
    assert lost["why"].startswith("no heartbeat for") and lost["action"] == "crouch"


def test_a_restarted_dcm_takes_its_clock_only_from_almemory(watch):
    """A queryable over ALMemory's data keys (``nao/*/data/DCM/*``), replying on the concrete
    keys the restarted DCM reads its clock from, is not ALMemory: its answer is ignored, and DCM
    time goes on from the last frame ALMemory holds (before: "time goes on from 1000000.000 s")."""
    from zenoqi.shared_memory.codec import encode
    w = watch()
    w.sim_sleep(1.0)

    def answer(query) -> None:
        key = str(query.key_expr)
        if key.endswith("DCM/Time") or key.endswith("DCM/Cycle"):
            query.reply(key, encode(1_000_000.0 if key.endswith("Time") else 100_000_000))
    rogue = w.s.z.declare_queryable("nao/*/data/DCM/*", answer)
    try:
        before = w.frames[-1]
        w.sup.kill("DCM")
        w.sup.respawn("DCM")
        w.sup.wait_alive(["DCM"], 60)
        seen = len(w.frames)
        assert wait_for(lambda: len(w.frames) > seen + 20, 30)
        after = w.frames[seen:]
        assert before["time"] < after[0]["time"] < before["time"] + 30, after[0]["time"]
        assert after[0]["cycle"] < 10**6
        log = (w.sup.log_dir / "DCM.log").read_text()
        assert "not ALMemory's" in log and "time goes on from 1000000" not in log
    finally:
        rogue.undeclare()
