"""``zenoqi bench``: benchmarks that print their figures (never timed tests).

    zenoqi bench memory     remote getData latency, insertData throughput, getListData(100)
    zenoqi bench scheduler  start jitter of the wall-clock scheduler at 10 ms and 20 ms
    zenoqi bench sim        simulator steps per second and real-time factor
    zenoqi bench dcm        DCM cycle jitter and overruns, wall clock, MuJoCo backend
    zenoqi bench fall       fall-manager cycle cost; virtual polygon vs prior art vs tilt on 24 pushes
    zenoqi bench pose       ALRobotPose confusion matrix over perturbed postures, cost per cycle
    zenoqi bench latency    wall clock: fall condition in a DCM frame -> leg stiffness cut at the DCM
    zenoqi bench all
"""
from __future__ import annotations

import argparse
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def _pct(xs) -> str:
    a = np.asarray(xs) * 1e3
    return f"p50 {np.percentile(a, 50):.3f} ms, p99 {np.percentile(a, 99):.3f} ms, max {a.max():.3f} ms"


def bench_memory(n: int = 2000) -> None:
    import socket

    import yaml

    from shared_memory.client import Session

    from .runtime.config import StackConfig, load_model
    from .runtime.launcher import Supervisor
    tmp = Path(tempfile.mkdtemp())
    s0 = socket.socket()
    s0.bind(("127.0.0.1", 0))
    port = s0.getsockname()[1]
    s0.close()
    (tmp / "stack.yaml").write_text(yaml.safe_dump({
        "clock": "wall", "ports": {"ALMemory": port},
        "services": {"ALMemory": {"module": "services.almemory"}}}))
    sup = Supervisor(tmp / "stack.yaml", restart=False)
    sup.start(30)
    s = Session(load_model(tmp / "stack.yaml", StackConfig).client_zenoh().open())
    try:
        m = s.service("ALMemory")
        m.insertData("bench/key", 1.0)
        for _ in range(100):
            m.getData("bench/key")
        lat = []
        for _ in range(n):
            t = time.perf_counter()
            m.getData("bench/key")
            lat.append(time.perf_counter() - t)
        print(f"memory: remote getData over loopback, {n} calls: {_pct(lat)}")
        lat = []
        for i in range(n):
            t = time.perf_counter()
            m.insertData(f"bench/k{i % 100}", float(i))
            lat.append(time.perf_counter() - t)
        print(f"memory: remote insertData (RPC, one at a time): {1 / np.median(lat):.0f} calls/s")
        from shared_memory.codec import encode
        batch = 1000
        t = time.perf_counter()
        for i in range(50):
            s.z.put("nao/ALMemory/insert", encode({f"bench/b{j}": float(i) for j in range(batch)}))
        m.getData("bench/key")  # the puts are in order before this reply
        while m.getData("bench/b999") != 49.0:
            time.sleep(0.001)
        el = time.perf_counter() - t
        print(f"memory: batched inserts (put of 1000 keys, as the DCM frame path): {50 * batch / el:.0f} keys/s")
        keys = [f"bench/k{i}" for i in range(100)]
        lat = []
        for _ in range(500):
            t = time.perf_counter()
            m.getListData(keys)
            lat.append(time.perf_counter() - t)
        print(f"memory: getListData of 100 keys: {_pct(lat)}")
    finally:
        s.close()
        sup.stop()


def _temp_stack(services: list[str], clock: str, configs: dict[str, dict] | None = None) -> Path:
    """A stack of ``services`` on free loopback ports in a temp dir, configs copied from configs/."""
    import shutil
    import socket

    import yaml

    from .runtime.config import config_dir
    tmp = Path(tempfile.mkdtemp())
    for f in config_dir().glob("*.yaml"):
        shutil.copy(f, tmp / f.name)
    socks = [socket.socket() for _ in services]
    for so in socks:
        so.bind(("127.0.0.1", 0))
    ports = {n: so.getsockname()[1] for n, so in zip(services, socks)}
    for so in socks:
        so.close()
    base = yaml.safe_load((config_dir() / "stack.yaml").read_text())
    for name, extra in (configs or {}).items():
        cfg_file = tmp / base["services"][name]["config"]
        cfg = yaml.safe_load(cfg_file.read_text()) or {}
        cfg.update(extra)
        cfg_file.write_text(yaml.safe_dump(cfg))
    (tmp / "stack.yaml").write_text(yaml.safe_dump({
        "clock": clock, "ports": ports, "services": {n: base["services"][n] for n in services},
        "sim_participants": [n for n in base.get("sim_participants", []) if n in services]}))
    return tmp


