"""DCM: the only process that touches the robot.

Every 10 ms: read the backend, publish one sensor frame on ``<ns>/DCM/sensors``, compute each
actuator's value from its timed commands, write them to the backend, and (for a simulator)
step it. Under the sim clock the DCM owns time: it moves to the next tick only when the
participating services have acknowledged the last one.
"""
from __future__ import annotations

import contextlib
import logging
import math
import time
from collections import deque
from typing import Any, Literal

import zenoh
from pydantic import Field

from zenoqi.robot_sim.description.geometry import trunk_tilt
from zenoqi.robot_sim.description.table import joint_limits as description_limits
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.codec import CodecError, decode, encode
from zenoqi.shared_memory.errors import BadArgumentsError
from zenoqi.shared_memory.frame import Schema, pack_frame
from zenoqi.shared_memory.zconf import Keys, is_concrete, refuse_wide

from ..runtime.clock import Clock, FrameClock
from ..runtime.config import ServiceConfig
from ..runtime.lockstep import LockstepClock
from ..runtime.rpc import rpc, rpc_unlocked
from ..runtime.shell import Context, Service
from . import backends
from .commands import CommandError, Timeline, parse_commands
from .faults import FRAME_FAULTS, FrameFaults, fault_params
from .watchdog import LOST, Watchdog, WatchdogConfig, safe_action

log = logging.getLogger("zenoqi.dcm")
PREFIX = K.DEV + "/"
#: LoLA's frame period [ms]: the DCM's, when its cycle is locked to the frames
FRAME_PERIOD_MS = 12.0
#: the joints the watchdog softens or cuts when the commander is gone (NAOqi's leg chains)
LEG_MOTORS = tuple(j for j in K.MOTOR_JOINTS if j in K.CHAINS["LLeg"] + K.CHAINS["RLeg"])


class DCMConfig(ServiceConfig):
    period_ms: float = Field(default=10.0, gt=0, le=1000)
    backend: Literal["mujoco", "mock", "replay", "lola"] = "mujoco"
    backend_params: dict[str, Any] = Field(default_factory=dict)
    #: seconds to wait for the sim participants' acks before going on (and counting it)
    ack_timeout_s: float = Field(default=5.0, gt=0)
    #: seconds to wait at start for the sim participants to come up
    wait_participants_s: float = Field(default=60.0, ge=0)
    #: publish the simulator's ground truth on <ns>/sim/truth (evaluation only)
    publish_truth: bool = False
    #: record every frame and command to this MCAP file (None: no recording)
    record: str | None = None
    #: what the joints do when their commander (ALMotion) is gone: services/dcm/watchdog.py
    watchdog: WatchdogConfig = Field(default_factory=WatchdogConfig)
    #: ``injectFault`` answers (faults, pushes, placements: tests and benchmarks on a simulated
    #: robot). Off unless said: on in configs/dcm.yaml, the simulator's; never on a real robot
    fault_injection: bool = False


def finite_frame(values: dict[str, Any]) -> dict[str, Any]:
    """``values``, or a BackendError naming the first value that is not a finite number: such a
    frame is never published (an unstable simulator, a broken sensor): the DCM goes to its
    error state and says why."""
    for k, v in values.items():
        if not math.isfinite(v):
            raise backends.BackendError(f"the backend's frame holds {v!r} at {k}: not published")
    return values


def joint_limits() -> dict[str, tuple[float, float]]:
    return {n: (lo, hi) for n, (lo, hi, _v, _t) in description_limits().items()}


