"""``lola``: a real NAO V6 through LoLA, the robot's low-level Unix socket.

LoLA sends a sensor frame every 12 ms and expects exactly one command map back for each.
That exchange runs in its own thread, paced by the robot, not by the DCM's 10 ms cycle:
the thread answers every frame at once with the latest targets ``write`` left (the previous
ones again when the DCM has not written since), and keeps the newest frame for ``read``.
A socket that closes, a garbled frame or frames that stop coming put the backend in error,
which the DCM reports (``DCM/Status`` and the ``DCM/BackendError`` event).
"""
from __future__ import annotations

import json
import logging
import socket
import threading
import time
from collections import deque
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from zenoqi.robot_sim.description import lola as P
from zenoqi.shared_memory import keys as K

from .base import Backend, BackendError, parse_params

log = logging.getLogger("DCM.lola")


class LolaParams(BaseModel):
    model_config = ConfigDict(extra="forbid")
    #: LoLA's socket on the robot
    socket: str = "/tmp/robocup"
    #: how long activate() retries connecting (LoLA may still be starting)
    connect_timeout_s: float = Field(default=10.0, ge=0.0, le=600.0)
    #: a gap between frames longer than this is the robot gone
    frame_timeout_s: float = Field(default=0.1, gt=0.0, le=10.0)
    #: LoLA's IMU axes to NAOqi's, per axis (check on a robot: teams flip some)
    accelerometer_signs: tuple[float, float, float] = (1.0, 1.0, 1.0)
    gyroscope_signs: tuple[float, float, float] = (1.0, 1.0, 1.0)
    #: the simulated NAO's control channel (``zenoqi sim lola``: ``<socket>.control``), through
    #: which injectFault pushes, holds and places it and the DCM publishes its truth; a real
    #: NAO has none (None)
    control_socket: str | None = None
    #: the DCM's cycle against LoLA's 12 ms frames (docs/BACKENDS.md): ``frames``, one DCM cycle
    #: per frame, its commands sent back on that frame; ``resample``, the DCM's own 10 ms cycle
    #: reading the newest frame, each frame answered at once with the latest commands
    dcm_cycle: Literal["frames", "resample"] = "frames"
    #: frames mode: how long a frame's reply waits for the DCM's cycle before it goes with the
    #: commands it has (a late cycle must not make LoLA wait)
    reply_wait_ms: float = Field(default=8.0, gt=0.0, le=11.0)