def bench_latency(pushes: int = 10) -> None:
    """Wall clock, four processes: from the DCM frame in which the fall condition first holds to
    the leg stiffness cut arriving on the DCM's actuator topic (a tap beside the DCM sees both)."""
    import threading

    from services.motion.fall_manager.config import FallManagerConfig
    from services.motion.fall_manager.pipeline import FallPipeline
    from shared_memory.client import Session

    from .runtime.config import StackConfig, load_model
    from .runtime.launcher import Supervisor
    tmp = _temp_stack(["ALMemory", "DCM", "ALRobotPose", "ALMotion"], "wall")
    sup = Supervisor(tmp / "stack.yaml", restart=False)
    sup.start(60)
    s = Session(load_model(tmp / "stack.yaml", StackConfig).client_zenoh().open(), timeout=30)
    lock = threading.Lock()
    frames: list[tuple[float, dict]] = []   # (arrival, frame)
    cuts: list[float] = []                  # arrival of a LKneePitch hardness-0 command
    recording = threading.Event()

    def on_frame(_k, f):
        if recording.is_set():
            with lock:
                frames.append((time.perf_counter(), f))

    def on_act(_k, cmds):
        t = time.perf_counter()
        if isinstance(cmds, list) and any(isinstance(c, list) and c and c[0] == "LKneePitch/Hardness/Actuator/Value"
                                          and c[2][-1][0] == 0.0 for c in cmds):
            with lock:
                cuts.append(t)

    subs = [s.subscribe("nao/DCM/sensors", on_frame), s.subscribe("nao/DCM/actuators", on_act)]
    lat: list[float] = []
    try:
        motion, dcm, pose = s.service("ALMotion"), s.service("DCM"), s.service("ALRobotPose")
        for i in range(pushes):
            dcm.injectFault("posture", {"name": "StandInit"})
            end = time.monotonic() + 10
            while (motion.getFallManagerState()["state"] != "Monitoring" or pose.getPosture() != "Stand") \
                    and time.monotonic() < end:
                time.sleep(0.05)
            motion.wakeUp()
            time.sleep(0.5)
            with lock:
                frames.clear()
                cuts.clear()
            recording.set()
            dcm.injectFault("push", {"direction": [0, 180, 90, -90][i % 4], "impulse": 3.0 if i % 4 < 2 else 6.0})
            time.sleep(2.0)
            recording.clear()
            with lock:
                fr, cut = list(frames), list(cuts)
            # the first frame in which the acting detector's condition holds, on every 10 ms frame
            pipe = FallPipeline(FallManagerConfig())
            first = None
            for arrival, f in fr:
                obs = pipe.observe(f["values"], f["time"] * 1000.0, "Stand")
                if pipe.manager.detectors["virtual"].raw(obs).falling:
                    first = arrival
                    break
            if first is not None and cut:
                lat.append(cut[0] - first)
                print(f"  [{i + 1}/{pushes}] {1e3 * lat[-1]:.1f} ms", flush=True)
            else:
                print(f"  [{i + 1}/{pushes}] no fall condition or no cut seen", flush=True)
    finally:
        for sub in subs:
            sub.undeclare()
        s.close()
        sup.stop()
    if lat:
        print(f"fall latency (wall, frame where the CoM first leaves the virtual polygon -> leg stiffness cut "
              f"on nao/DCM/actuators), {len(lat)} falls: {_pct(lat)}")


