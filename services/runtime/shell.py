"""The service shell: Zenoh session, liveliness, RPC, frames, the cycle, clean shutdown.

A service is a :class:`Service` subclass: NAOqi methods marked ``@rpc``, an optional
``step(cycle, t)`` run by the scheduler, and ``on_frame(frame)`` for the DCM sensor frame.
The shell does all the I/O; services keep their logic in pure functions.
"""
from __future__ import annotations

import argparse
import gc
import inspect
import logging
import signal
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any, ClassVar, Generic, TypeVar

import zenoh

import zenoqi
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.codec import CodecError, decode, encode
from zenoqi.shared_memory.errors import UnknownMethodError
from zenoqi.shared_memory.frame import FrameJudge, FrameReader, UnknownSchema, follow_schemas
from zenoqi.shared_memory.identity import Identities, replier_of
from zenoqi.shared_memory.zconf import Keys, refuse_wide

from . import realtime
from .clock import Clock, SimClock, WallClock
from .config import ConfigError, ServiceConfig, StackConfig, load_model, resolve
from .config import config_dir as default_config_dir
from .rpc import RpcServer, rpc, rpc_methods
from .scheduler import CycleStats, Scheduler

log = logging.getLogger("zenoqi")


#: how each kind of message travels. A command (the fall reflex's stiffness cut among them) goes
#: first and is never dropped; a sensor frame next (never dropped under the sim clock, where it
#: is the tick; on the wall clock dropped for a subscriber whose link is congested); events
#: before plain telemetry, which may be dropped when the link is congested.
QOS: dict[str, dict[str, Any]] = {
    "command": {"priority": zenoh.Priority.REAL_TIME, "express": True,
                "congestion_control": zenoh.CongestionControl.BLOCK},
    "frame": {"priority": zenoh.Priority.INTERACTIVE_HIGH, "express": True,
              "congestion_control": zenoh.CongestionControl.BLOCK},
    # on the wall clock the DCM never waits for a subscriber: one that cannot keep up (an
    # ALMemory flooded with telemetry, a busy viewer) loses frames on its own link, and the
    # robot's cycle and the other subscribers' frames go on (BLOCK stalled the DCM's put)
    "frame_live": {"priority": zenoh.Priority.INTERACTIVE_HIGH, "express": True,
                   "congestion_control": zenoh.CongestionControl.DROP},
    "event": {"priority": zenoh.Priority.DATA_HIGH, "congestion_control": zenoh.CongestionControl.BLOCK},
    "telemetry": {"priority": zenoh.Priority.DATA, "congestion_control": zenoh.CongestionControl.DROP},
}


class _Put:
    """Puts to one key with one QoS."""

    def __init__(self, z: zenoh.Session, key_expr: str, qos: dict[str, Any]) -> None:
        self._z, self._key, self._qos = z, zenoh.KeyExpr(key_expr), qos

    def put(self, payload: bytes) -> None:
        self._z.put(self._key, payload, **self._qos)