class DCM(Service[DCMConfig]):
    name = "DCM"
    urgent_methods = ("set",)
    not_served = {
        "calibration": "the real robot's joint sensor calibration: no such step on the simulator or LoLA "
                       "(LoLA's joints come calibrated)",
        "preferences": "NAOqi's device preference files: zenoqi's devices are configured by its YAML configs",
        "special": "NAOqi's hardware maintenance commands (chain reset); LoLA exposes none",
    }
    config_model = DCMConfig
    default_config = "dcm.yaml"

    def __init__(self, config: DCMConfig, stack, config_dir=None) -> None:
        if config.backend == "lola" and stack.clock != "wall":
            raise ValueError(
                "DCM: the lola backend runs on the robot's own time; set 'clock: wall' in the stack config"
            )
        backend = backends.create(config.backend)
        backend.configure(dict(config.backend_params))
        #: locked to the robot's frames (lola's dcm_cycle: frames): the DCM's period is theirs
        self.frame_locked = getattr(getattr(backend, "params", None), "dcm_cycle", None) == "frames"
        if self.frame_locked:
            config = config.model_copy(update={"period_ms": FRAME_PERIOD_MS})
        super().__init__(config, stack, config_dir)
        self.backend = backend
        self.limits = joint_limits()
        self.timelines: dict[str, Timeline] = {}
        self.aliases: dict[str, list[str]] = {}
        self.status = "starting"
        self.clamped = 0
        self.faults = FrameFaults()
        self._t0_wall = time.monotonic()
        self._now_ms = 0.0
        #: where a restarted DCM's clock goes on from (the last frame ALMemory saw): DCM time
        #: and cycles never go back, which every service's timing relies on
        self._base_cycle, self._base_ms = 0, 0.0
        self._lockstep: LockstepClock | None = None
        self._decl: list = []
        self.last_frame: dict[str, Any] = {}
        self._last_bytes: bytes | None = None
        #: the frames' key schema (shared_memory/frame.py), its wire bytes, when last published
        self._schema: Schema | None = None
        self._schema_bytes: bytes | None = None
        self._schema_sent_ms = -float("inf")
        #: [actuator key, arrival, written to the backend] (monotonic s) of the latest commands
        self.trace: deque[list] = deque(maxlen=1024)
        self._unwritten: list[list] = []
        #: (arrival, commands) from the actuator topic, drained at the start of each cycle
        self._inbox: deque[tuple[float, float, list]] = deque()
        self.watchdog = Watchdog(config.watchdog)
        self._commander_alive = False
        self._commander_change_ms = 0.0  # DCM time the last liveliness change was seen
        self._heartbeat_at: float | None = None  # monotonic s of the commander's last heartbeat
        self.recorder = None
        if config.record:
            from .recorder import Recorder
            self.recorder = Recorder(config.record, Keys(stack.namespace))

    # -- time ----------------------------------------------------------------------------
    def make_clock(self, z: zenoh.Session, keys: Keys) -> Clock | None:
        if self.frame_locked:
            return FrameClock(self.backend.wait_frame, FRAME_PERIOD_MS / 1000.0)
        if self.stack.clock != "sim":
            return None
        self._lockstep = LockstepClock(self.stack.sim_participants, self.config.ack_timeout_s, resend=self._resend)
        return self._lockstep

    # -- lifecycle -----------------------------------------------------------------------
    def start(self, ctx: Context) -> None:
        super().start(ctx)
        self._resume_clock()
        self.backend.activate()
        self._sync_timelines()
        z, k = ctx.z, ctx.keys
        # the commands and the ticks' acks are taken on the thread that reads their link, in the
        # order they came: a participant's command sent before its ack is in the inbox before the
        # ack lets the next cycle start (a Python thread per subscriber could reorder them)
        in_order = lambda f: zenoh.handlers.Callback(f, indirect=False)  # noqa: E731
        self._decl.append(z.declare_subscriber(k.actuators(), in_order(self._on_actuators)))
        self._decl.append(z.liveliness().declare_subscriber(k.alive_all(), self._on_alive, history=True))
        self._decl.append(z.declare_subscriber(k.heartbeat(self.config.watchdog.commander), self._on_heartbeat))
        self._decl.append(z.declare_queryable(k.frame_schema(), self._on_schema_query))
        if self._lockstep is not None:
            self._decl.append(z.declare_subscriber(k.tick_done("*"), in_order(self._on_ack)))
            self._wait_participants()
        self._set_status("ok")

    def _sync_timelines(self) -> None:
        """Every actuator holds what the robot does now (pending commands dropped)."""
        now = self.backend.read()
        for j in K.MOTOR_JOINTS:
            self.timelines[K.joint_position_actuator(j)] = Timeline(
                float(now.get(K.joint_position_sensor(j), 0.0)), self._now_ms
            )
            self.timelines[K.joint_hardness_actuator(j)] = Timeline(
                float(now.get(K.joint_hardness_actuator(j), 0.0)), self._now_ms
            )
        for k in self.backend.leds:
            self.timelines[k] = Timeline(float(now.get(k, 0.0)), self._now_ms)

    def _resume_clock(self) -> None:
        """After a restart, DCM time goes on past the last frame ALMemory holds (none: from 0)."""
        last = self.ctx.memory_get([K.DCM_CYCLE, K.DCM_TIME])
        cycle, t = last.get(K.DCM_CYCLE), last.get(K.DCM_TIME)
        if isinstance(cycle, int) and isinstance(t, (int, float)) and cycle >= 0 and t >= 0:
            self._base_cycle, self._base_ms = cycle + 1, t * 1000.0 + self.config.period_ms
            self._now_ms = self._base_ms
            log.info("DCM time goes on from %.3f s, cycle %d (the last frame before this start)", t, cycle)

    def _wait_participants(self) -> None:
        names = set(self.stack.sim_participants)
        deadline = time.monotonic() + self.config.wait_participants_s
        while names and time.monotonic() < deadline:
            for r in self.ctx.z.liveliness().get(self.ctx.keys.alive_all(), timeout=1.0):
                if r.ok is not None:
                    names.discard(str(r.ok.key_expr).rsplit("/", 1)[-1])
            if names:
                time.sleep(0.05)
        if names:
            log.warning("sim participants not alive after %.0f s: %s", self.config.wait_participants_s, sorted(names))

    def stop(self) -> None:
        for d in self._decl:
            try:
                d.undeclare()
            except Exception:
                pass
        try:
            self.backend.deactivate()
        except Exception as exc:
            log.error("backend deactivate failed: %s", exc)
        if self.recorder is not None:
            self.recorder.close()

    def _set_status(self, status: str) -> None:
        if status == self.status:
            return
        self.status = status
        if self.started:
            self.ctx.memory_insert({K.DCM_STATUS: status})
            if status != "ok":
                self.ctx.raise_event(K.EV_BACKEND_ERROR, status)

    # -- the frames' schema --------------------------------------------------------------------
    def _publish_schema(self, values: dict[str, Any], now_ms: float) -> Schema:
        """A new schema when the backend's keys change; published then and once a second (late
        joiners), on the frames' publisher so it is not overtaken by the first frame using it.
        Returns the schema the frame is packed with."""
        schema, wire = self._schema, self._schema_bytes
        if schema is None or wire is None or not schema.fits(values):
            self._schema = schema = Schema.of(values)
            self._schema_bytes = wire = encode(schema.to_wire())
            self._schema_sent_ms = -float("inf")
            log.info("sensor frame schema %d: %d keys", schema.id, len(schema.keys))
        if now_ms - self._schema_sent_ms >= 1000.0:
            self.ctx.publisher(self.ctx.keys.frame_schema(), self._frame_kind).put(wire)
            self._schema_sent_ms = now_ms
        return schema

    @property
    def _frame_kind(self) -> str:
        """Frames and their schema: never dropped under the sim clock (a frame is the tick);
        on the wall clock never waited for (runtime/shell.py, QOS)."""
        return "frame" if self._lockstep is not None else "frame_live"

    def _on_schema_query(self, query: zenoh.Query) -> None:
        if self._schema_bytes is not None:
            query.reply(self.ctx.keys.frame_schema(), self._schema_bytes)

    # -- commands ------------------------------------------------------------------------
    def _resend(self) -> None:
        if self._last_bytes is not None and self.started:
            self.ctx.publisher(self.ctx.keys.sensors(), "frame").put(self._last_bytes)

    def _on_ack(self, sample: zenoh.Sample) -> None:
        if why := refuse_wide(str(sample.key_expr)):  # an ack on clock/done/* would ack for all
            log.warning("clock: %s", why)
            return
        try:
            cycle = int(decode(sample.payload.to_bytes()))
        except (CodecError, TypeError, ValueError):
            return
        if self._lockstep is not None:
            self._lockstep.on_ack(str(sample.key_expr).rsplit("/", 1)[-1], cycle)

    def _on_alive(self, sample: zenoh.Sample) -> None:
        """Who is up: the watchdog's commander, and the sim participants the lockstep waits for
        (a dead one is not waited for: time goes on without it, and the watchdog acts)."""
        key = str(sample.key_expr)
        if not is_concrete(key):
            return
        name, alive = key.rsplit("/", 1)[-1], sample.kind == zenoh.SampleKind.PUT
        if name == self.config.watchdog.commander:
            self._commander_alive = alive
            self._commander_change_ms = self._now_ms
        if self._lockstep is not None:
            self._lockstep.set_alive(name, alive)

    def _on_heartbeat(self, sample: zenoh.Sample) -> None:
        # only the commander's own concrete key: a put on nao/heartbeat/* (or nao/**) reached this
        # subscriber too, and kept a wedged ALMotion "commanded"
        if refuse_wide(str(sample.key_expr), self.ctx.keys.heartbeat(self.config.watchdog.commander)):
            return
        self._heartbeat_at = time.monotonic()

    def _commander_state(self) -> tuple[bool, str]:
        """(alive, why not): the token, and on the wall clock the heartbeat once one was heard
        (under the sim clock the lockstep waits for the commander's acks: time cannot run past
        a wedged one)."""
        if not self._commander_alive:
            return False, "its liveliness token is gone"
        if self.stack.clock == "wall" and self._heartbeat_at is not None:
            silent = time.monotonic() - self._heartbeat_at
            if silent > self.config.watchdog.heartbeat_timeout_s:
                return False, f"no heartbeat for {silent * 1000:.0f} ms"
        return True, ""

    def _on_actuators(self, sample: zenoh.Sample) -> None:
        """Fire-and-forget commands: one ``set`` command or a list of them, on the concrete
        actuator key only (a put on a wider key such as ``nao/*/actuators`` escapes rules that
        name the concrete one, so it is refused).

        The callback only checks the payload's shape and hands it to the inbox, which the cycle
        drains when it starts: it never waits for the cycle's lock (Zenoh's thread that reads the
        link runs it, and would stall behind a whole cycle), so a command that arrives between
        two cycles is written by the next one, exactly; under the sim clock, also when the tick's
        ack follows it at once (both are taken on that thread, in order)."""
        try:
            if why := refuse_wide(str(sample.key_expr), self.ctx.keys.actuators()):
                raise CommandError(why)
            cmds = decode(sample.payload.to_bytes(), self.config.max_payload_bytes)
            if isinstance(cmds, list) and cmds and isinstance(cmds[0], str):
                cmds = [cmds]
            if not isinstance(cmds, list):
                raise CommandError("actuator payload must be a set command or a list of them")
            # with the DCM time it came at: its timeline starts there, as if applied on arrival
            self._inbox.append((time.monotonic(), self._now_ms, cmds))  # deque.append: atomic, no lock
        except Exception as exc:
            self._command_rejected(exc)

    def _command_rejected(self, exc: Exception) -> None:
        msg = f"actuator command rejected: {exc}"
        log.warning(msg)
        if self.ctx:
            self.ctx.memory_insert({K.DCM_LAST_ERROR: msg})

    def _drain_inbox(self) -> None:
        """Apply the commands that arrived since the last cycle, in their order of arrival; a
        bad one is reported and the rest still apply."""
        while self._inbox:
            arrived, at_ms, cmds = self._inbox.popleft()
            for c in cmds:
                try:
                    self._set(c, arrived, at_ms)
                except Exception as exc:
                    self._command_rejected(exc)

    def _resolve(self, name: Any) -> str:
        if not isinstance(name, str):
            raise CommandError(f"actuator name must be a string, got {type(name).__name__}")
        key = name if name.startswith(PREFIX) else PREFIX + name
        if key not in self.timelines:
            raise CommandError(f"unknown actuator {name!r} (e.g. 'HeadYaw/Position/Actuator/Value')")
        return key

    def _clamp(self, key: str, cmds: list[tuple[float, float]]) -> tuple[list[tuple[float, float]], list[str]]:
        joint = key[len(PREFIX):].split("/", 1)[0]
        lo, hi = (0.0, 1.0) if "/Hardness/" in key or "/Led/" in key else self.limits[joint]
        out, notes = [], []
        for t, v in cmds:
            c = min(max(v, lo), hi)
            if c != v:
                notes.append(f"{key[len(PREFIX):]}: {v:.4g} clamped to {c:.4g}")
            out.append((t, c))
        return out, notes

    def _apply(self, key: str, update: str, cmds: list[tuple[float, float]], arrived: float,
               at_ms: float | None = None) -> list[str]:
        """Add timed commands to ``key``'s timeline as of DCM time ``at_ms`` (now by default)."""
        if self.status.startswith("error"):  # the safe state: the robot holds, nothing new is taken
            raise CommandError(f"DCM is in its error state ({self.status}): command refused")
        cmds, notes = self._clamp(key, cmds)
        self.timelines[key].add(update, cmds, self._now_ms if at_ms is None else at_ms)
        entry = [key[len(PREFIX):], arrived, None]
        self.trace.append(entry)
        self._unwritten.append(entry)
        if self.recorder is not None:
            self.recorder.command(self._now_ms / 1000.0, [key[len(PREFIX):], update, [[v, t] for t, v in cmds]])
        if notes:
            self.clamped += len(notes)
            log.info("; ".join(notes))
        return notes

    @rpc
    def set(self, command: list[Any]) -> list[str]:
        """NAOqi DCM.set: ``[key or alias, update type, [[value, time], ...]]``.

        Returns notes on values clamped to the joint limits (empty when none).
        """
        return self._set(command, time.monotonic())

    def _set(self, command: list[Any], arrived: float, at_ms: float | None = None) -> list[str]:
        if not isinstance(command, list) or len(command) != 3:
            raise CommandError(f"set takes [name, updateType, [[value, time], ...]], got {command!r:.80}")
        name, update, raw = command
        if isinstance(name, str) and name in self.aliases:
            notes = []
            cmds = parse_commands(raw, name)
            for key in self.aliases[name]:
                notes += self._apply(key, update, cmds, arrived, at_ms)
            return notes
        key = self._resolve(name)
        return self._apply(key, update, parse_commands(raw, key), arrived, at_ms)

    @rpc
    def createAlias(self, alias: list[Any]) -> list[Any]:
        """``[aliasName, [actuator keys]]``: one name for several actuators, in that order."""
        if (
            not isinstance(alias, list)
            or len(alias) != 2
            or not isinstance(alias[0], str)
            or not isinstance(alias[1], list)
        ):
            raise CommandError("createAlias takes [aliasName, [actuator key, ...]]")
        keys = [self._resolve(n) for n in alias[1]]
        self.aliases[alias[0]] = keys
        return [alias[0], keys]

    @rpc
    def setAlias(self, command: list[Any]) -> list[str]:
        """NAOqi's two forms:

        - time-mixed: ``[alias, update, "time-mixed", [[[v, t], ...] per actuator]]``
        - time-separate: ``[alias, update, "time-separate", importance, [t, ...], [[v per time] per actuator]]``
        """
        if not isinstance(command, list) or len(command) < 4:
            raise CommandError("setAlias takes [alias, updateType, 'time-mixed' | 'time-separate', ...]")
        alias, update, form = command[0], command[1], command[2]
        if alias not in self.aliases:
            raise CommandError(f"unknown alias {alias!r}; create it with createAlias")
        keys = self.aliases[alias]
        if form == "time-mixed":
            per = command[3]
            if not isinstance(per, list) or len(per) != len(keys):
                raise CommandError(f"time-mixed: {len(keys)} command lists expected, one per actuator of {alias!r}")
            parsed = [parse_commands(c, k) for k, c in zip(keys, per)]
        elif form == "time-separate":
            if len(command) != 6:
                raise CommandError("time-separate takes [alias, update, 'time-separate', importance, times, values]")
            times, values = command[4], command[5]
            if not isinstance(times, list) or not isinstance(values, list) or len(values) != len(keys):
                raise CommandError(f"time-separate: a list of times and {len(keys)} value lists expected")
            parsed = []
            for k, vs in zip(keys, values):
                if not isinstance(vs, list) or len(vs) != len(times):
                    raise CommandError(f"time-separate: {k} needs {len(times)} values, one per time")
                parsed.append(parse_commands([[v, t] for v, t in zip(vs, times)], k))
        else:
            raise CommandError(f"unknown setAlias form {form!r}: 'time-mixed' or 'time-separate'")
        notes: list[str] = []
        for k, cmds in zip(keys, parsed):  # all parsed before any is applied
            notes += self._apply(k, update, cmds, time.monotonic())
        return notes

    @rpc
    def getTime(self, offset: int = 0) -> int:
        """DCM time in ms, plus ``offset`` ms (to time a command in the future)."""
        return int(round(self._now_ms)) + offset

    @rpc
    def getPrefix(self) -> str:
        return PREFIX

    @rpc
    def getStatus(self) -> dict[str, Any]:
        return {"status": self.status, "backend": self.config.backend, "clamped": self.clamped,
                "faults": sorted(self.faults.active), "time_ms": self.getTime(), "backend_stats": self.backend.stats(),
                "commander": self.watchdog.state}

    @rpc
    def getCommandTrace(self, count: int = 100) -> list[list]:
        """The latest ``count`` commands as [actuator, arrival, written to the backend], in
        CLOCK_MONOTONIC seconds (the same clock for every process of a host; written is None
        until the next cycle). For latency benchmarks."""
        if not isinstance(count, int) or not 0 < count <= 1024:
            raise BadArgumentsError(f"getCommandTrace: count must be an int in 1..1024, got {count!r}")
        return [list(e) for e in list(self.trace)[-count:]]

    @rpc_unlocked
    def injectFault(self, kind: str, params: dict[str, Any] | None = None) -> None:
        """Faults and scenario events for tests and benchmarks.

        DCM-level: ``fsr_dropout`` {foot, point?}, ``inertial_spike`` {sensor, value, cycles},
        ``drop_frames`` {count}, ``late_frame`` {ms}, ``clear``; anything else goes to the
        backend (mujoco: ``push`` {direction, impulse}, ``encoder`` {joint, mode, amount},
        ``hold`` {on}, ``posture`` {name, settle s}). A posture placement returns once the
        robot has settled, over the DCM's own cycles (the cycle never waits for this call).
        """
        if not self.config.fault_injection:
            raise BadArgumentsError("injectFault: fault injection is off in this DCM's configuration "
                                    "(fault_injection: false): faults are for simulated robots; set "
                                    "fault_injection: true in the DCM's config to use them")
        if not self.backend.simulated:
            raise BadArgumentsError(f"injectFault: the {self.config.backend} backend drives a real robot (no simulator "
                                    f"behind it): faults are only for simulated robots")
        params = fault_params(kind, params)
        with self.ctx.lock if self.started else contextlib.nullcontext():
            settle = self._inject(kind, params)
        if settle > 0:
            until = self._now_ms + settle * 1000.0
            deadline = time.monotonic() + 30.0 + 10.0 * settle  # DCM time stands still when it is paused
            while self._now_ms < until:
                if time.monotonic() > deadline:
                    raise RuntimeError(f"injectFault({kind}): DCM time did not pass {settle} s to settle")
                time.sleep(0.005)

    def _inject(self, kind: str, params: dict[str, Any]) -> float:
        if kind in FRAME_FAULTS:
            self.faults.add(kind, params)
            return 0.0
        settle = self.backend.inject(kind, params) or 0.0
        if kind == "posture":  # the robot was put somewhere else: hold it there
            self._sync_timelines()
        return settle

    # -- the cycle -----------------------------------------------------------------------
    def step(self, cycle: int, t: float) -> None:
        now_ms = self._base_ms + (
            t * 1000.0 if self.stack.clock == "sim" else (time.monotonic() - self._t0_wall) * 1000.0
        )
        cycle += self._base_cycle
        self._now_ms = now_ms
        self._drain_inbox()
        if self.status.startswith("error"):
            self._try_recover()
            return
        try:
            values = finite_frame(self.backend.read())
            publish = self.faults.apply(values)
            if publish:
                schema = self._publish_schema(values, now_ms)
                self._last_bytes = encode(pack_frame(cycle, now_ms / 1000.0, values, schema))
                if self.recorder is not None:
                    self.recorder.frame(cycle, now_ms / 1000.0, values)
                self.ctx.publisher(self.ctx.keys.sensors(), self._frame_kind).put(self._last_bytes)
                self.last_frame = values
            if self.config.publish_truth:
                gt = self.backend.ground_truth()
                if gt is not None:
                    self.ctx.publish(self.ctx.keys.truth(), {"cycle": cycle, **gt})
            if self._lockstep is not None:
                self._lockstep.published(cycle if publish else self._lockstep.expected)
            self._guard(values, now_ms)
            pos, stiff = {}, {}
            for j in K.MOTOR_JOINTS:
                pos[j] = self.timelines[K.joint_position_actuator(j)].advance(now_ms)
                stiff[j] = self.timelines[K.joint_hardness_actuator(j)].advance(now_ms)
            self.backend.write(pos, stiff)
            if self.backend.leds:
                self.backend.write_leds({k: self.timelines[k].advance(now_ms) for k in self.backend.leds})
            self.backend.end_cycle()
            if self._unwritten:
                written = time.monotonic()
                for e in self._unwritten:
                    e[2] = written
                self._unwritten.clear()
            if self.backend.owns_time:
                self.backend.step(self.config.period_ms / 1000.0)
        except Exception as exc:
            log.exception("backend failed")
            self._set_status(f"error: {exc}")

    def _guard(self, values: dict[str, Any], now_ms: float) -> None:
        """The watchdog's turn, before this cycle's values are computed: an order takes effect
        in the very cycle it is given."""
        tilt = trunk_tilt(float(values.get(K.inertial("AngleX"), 0.0)), float(values.get(K.inertial("AngleY"), 0.0)))
        legs = max(self.timelines[K.joint_hardness_actuator(j)].value_at(now_ms) for j in LEG_MOTORS)
        alive, why = self._commander_state()
        order = self.watchdog.update(now_ms, alive, tilt, legs)
        if order is None:
            return
        wd, name = self.config.watchdog, self.config.watchdog.commander
        if order == "lost":
            action = wd.action if self.watchdog.state == LOST else "none (the legs are limp)"
            log.error("commander %s lost (%s) with the legs at stiffness %.2f: %s", name, why, legs, action)
            if self.watchdog.state == LOST:
                safe_action(self.timelines, values, now_ms, wd, LEG_MOTORS)
            noticed = self._commander_change_ms if not self._commander_alive else now_ms
            self.ctx.raise_event(K.EV_COMMANDER_LOST, {"commander": name, "action": action, "time": now_ms / 1000.0,
                                                  "noticed": noticed / 1000.0, "why": why})
        elif order == "limp":
            log.error("commander %s lost and the trunk tilts %.2f rad: legs limp", name, tilt)
            for j in LEG_MOTORS:
                self.timelines[K.joint_hardness_actuator(j)].add(K.CLEAR_ALL, [(now_ms, 0.0)], now_ms)
        else:
            log.warning("commander %s is back: the joints are its own again", name)
            self.ctx.raise_event(K.EV_COMMANDER_RETURNED, {"commander": name, "time": now_ms / 1000.0})
        self.ctx.memory_insert({K.DCM_COMMANDER: self.watchdog.state})

    def _try_recover(self) -> None:
        """In the error state, each cycle asks the backend for a frame again: when it has one
        (LoLA's frames are back after a gap), the actuators hold where the robot is now (what
        was commanded before is dropped: the world moved on) and the DCM is ok again."""
        try:
            finite_frame(self.backend.read())  # a diverged simulator stays in error until it is reset
        except Exception:
            return
        was = self.status
        self._sync_timelines()
        self._set_status("ok")
        log.warning("backend recovered (it was in %s); the actuators hold where the robot is", was)
        if self.started:
            self.ctx.raise_event(K.EV_BACKEND_RECOVERED, was)

    def on_stats(self, stats) -> None:
        super().on_stats(stats)
        extra: dict[str, Any] = {K.DCM_STATUS: self.status, K.DCM_CLAMPED: self.clamped,
                                 K.DCM_COMMANDER: self.watchdog.state}
        if self._lockstep is not None:
            extra[K.DCM_LOCKSTEP_TIMEOUTS] = self._lockstep.timeouts
            extra[K.DCM_LOCKSTEP_RESENDS] = self._lockstep.resends
        self.ctx.memory_insert(extra)
