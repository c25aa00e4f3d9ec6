"""``zenoqi sim lola``: the simulated NAO as a LoLA robot, on LoLA's Unix socket.

What a NAO V6 does with its LoLA client, done by the MuJoCo NAO in real time:

- every 12 ms it steps the physics 12 ms and sends one sensor frame: an 896-byte old-spec
  msgpack map of float32 arrays, every field of docs/lola.md (Position, Stiffness, Current,
  Temperature, Status, Accelerometer, Gyroscope, Angles, FSR, Touch, Sonar, Battery and the
  RobotConfig strings);
- the command map it receives (Position, Stiffness, the LED fields) is applied from its
  arrival for the next 12 ms; the Stiffness it reports is the one it was given; LEDs are kept as
  state; a client that is slow or silent leaves the last command in force, as on the robot;
- one client at a time; it reports frames sent, commands received, late replies (none before
  the next frame) and malformed ones.

Its **control channel** (``<socket>.control``, JSON lines, one reply line per request) lets an
evaluation act on a robot it does not step itself: ``push``, ``hold``, ``posture``, ``encoder``,
``stats``, and ``truth`` (with ``"stream": true`` the simulator's ground truth follows on that
connection after every frame). The DCM's ``lola`` backend uses it when its ``control_socket``
is set (the simulator only; a real NAO has none).

The protocol tables are shared with the DCM backend (``robot_sim/description/lola.py``); the
fake LoLA of the tests (tests/fake_lola.py) is written independently of both.
"""
from __future__ import annotations

import json
import logging
import os
import select
import socket
import time
from dataclasses import dataclass, field
from typing import Any

import msgpack

from zenoqi.shared_memory import keys as K

from .description import lola as P
from .sim import NaoSim

log = logging.getLogger("zenoqi.sim.lola")
PERIOD_S = 0.012
FRAME_BYTES = 896
#: Body id, body version, head id, head version (the strings' lengths pad the frame to 896 bytes)
CONFIG = ["P0000074A05S93P00001", "6.0.0", "P0000073A07S94700033", "6.0.0"]


def sensor_fields(values: dict[str, float], stiffness: list[float]) -> dict[str, list]:
    """One NaoSim frame (NAOqi keys) as LoLA's named arrays, joints in LoLA's order."""
    j = K.MOTOR_JOINTS
    return {
        "Position": [values[K.joint_position_sensor(n)] for n in j],
        "Stiffness": list(stiffness),
        "Current": [values.get(K.joint_current(n), 0.0) for n in j],
        "Temperature": [values.get(K.joint_temperature(n), 30.0) for n in j],
        "Status": [values.get(K.joint_temperature_status(n), 0.0) for n in j],
        "Accelerometer": [values[K.inertial(f"Accelerometer{a}")] for a in "XYZ"],
        "Gyroscope": [values[K.inertial(f"Gyroscope{a}")] for a in "XYZ"],
        "Angles": [values[K.inertial("AngleX")], values[K.inertial("AngleY")]],
        "FSR": [values[K.fsr(f, p)] for f in K.FEET for p in K.FSR_POINTS],
        "Touch": [values.get(K.touch(t), 0.0) for t in P.TOUCH_ORDER],
        "Sonar": [values.get(K.SONAR_LEFT, 2.55), values.get(K.SONAR_RIGHT, 2.55)],
        "Battery": [values.get(k, 0.0) for k in P.BATTERY_ORDER],
    }


def encode_frame(fields: dict[str, list], config: list[str]) -> bytes:
    """The frame as LoLA sends it: padded through the RobotConfig strings to 896 bytes."""
    cfg, pad = list(config), 0
    for _ in range(4):  # a longer string may take a longer msgpack header: settle in a few tries
        raw = P.pack({**fields, "RobotConfig": [cfg[0], cfg[1] + " " * pad, *cfg[2:]]})
        if len(raw) == FRAME_BYTES or (len(raw) > FRAME_BYTES and pad == 0):
            break
        pad = max(0, pad + FRAME_BYTES - len(raw))
    return raw


def parse_command(raw: Any) -> tuple[list[float], list[float], dict[str, list[float]]]:
    """A command map as (25 positions, 25 stiffnesses, LED fields); ValueError naming the field."""
    if not isinstance(raw, dict):
        raise ValueError(f"a command map is a map, got {type(raw).__name__}")
    msg = {(k.decode() if isinstance(k, bytes) else str(k)): v for k, v in raw.items()}
    out = []
    for name in ("Position", "Stiffness"):
        v = msg.get(name)
        if not isinstance(v, list) or len(v) != 25 or not all(isinstance(x, (int, float)) for x in v):
            raise ValueError(f"command field {name!r}: 25 numbers expected")
        out.append([float(x) for x in v])
    if not all(0.0 <= s <= 1.0 for s in out[1]):
        raise ValueError("command field 'Stiffness': values must be in [0, 1]")
    leds = {
        f: [float(x) for x in msg[f]] for f in K.LEDS if isinstance(msg.get(f), list) and len(msg[f]) == len(K.LEDS[f])
    }
    return out[0], out[1], leds