class Context:
    """What a running service may do to the outside world (given by the shell)."""

    def __init__(self, z: zenoh.Session, keys: Keys, name: str, lock: threading.RLock | None = None,
                 callback_threads: Callable[[], None] | None = None) -> None:
        self.z = z
        #: call first in a Zenoh callback that a real-time cycle waits on (runtime/realtime.py)
        self.promote_thread = callback_threads or (lambda: None)
        self.keys = keys
        self.name = name
        #: the lock the shell holds around step, on_frame and RPC calls (for Conditions)
        self.lock = lock or threading.RLock()
        self._publishers: dict[tuple[str, str], _Put] = {}

    def publisher(self, key_expr: str, kind: str = "telemetry") -> _Put:
        """What puts to ``key_expr`` with the QoS of its ``kind`` (see :data:`QOS`): session puts
        with the QoS given, one path for every kind, nothing to undeclare."""
        pub = self._publishers.get((key_expr, kind))
        if pub is None:
            pub = self._publishers[(key_expr, kind)] = _Put(self.z, key_expr, QOS[kind])
        return pub

    def memory_insert(self, values: dict[str, Any]) -> None:
        """Insert keys into ALMemory, fire and forget (no round trip on a cycle)."""
        self.publisher(self.keys.insert(), "telemetry").put(encode(values))

    def memory_get(self, keys: list[str], timeout: float = 0.5) -> dict[str, Any]:
        """The values ALMemory holds for ``keys`` (those it has), read through its data
        queryable; empty when it does not answer within ``timeout`` s (it may be down too).
        Only ALMemory's own replies count: on the concrete key asked, from the session holding
        ALMemory's identity token (a queryable on ``nao/*/data/DCM/*`` had answered a restarted
        DCM's read of its clock). For start-up only: never on a cycle."""
        identities = Identities(self.z, self.keys)
        found: dict[str, Any] = {}
        for key in keys:
            wanted = self.keys.data(key)
            try:
                # every reply (Zenoh's default keeps one per key, the latest: an impostor's could
                # have hidden ALMemory's), then only ALMemory's taken
                for reply in self.z.get(wanted, timeout=timeout, target=zenoh.QueryTarget.ALL,
                                        consolidation=zenoh.ConsolidationMode.NONE):
                    if reply.ok is None:
                        continue
                    where, who = str(reply.ok.key_expr), replier_of(reply)
                    if where != wanted or not identities.trusts("ALMemory", who):
                        log.warning("%s: ignored a reply to its read of %s from %s on %s: not ALMemory's",
                                    self.name, key, who, where)
                        continue
                    found[key] = decode(reply.ok.payload.to_bytes())
            except (CodecError, zenoh.ZError):
                continue
        return found

    def raise_event(self, name: str, value: Any) -> None:
        """Raise an ALMemory event: subscribers get it directly, ALMemory records it."""
        self.z.put(self.keys.event(name), encode(value), **QOS["event"])

    def publish(self, key_expr: str, value: Any, kind: str = "telemetry") -> None:
        self.publisher(key_expr, kind).put(encode(value))

    def command(self, key_expr: str, value: Any) -> None:
        """Actuator commands: real-time priority, express, never dropped."""
        self.publisher(key_expr, "command").put(encode(value))


C = TypeVar("C", bound=ServiceConfig)


def _signature(name: str, fn: Callable) -> str:
    """``name(arg: type = default, ...) -> type`` as written in the source."""
    def ann(a: Any) -> str:
        return a if isinstance(a, str) else getattr(a, "__name__", str(a))
    sig = inspect.signature(fn)
    params = []
    for p in sig.parameters.values():
        if p.name == "self":
            continue
        text = p.name + (f": {ann(p.annotation)}" if p.annotation is not p.empty else "")
        params.append(text + (f" = {p.default!r}" if p.default is not p.empty else ""))
    ret = f" -> {ann(sig.return_annotation)}" if sig.return_annotation is not sig.empty else ""
    return f"{name}({', '.join(params)}){ret}"


def _rpc_names(cls: type) -> set[str]:
    return {n for n in dir(cls) if getattr(getattr(cls, n, None), "__zenoqi_rpc__", False)}


