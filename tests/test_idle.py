"""ALMotion's idle control, on a real MotionBus with hand-made frames: breathing sways the
free arms and head, gives way at once to a command and comes back once the chain is free;
the idle posture brings a free arm back to the posture's; neither runs on limp joints."""
import math
import threading

import pytest

from zenoqi.robot_sim.description.postures import get
from zenoqi.services.motion.bus import MotionBus
from zenoqi.services.motion.commands import JointLimits
from zenoqi.services.motion.idle import BREATH, POSTURE, RESUME_MS, IdleControl
from zenoqi.services.motion.snapshot import Snapshot
from zenoqi.services.motion.tasks import POSITION, resources
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import BadArgumentsError

STAND = get("StandInit").angles


class Robot:
    def __init__(self):
        self.sent: list = []
        self.bus = MotionBus(self.sent.extend, lambda _d: None, lambda *_a: None,
                             threading.Condition(threading.RLock()), 5.0, 20.0)
        self.bus.cond.acquire()  # as the shell's cycle and RPCs hold it
        self.idle = IdleControl(self.bus, JointLimits(), lambda: True)
        self.t = 0.0
        self.stiffness = 1.0
        self.frame()

    def frame(self, angles=None):
        a = dict(STAND, **(angles or {}))
        values = {K.joint_position_sensor(j): a.get(j, 0.0) for j in K.BODY_JOINTS}
        values.update({K.joint_position_actuator(j): a.get(j, 0.0) for j in K.BODY_JOINTS})
        values.update({K.joint_hardness_actuator(j): self.stiffness for j in K.BODY_JOINTS})
        self.bus.snapshot = Snapshot(values, self.t, {"pose": "Stand"}, True)

    def run(self, ms, **kw):
        end = self.t + ms
        while self.t < end:
            self.t += 20.0
            self.frame(**kw)
            self.idle.cycle()

    def commanded(self, joint):
        cmds = [c for c in self.sent if c[0] == K.position_command(joint, [])[0]]
        return [p[0] for c in cmds for p in c[2]]


def test_breathing_sways_the_free_arms_and_gives_way_to_a_command():
    r = Robot()
    r.idle.set_config([["Bpm", 15], ["Amplitude", 0.5]])
    r.idle.set_mode("Body", BREATH, True, "setBreathEnabled")
    r.run(RESUME_MS - 100)
    assert r.sent == []  # not before the chain has been free a while
    r.run(4200)  # one breath at 15 Bpm
    sway = r.commanded("LShoulderPitch")
    amp = math.radians(10.0)
    assert max(sway) - STAND["LShoulderPitch"] == pytest.approx(amp, rel=0.05)
    assert STAND["LShoulderPitch"] - min(sway) == pytest.approx(amp, rel=0.05)
    assert r.commanded("LHipPitch") == []  # the legs hold
    # a command on the left arm replaces its breath at once, the right arm breathes on
    task = r.bus.start("setAngles", resources(["LShoulderPitch"], POSITION))
    r.sent.clear()
    r.run(500)
    assert r.commanded("LShoulderPitch") == [] and r.commanded("RShoulderPitch") != []
    r.bus.end(task)
    r.run(RESUME_MS + 200)
    assert r.commanded("LShoulderPitch") != []  # back once the arm is free
    assert r.idle.enabled("Arms", BREATH, "getBreathEnabled") is True


def test_the_idle_posture_brings_a_free_arm_back_and_limp_joints_stay_alone():
    r = Robot()
    r.idle.set_mode("LArm", POSTURE, True, "setIdlePostureEnabled")
    r.run(RESUME_MS + 100, angles={"LShoulderPitch": 0.3})
    cmd = [c for c in r.sent if c[0] == K.position_command("LShoulderPitch", [])[0]][-1]
    assert cmd[2][-1][0] == pytest.approx(STAND["LShoulderPitch"])  # back to StandInit's arm
    assert r.idle.enabled("LArm", POSTURE, "") and not r.idle.enabled("Body", POSTURE, "")
    r.idle.set_mode("LArm", POSTURE, False, "")
    r.stiffness = 0.0
    r.idle.set_mode("Head", BREATH, True, "")
    r.sent.clear()
    r.run(RESUME_MS + 500)
    assert r.sent == []