@dataclass
class Stats:
    frames: int = 0
    commands: int = 0
    late: int = 0          # frames with no command map back before the next one
    malformed: int = 0
    overruns: int = 0      # frames the server itself sent late (a busy machine)
    dropped: int = 0       # frames not queued for a client that stopped reading
    clients: int = 0
    last_error: str = ""
    leds: dict[str, list[float]] = field(default_factory=dict)


class LolaRobot:
    """The simulated robot behind the socket: applies commands, steps, makes frames."""

    def __init__(self, sim: NaoSim) -> None:
        self.sim = sim
        self.stiffness = self._stiffness_now()
        self.stats = Stats()

    def _stiffness_now(self) -> list[float]:
        v = self.sim.read_sensors()
        return [v[K.joint_hardness_actuator(n)] for n in K.MOTOR_JOINTS]

    def apply(self, raw: Any) -> None:
        pos, stiff, leds = parse_command(raw)
        self.sim.set_targets(dict(zip(K.MOTOR_JOINTS, pos)))
        self.sim.set_stiffness(dict(zip(K.MOTOR_JOINTS, stiff)))
        self.stiffness = stiff
        self.stats.leds.update(leds)
        self.stats.commands += 1

    def frame(self) -> bytes:
        self.sim.step(PERIOD_S)
        return encode_frame(sensor_fields(self.sim.read_sensors(), self.stiffness), CONFIG)

    def control(self, req: dict[str, Any]) -> dict[str, Any]:
        """One control-channel request; the reply (``ok`` or ``error``)."""
        op, s = req.get("op"), self.sim
        try:
            if op == "push":
                s.push(float(req["direction"]), float(req["impulse"]), float(req.get("duration", 0.05)))
            elif op == "hold":
                s.hold(bool(req.get("on", True)), float(req.get("lift", 0.0)))
            elif op == "posture":
                settle = float(req.get("settle", 1.0))
                s.set_posture(str(req["name"]), settle=0.0)  # settled by the frames that follow
                self.stiffness = self._stiffness_now()
                return {"ok": True, "settle": settle}
            elif op == "encoder":
                s.add_encoder_fault(str(req["joint"]), str(req.get("mode", "drift")), float(req["amount"]))
            elif op == "stats":
                st = self.stats
                return {"ok": True, "frames": st.frames, "commands": st.commands, "late": st.late,
                        "malformed": st.malformed, "overruns": st.overruns, "dropped": st.dropped,
                        "clients": st.clients,
                        "last_error": st.last_error, "leds": st.leds}
            elif op == "truth":
                return {"ok": True, "truth": s.ground_truth()}
            else:
                raise ValueError(f"unknown op {op!r} (push, hold, posture, encoder, stats, truth)")
        except (KeyError, TypeError, ValueError) as exc:
            return {"error": f"{op}: {exc}"}
        return {"ok": True}