def bench_dcm(seconds: float = 60.0) -> None:
    """ALMemory + DCM (MuJoCo backend) as processes in the wall clock; the DCM's own statistics."""
    from shared_memory.client import Session

    from .runtime.config import StackConfig, load_model
    from .runtime.launcher import Supervisor
    tmp = _temp_stack(["ALMemory", "DCM"], "wall")
    sup = Supervisor(tmp / "stack.yaml", restart=False)
    sup.start(60)
    s = Session(load_model(tmp / "stack.yaml", StackConfig).client_zenoh().open())
    try:
        m = s.service("ALMemory")
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            time.sleep(min(10.0, max(0.0, end - time.monotonic())))
            print(f"\r  dcm: {seconds - max(0.0, end - time.monotonic()):.0f} / {seconds:.0f} s", end="",
                  file=sys.stderr, flush=True)
        print(file=sys.stderr)
        st = {k: m.getData(f"DCM/CycleStats/{k}") for k in
              ("Count", "Overruns", "Skipped", "JitterP50Ms", "JitterP99Ms", "JitterMaxMs", "ExecP50Ms", "ExecP99Ms")}
        share = 100.0 * st["Overruns"] / max(1, st["Count"] + st["Skipped"])
        print(f"dcm (wall, mujoco, {seconds:.0f} s): {st['Count']} cycles, start jitter p50 {st['JitterP50Ms']:.3f} ms, "
              f"p99 {st['JitterP99Ms']:.3f} ms, max {st['JitterMaxMs']:.3f} ms; exec p50 {st['ExecP50Ms']:.3f} ms, "
              f"p99 {st['ExecP99Ms']:.3f} ms; overruns {st['Overruns']} ({share:.2f}%), skipped {st['Skipped']}")
    finally:
        s.close()
        sup.stop()


def bench_set(commands: int = 200) -> None:
    """Wall clock, ALMemory + DCM (MuJoCo) as processes: from a client's ``set`` to the DCM
    writing the command to the backend, by the RPC (``DCM.set``) and by the fire-and-forget
    actuator topic (the path ALMotion uses). Client and DCM stamp CLOCK_MONOTONIC, which all
    processes of a host share; commands are spaced off the 10 ms grid so they land anywhere
    in a cycle."""
    import random

    from shared_memory.client import Session
    from shared_memory.codec import encode

    from .runtime.config import StackConfig, load_model
    from .runtime.launcher import Supervisor
    tmp = _temp_stack(["ALMemory", "DCM"], "wall")
    sup = Supervisor(tmp / "stack.yaml", restart=False)
    sup.start(60)
    s = Session(load_model(tmp / "stack.yaml", StackConfig).client_zenoh().open(), timeout=10)
    rng = random.Random(7)
    try:
        dcm = s.service("DCM")
        dcm.getStatus()
        for path in ("rpc", "topic"):
            sent: list[float] = []
            for i in range(commands):
                cmd = ["HeadYaw/Position/Actuator/Value", "ClearAll", [[0.1 * (i % 5), 0]]]
                sent.append(time.monotonic())
                if path == "rpc":
                    dcm.set(cmd)
                else:
                    s.z.put("nao/DCM/actuators", encode(cmd))
                time.sleep(rng.uniform(0.011, 0.029))
                if (i + 1) % 50 == 0:
                    print(f"\r  set via {path}: {i + 1}/{commands}", end="", file=sys.stderr, flush=True)
            print(file=sys.stderr)
            time.sleep(0.1)
            trace = dcm.getCommandTrace(commands)
            if len(trace) != commands or any(w is None for _k, _a, w in trace):
                print(f"set via {path}: {len(trace)} of {commands} commands traced; incomplete")
                continue
            arrive = [a - t for t, (_k, a, _w) in zip(sent, trace)]
            write = [w - a for _k, a, w in trace]
            total = [w - t for t, (_k, _a, w) in zip(sent, trace)]
            print(f"set via {path}, {commands} commands: client -> DCM {_pct(arrive)}")
            print(f"    DCM -> backend write (waits for the next 10 ms cycle) {_pct(write)}")
            print(f"    client -> backend {_pct(total)}")
    finally:
        s.close()
        sup.stop()


def _rss_mb(pid: int | None) -> float:
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    except (OSError, TypeError):
        pass
    return float("nan")


