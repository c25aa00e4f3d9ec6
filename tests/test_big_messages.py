"""A message far over the payload limit, put where the robot's services listen, through the
running stack on the wall clock: Zenoh's transport drops it as its fragments come (the
sessions' ``max_message_bytes``), before it is reassembled or decoded; the link stays up and
the cycles, the DCM's watchdog and the fall manager never notice."""
from __future__ import annotations

import time

from conftest import running_stack, wait_for

from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.codec import encode
from zenoqi.shared_memory.zconf import ZenohSettings

BIG = 64 * 1024 * 1024


def test_64_mb_messages_are_dropped_by_the_transport_and_the_robot_never_notices(tmp_path):
    with running_stack(tmp_path, ["ALMemory", "DCM", "ALRobotPose", "ALMotion"], clock="wall",
                       service_configs={"DCM": {"backend_params": {"posture": "StandInit", "stiffness": 1.0}}}) \
            as (stack, sup):
        s = Session(stack.client_zenoh().open(), timeout=10.0)
        seen: list[str] = []
        subs = [s.subscribe(s.keys.event(ev), lambda k, _v: seen.append(k))
                for ev in (K.EV_SENSOR_FRAMES_LOST, K.EV_COMMANDER_LOST, K.EV_ROBOT_IS_FALLING)]
        try:
            motion, mem = s.service("ALMotion"), s.service("ALMemory")
            assert wait_for(lambda: motion.getFallManagerState()["state"] == "Monitoring", 30.0)
            pids = sup.pids()
            big = encode(["x" * BIG])
            tries = 0
            for _ in range(7):  # 21 messages of 64 MB, three ways in
                s.z.put(s.keys.insert(), big)
                s.z.put(s.keys.actuators(), big)
                replies = list(s.z.get(s.keys.rpc("ALMemory", "getData"), payload=big, timeout=2.0))
                # dropped before any service saw it: no answer, only Zenoh's own timeout
                assert all(r.ok is None and r.err.payload.to_bytes() == b"Timeout" for r in replies), replies
                tries += 3
            mem.insertData("big/after", 1)  # the links are up
            assert mem.getData("big/after") == 1
            time.sleep(1.0)
            assert tries >= 20 and seen == [], f"the robot noticed: {seen}"
            assert motion.getFallManagerState()["state"] == "Monitoring"
            assert not mem.getDataList(K.MOTION_SAFE_STATE) or mem.getData(K.MOTION_SAFE_STATE) == ""
            assert sup.pids() == pids
            logs = "".join(p.read_text() for p in (tmp_path / "logs").glob("*.log"))
            assert "exceeds the limit" not in logs  # nothing was reassembled to be refused
        finally:
            for sub in subs:
                sub.undeclare()
            s.close()


def test_every_session_the_project_opens_has_the_transport_limit():
    conf = ZenohSettings().to_config()
    assert '8388608' in str(conf.get_json("transport/link/rx/max_message_size"))