class Service(Generic[C]):
    """Base of the four services, each of its own config model ``C``."""

    name: ClassVar[str] = "Service"
    config_model: ClassVar[type[ServiceConfig]] = ServiceConfig
    default_config: ClassVar[str | None] = None
    #: subscribe to the DCM sensor frame (always done under the sim clock, for the ticks)
    wants_frames: ClassVar[bool] = False
    #: stop and safety methods: answered in a lane of their own, never behind blocking calls
    urgent_methods: ClassVar[tuple[str, ...]] = ()
    #: NAOqi's names of this module that zenoqi does not serve, each with why (said to a caller;
    #: docs/NAOQI_API.md's "no" rows, which its test keeps the same)
    not_served: ClassVar[dict[str, str]] = {}

    def __init__(self, config: C, stack: StackConfig, config_dir: Path | None = None) -> None:
        self.config: C = config
        self.stack = stack
        #: where this service's config file lives: files it names are relative to it
        self.config_dir = config_dir or default_config_dir()
        self._ctx: Context | None = None
        self.frame: dict | None = None
        #: the cycle thread's scheduling, as the shell got it (reported with the CycleStats)
        self.realtime_state: realtime.RealtimeState | None = None
        #: how many of Zenoh's transport threads run real-time (runtime/realtime.py)
        self.transport_threads = 0
        #: the shell's judge of the sensor frames (what it refused, for the cycle statistics)
        self.frame_judge: FrameJudge | None = None

    # lifecycle hooks -------------------------------------------------------------------
    def start(self, ctx: Context) -> None:
        self._ctx = ctx

    @property
    def started(self) -> bool:
        return self._ctx is not None

    @property
    def ctx(self) -> Context:
        """The service's I/O, from :meth:`start` on."""
        if self._ctx is None:
            raise RuntimeError(f"{self.name}: not started (no context before start())")
        return self._ctx

    def stop(self) -> None:
        pass

    # introspection, on every service (NAOqi's ALModule methods; qicli info) -------------
    @rpc
    def getMethodList(self) -> list[str]:
        """NAOqi's: the names of this service's methods."""
        return sorted(_rpc_names(type(self)))

    @rpc
    def getMethodHelp(self, methodName: str) -> dict[str, str]:
        """NAOqi's: a method's signature and documentation (``name``, ``signature``, ``doc``)."""
        if methodName not in _rpc_names(type(self)):
            raise UnknownMethodError(f"{self.name} has no method {methodName!r} (getMethodList names them)")
        fn = getattr(type(self), methodName)
        return {"name": methodName, "signature": _signature(methodName, fn), "doc": inspect.getdoc(fn) or ""}

    @rpc
    def version(self) -> str:
        """NAOqi's: the version of the software serving this module (zenoqi's)."""
        return zenoqi.__version__

    def on_frame(self, frame: dict) -> None:
        self.frame = frame

    def on_frame_unlocked(self, frame: dict) -> None:
        """Each frame as it arrives, before :meth:`on_frame`, on the frame subscriber's thread and
        outside the service's lock (so no RPC holding it can delay this), and, under the sim
        clock, before the tick is acknowledged: work locked to the DCM's frames (ALMotion's fall
        check). It may touch only what it owns or guards with a lock of its own."""

    def step(self, cycle: int, t: float) -> None:
        pass

    def make_clock(self, z: zenoh.Session, keys: Keys) -> Clock | None:
        """A service that owns time (the DCM) returns its own clock; others get the default."""
        return None

    def on_stats(self, stats: CycleStats) -> None:
        """Publish cycle statistics as ALMemory keys ``<Service>/CycleStats/<field>``."""
        if self.started:
            summary = stats.summary()
            if self.realtime_state is not None:
                summary.update(self.realtime_state.keys())
                summary["TransportThreadsRealtime"] = self.transport_threads
            if self.frame_judge is not None:
                summary["FramesRefused"] = self.frame_judge.refused
                summary["LastFrameRefusal"] = self.frame_judge.last_refusal
            self.ctx.memory_insert({K.cycle_stats(self.name, k): v for k, v in summary.items()})


