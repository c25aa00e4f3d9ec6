"""The harness of the benchmarks that watch one robot (``bench falls``, ``walk``, ``getup``,
the postures test): the four services on a temporary stack, a session, and taps on the
simulator's truth, the detectors' decisions, the actuators and the events."""
from __future__ import annotations

import math
import sys
import tempfile
import threading
import time
from contextlib import ExitStack

from zenoqi.services.motion.fall_manager.config import FallManagerConfig
from zenoqi.shared_memory import keys as K

from .rig import FOUR, stack

DETECTORS = ("virtual", "prior_art", "tilt", "xcom")
#: the detector ALMotion acts on as shipped (its decision comes with its exact DCM time)
ACTING = FallManagerConfig().acting
#: bodies whose floor contact is not an impact: the soles and the hands
SUPPORT_BODIES = {"LAnkleRoll", "RAnkleRoll", "LWristYaw", "RWristYaw"}
#: the simulated sensors' noise in the evaluation (the same through LoLA)
NOISE = {"encoder_noise": 0.002, "fsr_noise": 0.02}
#: the leg stiffness cut, as the DCM receives it
CUT_KEY = K.device_name(K.joint_hardness_actuator("LKneePitch"))
#: the legs' stiffness in the DCM's frame (what the robot reports): limp when all are 0
LIMP_KEYS = tuple(K.joint_hardness_actuator(f"{s}{j}") for s in "LR" for j in ("HipPitch", "KneePitch", "AnklePitch"))