def test_bad_chains_and_configs_are_refused_and_the_amplitude_clipped():
    r = Robot()
    with pytest.raises(BadArgumentsError, match="not supported on the legs"):
        r.idle.set_mode("Legs", BREATH, True, "setBreathEnabled")
    with pytest.raises(BadArgumentsError, match="chain must be one of Body, Arms"):
        r.idle.set_mode("Tail", BREATH, True, "setBreathEnabled")
    with pytest.raises(BadArgumentsError, match=r"Bpm must be in \[5, 30\]"):
        r.idle.set_config([["Bpm", 60]])
    with pytest.raises(BadArgumentsError, match="Amplitude must be a finite number"):
        r.idle.set_config([["Amplitude", float("nan")]])
    r.idle.set_config([["Bpm", 30], ["Amplitude", 1.0]])  # at 30 Bpm only the least amplitude
    assert r.idle.get_config() == [["Bpm", 30.0], ["Amplitude", 0.0]]


def test_smart_stiffness_lowers_a_still_arm_and_gives_it_back_when_it_moves():
    from zenoqi.services.motion.smart_stiffness import FLOOR, SmartStiffness
    r = Robot()
    smart = SmartStiffness(r.bus)
    smart.set_enabled(True)
    stiffness = {}

    def apply():  # the DCM: the newest hardness command of each joint
        for c in r.sent:
            if "/Hardness/" in c[0]:
                stiffness[c[0].split("/")[0]] = c[2][-1][0]
        r.sent.clear()

    for _ in range(150):  # 3 s still
        r.t += 20.0
        r.frame()
        r.bus.snapshot = type(r.bus.snapshot)(
            {**r.bus.snapshot.values, **{K.joint_hardness_actuator(j): s for j, s in stiffness.items()}},
            r.t, {"pose": "Stand"}, True)
        smart.cycle()
        apply()
    assert stiffness["LShoulderPitch"] == pytest.approx(FLOOR)  # held still with no error: lowered
    assert "LHipPitch" not in stiffness  # the legs are left alone
    task = r.bus.start("setAngles", resources(["LShoulderPitch"], POSITION))
    smart.cycle()
    apply()
    assert stiffness["LShoulderPitch"] == 1.0  # a motion on it: its stiffness back first
    r.bus.end(task)
    smart.set_enabled(False)
    apply()
    assert all(v == 1.0 for v in stiffness.values())


def test_smart_stiffness_keeps_the_stiffness_a_user_sets_on_a_joint_it_lowered():
    """setStiffnesses on a lowered arm: that value is the joint's. Smart Stiffness neither
    lowers it at once nor raises it past it when the arm is pushed (it used to restore the
    stiffness it had been given before the user's, in the cycle the user's task expired)."""
    from zenoqi.services.motion.joints import JointControl
    from zenoqi.services.motion.smart_stiffness import FLOOR, STILL_MS, SmartStiffness
    r = Robot()
    smart = SmartStiffness(r.bus)
    joints = JointControl(r.bus, JointLimits())
    smart.set_enabled(True)
    stiffness = {}
    seen = []

    def cycle(push=0.0):  # the DCM applies the newest commands; the shell's cycle runs
        for c in r.sent:
            if "/Hardness/" in c[0]:
                stiffness[c[0].split("/")[0]] = c[2][-1][0]
        r.sent.clear()
        r.t += 20.0
        r.frame()
        values = {**r.bus.snapshot.values, **{K.joint_hardness_actuator(j): s for j, s in stiffness.items()}}
        values[K.joint_position_sensor("LShoulderPitch")] += push
        r.bus.snapshot = Snapshot(values, r.t, {"pose": "Stand"}, True)
        r.bus.tasks.expire(r.t)
        smart.cycle()
        seen.append(stiffness.get("LShoulderPitch", 1.0))

    for _ in range(150):  # 3 s still: lowered to the floor
        cycle()
    assert stiffness["LShoulderPitch"] == pytest.approx(FLOOR)
    joints.set_stiffnesses("LShoulderPitch", 0.5)
    del seen[:]
    for _ in range(int(0.8 * STILL_MS / 20)):
        cycle()
    assert seen[1:] == [0.5] * (len(seen) - 1), "the user's stiffness was changed while the arm stayed still"
    for _ in range(5):  # pushed away from its target: given back, up to the user's value only
        cycle(push=0.1)
    assert max(seen) == pytest.approx(0.5)