def bench_soak(minutes: float = 10.0, clients: int = 3, sample_s: float = 30.0) -> None:
    """Wall clock, the four services with the MuJoCo NAO standing, ``clients`` remote clients
    hammering ALMemory (insert then read back) and one counting every sensor frame. Every
    ``sample_s``: each service's resident memory and overruns; at the end: frames seen against
    frames published, inserts lost, growth between the first and the last samples."""
    import threading

    from shared_memory.client import Session

    from .runtime.config import StackConfig, load_model
    from .runtime.launcher import Supervisor
    names = ["ALMemory", "DCM", "ALRobotPose", "ALMotion"]
    tmp = _temp_stack(names, "wall", {"DCM": {"backend_params": {"posture": "StandInit", "stiffness": 1.0}}})
    sup = Supervisor(tmp / "stack.yaml", restart=False)
    sup.start(60)
    cfg = load_model(tmp / "stack.yaml", StackConfig)
    stop = threading.Event()
    counts = {"frames": 0, "calls": 0, "lost": 0, "errors": 0}
    lock = threading.Lock()
    frames_seen: list[int] = []

    def on_frame(_k, f):
        with lock:
            counts["frames"] += 1
            frames_seen.append(f["cycle"])

    def hammer(i: int) -> None:
        with Session(cfg.client_zenoh().open(), timeout=5) as c:
            mem, n = c.service("ALMemory"), 0
            while not stop.is_set():
                key = f"soak/client{i}/k{n % 500}"
                try:
                    mem.insertData(key, n)
                    if mem.getData(key) != n:
                        with lock:
                            counts["lost"] += 1
                    mem.getListData(["Device/SubDeviceList/HeadYaw/Position/Sensor/Value", "robotPose"])
                except Exception:
                    with lock:
                        counts["errors"] += 1
                n += 1
                with lock:
                    counts["calls"] += 3
                time.sleep(0.002)  # busy remote clients, not a denial of service on 2 cores

    s = Session(cfg.client_zenoh().open(), timeout=10)
    sub = s.subscribe("nao/DCM/sensors", on_frame)
    threads = [threading.Thread(target=hammer, args=(i,), daemon=True) for i in range(clients)]
    for t in threads:
        t.start()
    mem = s.service("ALMemory")
    samples: list[dict] = []
    t0 = time.monotonic()
    try:
        s.service("ALMotion").wakeUp()
        while True:
            time.sleep(max(0.0, min(sample_s, minutes * 60 - (time.monotonic() - t0))))
            left = minutes * 60 - (time.monotonic() - t0)
            pids = sup.pids()
            row = {"t": time.monotonic() - t0, **{f"rss:{n}": _rss_mb(pids[n]) for n in names}}
            for n in names[1:]:
                row[f"over:{n}"] = mem.getData(f"{n}/CycleStats/Overruns")
                row[f"count:{n}"] = mem.getData(f"{n}/CycleStats/Count")
            row["skipped"] = mem.getData("DCM/CycleStats/Skipped")
            with lock:
                row.update(counts)
            samples.append(row)
            print(f"  soak {row['t'] / 60:5.1f} / {minutes:g} min: rss MB " +
                  " ".join(f"{n} {row[f'rss:{n}']:.0f}" for n in names) +
                  f"; overruns {[row[f'over:{n}'] for n in names[1:]]}; calls {row['calls']}, frames {row['frames']}",
                  file=sys.stderr, flush=True)
            if left <= 0.5:
                break
        stop.set()
        for t in threads:
            t.join(10)
        time.sleep(1.5)  # the last statistics publication
        published = mem.getData("DCM/CycleStats/Count")
        skipped = mem.getData("DCM/CycleStats/Skipped")
    finally:
        sub.undeclare()
        s.close()
        sup.stop()
    first, last = samples[0], samples[-1]
    with lock:
        seen = sorted(set(frames_seen))
    # a skipped cycle (an overrun's catch-up) has no frame: a gap in the indices, not a loss
    missing = sum(b - a - 1 for a, b in zip(seen, seen[1:]))
    half = len(samples) // 2
    rate = lambda a, b: (b["over:DCM"] - a["over:DCM"]) / max(1e-9, (b["t"] - a["t"]) / 60)  # noqa: E731
    print(f"soak ({minutes:g} min, wall, 4 services, {clients} clients hammering ALMemory): "
          f"{last['calls']} client calls, {last['errors']} errors, {last['lost']} inserts read back wrong")
    print(f"    frames: {len(seen)} seen, {missing} cycle indices missing in between, DCM skipped {skipped} cycles "
          f"in all ({published} run)")
    if len(samples) >= 3:
        print(f"    DCM overruns per minute: first half {rate(samples[0], samples[half]):.1f}, "
              f"second half {rate(samples[half], samples[-1]):.1f}")
    for n in names:
        print(f"    {n}: rss {first[f'rss:{n}']:.1f} -> {last[f'rss:{n}']:.1f} MB "
              f"({last[f'rss:{n}'] - first[f'rss:{n}']:+.1f} MB after the first {first['t']:.0f} s)"
              + (f"; overruns {first[f'over:{n}']} -> {last[f'over:{n}']} of {last[f'count:{n}']} cycles"
                 if n != "ALMemory" else ""))


