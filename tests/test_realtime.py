"""Real-time scheduling of the cycle thread: the config validated, the policy applied to the
calling thread only (in a subprocess, so that pytest itself stays normal), refusals reported
rather than fatal; and through the processes, each cycle service reports the policy it got,
as ALMemory keys and in ``zenoqi services``."""
import json
import os
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from conftest import cli, running_stack
from pydantic import ValidationError

from zenoqi import connect
from zenoqi.services.runtime.config import RealtimeConfig
from zenoqi.shared_memory.errors import MotionRefused

ROOT = Path(__file__).resolve().parents[1]


def can_fifo() -> bool:
    r = subprocess.run(["chrt", "-f", "10", "true"], capture_output=True)
    return r.returncode == 0


def zenoh_threads(stack_dir: Path, module: str) -> dict[str, int]:
    """The scheduling policy of each of Zenoh's runtime threads (rx-N, tx-N, net-N, app-N, ...)
    in the process that runs ``services.<module>`` for the stack in ``stack_dir``."""
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            cmd = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if f"zenoqi.services.{module}".encode() in cmd and any(str(stack_dir).encode() in a for a in cmd):
            found = {}
            for tid in os.listdir(f"/proc/{pid}/task"):
                name = Path(f"/proc/{pid}/task/{tid}/comm").read_text().strip()
                if name.split("-")[0] in ("rx", "tx", "net", "app", "acc") and name.split("-")[-1].isdigit():
                    found[name] = os.sched_getscheduler(int(tid))
            return found
    raise AssertionError(f"no process runs services.{module} for {stack_dir}")


def test_the_config_is_validated():
    assert RealtimeConfig().policy == "other"
    with pytest.raises(ValidationError, match="needs a priority in 1..99"):
        RealtimeConfig(policy="fifo")
    with pytest.raises(ValidationError, match="priority must be 0 with policy 'other'"):
        RealtimeConfig(priority=5)
    with pytest.raises(ValidationError, match="less than or equal to 99"):
        RealtimeConfig(policy="rr", priority=120)


def test_apply_changes_the_calling_thread_only():
    script = textwrap.dedent("""
        import os, threading, json
        from zenoqi.services.runtime.config import RealtimeConfig
        from zenoqi.services.runtime import realtime
        other = {}
        t = threading.Thread(target=lambda: other.update(p=os.sched_getscheduler(0)))
        state = realtime.apply(RealtimeConfig(policy="fifo", priority=10, lock_memory=True, cpu=0), "test")
        t.start(); t.join()
        print(json.dumps({**state.keys(), "self": os.sched_getscheduler(0),
                          "new_thread": other["p"]}))
    """)
    r = subprocess.run([sys.executable, "-c", script], cwd=ROOT, capture_output=True, text=True, timeout=30)
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout)
    if can_fifo():
        assert got["SchedPolicy"] == "SCHED_FIFO" and got["SchedPriority"] == 10 and got["self"] == os.SCHED_FIFO
        assert got["MemoryLocked"] is True and got["Cpu"] == 0 and got["RealtimeRefused"] == ""
    else:  # refused, said so, and still running
        assert got["SchedPolicy"] == "SCHED_OTHER" and "CAP_SYS_NICE" in got["RealtimeRefused"]


def test_each_cycle_service_reports_its_scheduling(tmp_path):
    cycles = ("DCM", "ALMotion", "ALRobotPose")  # in the order of their priorities
    with running_stack(tmp_path, ["ALMemory", *cycles], clock="wall",
                       service_configs={n: {"stats_every_s": 0.2} for n in cycles}) as (cfg, _):
        url = f"tcp/127.0.0.1:{cfg.ports['ALMemory']}"
        with connect(url) as s:
            mem = s.service("ALMemory")
            end = time.monotonic() + 15
            while time.monotonic() < end and not {f"{n}/CycleStats/SchedPolicy" for n in cycles} \
                    <= set(mem.getDataList("SchedPolicy")):
                time.sleep(0.1)
            policies = [mem.getData(f"{n}/CycleStats/SchedPolicy") for n in cycles]
            dcm = policies[0]
            if can_fifo():
                assert policies == ["SCHED_FIFO"] * 3
                prio = [mem.getData(f"{n}/CycleStats/SchedPriority") for n in cycles]
                assert prio[0] > prio[1] > prio[2], prio
                # and Zenoh's transport threads (rx-N, tx-N, net-N) that carry frames and commands
                end = time.monotonic() + 5
                while time.monotonic() < end and not all(
                        mem.getData(f"{n}/CycleStats/TransportThreadsRealtime") for n in cycles):
                    time.sleep(0.1)
                assert all(mem.getData(f"{n}/CycleStats/TransportThreadsRealtime") >= 3 for n in cycles)
                # net-N among them: left normal, a telemetry flood held the frames there
                for module in ("dcm", "motion", "robotpose"):
                    threads = zenoh_threads(tmp_path, module)
                    carry = {k: v for k, v in threads.items() if k.split("-")[0] in ("rx", "tx", "net")}
                    assert {"rx", "tx", "net"} <= {k.split("-")[0] for k in carry}, threads
                    assert set(carry.values()) == {os.SCHED_FIFO}, (module, threads)
                assert mem.getData("DCM/CycleStats/MemoryLocked") is True
            else:
                assert dcm == "SCHED_OTHER" and "CAP_SYS_NICE" in mem.getData("DCM/CycleStats/RealtimeRefused")
        stack = tmp_path / "stack.yaml"
        r = cli("services", stack=stack)
        assert r.returncode == 0, r.stderr
        line = next(ln for ln in r.stdout.splitlines() if ln.startswith("DCM"))
        assert ("SCHED_FIFO 80, memory locked" in line) if can_fifo() else ("refused" in line), r.stdout
        motion = next(ln for ln in r.stdout.splitlines() if ln.startswith("ALMotion"))
        assert ("SCHED_FIFO 70, memory locked" in motion) if can_fifo() else ("refused" in motion), r.stdout
        assert json.loads(cli("--json", "services", stack=stack).stdout)["ALMemory"] == {}


