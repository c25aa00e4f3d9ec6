"""``zenoqi bench latency``: wall clock, fall condition in a DCM frame -> the reflex's leg command at the DCM.

Two figures per fall: the cut's arrival on the DCM's actuator topic, and its write to the
robot by the DCM (the DCM's command trace, ``getCommandTrace``: CLOCK_MONOTONIC, the clock of
every process of the host, as the tap's ``perf_counter`` is)."""
from __future__ import annotations

import threading
import time

from zenoqi.services.motion.fall_manager.config import FallManagerConfig
from zenoqi.services.motion.fall_manager.pipeline import FallPipeline
from zenoqi.shared_memory import keys as K

from ..runtime.config import RealtimeConfig
from ..runtime.realtime import CallbackThreads, promote_transport
from .rig import FOUR, Flood, Stack, pct, stack

#: the reflex's leg command, as the DCM receives it: the stiffness cut (to 0), or for a backward
#: fall the squat (stiff, cut 400 ms later); either is the reflex reaching the legs
CUT_KEY = K.device_name(K.joint_hardness_actuator("LKneePitch"))


def bench_latency(pushes: int = 10, flood: int = 0) -> None:
    """Wall clock, four processes: from the DCM frame in which the fall condition first holds to
    the reflex's leg command (the stiffness cut; a backward fall's squat) arriving on the DCM's
    actuator topic (a tap beside the DCM sees both), and to the DCM's write of it to the robot. ``flood``: as
    many more falls again, on the same
    stack, while that many clients flood ALMemory with telemetry (:class:`.rig.Flood`)."""
    with stack(FOUR, "wall") as st:
        _report("", *_measure(st, pushes))  # said at once: a long run's first half is never lost
        if flood:
            with Flood(st, flood) as f:
                half = _measure(st, pushes)
                print(f"the flood: {flood} clients putting 32 KB ALMemory inserts at data priority, {f.rate()}")
            _report(" under a telemetry flood", *half)


def _report(label: str, lat: list[float], written: list[float], missed: int) -> None:
    if lat:
        print(f"fall latency{label} (wall, frame where the acting detector's condition first holds -> the "
              f"reflex's leg command on the DCM's actuator topic), {len(lat)} falls: {pct(lat)}")
    if written:
        print(f"fall latency{label} (same frame -> that command written to the robot by the DCM, its command trace), "
              f"{len(written)} falls: {pct(written)}")
    print(f"falls{label} with a fall condition and no cut seen: {missed}")


def _written(trace: list, arrival: float) -> float | None:
    """When the DCM wrote the leg cut that reached the tap at ``arrival`` (the entry of its
    command trace that arrived within 5 ms of it)."""
    for key, came, wrote in reversed(trace):
        if key == CUT_KEY and wrote is not None and abs(came - arrival) < 0.005:
            return wrote
    return None


#: the tap's threads, real-time where the machine allows (below the DCM and ALMotion): it must
#: time the frames and the cut however busy the rest of the machine is
TAP = RealtimeConfig(policy="fifo", priority=60)


def _wake(motion, until: float) -> bool:
    """wakeUp, again while ALMotion refuses it for its safe state (under a flood, ALMemory's copy
    of the safe-state key may lag ALMotion's own); False if it still refuses at ``until``."""
    from zenoqi.shared_memory.errors import MotionRefused
    while True:
        try:
            motion.wakeUp()
            return True
        except MotionRefused as exc:
            if "safe state" not in str(exc) or time.monotonic() > until:
                return False
            time.sleep(0.2)


def _measure(st: Stack, pushes: int) -> tuple[list[float], list[float], int]:
    s = st.session
    promote = CallbackThreads(TAP, "bench latency's tap", True, below=0)
    promote_transport(TAP, set(), below=0)
    lock = threading.Lock()
    frames: list[tuple[float, dict]] = []   # (arrival, frame)
    cuts: list[float] = []                  # arrival of a LKneePitch hardness-0 command
    recording = threading.Event()

    def on_frame(_k, f):
        promote()
        if recording.is_set():
            with lock:
                frames.append((time.perf_counter(), f))

    def on_act(_k, cmds):  # the reflex's first command to the knee: the cut, or a backward fall's squat
        t = time.perf_counter()
        promote()
        if isinstance(cmds, list) and any(isinstance(c, list) and c and c[0] == CUT_KEY for c in cmds):
            with lock:
                cuts.append(t)

    subs = [s.subscribe(st.keys.sensors(), on_frame), s.subscribe(st.keys.actuators(), on_act)]
    lat: list[float] = []
    written: list[float] = []
    missed = 0
    try:
        motion, dcm, pose = s.service("ALMotion"), s.service("DCM"), s.service("ALRobotPose")
        mem = s.service("ALMemory")
        for i in range(pushes):
            # the placement settles the simulator inside one DCM cycle (1.5 s of physics): on a
            # loaded machine the frames stop long enough for ALMotion's safe state, which ends
            # when they are back
            dcm.injectFault("posture", {"name": "StandInit"})
            end = time.monotonic() + 10
            while (motion.getFallManagerState()["state"] != "Monitoring" or pose.getPosture() != "Stand"
                   or mem.getData(K.MOTION_SAFE_STATE)) and time.monotonic() < end:
                time.sleep(0.05)
            if not _wake(motion, end + 10):
                print(
                    f"  [{i + 1}/{pushes}] skipped: ALMotion stayed in its safe state after the placement", flush=True
                )
                continue
            time.sleep(0.5)
            with lock:
                frames.clear()
                cuts.clear()
            recording.set()
            dcm.injectFault("push", {"direction": [0, 180, 90, -90][i % 4], "impulse": 3.0 if i % 4 < 2 else 6.0})
            end = time.monotonic() + 1.2
            while not cuts and time.monotonic() < end:
                time.sleep(0.01)
            # the trace holds the last 1024 commands, some 0.8 s of ALMotion's: read it while
            # the cut is in it (read at the end, under a flood's slower calls it had gone by)
            time.sleep(0.05)
            trace = dcm.getCommandTrace(1024)
            time.sleep(max(0.0, end - time.monotonic()))
            recording.clear()
            with lock:
                fr, cut = list(frames), list(cuts)
            # the first frame in which the acting detector's condition holds, on every 10 ms frame
            pipe = FallPipeline(FallManagerConfig())
            acting = pipe.manager.detectors[pipe.manager.acting]
            first = None
            for arrival, f in fr:
                obs = pipe.observe(f["values"], f["time"] * 1000.0, "Stand")
                if acting.raw(obs).falling:
                    first = arrival
                    break
            applied = _written(trace, cut[0]) if first is not None and cut else None
            if first is not None and cut:
                lat.append(cut[0] - first)
                if applied is not None:
                    written.append(applied - first)
                if pushes <= 20 or (i + 1) % 10 == 0:
                    print(f"  [{i + 1}/{pushes}] {1e3 * lat[-1]:.1f} ms"
                          + (f", written {1e3 * written[-1]:.1f} ms" if applied is not None else ""), flush=True)
            else:
                missed += first is not None
                print(f"  [{i + 1}/{pushes}] {'no cut seen' if first is not None else 'no fall condition'}", flush=True)
    finally:
        for sub in subs:
            sub.undeclare()
    return lat, written, missed