class Shell:
    """Runs one :class:`Service` until SIGINT/SIGTERM or :meth:`stop`."""

    #: a cycle that has not run for this long [s] while frames arrive is stalled
    STALL_S = 1.0

    def __init__(self, service: Service) -> None:
        self.service = service
        self.stack = service.stack
        self.keys = Keys(self.stack.namespace)
        self.lock = threading.RLock()
        self._stopped = threading.Event()
        #: the DCM's frames, packed with a key schema (shared_memory/frame.py)
        self.frames = FrameReader()
        #: whether a frame is believed: the one clock of the stack never jumps or goes back
        self.judge = FrameJudge()
        self._unknown_said = False
        self._refusal_said = 0.0
        self._resyncs = 0
        #: when the cycle last ran (DCM time under the sim clock), and whether its stall was said
        self._stepped_at: float | None = None
        self._stall_said = False
        cfg = service.config
        #: Zenoh's threads delivering the frames (and what else a cycle needs), real-time under
        #: the cycle's priority on the wall clock
        self.callback_threads = realtime.CallbackThreads(cfg.realtime, service.name,
                                                         self.stack.clock == "wall" and cfg.period_ms is not None)
        self.scheduler: Scheduler | None = None
        self.clock: Clock | None = None
        self.z: zenoh.Session | None = None
        self._decl: list = []

    def _make_clock(self, z: zenoh.Session) -> Clock:
        if self.stack.clock == "sim":
            name = self.service.name
            return SimClock(lambda c: z.put(self.keys.tick_done(name), encode(c)),
                            timeout=self.service.config.sim_tick_timeout_s)
        return WallClock()

    def _on_frame(self, sample: zenoh.Sample) -> None:
        self.callback_threads()
        if why := refuse_wide(str(sample.key_expr), self.keys.sensors()):
            log.warning("%s: dropped a sensor frame: %s", self.service.name, why)
            return
        try:
            frame = self.frames.read(decode(sample.payload.to_bytes(), self.service.config.max_payload_bytes))
        except UnknownSchema as exc:  # just started, or the DCM's keys changed: asked for, said once
            if not self._unknown_said:
                log.info("%s: waiting for the frames' schema: %s", self.service.name, exc)
                self._unknown_said = True
            return
        except (CodecError, KeyError, TypeError, ValueError) as exc:
            self.judge.refused += 1
            self.judge.last_refusal = str(exc)
            self._say_refusal(str(exc))
            return
        verdict = self.judge.judge(frame)
        if verdict == "again":  # the DCM resent a tick: acknowledged again, not believed twice
            if isinstance(self.clock, SimClock):
                self.clock.on_tick(frame["cycle"], float(frame["time"]))
            return
        if verdict is not None:
            self._say_refusal(verdict)
            return
        cycle, t = frame["cycle"], float(frame["time"])
        try:
            self.service.on_frame_unlocked(frame)
        except Exception:  # a bug in the hook must not take the frames away from the service
            log.exception("%s: on_frame_unlocked failed", self.service.name)
        with self.lock:
            self.service.on_frame(frame)
        if isinstance(self.clock, SimClock):
            if self.judge.resyncs != self._resyncs:  # a DCM on a new clock: followed, not waited past
                self._resyncs = self.judge.resyncs
                self.clock.follow(cycle, t)
            else:
                self.clock.on_tick(cycle, t)
        self._watch_cycle(cycle, t)

    def _watch_cycle(self, cycle: int, t: float) -> None:
        """A cycle that stops advancing while believed frames arrive: said (log, and
        ``<Service>/CycleStats/Stalled``, which ``zenoqi services`` shows) and, under the sim
        clock, recovered: the clock follows the frame, which ends whatever wait the cycle is in.
        Measured in DCM time under the sim clock, in this machine's otherwise."""
        if self.scheduler is None:
            return
        now = t if isinstance(self.clock, SimClock) else time.monotonic()
        last = self._stepped_at
        if last is None or now < last:  # no cycle yet, or a clock that went back (followed above)
            self._stepped_at = now if last is None else min(last, now)
            return
        if now - last < self.STALL_S or self._stall_said:
            return
        self._stall_said = True
        why = f"no cycle for {now - last:.1f} s while sensor frames arrive (frame cycle {cycle} at {t:.3f} s)"
        log.warning("%s: cycle stalled: %s%s", self.service.name, why,
                    "; the clock follows the frames again" if isinstance(self.clock, SimClock) else "")
        self._say_stall(why)
        if isinstance(self.clock, SimClock):
            self.clock.follow(cycle, t)

    def _say_stall(self, why: str) -> None:
        if self.service.started:
            try:
                self.service.ctx.memory_insert({K.cycle_stats(self.service.name, "Stalled"): why})
            except Exception as exc:  # ALMemory away: the log said it
                log.debug("could not say the stall: %s", exc)

    def _stepped(self, t: float) -> None:
        """A cycle ran (on the cycle thread): a stall said is over."""
        self._stepped_at = t if isinstance(self.clock, SimClock) else time.monotonic()
        if self._stall_said:
            self._stall_said = False
            log.info("%s: the cycle runs again", self.service.name)
            self._say_stall("")

    def _say_refusal(self, why: str) -> None:
        """A refused frame is logged at most once a second (a flood of them is counted, in
        ``<Service>/CycleStats/FramesRefused``, not logged one by one)."""
        now = time.monotonic()
        if now - self._refusal_said >= 1.0:
            self._refusal_said = now
            log.warning("%s: refused a sensor frame (%d so far): %s", self.service.name, self.judge.refused, why)

    def open(self) -> None:
        svc = self.service
        self.z = z = self.stack.zenoh_for(svc.name).open()
        cfg = svc.config
        if cfg.period_ms is not None:  # before start: the DCM's start needs its lockstep clock
            self.clock = svc.make_clock(z, self.keys) or self._make_clock(z)
            self.scheduler = Scheduler(cfg.period_ms / 1000.0, self.clock)
        with self.lock:
            svc.start(Context(z, self.keys, svc.name, self.lock, self.callback_threads))
        if svc.wants_frames or isinstance(self.clock, SimClock):
            svc.frame_judge = self.judge
            self._decl.append(follow_schemas(z, self.keys.frame_schema(), self.frames))
            self._decl.append(z.declare_subscriber(self.keys.sensors(), self._on_frame))
        # the identity token before the queryable: a reply must never come before its proof
        self._decl.append(z.liveliness().declare_token(self.keys.identity(svc.name, str(z.zid()))))
        self.rpc = RpcServer(z, self.keys.rpc(svc.name), svc.name, rpc_methods(svc), self.lock,
                             workers=cfg.rpc_workers, max_bytes=cfg.max_payload_bytes, urgent=svc.urgent_methods,
                             not_served=svc.not_served)
        # liveliness last: "alive" means ready to answer
        self._decl.append(z.liveliness().declare_token(self.keys.alive(svc.name)))
        log.info("%s up (clock %s, period %s ms)", svc.name, self.stack.clock, cfg.period_ms)

    def run(self, max_cycles: int | None = None) -> None:
        if self.scheduler is None:
            self._stopped.wait()
            return
        every = max(1, round(self.service.config.stats_every_s / self.scheduler.period))
        svc = self.service
        if self.stack.clock == "wall":
            svc.realtime_state = realtime.apply(svc.config.realtime, svc.name)
        else:  # sim time waits for the DCM's ticks: priority would buy nothing and could starve peers
            state = realtime.current()
            svc.realtime_state = realtime.RealtimeState(
                state.policy, state.priority, False, None,
                "not applied under the sim clock" if svc.config.realtime.policy != "other" else "")
        # no collector pause inside a cycle: what start-up made is frozen, and the young
        # generations are collected after a cycle, before the wait for the next one
        gc.collect()
        gc.freeze()
        gc.disable()
        young = gc.get_threshold()[0]

        def step(k: int, t: float) -> None:
            with self.lock:
                svc.step(k, t)
            self._stepped(t)

        transport: set[int] = set()
        #: stats publications left to look for Zenoh's transport threads in /proc (they start
        #: with the links, within the first seconds; after that no file is read between cycles)
        scans = [10 if self.stack.clock == "wall" and svc.config.realtime.policy != "other" else 0]

        def after(stats: CycleStats) -> None:
            if gc.get_count()[0] > young:
                gc.collect(2 if stats.count % 4096 == 0 else 1 if stats.count % 64 == 0 else 0)
            if stats.count % every == 0:
                if scans[0] > 0:  # Zenoh starts its transport threads as links come: looked for again
                    scans[0] -= 1
                    svc.transport_threads = realtime.promote_transport(svc.config.realtime, transport)
                svc.on_stats(stats)

        try:
            self.scheduler.run(step, max_cycles=max_cycles, after_cycle=after)
        finally:
            gc.enable()

    def stop(self) -> None:
        self._stopped.set()
        if self.scheduler is not None:
            self.scheduler.stop()

    def close(self) -> None:
        try:
            self.service.stop()
        finally:
            for d in self._decl:
                try:
                    d.undeclare()
                except Exception:
                    pass
            if hasattr(self, "rpc"):
                self.rpc.close()
            if self.z is not None:
                self.z.close()
        log.info("%s stopped", self.service.name)