def test_commands_travel_first_and_undropped_frames_next(tmp_path):
    """The actuator commands go at real-time priority, express, blocking on congestion; the
    sensor frames at interactive-high priority; telemetry (ALMemory inserts) at data priority."""
    import threading

    import zenoh

    from zenoqi.services.runtime.config import StackConfig, load_model
    with running_stack(tmp_path, ["ALMemory", "DCM", "ALRobotPose", "ALMotion"], clock="sim") as (cfg, _):
        seen: dict[str, set] = {"actuators": set(), "sensors": set(), "insert": set()}
        lock = threading.Lock()

        def tap(sample):
            kind = str(sample.key_expr).rsplit("/", 1)[-1]
            with lock:
                seen.setdefault(kind, set()).add((str(sample.priority), sample.express, str(sample.congestion_control)))

        z = load_model(tmp_path / "stack.yaml", StackConfig).client_zenoh().open()
        try:
            subs = [
                z.declare_subscriber(k, tap) for k in ("nao/DCM/actuators", "nao/DCM/sensors", "nao/ALMemory/insert")
            ]
            with connect(f"tcp/127.0.0.1:{cfg.ports['ALMemory']}") as s:
                s.service("ALMotion").setStiffnesses("Head", 1.0)
                s.service("ALMotion").setAngles("HeadYaw", 0.2, 0.2)
                end = time.monotonic() + 10
                while time.monotonic() < end and not all(seen.values()):
                    time.sleep(0.05)
            for sub in subs:
                sub.undeclare()
        finally:
            z.close()
        block = str(zenoh.CongestionControl.BLOCK)
        assert seen["actuators"] == {(str(zenoh.Priority.REAL_TIME), True, block)}
        assert seen["sensors"] == {(str(zenoh.Priority.INTERACTIVE_HIGH), True, block)}
        assert {p for p, _, _ in seen["insert"]} == {str(zenoh.Priority.DATA)}


def test_a_long_inverse_kinematics_call_does_not_stop_the_motion_cycle(tmp_path):
    """A 20 s Cartesian path of both arms and the head is solved in 600 IK points before it
    starts, and its 600 samples are checked for self-collision: most of a second of work. Run
    outside the service's lock (the self-collision check too: it held the lock for 150-190 ms
    and the frames waited behind it, long enough for the safe state), ALMotion's cycle, real-time
    as shipped, goes on meanwhile and no frame is missed for 100 ms (the default
    sensor_timeout_ms); holding the lock, the cycle stops for the whole plan."""
    with running_stack(tmp_path, ["ALMemory", "DCM", "ALRobotPose", "ALMotion"], clock="wall",
                       service_configs={"ALMotion": {"stats_every_s": 0.2}}) as (cfg, _):
        with connect(f"tcp/127.0.0.1:{cfg.ports['ALMemory']}") as s:
            m, mem = s.service("ALMotion"), s.service("ALMemory")
            end = time.monotonic() + 15
            while not mem.getDataList("ALMotion/CycleStats/Skipped") and time.monotonic() < end:
                time.sleep(0.1)
            # the robot read: on a busy machine the first frames may come after ALMotion's first
            # cycles (positions asked before them are refused, not zeros)
            while time.monotonic() < end + 15:
                try:
                    m.getAngles("Body", False)
                    break
                except MotionRefused:
                    time.sleep(0.1)
            names = ["LArm", "RArm", "Head"]
            paths = []
            for n in names:
                p = m.getPosition(n, 0, False)
                a = list(p)
                a[2] += 0.01 if n != "Head" else 0.0
                paths.append([a, list(p)])
            safe: list[str] = []
            mem.subscriber("ALMotion/SafeState").signal.connect(safe.append)
            time.sleep(0.5)
            before = mem.getData("ALMotion/CycleStats/Skipped")
            t = time.perf_counter()
            task = m.post.positionInterpolations(names, 0, paths, [7, 7, 56], [[10.0, 20.0]] * 3)
            while not m.getTaskList() and time.perf_counter() - t < 10:  # planned: the motion has begun
                time.sleep(0.01)
            planning = time.perf_counter() - t
            if m.wait(task, 1):
                m.result(task)  # an error, if it ended early
            m.killAll()
            m.wait(task, 10000)
            time.sleep(0.6)
            skipped = mem.getData("ALMotion/CycleStats/Skipped") - before
        slots = planning / 0.02
        assert planning > 0.3, f"planning took {planning * 1000:.0f} ms: too short to tell"
        assert not any(safe), f"the safe state during the plan: {safe}"
        # the claim: the cycle goes on while the plan is made (holding the lock, it skipped them
        # all); how many slots a plan costs depends on the machine (14 % once on a fresh one, the
        # GIL shared with the solver): a figure for a benchmark, not a pass mark
        assert skipped <= 0.5 * slots, f"{skipped} of {slots:.0f} cycle slots skipped while planning"