class LolaBackend(Backend):
    owns_time = False
    leds = K.LED_KEYS

    def configure(self, params: dict[str, Any]) -> None:
        self.params = parse_params("lola", LolaParams, params)
        for name, signs in (("accelerometer_signs", self.params.accelerometer_signs),
                            ("gyroscope_signs", self.params.gyroscope_signs)):
            if any(s not in (1.0, -1.0) for s in signs):
                raise ValueError(f"lola backend: {name} must be three of 1 or -1, got {signs}")
        self._sock: socket.socket | None = None
        self._thread: threading.Thread | None = None
        self._control: socket.socket | None = None
        self._control_file: Any = None  # the control socket's file (binary, read and write)
        self._truth_sock: socket.socket | None = None
        self._truth: dict[str, Any] | None = None

    # -- lifecycle -----------------------------------------------------------------------
    def activate(self) -> None:
        p = self.params
        self._lock = threading.Lock()
        self._frame: dict[str, list] | None = None
        self._frame_at = 0.0
        self._error: str | None = None
        self._stop = threading.Event()
        self._positions: dict[str, float] = {}
        self._stiffness: dict[str, float] = {}
        self._leds: dict[str, float] = {}
        self._command = P.pack(P.command_map({}, {}, {}))  # limp until the DCM writes
        self._yaw = 0.0
        self._arrived = threading.Condition(self._lock)
        self._cycle_done = threading.Event()
        self._read_no = 0       # the frame the DCM's last read() returned
        self._command_from = 0  # the frame the current command was computed from
        self._arrivals: deque[float] = deque(maxlen=64)  # arrival time of the latest frames, by number
        #: seconds from a frame's arrival to the reply carrying the commands computed from it
        self.latency: deque[float] = deque(maxlen=4000)
        self.waited_out = 0     # frames mode: replies sent without the DCM's cycle (it was late)
        self.frames = self.replies = self.bad_frames = 0
        self.max_gap_ms = 0.0
        self.robot_config: list[str] = []
        self._sock = self._connect(p.socket, p.connect_timeout_s)
        self._thread = threading.Thread(target=self._exchange, name="lola", daemon=True)
        self._thread.start()
        deadline = time.monotonic() + max(1.0, p.connect_timeout_s)
        while self._frame is None and self._error is None and time.monotonic() < deadline:
            time.sleep(0.002)
        if self._frame is None:
            self.deactivate()
            raise BackendError(self._error or f"lola backend: no frame from {p.socket} within {deadline:.0f} s")
        if p.control_socket:
            self._control = self._connect(p.control_socket, p.connect_timeout_s)
            self._control_file = self._control.makefile("rwb")
            self._truth_sock = self._connect(p.control_socket, p.connect_timeout_s)
            threading.Thread(target=self._read_truth, name="lola-truth", daemon=True).start()

    @staticmethod
    def _connect(path: str, timeout_s: float) -> socket.socket:
        deadline = time.monotonic() + timeout_s
        while True:
            s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            try:
                s.connect(path)
                return s
            except OSError as exc:
                s.close()
                if time.monotonic() >= deadline:
                    raise BackendError(f"lola backend: cannot connect to {path}: {exc.strerror or exc}") from None
                time.sleep(0.05)

    def deactivate(self) -> None:
        if self._thread is not None:
            self._stop.set()
        for c in (self._control, self._truth_sock):
            if c is not None:
                try:
                    c.shutdown(socket.SHUT_RDWR)
                except OSError:
                    pass
                c.close()
        self._control = None
        if self._sock is not None:
            try:
                self._sock.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass
            self._sock.close()
            self._sock = None
        if self._thread is not None:
            self._thread.join(timeout=1.0)
            self._thread = None

    # -- the exchange (robot-paced thread) -----------------------------------------------
    def _exchange(self) -> None:
        sock, unpack = self._sock, P.unpacker()
        if sock is None:
            return
        while not self._stop.is_set():
            try:
                data = sock.recv(4096)
            except OSError as exc:
                self._fail(f"lola backend: socket error: {exc}")
                return
            if not data:
                self._fail("lola backend: LoLA closed the socket")
                return
            unpack.feed(data)
            try:
                for raw in unpack:
                    self._on_frame(raw, sock)
            except P.ProtocolError as exc:
                self.bad_frames += 1
                self._fail(f"lola backend: bad frame: {exc}")
                return
            except Exception as exc:  # undecodable bytes: the stream cannot be resynchronised
                self._fail(f"lola backend: undecodable data on the socket: {exc}")
                return

    def _on_frame(self, raw: Any, sock: socket.socket) -> None:
        frame = P.normalise(raw)
        now = time.monotonic()
        with self._lock:
            if self._frame is not None:
                self.max_gap_ms = max(self.max_gap_ms, (now - self._frame_at) * 1000.0)
            if self._frame is not None:  # LoLA has no yaw: integrated from the gyroscope, as NAOqi's AngleZ
                dt = min(now - self._frame_at, 0.05)
                self._yaw += self.params.gyroscope_signs[2] * frame["Gyroscope"][2] * dt
            self._frame, self._frame_at = frame, now
            if "RobotConfig" in frame:
                self.robot_config = frame["RobotConfig"]
            self.frames += 1
            self._arrivals.append(now)
            self._cycle_done.clear()
            self._arrived.notify_all()
        if self.params.dcm_cycle == "frames" and self._read_no:  # the DCM's cycle runs on this frame
            if not self._cycle_done.wait(self.params.reply_wait_ms / 1000.0):
                self.waited_out += 1
        with self._lock:
            reply, source = self._command, self._command_from
        sock.sendall(reply)  # exactly one command map per frame
        self.replies += 1
        lag = self.frames - source
        if source and lag < len(self._arrivals):
            self.latency.append(time.monotonic() - self._arrivals[-1 - lag])

    def _fail(self, msg: str) -> None:
        if not self._stop.is_set():
            log.error(msg)
            self._error = msg

    # -- DCM side ------------------------------------------------------------------------
    def read(self) -> dict[str, Any]:
        if self._error:
            raise BackendError(self._error)
        with self._lock:
            frame, at, commanded, yaw = self._frame, self._frame_at, dict(self._positions), self._yaw
            self._read_no = self.frames
        gap = time.monotonic() - at
        if frame is None or gap > self.params.frame_timeout_s:
            raise BackendError(f"lola backend: no frame from LoLA for {gap * 1000:.0f} ms "
                               f"(limit {self.params.frame_timeout_s * 1000:.0f} ms)")
        return P.to_naoqi(frame, commanded, self.params.accelerometer_signs, self.params.gyroscope_signs, yaw)

    def write(self, positions: dict[str, float], stiffness: dict[str, float]) -> None:
        with self._lock:
            self._positions.update(positions)
            self._stiffness.update(stiffness)
            self._command = P.pack(P.command_map(self._positions, self._stiffness, self._leds))
            self._command_from = self._read_no

    def write_leds(self, values: dict[str, float]) -> None:
        with self._lock:
            self._leds.update(values)
            self._command = P.pack(P.command_map(self._positions, self._stiffness, self._leds))

    def end_cycle(self) -> None:
        self._cycle_done.set()  # frames mode: this frame's reply may go now

    def wait_frame(self, timeout: float) -> bool:
        with self._lock:
            seen = self._read_no
            return self._arrived.wait_for(lambda: self.frames > seen or self._error is not None, timeout) \
                and self._error is None

    # -- the simulator's control channel (zenoqi sim lola only) -----------------------------
    def _ask(self, request: dict[str, Any]) -> dict[str, Any]:
        if self._control is None or self._control_file is None:
            raise ValueError("lola backend: a real NAO takes no injected faults (no control_socket set: "
                             "only `zenoqi sim lola` has one)")
        self._control_file.write((json.dumps(request) + "\n").encode())
        self._control_file.flush()
        reply = json.loads(self._control_file.readline() or b"{}")
        if "error" in reply or not reply.get("ok"):
            raise ValueError(f"sim lola: {reply.get('error', 'no reply')}")
        return reply

    @property
    def simulated(self) -> bool:
        """The simulated NAO behind LoLA's socket has a control channel; a real NAO has none."""
        return bool(self.params.control_socket)

    def inject(self, kind: str, params: dict[str, Any]) -> float:
        """push, hold, posture, encoder: as on the mujoco backend, through the control channel."""
        if kind not in ("push", "hold", "posture", "encoder"):
            raise ValueError(f"lola backend: unknown fault or scenario {kind!r} (push, encoder, hold, posture)")
        if kind == "posture":
            # the replies until the DCM takes the new posture over hold it, stiff, where the
            # simulator puts it (not the old targets and stiffness: a fallen robot's are limp)
            from zenoqi.robot_sim.description.postures import get
            angles = get(str(params.get("name"))).angles
            with self._lock:
                self._positions.update({j: angles[j] for j in K.MOTOR_JOINTS if j in angles})
                self._stiffness.update({j: 1.0 for j in K.MOTOR_JOINTS})
                self._command = P.pack(P.command_map(self._positions, self._stiffness, self._leds))
        reply = self._ask({"op": kind, **params})
        if kind == "posture":  # the next frame shows the robot where it was put: wait for it
            seen = self.frames
            deadline = time.monotonic() + 1.0
            while self.frames < seen + 2 and time.monotonic() < deadline:
                time.sleep(0.002)
            return float(reply.get("settle", 1.0))
        return 0.0

    def _read_truth(self) -> None:
        sock = self._truth_sock
        if sock is None:
            return
        try:
            sock.sendall(b'{"op": "truth", "stream": true}\n')
            for line in sock.makefile("rb"):
                msg = json.loads(line)
                if "truth" in msg:
                    self._truth = msg["truth"]
        except (OSError, ValueError):
            return

    def ground_truth(self) -> dict[str, Any] | None:
        return self._truth

    def stats(self) -> dict[str, Any]:
        lat = sorted(self.latency)
        pct = (lambda q: round(lat[min(len(lat) - 1, int(q * len(lat)))] * 1000.0, 3)) if lat else (lambda q: None)
        return {"frames": self.frames, "replies": self.replies, "bad_frames": self.bad_frames,
                "max_gap_ms": round(self.max_gap_ms, 2), "robot_config": self.robot_config,
                "dcm_cycle": self.params.dcm_cycle, "frame_to_reply_ms": {"p50": pct(0.5), "p99": pct(0.99),
                                                                          "samples": len(lat)},
                "replies_without_the_cycle": self.waited_out}
