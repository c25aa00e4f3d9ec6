"""The fall manager's host in ALMotion, on the real pipeline and the MuJoCo NAO: nothing is
checked before the robot is judged; a robot found on the floor is made limp and said fallen
before the frame thread's check starts; a fall is seen by its count, even by a cycle that
looks only once it is over (a stalled cycle, or a Falling shorter than a cycle)."""
import threading

from zenoqi.robot_sim.sim import NaoSim
from zenoqi.services.motion.fall_manager.config import FallManagerConfig
from zenoqi.services.motion.fall_manager.guard import FallGuard
from zenoqi.shared_memory import keys as K


class Host:
    def __init__(self):
        self.sent: list = []
        self.events: list = []
        self.guard = FallGuard(FallManagerConfig(), threading.Lock(), self.sent.extend,
                               lambda name, value: self.events.append(name))


def _standing():
    sim = NaoSim()
    sim.set_posture("StandInit", settle=1.0, stiffness=1.0)
    return sim


def test_nothing_is_checked_before_the_robot_is_judged():
    h, sim = Host(), _standing()
    h.guard.on_frame(sim.read_sensors(), 0.0, {"pose": "Stand", "raw": "Stand"}, False, None)
    assert h.guard.manager.decisions == {}, "the check ran before the robot was judged"
    assert h.guard.judge_start(None, 0.0, 0.0, 0.0) is None  # no pose yet: wait for one
    assert h.guard.judge_start("Stand", 0.0, 0.0, 20.0) == "Monitoring" and h.guard.judged
    h.guard.on_frame(sim.read_sensors(), 30.0, {"pose": "Stand", "raw": "Stand"}, False, None)
    assert set(h.guard.manager.decisions) >= {"virtual", "xcom"}
    assert not h.guard.new_falls() and h.sent == []


def test_a_robot_found_on_the_floor_is_limp_and_fallen_before_any_check():
    h = Host()
    verdict = h.guard.judge_start("Belly", 0.0, 1.5, 0.0)  # lying on its front
    assert verdict == "Fallen" and h.guard.state == "Fallen" and h.guard.judged
    limp = {c[0].split("/")[0] for c in h.sent if "/Hardness/" in c[0] and c[2][-1][0] == 0.0}
    assert {"LKneePitch", "RAnklePitch", "LShoulderPitch", "HeadYaw"} <= limp
    assert h.events == [K.EV_ROBOT_HAS_FALLEN]
    assert not h.guard.new_falls(), "the robot found fallen counted as a fall to preempt (no task ran)"


def test_a_fall_is_seen_by_a_cycle_that_looks_only_once_it_is_over():
    h, sim = Host(), _standing()
    assert h.guard.judge_start("Stand", 0.0, 0.0, 0.0) == "Monitoring"
    states = []
    for k in range(300):  # 3 s of 10 ms frames; pushed at 0.5 s; no cycle looks meanwhile
        if k == 50:
            sim.push(0.0, 6.0)
        pose = "Stand" if k < 80 else "Belly"  # ALRobotPose, once it has seen the robot down
        h.guard.on_frame(sim.read_sensors(), k * 10.0, {"pose": pose, "raw": pose}, False, None)
        states.append(h.guard.state)
        sim.step(0.01)
    assert "Falling" in states and states[-1] == "Fallen", states[::20]
    assert K.EV_ROBOT_IS_FALLING in h.events and K.EV_ROBOT_HAS_FALLEN in h.events
    assert h.guard.new_falls(), "a cycle that looked after the fall did not learn of it"
    assert not h.guard.new_falls(), "one fall was taken up twice"
    assert h.guard.keys(0)[K.FM_STATE] == "Fallen"