def test_a_flood_of_calls_does_not_delay_the_sim_clock(tmp_path):
    """Three clients call ALMotion, the DCM and ALMemory as fast as they can (reads that take
    ALMotion's lock, the DCM's trace, a 50-key getListData) while the robot stands under the
    sim clock. The DCM may not wait more than 0.5 s for a tick's ack (5 s by default), so a call
    that held a cycle for that long would show as a lockstep timeout and as cycles the others
    skipped. Every DCM second keeps its 100 frames, consecutive, 10 ms apart, and no cycle
    service misses a tick."""
    import threading
    keys50 = [f"Device/SubDeviceList/{j}/Position/Sensor/Value" for j in
              ("HeadYaw", "HeadPitch", "LKneePitch", "RKneePitch", "LAnklePitch")] * 10
    with running_stack(tmp_path, ["ALMemory", "DCM", "ALRobotPose", "ALMotion"], clock="sim",
                       service_configs={"DCM": {"ack_timeout_s": 0.5, "stats_every_s": 0.2},
                                        "ALMotion": {"stats_every_s": 0.2},
                                        "ALRobotPose": {"stats_every_s": 0.2}}) as (cfg, _):
        url = f"tcp/127.0.0.1:{cfg.ports['ALMemory']}"
        frames: list[tuple[int, float]] = []
        with connect(url) as s:
            mem = s.service("ALMemory")
            s.service("ALMotion").wakeUp()
            sub = s.subscribe("nao/DCM/sensors", lambda _k, f: frames.append((f["cycle"], f["time"])))
            stop, calls, errors = threading.Event(), [0, 0, 0], []

            def client(i: int) -> None:
                try:
                    with connect(url) as c:
                        m, dcm, cm = c.service("ALMotion"), c.service("DCM"), c.service("ALMemory")
                        call = (lambda: (m.getAngles("Body", True), m.getRobotPosition(False)),
                                lambda: (dcm.getCommandTrace(100), dcm.getStatus()),
                                lambda: cm.getListData(keys50))[i]
                        while not stop.is_set():
                            call()
                            calls[i] += 1
                except Exception as exc:  # the assertion below names it
                    errors.append(f"client {i}: {exc!r}")

            def stat(service: str, field: str) -> int:
                return mem.getData(f"{service}/CycleStats/{field}") or 0

            time.sleep(1.0)
            before = {sv: stat(sv, "Skipped") for sv in ("ALMotion", "ALRobotPose")}
            threads = [threading.Thread(target=client, args=(i,)) for i in range(3)]
            for t in threads:
                t.start()
            t0 = time.monotonic()
            time.sleep(6.0)
            stop.set()
            for t in threads:
                t.join(10)
            wall = time.monotonic() - t0
            time.sleep(0.5)  # the last stats
            skipped = {sv: stat(sv, "Skipped") - n for sv, n in before.items()}
            timeouts = mem.getData("DCM/LockstepTimeouts")
            sub.undeclare()
    assert not errors, errors
    assert min(calls) > 50, f"the flood was too thin to tell: {calls} calls"
    cycles = [c for c, _ in frames]
    assert cycles == list(range(cycles[0], cycles[0] + len(cycles))), "a frame is missing or out of order"
    assert all(abs(t - frames[0][1] - (c - cycles[0]) * 0.010) < 1e-9 for c, t in frames), "frames not 10 ms apart"
    assert timeouts == 0, f"the DCM waited out {timeouts} acks: a call held a cycle for 0.5 s"
    assert skipped == {"ALMotion": 0, "ALRobotPose": 0}, skipped
    sim_s = (cycles[-1] - cycles[0]) * 0.010
    assert sim_s > 0.1 * wall, f"only {sim_s:.2f} DCM seconds in {wall:.1f} s of wall clock under the flood"
    print(f"flood: {calls} calls, {len(frames)} frames, {sim_s:.2f} DCM s in {wall:.1f} s of wall clock")