class LolaServer:
    """The socket side: one LoLA client, control clients, the 12 ms frame clock."""

    def __init__(self, robot: LolaRobot, path: str) -> None:
        self.robot, self.path = robot, path
        self.control_path = path + ".control"
        self.listen = self._listen(path)
        self.control_listen = self._listen(self.control_path)
        self.client: socket.socket | None = None
        self.out = b""  # frame bytes the client has not taken yet
        self.unpacker = P.unpacker()
        self.controls: dict[socket.socket, bytes] = {}
        self.streams: set[socket.socket] = set()
        self._answered = True

    @staticmethod
    def _listen(path: str) -> socket.socket:
        if os.path.exists(path):
            os.unlink(path)
        s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        s.bind(path)
        s.listen(4)
        s.setblocking(False)
        return s

    def close(self) -> None:
        for s in [self.listen, self.control_listen, self.client, *self.controls]:
            if s is not None:
                s.close()
        for p in (self.path, self.control_path):
            if os.path.exists(p):
                os.unlink(p)

    def serve(self, seconds: float | None = None, stop=lambda: False,
              events: list[tuple[float, str, dict[str, Any]]] | None = None) -> Stats:
        """Frames every 12 ms until ``stop()`` or ``seconds``; a scenario's ``events`` applied
        at their times (seconds since the start)."""
        from .scenarios import apply_event
        st = self.robot.stats
        pending = sorted(events or [], key=lambda e: e[0])
        start = next_frame = time.monotonic()
        while not stop() and (seconds is None or time.monotonic() - start < seconds):
            while pending and pending[0][0] <= time.monotonic() - start:
                _, kind, params = pending.pop(0)
                apply_event(self.robot.sim, kind, params)
            self._wait(next_frame)
            now = time.monotonic()
            if now - next_frame > PERIOD_S:  # the machine was busy: skip, do not burst
                st.overruns += int((now - next_frame) / PERIOD_S)
                next_frame = now
            next_frame += PERIOD_S
            frame = self.robot.frame()
            if self.client is not None:
                if not self._answered:
                    st.late += 1  # the last command holds, as on the robot
                self._send_frame(frame)
            self._stream_truth()
        return st

    def _send_frame(self, frame: bytes) -> None:
        """Never blocks: a client that does not read (stopped, stuck) gets no more frames
        queued than a second's worth, and the robot's clock goes on."""
        st = self.robot.stats
        if len(self.out) < 83 * FRAME_BYTES:
            self.out += frame
            st.frames += 1
            self._answered = False
        else:
            st.dropped += 1
        if self.client is None:
            return
        try:
            n = self.client.send(self.out)
            self.out = self.out[n:]
        except BlockingIOError:
            pass
        except OSError:
            self._drop_client("the client went away")

    def _wait(self, until: float) -> None:
        """Serve sockets until the next frame is due."""
        while True:
            left = until - time.monotonic()
            if left <= 0:
                return
            socks = [self.listen, self.control_listen, *self.controls] + ([self.client] if self.client else [])
            ready, _, _ = select.select(socks, [], [], left)
            for s in ready:
                if s is self.listen:
                    self._accept()
                elif s is self.control_listen:
                    c, _ = s.accept()
                    self.controls[c] = b""
                elif s is self.client:
                    self._read_client()
                else:
                    self._read_control(s)

    def _accept(self) -> None:
        c, _ = self.listen.accept()
        if self.client is not None:  # LoLA serves one client: the newer one waits its turn
            c.close()
            return
        c.setblocking(False)
        self.client, self.unpacker, self._answered, self.out = c, P.unpacker(), True, b""
        self.robot.stats.clients += 1
        log.info("LoLA client connected")

    def _drop_client(self, why: str) -> None:
        log.info("LoLA client gone: %s (the robot holds the last command)", why)
        if self.client is not None:
            self.client.close()
        self.client = None

    def _read_client(self) -> None:
        if self.client is None:
            return
        try:
            data = self.client.recv(65536)
        except BlockingIOError:
            return
        except OSError:
            data = b""
        if not data:
            self._drop_client("closed")
            return
        self.unpacker.feed(data)
        try:
            for raw in self.unpacker:
                self._answered = True
                try:
                    self.robot.apply(raw)
                except ValueError as exc:
                    self.robot.stats.malformed += 1
                    self.robot.stats.last_error = str(exc)
        except (msgpack.UnpackException, ValueError) as exc:
            self.robot.stats.malformed += 1
            self.robot.stats.last_error = f"undecodable bytes: {exc}"
            self._drop_client("undecodable bytes")

    def _read_control(self, s: socket.socket) -> None:
        try:
            data = s.recv(65536)
        except OSError:
            data = b""
        if not data:
            self.controls.pop(s, None)
            self.streams.discard(s)
            s.close()
            return
        buf = self.controls[s] + data
        *lines, self.controls[s] = buf.split(b"\n")
        for line in lines:
            try:
                req = json.loads(line)
                reply = self.robot.control(req) if isinstance(req, dict) else {"error": "a request is a JSON object"}
                if isinstance(req, dict) and req.get("op") == "truth" and req.get("stream"):
                    self.streams.add(s)
            except json.JSONDecodeError as exc:
                reply = {"error": f"not JSON: {exc}"}
            self._send_line(s, reply)

    def _send_line(self, s: socket.socket, obj: dict) -> None:
        try:
            s.sendall((json.dumps(obj) + "\n").encode())
        except OSError:
            self.controls.pop(s, None)
            self.streams.discard(s)

    def _stream_truth(self) -> None:
        if self.streams:
            line = {"truth": self.robot.sim.ground_truth()}
            for s in list(self.streams):
                self._send_line(s, line)


def main(args) -> int:
    """``zenoqi sim lola``: serve until SIGINT/SIGTERM or ``--seconds``; the counts at the end."""
    import signal

    from . import scenarios
    logging.basicConfig(level=logging.INFO, format="%(asctime)s sim-lola %(levelname)s %(message)s")
    sc = scenarios.build(args.scenario, {"posture": args.posture} if args.scenario == "stand" else {})
    sim = NaoSim(seed=args.seed, encoder_noise=args.encoder_noise, fsr_noise=args.fsr_noise)
    sim.set_posture(sc.posture, settle=1.0, stiffness=1.0)
    sim.set_stiffness(args.stiffness if args.stiffness is not None else sc.stiffness)
    server = LolaServer(LolaRobot(sim), args.socket)
    stopping = []
    signal.signal(signal.SIGTERM, lambda *_: stopping.append(1))
    signal.signal(signal.SIGINT, lambda *_: stopping.append(1))
    print(f"sim lola: the simulated NAO ({sc.posture}) on {args.socket}, control on {server.control_path}",
          flush=True)
    try:
        st = server.serve(args.seconds, stop=lambda: bool(stopping), events=sc.events)
    finally:
        server.close()
    print(f"sim lola: {st.frames} frames sent, {st.commands} commands received, {st.late} late replies, "
          f"{st.malformed} malformed, {st.overruns} frames late on this side, {st.dropped} not queued for a client "
          f"that stopped reading, {st.clients} client(s)", flush=True)
    return 0