def parse_args(service_cls: type[Service], argv: list[str] | None) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog=f"zenoqi-{service_cls.name.lower()}",
                                description=f"Run the {service_cls.name} service.")
    p.add_argument("--stack", help="stack config (default configs/stack.yaml)")
    p.add_argument("--config", help=f"service config (default configs/{service_cls.default_config})")
    p.add_argument("--log-level", default="INFO")
    return p.parse_args(argv)


def load_service(service_cls: type[Service], stack_path: str | None, config_path: str | None) -> Service:
    stack = load_model(resolve(stack_path, "stack.yaml"), StackConfig)
    cfg_file = resolve(config_path, service_cls.default_config)
    cfg = load_model(cfg_file, service_cls.config_model)
    return service_cls(cfg, stack, config_dir=cfg_file.parent if cfg_file else None)


def main_for(service_cls: type[Service], argv: list[str] | None = None) -> int:
    """Console entry point of a service: exit 0 on clean stop, 2 on a bad config."""
    args = parse_args(service_cls, argv)
    logging.basicConfig(level=args.log_level.upper(), stream=sys.stderr,
                        format=f"%(asctime)s {service_cls.name} %(levelname)s %(message)s")
    try:
        service = load_service(service_cls, args.stack, args.config)
    except ConfigError as exc:
        print(f"{service_cls.name}: bad config: {exc}", file=sys.stderr)
        return 2
    if service.stack.clock == "wall":  # before any thread: they inherit it
        realtime.renice_process(service.config.realtime, service.name)
    shell = Shell(service)
    signal.signal(signal.SIGTERM, lambda *_: shell.stop())
    signal.signal(signal.SIGINT, lambda *_: shell.stop())
    shell.open()
    try:
        shell.run()
    finally:
        shell.close()
    return 0
