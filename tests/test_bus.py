"""The motion bus's contract, on a real MotionBus and TaskArbiter: a command goes out only under
a task that owns its key; a task ended, or begun before the latest fall, sends nothing (even
when the fall has come and gone to Fallen between two cycles); the hold writes only joints
nobody owns; background tasks yield to every task and are not listed."""
import threading

import pytest

from zenoqi.services.motion.bus import MotionBus, OwnershipError
from zenoqi.services.motion.snapshot import Snapshot
from zenoqi.services.motion.tasks import POSITION, PREEMPTED, STIFFNESS, resources
from zenoqi.shared_memory import keys as K


class World:
    """What the shell gives the bus: a recording DCM, a fall manager's state and count."""

    def __init__(self):
        self.sent: list = []
        self.state, self.falls = "Monitoring", 0
        self.bus = MotionBus(self.sent.extend, lambda _d: None, lambda *_a: None,
                             threading.Condition(threading.RLock()), 5.0, 20.0,
                             fall_state=lambda: self.state, falls=lambda: self.falls)
        self.bus.cond.acquire()  # as the shell's cycle and RPCs hold it
        values = {K.joint_position_sensor(j): 0.1 for j in K.BODY_JOINTS}
        self.bus.snapshot = Snapshot(values, 1000.0, {"pose": "Stand"}, True)

    def keys(self):
        return [c[0].split("/")[0] + "/" + c[0].split("/")[1] for c in self.sent]


def test_a_task_sends_what_it_owns_and_is_refused_a_joint_it_does_not():
    w = World()
    head = w.bus.start("setAngles", resources(["HeadYaw"], POSITION))
    w.bus.send(head, [K.position_command("HeadYaw", [[0.2, 1010.0]])])
    assert w.keys() == ["HeadYaw/Position"]
    with pytest.raises(OwnershipError, match=r"task 1 \(setAngles\) does not own LKneePitch/Position"):
        w.bus.send(head, [K.position_command("HeadYaw", [[0.3, 1020.0]]),
                          K.position_command("LKneePitch", [[0.3, 1020.0]])])
    with pytest.raises(OwnershipError, match="does not own HeadYaw/Stiffness"):
        w.bus.send(head, [K.hardness_command("HeadYaw", [[0.5, 1020.0]])])
    with pytest.raises(OwnershipError, match="not a joint actuator command"):
        w.bus.send(head, [["ChestBoard/Led/Red/Actuator/Value", "ClearAll", [[1.0, 1020.0]]]])
    assert w.keys() == ["HeadYaw/Position"], "a refused send sent part of its commands"


def test_an_ended_or_replaced_task_sends_nothing():
    w = World()
    a = w.bus.start("setAngles", resources(["HeadYaw"], POSITION))
    b = w.bus.start("setAngles", resources(["HeadYaw"], POSITION))  # replaces a
    w.sent.clear()
    w.bus.send(a, [K.position_command("HeadYaw", [[0.2, 1010.0]])])
    assert w.sent == [] and a.replaced_by == b.id
    w.bus.end(b)
    w.bus.send(b, [K.position_command("HeadYaw", [[0.2, 1010.0]])])
    assert w.sent == []


def test_a_fall_seen_by_no_cycle_still_silences_the_tasks_begun_before_it():
    """A fall that came and went to Fallen between two cycles (one frame of Falling, or a
    stalled cycle): no task has been ended yet, but none of those begun before it may write."""
    w = World()
    walk = w.bus.start("move", resources(["LKneePitch"], POSITION, STIFFNESS), exclusive=True)
    w.state, w.falls = "Falling", 1
    w.bus.send(walk, [K.position_command("LKneePitch", [[0.5, 1010.0]])])
    w.state = "Fallen"  # the reflex is over; the cycle has not run since
    w.bus.send(walk, [K.position_command("LKneePitch", [[0.5, 1030.0]]),
                      K.hardness_command("LKneePitch", [[1.0, 1030.0]])])
    assert walk.running and w.sent == [], "a task from before the fall wrote after it"
    get_up = w.bus.start("goToPosture", resources(["LKneePitch"], POSITION, STIFFNESS), exclusive=True)
    assert walk.ended == PREEMPTED, "a task from before the fall kept its joints from the get-up"
    w.bus.send(get_up, [K.position_command("LKneePitch", [[0.4, 1040.0]])])
    assert w.keys() == ["LKneePitch/Position"]


def test_the_hold_writes_only_the_joints_nobody_owns():
    w = World()
    w.bus.start("setAngles", resources(["HeadYaw"], POSITION))
    w.sent.clear()
    w.bus.hold(["HeadYaw", "HeadPitch", "RHipYawPitch"])
    assert w.keys() == ["HeadPitch/Position"]  # HeadYaw is its task's; RHipYawPitch is slaved
    w.state = "Falling"
    w.sent.clear()
    w.bus.hold(["HeadPitch"])
    assert w.sent == [], "the hold wrote over the reflex"


def test_a_background_task_yields_to_any_task_and_is_not_listed():
    w = World()
    smart = w.bus.start("smartStiffness", resources(["HeadYaw"], STIFFNESS), background=True)
    assert w.bus.tasks.rows() == [] and w.bus.tasks.busy(["HeadYaw"]) == []
    posture = w.bus.start("goToPosture", resources(["HeadYaw", "HeadPitch"], POSITION, STIFFNESS), exclusive=True)
    assert not smart.running and smart.replaced_by == posture.id
    with pytest.raises(ValueError, match="cannot take joints task"):
        w.bus.start("smartStiffness", resources(["HeadYaw"], STIFFNESS), background=True)
    with pytest.raises(ValueError, match="cannot be exclusive"):
        w.bus.start("moveEnd", resources(["LKneePitch"], POSITION), background=True, exclusive=True)