def bench_scheduler(seconds: float = 10.0) -> None:
    from .runtime.clock import WallClock
    from .runtime.scheduler import Scheduler
    for period in (0.010, 0.020):
        sched = Scheduler(period, WallClock())
        sched.run(lambda k, t: None, max_cycles=int(seconds / period))
        s = sched.stats.summary()
        print(f"scheduler {period * 1e3:.0f} ms: {s['Count']} cycles, start jitter p50 {s['JitterP50Ms']:.3f} ms, "
              f"p99 {s['JitterP99Ms']:.3f} ms, max {s['JitterMaxMs']:.3f} ms, overruns {s['Overruns']}")


def bench_sim(seconds: float = 20.0) -> None:
    from robot_sim.sim import NaoSim
    s = NaoSim()
    s.set_posture("StandInit", settle=0.5)
    n = int(seconds / s.timestep)
    t = time.perf_counter()
    s.step(seconds)
    el = time.perf_counter() - t
    print(f"sim: {n / el:.0f} physics steps/s ({s.timestep * 1e3:.0f} ms step), real-time factor {seconds / el:.1f}")
    t = time.perf_counter()
    for _ in range(500):
        s.read_sensors()
    print(f"sim: read_sensors (one DCM frame) {(time.perf_counter() - t) / 500 * 1e3:.3f} ms")


def _fall_run(direction: float, impulse: float, seed: int, pipe, record: list | None = None) -> dict:
    """``record`` collects the 20 ms frames the pipeline saw (to time it alone afterwards)."""
    """One push on the simulated robot with the fall pipeline in shadow mode (no reflex applied)."""
    from robot_sim.sim import NaoSim
    sim = NaoSim(seed=seed, encoder_noise=0.002, fsr_noise=0.02)
    sim.set_posture("StandInit")
    first: dict[str, tuple[float, float]] = {}
    impact = None
    for k in range(300):
        if k == 50:
            sim.push(direction, impulse)
        v = sim.read_sensors()
        if k % 2 == 0:
            obs = pipe.observe(v, k * 10.0, "Stand")
            decisions = {n: d.decide(obs) for n, d in pipe.manager.detectors.items()}
            if record is not None:
                record.append(v)
            for n, d in decisions.items():
                if d.falling and n not in first:
                    first[n] = (k * 10.0, d.direction)
        if impact is None and set(b for b, f in sim.floor_contacts().items() if f > 1.0) - {"LAnkleRoll", "RAnkleRoll"}:
            impact = k * 10.0
        sim.step(0.01)
    return {"first": first, "impact": impact, "fell": sim.d.qpos[2] < 0.2}