class Rig:
    """The four services, a session, and taps on truth, decisions, actuators and events."""

    def __init__(self, backend: str = "mujoco") -> None:
        self._exit = ExitStack()
        self.backend = backend
        if backend == "lola":  # the simulated NAO behind LoLA's socket, on the robot's own time
            from .lola import SimLolaProcess
            robot = self._exit.enter_context(SimLolaProcess(tempfile.mkdtemp(), "StandInit", 1.0, NOISE))
            clock, dcm = "wall", {"backend": "lola", "publish_truth": True, "backend_params": robot.backend_params()}
        elif backend == "mujoco":
            clock, dcm = "sim", {"publish_truth": True, "backend_params": {"posture": "StandInit", "stiffness": 1.0,
                                                                           **NOISE}}
        else:
            raise ValueError(f"bench falls: backend must be mujoco or lola, got {backend!r}")
        self.stack = self._exit.enter_context(stack(FOUR, clock, {"DCM": dcm}, timeout=60))
        self.s, keys = self.stack.session, self.stack.keys
        self.dcm, self.motion, self.pose = (
            self.s.service("DCM"),
            self.s.service("ALMotion"),
            self.s.service("ALRobotPose"),
        )
        self.lock = threading.Lock()
        self.now_ms = 0.0
        self.values: dict[str, float] = {}
        #: the simulator's torso (x, y, yaw) in the world, whether recording or not
        self.torso_pose = (0.0, 0.0, 0.0)
        #: the ankles' midpoint (x, y) with the torso's heading: the robot frame the odometry reports
        self.feet_pose = (0.0, 0.0, 0.0)
        self.run_start = 0.0
        self.recording = False
        self.clear()
        self._subs = [
            self.s.subscribe(keys.sensors(), self._on_frame),
            self.s.subscribe(keys.truth(), self._on_truth),
            self.s.subscribe(keys.insert(), self._on_insert),
            self.s.subscribe(keys.actuators(), self._on_act),
        ]

    def clear(self) -> None:
        with self.lock:
            self.first: dict[str, tuple[float, float | None]] = {}
            #: DCM time of the run's first push (what the lead is a share of: push to impact)
            self.push_ms: float | None = None
            #: DCM time of every push of the run
            self.pushes: list[float] = []
            #: the bodies whose floor contact is no impact: the soles and hands, and from the first
            #: push on whatever touched the floor then (a kneeling robot's knees and shins)
            self.not_impact = set(SUPPORT_BODIES)
            self._rebase = False
            #: the torso (x, y, heading) at the first push, and where it fell from there: clockwise
            #: degrees in the robot's frame at the push (x forward), the simulator's fall direction
            self.push_pose: tuple[float, float, float] | None = None
            self.fall_deg: float | None = None
            self.impact_ms: float | None = None
            self.cut_ms: float | None = None
            self.limp_ms: float | None = None
            self.head: list[tuple[float, float]] = []  # (ms, head z)
            self.head_impact_speed: float | None = None
            self.torso_z = 1.0
            #: (ms, first, virtual, CoM projection, whether the posture pre-filter let the virtual detector
            #: decide, the extrapolated CoM's margin outside the virtual polygon [m] or None)
            self.trace: list[tuple[float, list, list, list, bool, float | None]] = []
            self.snapshots: list[tuple[float, list[float]]] = []   # (ms, qpos) every 50 ms

    def _on_frame(self, _k, f) -> None:
        self.now_ms = f["time"] * 1000.0
        self.values = f["values"]
        if self.recording and self.limp_ms is None and self.cut_ms is not None and \
                all(f["values"].get(k, 1.0) == 0.0 for k in LIMP_KEYS):
            self.limp_ms = self.now_ms  # the robot's own frame says the legs are limp

    def _on_truth(self, _k, gt) -> None:
        q = gt["torso_quat"]  # w, x, y, z: the heading about the vertical, unwrapped (turns add up)
        yaw = math.atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] ** 2 + q[3] ** 2))
        turned = self.torso_pose[2] + math.remainder(yaw - self.torso_pose[2], 2 * math.pi)
        self.torso_pose = (gt["torso_pos"][0], gt["torso_pos"][1], turned)
        feet = [gt["bodies"][f"{side}AnkleRoll"] for side in "LR"]
        self.feet_pose = ((feet[0][0] + feet[1][0]) / 2, (feet[0][1] + feet[1][1]) / 2, turned)
        if not self.recording:
            return
        with self.lock:
            t = self.now_ms  # DCM time, as the decisions (the simulator's own clock includes settling)
            self.torso_z = gt["torso_pos"][2]
            if not self.snapshots or t - self.snapshots[-1][0] >= 50.0:
                self.snapshots.append((t, gt["qpos"]))
            self.head.append((t, gt["bodies"]["HeadPitch"][2]))
            touching = {b for b, f in gt["contacts"].items() if f > 1.0}
            if self._rebase:  # the first push: an impact is a new contact since
                self._rebase, self.impact_ms = False, None
                self.not_impact = SUPPORT_BODIES | touching
                self.push_pose = self.torso_pose
            if self.impact_ms is None and touching - self.not_impact:
                self.impact_ms = t
                if self.push_pose is not None:
                    x0, y0, yaw = self.push_pose
                    dx, dy = self.torso_pose[0] - x0, self.torso_pose[1] - y0
                    fwd, left = math.cos(yaw) * dx + math.sin(yaw) * dy, -math.sin(yaw) * dx + math.cos(yaw) * dy
                    self.fall_deg = math.degrees(math.atan2(-left, fwd))
            if self.head_impact_speed is None and {"HeadPitch", "HeadYaw"} & touching and len(self.head) > 3:
                (t0, z0), (t1, z1) = self.head[-4], self.head[-2]
                self.head_impact_speed = max(0.0, (z0 - z1) / max(1e-3, (t1 - t0) / 1000.0))

    def _on_insert(self, _k, batch) -> None:
        if not self.recording or not isinstance(batch, dict):
            return
        with self.lock:
            # stamped with the latest frame seen (within a DCM period); the acting detector's
            # decision also comes with its exact DCM time
            exact = batch.get(K.FM_DECISION_TIME)
            if K.FM_COM_PROJECTION in batch:
                v, x = batch.get(K.fm_detector("virtual")), batch.get(K.fm_detector("xcom"))
                self.trace.append((self.now_ms, batch.get(K.FM_FIRST_POLYGON) or [],
                                   batch.get(K.FM_VIRTUAL_POLYGON) or [],
                                   batch[K.FM_COM_PROJECTION],
                                   isinstance(v, dict) and v.get("margin") is not None,
                                   x.get("margin") if isinstance(x, dict) else None))
            for det in DETECTORS:
                d = batch.get(K.fm_detector(det))
                if isinstance(d, dict) and d.get("falling") and det not in self.first:
                    exact_ms = float(exact) * 1000.0 if isinstance(exact, (int, float)) else None
                    fresh = exact_ms is not None and exact_ms >= self.run_start  # not the last fall's
                    t = exact_ms if det == ACTING and fresh and exact_ms is not None else self.now_ms
                    self.first[det] = (t, d.get("direction"))

    def _on_act(self, _k, cmds) -> None:
        if not self.recording or self.cut_ms is not None or not isinstance(cmds, list):
            return
        for c in cmds:
            if isinstance(c, list) and c and c[0] == CUT_KEY and c[2][-1][0] == 0.0:
                self.cut_ms = float(c[2][-1][1])  # the command's own DCM time: exact

    def push(self, direction: float, impulse: float) -> None:
        """The simulator's torso impulse [N*s] towards ``direction`` (clockwise deg, x forward);
        the first of a run is timed, and from it on an impact is a new contact."""
        with self.lock:
            if self.push_ms is None:
                self.push_ms, self._rebase = self.now_ms, True
            self.pushes.append(self.now_ms)
        self.dcm.injectFault("push", {"direction": direction, "impulse": impulse})

    def wait(self, ms: float) -> None:
        t0 = self.dcm.getTime()
        while self.dcm.getTime() < t0 + ms:
            time.sleep(0.01)

    def wait_for(self, cond, ms: float = 10000) -> bool:
        t0 = self.dcm.getTime()
        while not cond():
            if self.dcm.getTime() > t0 + ms:
                return False
            time.sleep(0.02)
        return True

    def reset(self, fall_manager: bool) -> None:
        self.recording = False
        self.motion.stopMove()
        self.wait_for(lambda: not self.motion.moveIsActive(), 5000)
        for _attempt in range(3):
            # off while the robot is moved: the jump of a placement read as a fall, the reflex
            # let the robot down, and the next placement had to follow (after a get-up, always)
            self.motion.setFallManagerEnabled(False)
            self.dcm.injectFault("clear")
            self.dcm.injectFault("posture", {"name": "StandInit"})
            self.wait(100)
            self.motion.setFallManagerEnabled(True)
            if self.wait_for(lambda: self.motion.getFallManagerState()["state"] == "Monitoring"
                             and self.pose.getPosture() == "Stand", 10000):
                break
            # seen once in a long suite: said, and the robot put down again
            st = self.motion.getFallManagerState()
            print(f"    (reset: after 10 s the fall manager is {st['state']} and ALRobotPose says "
                  f"{self.pose.getPosture()}; placing the robot again)", file=sys.stderr)
        else:
            raise RuntimeError("the robot could not be put back standing with the fall manager monitoring")
        self.motion.wakeUp()
        self.motion.setFallManagerEnabled(fall_manager)
        self.wait(300)
        self.clear()
        self.run_start = self.now_ms
        self.recording = True

    def close(self) -> None:
        for s in self._subs:
            s.undeclare()
        self._exit.close()
