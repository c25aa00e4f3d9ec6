"""``zenoqi bench walk``: walks through the four processes: speed, truth against both odometries, detectors."""
from __future__ import annotations

import math
import threading
import time

import numpy as np

from robot_sim.sim import rpy_from_quat
from services.motion.fall_manager.config import FallManagerConfig
from services.motion.fall_manager.pipeline import FallPipeline
from services.motion.walk.engine import MoveConfig
from shared_memory import keys as K

from .rig import FOUR, Stack, stack


def bench_walk() -> None:
    """The walk through the four processes (sim clock): per case the speed reached, where the
    robot really went (simulator truth) against both odometries, and how often each fall
    detector's condition held on the walk's frames (the acting virtual polygon must stay
    silent; the prior-art feet polygon is what the patent improves on)."""
    with stack(FOUR, "sim", {"DCM": {"publish_truth": True}}) as st:
        _walks(st)


def _walks(st: Stack) -> None:
    s = st.session
    lock = threading.Lock()
    frames: list[dict] = []
    truth: dict = {}
    alarms: list = []

    def on_truth(_k, gt):
        with lock:
            truth["p"], truth["yaw"], truth["t"] = np.array(gt["torso_pos"]), rpy_from_quat(np.array(gt["torso_quat"]))[2], gt["time"]

    subs = [s.subscribe(st.keys.truth(), on_truth),
            s.subscribe(st.keys.sensors(), lambda _k, f: frames.append(f)),
            s.subscribe(st.keys.event(K.EV_ROBOT_IS_FALLING), lambda _k, v: alarms.append(v))]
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