def bench_fall() -> None:
    """Fall-manager cycle cost, and the three detectors side by side on the same pushes."""
    from services.motion.fall_manager.config import FallManagerConfig
    from services.motion.fall_manager.sectors import sector
    from services.motion.fall_manager.pipeline import FallPipeline
    frames: list[dict] = []
    rows = []
    directions = [0, 45, 90, 135, 180, -135, -90, -45]
    impulses = [1.5, 3.0, 6.0]
    n = len(directions) * len(impulses)
    for i, (d, imp) in enumerate((d, imp) for d in directions for imp in impulses):
        pipe = FallPipeline(FallManagerConfig())
        r = _fall_run(d, imp, seed=i, pipe=pipe, record=frames)
        rows.append((d, imp, r))
        print(f"  [{i + 1}/{n}] push {d:+4d} deg {imp:.1f} N*s: {'fell' if r['fell'] else 'stood'}", flush=True)
    # the cycle alone, as ALMotion runs it (no physics in between to evict the caches)
    pipe = FallPipeline(FallManagerConfig())
    costs = []
    for k, v in enumerate(frames):
        t0 = time.perf_counter()
        obs = pipe.observe(v, k * 20.0, "Stand")
        for det in pipe.manager.detectors.values():
            det.decide(obs)
        costs.append(time.perf_counter() - t0)
    print(f"fall manager cycle (FK + CoM + contacts + polygons + 3 detectors) on the {len(costs)} frames "
          f"of the runs: {_pct(costs)}")
    print("detector    falls caught  lead before impact (median)  right sector  false alarms (pushes survived)")
    for det in ("virtual", "prior_art", "tilt"):
        falls = [(d, r) for d, _, r in rows if r["fell"]]
        stood = [r for _, _, r in rows if not r["fell"]]
        caught = [(d, r) for d, r in falls if det in r["first"] and (r["impact"] is None or r["first"][det][0] < r["impact"])]
        leads = [r["impact"] - r["first"][det][0] for _, r in caught if r["impact"] is not None]
        want = lambda d: sector(d)  # noqa: E731
        right = sum(1 for d, r in caught if sector(r["first"][det][1]) == want(d))
        false = sum(1 for r in stood if det in r["first"])
        print(f"{det:10s}  {len(caught):2d}/{len(falls):2d}         {np.median(leads) if leads else float('nan'):6.0f} ms"
              f"                    {right:2d}/{len(caught):2d}         {false}/{len(stood)}")


def bench_walk() -> None:
    """The walk through the four processes (sim clock): per case the speed reached, where the
    robot really went (simulator truth) against both odometries, and how often each fall
    detector's condition held on the walk's frames (the acting virtual polygon must stay
    silent; the prior-art feet polygon is what the patent improves on)."""
    import math
    import threading

    from robot_sim.sim import rpy_from_quat
    from services.motion.fall_manager.config import FallManagerConfig
    from services.motion.fall_manager.pipeline import FallPipeline
    from shared_memory.client import Session

    from .runtime.config import StackConfig, load_model
    from .runtime.launcher import Supervisor
    tmp = _temp_stack(["ALMemory", "DCM", "ALRobotPose", "ALMotion"], "sim", {"DCM": {"publish_truth": True}})
    sup = Supervisor(tmp / "stack.yaml", restart=False)
    sup.start(60)
    s = Session(load_model(tmp / "stack.yaml", StackConfig).client_zenoh().open(), timeout=30)
    lock = threading.Lock()
    frames: list[dict] = []
    truth: dict = {}
    alarms: list = []

    def on_truth(_k, gt):
        with lock:
            truth["p"], truth["yaw"], truth["t"] = np.array(gt["torso_pos"]), rpy_from_quat(np.array(gt["torso_quat"]))[2], gt["time"]

    subs = [s.subscribe("nao/sim/truth", on_truth),
            s.subscribe("nao/DCM/sensors", lambda _k, f: frames.append(f)),
            s.subscribe("nao/ALMemory/event/ALMotion/RobotIsFalling", lambda _k, v: alarms.append(v))]
    from services.motion.walk.engine import MoveConfig
    motion, cfg = s.service("ALMotion"), FallManagerConfig()
    period = MoveConfig().period()  # steps counted at the forward period: a rough count sideways
    cases = [("moveTo 1 m forward", (1.0, 0.0, 0.0)), ("moveTo 0.5 m left", (0.0, 0.5, 0.0)),
             ("moveTo 90 deg turn", (0.0, 0.0, math.pi / 2)), ("moveTo 0.5 m right", (0.0, -0.5, 0.0)),
             ("moveTo 1 m, 0.3 m left, 45 deg", (1.0, 0.3, math.pi / 4))]
    print("case                         ok   time   true (x, y, yaw)        sensor odom err  commanded odom err   speed    "
          "prior-art fires / steps   virtual fires")
    try:
        motion.wakeUp()
        for name, (x, y, th) in cases:
            time.sleep(0.5)
            with lock:
                p0, y0, t0 = truth["p"].copy(), truth["yaw"], truth["t"]
                frames.clear()
            odo0, cmd0 = motion.getRobotPosition(True), motion.getRobotPosition(False)
            ok = s.call("ALMotion", "moveTo", x, y, th, _timeout=300)
            with lock:
                p1, y1, t1, fr = truth["p"].copy(), truth["yaw"], truth["t"], list(frames)
            c, sn = math.cos(-y0), math.sin(-y0)
            d = p1 - p0
            true = np.array([c * d[0] - sn * d[1], sn * d[0] + c * d[1], math.remainder(y1 - y0, 2 * math.pi)])
            def rel(a, b):  # b seen from a: the move in the robot's frame at the start
                ca, sa = math.cos(-a[2]), math.sin(-a[2])
                dx, dy = b[0] - a[0], b[1] - a[1]
                return np.array([ca * dx - sa * dy, sa * dx + ca * dy, math.remainder(b[2] - a[2], 2 * math.pi)])
            so, co = rel(odo0, motion.getRobotPosition(True)), rel(cmd0, motion.getRobotPosition(False))
            pipe = FallPipeline(cfg)
            fires = {"virtual": 0, "prior_art": 0}
            prev = {k: False for k in fires}
            for f in fr:
                obs = pipe.observe(f["values"], f["time"] * 1000.0, "Stand")
                for k in fires:
                    now = pipe.manager.detectors[k].raw(obs).falling
                    fires[k] += int(now and not prev[k])  # episodes, not frames
                    prev[k] = now
            steps = max(1, round((t1 - t0) / period))
            dist = max(1e-6, float(np.hypot(true[0], true[1])))
            speed = dist / max(1e-6, t1 - t0)
            print(f"{name:28s} {str(ok):5s} {t1 - t0:5.1f}s  ({true[0]:+.3f}, {true[1]:+.3f}, {true[2]:+.2f})  "
                  f"{np.hypot(*(so[:2] - true[:2])):.3f} m {abs(so[2] - true[2]):.2f} rad  "
                  f"{np.hypot(*(co[:2] - true[:2])):.3f} m {abs(co[2] - true[2]):.2f} rad  {speed:.3f} m/s  "
                  f"{fires['prior_art']:3d} / {steps:3d}               {fires['virtual']}", flush=True)
        print(f"RobotIsFalling raised during the walks: {len(alarms)}")
    finally:
        for sub in subs:
            sub.undeclare()
        s.close()
        sup.stop()


