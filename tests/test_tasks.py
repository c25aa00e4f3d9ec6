"""The task arbiter: joint claims, replacement, refusal by exclusive tasks, kill, expiry."""
import pytest

from zenoqi.services.motion.tasks import DONE, POSITION, STIFFNESS, TaskArbiter, resources
from zenoqi.shared_memory.errors import MotionRefused

LEGS = ["LHipPitch", "LKneePitch", "RHipPitch", "RKneePitch"]


def test_a_new_task_replaces_the_one_on_its_joints_and_leaves_the_others():
    a = TaskArbiter()
    head, _ = a.start("angleInterpolation", resources(["HeadYaw", "HeadPitch"]), 0.0, 1000.0)
    arm, _ = a.start("setAngles", resources(["LShoulderPitch"]), 0.0, 500.0)
    new, replaced = a.start("setAngles", resources(["HeadYaw"]), 10.0, 300.0)
    assert replaced == [head] and head.ended == f"replaced by task {new.id} (setAngles)"
    assert arm.running and sorted(t[1] for t in a.rows()) == [arm.id, new.id]


def test_an_exclusive_task_refuses_anything_on_its_joints_naming_itself():
    a = TaskArbiter()
    walk, _ = a.start("moveTo", resources(LEGS, POSITION, STIFFNESS), 0.0, exclusive=True)
    with pytest.raises(MotionRefused, match=rf"LKneePitch in use by task {walk.id} \(moveTo\); stopMove or killTask"):
        a.start("setAngles", resources(["LKneePitch"]), 10.0)
    with pytest.raises(MotionRefused, match="in use by task"):  # its stiffness too
        a.start("setStiffnesses", resources(["RHipPitch"], STIFFNESS), 10.0)
    arm, _ = a.start("setAngles", resources(["LShoulderPitch"]), 10.0)  # elsewhere: fine
    assert walk.running and arm.running


def test_an_exclusive_task_is_refused_by_another_and_replaces_plain_ones():
    a = TaskArbiter()
    knee, _ = a.start("angleInterpolation", resources(["LKneePitch"]), 0.0, 900.0)
    posture, replaced = a.start("goToPosture(Stand)", resources(LEGS, POSITION, STIFFNESS), 5.0, exclusive=True)
    assert replaced == [knee] and not knee.running
    with pytest.raises(MotionRefused, match="goToPosture"):
        a.start("moveTo", resources(LEGS), 6.0, exclusive=True)


def test_timed_tasks_expire_done_and_kill_all_says_why():
    a = TaskArbiter()
    t1, _ = a.start("setAngles", resources(["HeadYaw"]), 0.0, 100.0)
    t2, _ = a.start("moveTo", resources(LEGS), 0.0, exclusive=True)
    assert a.expire(99.0) == [] and t1.running
    assert a.expire(100.0) == [t1]
    assert t1.ended == DONE and a.rows()[0][:2] == ["moveTo", t2.id]
    assert a.kill_all("preempted by the fall manager") == [t2]
    assert t2.ended == "preempted by the fall manager" and a.rows() == []


def test_task_rows_name_their_resources():
    a = TaskArbiter()
    t, _ = a.start("stiffnessInterpolation", resources(["HeadYaw"], STIFFNESS), 1500.0)
    posted, _ = a.start("angleInterpolation", resources(["LElbowRoll"]), 1500.0, broker=77)
    # NAOqi's: [name, motion id, broker task id, priority, resources, removed on collision]
    assert a.rows() == [["stiffnessInterpolation", t.id, 0, 0, ["HeadYaw/Stiffness"], False],
                        ["angleInterpolation", posted.id, 77, 0, ["LElbowRoll/Position"], False]]
