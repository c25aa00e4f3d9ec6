"""ALMotion's safe state on a real MotionBus: entered, it aborts the walk, ends every task with
its reason, holds the joints, says why and refuses every motion; left, it says so."""
import threading

import pytest

from zenoqi.services.motion.bus import MotionBus
from zenoqi.services.motion.safe_state import SafeState
from zenoqi.services.motion.snapshot import Snapshot
from zenoqi.services.motion.tasks import POSITION, resources
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import MotionRefused


def test_the_safe_state_stops_everything_and_says_why_until_frames_come_back():
    sent, inserted, events, aborted = [], {}, [], []
    safe: SafeState | None = None
    bus = MotionBus(sent.extend, inserted.update, lambda n, v: events.append((n, v)),
                    threading.Condition(threading.RLock()), 5.0, 20.0, blind=lambda: safe.why)
    bus.cond.acquire()
    bus.snapshot = Snapshot({K.joint_position_sensor(j): 0.1 for j in K.BODY_JOINTS}, 1000.0)
    safe = SafeState(bus, aborted.append, timeout_ms=100.0)
    task = bus.start("angleInterpolation", resources(["HeadYaw"], POSITION))
    assert safe.watch(40.0) is False and safe.why is None and task.running
    assert safe.watch(150.0) is True
    assert safe.why == "no sensor frame from the DCM for 150 ms"
    assert task.ended == "safe state: no sensor frame from the DCM for 150 ms"
    assert aborted == ["safe state: no sensor frame from the DCM for 150 ms"]
    held = {c[0].split("/")[0] for c in sent}
    assert {"HeadYaw", "LKneePitch", "RAnklePitch"} <= held  # every joint held where it is
    assert inserted[K.MOTION_SAFE_STATE] == safe.why and events[-1][0] == K.EV_SENSOR_FRAMES_LOST
    with pytest.raises(MotionRefused, match="refused in the safe state"):
        bus.check_can_move("moveTo")
    safe.enter("the DCM is gone")  # already in it: said once
    assert [n for n, _ in events].count(K.EV_SENSOR_FRAMES_LOST) == 1
    assert safe.watch(10.0) is False and safe.why is None
    assert inserted[K.MOTION_SAFE_STATE] == "" and events[-1] == (K.EV_SENSOR_FRAMES_RESUMED, True)