def _confusion(title: str, names: list[str], labels: list[str], M: np.ndarray, truth: dict[str, str]) -> None:
    print(title)
    print(f"{'':12s}" + "".join(f"{lab[:7]:>8s}" for lab in labels))
    correct = wrong_standing = 0
    for i, name in enumerate(names):
        print(f"{name:12s}" + "".join(f"{x:8d}" for x in M[i]))
        correct += M[i, labels.index(truth[name])]
        if truth[name] not in ("Stand", "Crouch"):
            wrong_standing += M[i, labels.index("Stand")] + M[i, labels.index("Crouch")]
    total = max(1, int(M.sum()))
    print(f"correct {correct}/{total} ({100 * correct / total:.1f}%), non-standing labelled Stand/Crouch: {wrong_standing}")


def bench_pose(per_posture: int = 40) -> None:
    """ALRobotPose confusion matrices over perturbed postures, and the cost per cycle.

    (a) sensor perturbation: the robot at rest in the posture, its readings perturbed (joint
    offsets N(0, 0.05 rad), inertial angles N(0, 0.05 rad), FSR noise); (b) physical
    perturbation: the posture set with joints N(0, 0.05 rad) and torso N(0, 0.03 rad) off and
    let settle; samples where the robot ended elsewhere (torso attitude over 0.35 rad from the
    unperturbed settle: it fell or rolled) are counted apart, not labelled.
    """
    from robot_sim.description.postures import Posture, get
    from robot_sim.sim import NaoSim
    from services.robotpose.references import CLASSES
    from services.robotpose.service import ALRobotPose, RobotPoseConfig
    from shared_memory import keys as K
    from .runtime.config import StackConfig, config_dir
    svc = ALRobotPose(RobotPoseConfig(), StackConfig(), config_dir=config_dir())
    names = list(CLASSES)
    truth = {n: CLASSES[n][1] for n in names}
    labels = sorted(set(truth.values())) + ["Unknown"]
    A = np.zeros((len(names), len(labels)), int)
    B = np.zeros_like(A)
    left = {n: 0 for n in names}
    rng = np.random.default_rng(0)
    costs = []
    sim = NaoSim(seed=0, encoder_noise=0.005, fsr_noise=0.02)
    joint_keys = [K.joint_position_sensor(j) for j in K.BODY_JOINTS]
    imu_keys = [K.inertial("AngleX"), K.inertial("AngleY")]

    def classify(v: dict) -> str:
        svc.contacts.state = {f: False for f in svc.contacts.state}
        t0 = time.perf_counter()
        pose = svc.classify_frame(v)[0]
        costs.append(time.perf_counter() - t0)
        return pose

    for i, name in enumerate(names):
        p = get(name)
        sim.set_posture(name, settle=2.0)
        rest = sim.read_sensors()
        up0 = np.array([rest[k] for k in imu_keys])
        for _ in range(per_posture):
            v = dict(rest)
            for k in joint_keys:
                v[k] += rng.normal(0, 0.05)
            for k in imu_keys:
                v[k] += rng.normal(0, 0.05)
            for f in K.FEET:
                v[K.fsr_total(f)] = max(0.0, v[K.fsr_total(f)] + rng.normal(0, 0.05))
            A[i, labels.index(classify(v))] += 1
        for _ in range(per_posture):
            angles = {j: a + rng.normal(0, 0.05) for j, a in p.angles.items()}
            sim.set_posture(Posture(name, p.family, p.torso_roll + rng.normal(0, 0.03),
                                    p.torso_pitch + rng.normal(0, 0.03), angles), settle=1.0)
            v = sim.read_sensors()
            if np.abs(np.array([v[k] for k in imu_keys]) - up0).max() > 0.35:
                left[name] += 1
                continue
            B[i, labels.index(classify(v))] += 1
        print(f"  [{i + 1}/{len(names)}] {name}", flush=True)
    _confusion("(a) sensor perturbation (rows: posture, columns: ALRobotPose's pose)", names, labels, A, truth)
    _confusion("(b) physical perturbation, settled in the posture", names, labels, B, truth)
    print("(b) samples that left the posture while settling: "
          + ", ".join(f"{n} {c}" for n, c in left.items() if c) + f" (of {per_posture} each)")
    print(f"classification per cycle: {_pct(costs)}")


