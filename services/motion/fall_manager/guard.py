"""The fall manager's place in ALMotion: the fall check locked to the DCM's frames, its lock,
the judgement of how the robot is found at start, and what the fall manager publishes.

Threads (``docs/THREADS.md`` has the whole contract):

- :meth:`FallGuard.on_frame` runs on the frame subscriber's thread, outside the service's lock,
  on every DCM frame: it holds :attr:`FallGuard.lock` while the pipeline decides and the
  reflex's commands leave, so no part's command can slip in between (``MotionBus`` takes the
  same lock to send);
- everything else runs in ALMotion's cycle or its RPCs, under the service's lock. What they
  read of the pipeline needs no lock: the pipeline replaces its results whole (the support,
  the decisions) and each is read once into a local; only the kinematic model, updated in
  place, is read under :attr:`FallGuard.lock`.

The cycle learns of falls by their count (:meth:`FallGuard.new_falls`): a fall that came and
went to Fallen between two cycles is still seen.
"""
from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from typing import Any

from zenoqi.robot_sim.description.geometry import trunk_tilt
from zenoqi.shared_memory import keys as K

from .config import FallManagerConfig
from .pipeline import FallPipeline
from .start import judge_start

log = logging.getLogger("zenoqi.motion")


class FallGuard:
    def __init__(self, config: FallManagerConfig, lock: threading.Lock, send_reflex: Callable[[list], None],
                 event: Callable[[str, Any], None]) -> None:
        """``lock`` orders the reflex's commands against every other (the motion bus's reflex
        lock); ``send_reflex`` sends commands without a task; ``event`` raises an event."""
        self.config = config
        self.pipeline = FallPipeline(config)
        self.manager = self.pipeline.manager
        self.lock = lock
        self._send, self._event = send_reflex, event
        #: DCM time of the first frame until the robot is judged; then whether it was
        self._judging_since: float | None = None
        self.judged = False
        self._falls_seen = 0
        #: what the last frame's check cost [ns] (written by the frame thread, one int)
        self.decide_ns = 0

    # -- the frame thread ----------------------------------------------------------------------
    def on_frame(self, values: dict[str, Any], time_ms: float, pose_state: dict[str, Any] | None, walking: bool,
                 landing: Any, deliberate: bool = False) -> None:
        """One frame's fall check: ``pose_state`` ALRobotPose's latest (None: none fresh);
        ``walking`` and ``landing`` the walk's (a walking robot is on its feet, whatever the
        classifier makes of a stride); ``deliberate``: ALMotion moves the robot to or from the
        floor (the pre-filter's one exception it is told of). Not before the robot is judged."""
        if not self.judged:
            return
        t0 = time.perf_counter_ns()
        pose = "Stand" if walking else (pose_state["pose"] if pose_state is not None else None)
        raw = pose_state.get("raw") if pose_state is not None else None
        with self.lock:
            out = self.pipeline.step(values, time_ms, pose, None, raw, landing, walking, deliberate)
            if out.commands:
                self._send(out.commands)
        for name, value in out.events.items():
            self._event(name, value)
        self.decide_ns = time.perf_counter_ns() - t0

    # -- the cycle -------------------------------------------------------------------------------
    def judge_start(self, raw_pose: str | None, angle_x: float, angle_y: float, time_ms: float) -> str | None:
        """The first cycles: is the robot on its feet or on the floor (``start.py``)? None while
        a pose is awaited; then the verdict, once. A robot found on the floor is made limp and
        said fallen before the frame thread's check begins."""
        if self.judged:
            return self.manager.state
        if self._judging_since is None:
            self._judging_since = time_ms
        tilt = trunk_tilt(angle_x, angle_y)
        verdict = judge_start(raw_pose, tilt, time_ms - self._judging_since, self.config.pose_timeout_s * 1000.0)
        if verdict is None:
            return None
        if verdict == "Fallen":
            log.warning("found the robot on the floor (pose %s, trunk tilt %.2f rad): Fallen", raw_pose, tilt)
            with self.lock:
                out = self.manager.found_fallen(time_ms)
                if out.commands:
                    self._send(out.commands)
            for name, value in out.events.items():
                self._event(name, value)
        self._falls_seen = self.manager.falls
        self.judged = True  # last: the frame thread checks from here on
        return verdict

    def new_falls(self) -> bool:
        """Whether a fall began since the last call (the cycle ends the tasks it preempted)."""
        falls = self.manager.falls
        new, self._falls_seen = falls != self._falls_seen, falls
        return new

    @property
    def falls(self) -> int:
        return self.manager.falls

    @property
    def state(self) -> str:
        return self.manager.state

    @property
    def enabled(self) -> bool:
        return self.manager.enabled

    @enabled.setter
    def enabled(self, on: bool) -> None:
        self.manager.enabled = bool(on)

    def feet_placements(self) -> dict:
        """The ankles' placements of the latest frame's kinematics (the frame thread updates it)."""
        with self.lock:
            return {f: self.pipeline.kin.placement(f"{f[0]}AnkleRoll") for f in K.FEET}

    def keys(self, decide_ns: int) -> dict[str, Any]:
        """The fall manager's ALMemory keys, from the last frame's decisions."""
        f, s = self.manager, self.pipeline.support
        keys: dict[str, Any] = {
            K.FM_STATE: f.state, K.FM_ENABLED: f.enabled, K.FM_CYCLE_MS: decide_ns / 1e6,
            K.FM_FIRST_POLYGON: s.first_polygon.tolist() if s else [],
            K.FM_VIRTUAL_POLYGON: s.virtual_polygon.tolist() if s else [],
            K.FM_COM_PROJECTION: s.com.tolist() if s else [],
            K.FM_NEAR_CONTACT: s.near if s else [], K.FM_FOOT_TILT: s.tilt if s else 0.0,
            K.FM_GROUND_FRAME: s.to_torso.tolist() if s is not None and s.to_torso is not None else [],
            K.FM_XCOM: xcom.tolist() if s is not None and (xcom := self._xcom()) is not None else [],
            K.FM_PREFILTER: self.pipeline.prefilter}
        contact = self.pipeline.contact.state
        keys.update({K.FOOT_CONTACT: float(any(contact.values())), K.LEFT_FOOT_CONTACT: float(contact["LFoot"]),
                     K.RIGHT_FOOT_CONTACT: float(contact["RFoot"])})
        for n, d in f.decisions.items():
            keys[K.fm_detector(n)] = d.to_dict()
        if (t := f.fall_time_ms) is not None:
            keys.update({K.FM_DIRECTION: f.fall_direction, K.FM_SECTOR: f.fall_sector, K.FM_DECISION_TIME: t / 1000.0})
        return keys

    def _xcom(self) -> Any:
        d = self.manager.detectors.get("xcom")
        return getattr(d, "point", None)

    def summary(self, pose: str | None) -> dict[str, Any]:
        """getFallManagerState's: everything the fall manager decided on the last frame."""
        f, s = self.manager, self.pipeline.support
        return {"state": f.state, "enabled": f.enabled, "acting": f.acting,
                "support": s.to_dict() if s else None,
                "decisions": {n: d.to_dict() for n, d in f.decisions.items()},
                "fall": {"time": (f.fall_time_ms or 0) / 1000.0, "direction": f.fall_direction,
                         "sector": f.fall_sector} if f.fall_time_ms is not None else None,
                "pose": pose, "prefilter": self.pipeline.prefilter, "lifted": self.pipeline.lifted}

    def support_polygon(self) -> list[list[float]]:
        s = self.pipeline.support
        return s.first_polygon.tolist() if s else []
