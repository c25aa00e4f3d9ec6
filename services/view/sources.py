"""Where the view's data comes from: a running stack (Zenoh) or a DCM recording (MCAP).

Live, the view is one more client: it subscribes and never queries in a cycle's path. Zenoh's
callbacks only hand data over (the latest frame in a slot, older ones dropped; ALMemory
batches and events in a queue); one worker thread logs, so a slow browser or a busy machine
drops view frames, never the stack's.
"""
from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from zenoqi.services.dcm.recorder import read_commands, read_frames
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.errors import ZenoqiError

from .scene import Scene

log = logging.getLogger("zenoqi.view")


class LiveSource:
    """Feeds ``scene`` from a stack's topics: at most ``rate_hz`` frames a second of the wall
    clock (the view is for eyes: a sim clock running faster than real time is not drawn faster)."""

    def __init__(self, session: Session, scene: Scene, rate_hz: float = 30.0) -> None:
        if not rate_hz > 0:
            raise ValueError(f"rate_hz must be > 0, got {rate_hz!r}")
        self.session, self.scene, self.period_s = session, scene, 1.0 / rate_hz
        self._frame: dict | None = None
        self._qpos: list[float] | None = None
        self._inbox: queue.SimpleQueue = queue.SimpleQueue()
        self._wake = threading.Event()
        self._stop = threading.Event()
        self.frames_seen = self.frames_logged = 0
        keys = session.keys
        self._subs = [session.subscribe(keys.sensors(), self._on_frame),
                      session.subscribe(keys.truth(), self._on_truth),
                      session.subscribe(keys.insert(), lambda _k, b: self._put(("memory", b))),
                      session.subscribe(keys.pose(), lambda _k, p: self._put(("pose", p))),
                      session.subscribe(keys.event(), lambda k, v: self._put(("event", keys.strip_event(k), v)))]
        self._seed()
        self._thread = threading.Thread(target=self._run, name="view-live", daemon=True)
        self._thread.start()

    def _seed(self) -> None:
        """What was decided before the view came: the posture and the fall manager's state."""
        wanted = [K.ROBOT_POSE, K.FM_STATE, K.FM_SECTOR, K.WALK_ODOMETRY]
        try:
            memory = self.session.service("ALMemory")
            known = set(memory.getDataListName())
            present = [k for k in wanted if k in known]
            if present:
                self._put(("memory", dict(zip(present, memory.getListData(present)))))
        except ZenoqiError as exc:  # no ALMemory (a bare DCM, a replay): the topics will tell
            log.info("view: ALMemory not read at start: %s", exc)

    # Zenoh's threads: hand over and return
    def _on_frame(self, _key: str, frame: Any) -> None:
        if isinstance(frame, dict) and isinstance(frame.get("values"), dict):
            self.frames_seen += 1
            self._frame = frame
            self._wake.set()

    def _on_truth(self, _key: str, truth: Any) -> None:
        if isinstance(truth, dict) and isinstance(truth.get("qpos"), list):
            self._qpos = truth["qpos"]

    def _put(self, item: tuple) -> None:
        self._inbox.put(item)
        self._wake.set()

    # the view's worker
    def _run(self) -> None:
        last_logged = -float("inf")
        while not self._stop.is_set():
            self._wake.wait(0.2)
            self._wake.clear()
            self._drain()
            frame = self._frame
            if frame is None:
                continue
            now = time.monotonic()
            if now - last_logged >= self.period_s:
                self._frame = None
                last_logged = now
                self.scene.frame(float(frame.get("time", 0.0)), frame["values"], self._qpos)
                self.frames_logged += 1
            else:
                self._wake.wait(self.period_s - (now - last_logged))

    def _drain(self) -> None:
        """Take what had come when the pass began, no more (on a busy machine the inserts came
        faster than a starved view took them one by one, and no frame was ever drawn); the
        memory inserts merged into one (the latest value of each key is what is shown)."""
        merged: dict = {}
        for _ in range(self._inbox.qsize()):
            try:
                item = self._inbox.get_nowait()
            except queue.Empty:
                break
            if item[0] == "memory" and isinstance(item[1], dict):
                merged.update(item[1])
                continue
            if merged:  # in order: an event after the values that came before it
                self._handle(("memory", merged))
                merged = {}
            self._handle(item)
        if merged:
            self._handle(("memory", merged))

    def _handle(self, item: tuple) -> None:
        kind = item[0]
        if kind == "memory" and isinstance(item[1], dict):
            self.scene.memory(item[1])
        elif kind == "pose" and isinstance(item[1], dict) and isinstance(item[1].get("pose"), str):
            self.scene.pose = item[1]["pose"]
        elif kind == "event":
            self.scene.event(self.scene.time_s, item[1], item[2])

    def close(self) -> None:
        self._stop.set()
        self._wake.set()
        for s in self._subs:
            try:
                s.undeclare()
            except Exception:
                pass
        self._thread.join(timeout=2.0)


def stiffness_changes(commands: list[dict[str, Any]]) -> Iterator[tuple[float, str]]:
    """The recorded commands that set stiffness, one line per DCM time they arrived at."""
    by_time: dict[float, list[tuple[str, float]]] = {}
    for c in commands:
        cmd = c.get("command")
        if not (isinstance(cmd, list) and len(cmd) == 3 and isinstance(cmd[0], str) and "Hardness" in cmd[0]):
            continue
        points = cmd[2]
        if points and isinstance(points[-1], list) and points[-1]:
            by_time.setdefault(float(c["time"]), []).append((cmd[0].split("/")[0], float(points[-1][0])))
    for t in sorted(by_time):
        joints = by_time[t]
        values = sorted({round(v, 2) for _j, v in joints})
        yield t, (f"stiffness -> {', '.join(f'{v:g}' for v in values)} on {len(joints)} joints "
                  f"({', '.join(j for j, _v in joints[:6])}{', ...' if len(joints) > 6 else ''})")


def play_log(path: str | Path, scene: Scene, classify: Callable[[dict, float], str] | None = None,
             until_s: float | None = None, every: int = 1) -> int:
    """Log a DCM recording's frames (every ``every``-th, up to ``until_s``) and its stiffness
    commands into ``scene``; ``classify(values, time_ms)`` gives the posture (ALRobotPose's). Returns the
    number of frames logged."""
    if every < 1:
        raise ValueError(f"every must be >= 1, got {every}")
    changes = list(stiffness_changes(read_commands(path)))
    n = 0
    for i, frame in enumerate(read_frames(path)):
        t = float(frame["time"])
        if until_s is not None and t > until_s:
            break
        values = frame["values"]
        if classify is not None:
            scene.pose = classify(values, t * 1000.0)
        while changes and changes[0][0] <= t:
            when, text = changes.pop(0)
            scene.event(when, "DCM command", text)
        if i % every == 0:
            scene.frame(t, values)
            n += 1
    return n