def run(args: argparse.Namespace) -> int:
    print(f"machine: {platform.node()} {platform.machine()} {platform.processor() or ''}, "
          f"Python {platform.python_version()}, {__import__('os').cpu_count()} cores")
    what = args.what
    if what in ("memory", "all"):
        bench_memory()
    if what in ("scheduler", "all"):
        bench_scheduler(args.seconds)
    if what in ("sim", "all"):
        bench_sim()
    if what in ("dcm", "all"):
        bench_dcm(args.dcm_seconds)
    if what in ("fall", "all"):
        bench_fall()
    if what in ("pose", "all"):
        bench_pose()
    if what in ("latency", "all"):
        bench_latency()
    if what in ("set", "all"):
        bench_set()
    if what in ("walk", "all"):
        bench_walk()
    if what == "falls":  # the evaluation suite (minutes): not part of "all"
        from .evaluation import bench_falls
        bench_falls()
    if what == "timing":
        from .evaluation import bench_timing
        bench_timing(args.seconds_per_phase)
    if what == "soak":  # ten minutes: not part of "all"
        bench_soak(args.minutes)
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bench", help="benchmarks that print figures")
    p.add_argument("what", choices=["memory", "scheduler", "sim", "dcm", "fall", "pose", "latency", "set", "walk", "falls", "timing", "soak", "all"])
    p.add_argument("--dcm-seconds", type=float, default=60.0, help="length of the DCM wall-clock run")
    p.add_argument("--seconds", type=float, default=10.0, help="scheduler run length per period")
    p.add_argument("--minutes", type=float, default=10.0, help="length of the soak run")
    p.add_argument("--seconds-per-phase", type=float, default=60.0, help="bench timing: idle and loaded phases")
    p.set_defaults(func=run)


def main() -> int:
    p = argparse.ArgumentParser(prog="python -m services.bench")
    sub = p.add_subparsers(dest="cmd", required=True)
    register(sub)
    return run(p.parse_args(["bench", *sys.argv[1:]]))


if __name__ == "__main__":
    sys.exit(main())
