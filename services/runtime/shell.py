"""The service shell: Zenoh session, liveliness, RPC, frames, the cycle, clean shutdown.

A service is a :class:`Service` subclass: NAOqi methods marked ``@rpc``, an optional
``step(cycle, t)`` run by the scheduler, and ``on_frame(frame)`` for the DCM sensor frame.
The shell does all the I/O; services keep their logic in pure functions.
"""
from __future__ import annotations

import argparse
import logging
import signal
import sys
import threading
from pathlib import Path
from typing import Any, ClassVar

import zenoh

from shared_memory.codec import CodecError, decode, encode
from shared_memory.zconf import Keys, refuse_wide

from .clock import Clock, SimClock, WallClock
from .config import ConfigError, ServiceConfig, StackConfig, load_model, resolve
from .config import config_dir as default_config_dir
from .rpc import RpcServer, rpc_methods
from .scheduler import CycleStats, Scheduler

log = logging.getLogger("zenoqi")


class Context:
    """What a running service may do to the outside world (given by the shell)."""

    def __init__(self, z: zenoh.Session, keys: Keys, name: str, lock: threading.RLock | None = None) -> None:
        self.z = z
        self.keys = keys
        self.name = name
        #: the lock the shell holds around step, on_frame and RPC calls (for Conditions)
        self.lock = lock or threading.RLock()

    def memory_insert(self, values: dict[str, Any]) -> None:
        """Insert keys into ALMemory, fire and forget (no round trip on a cycle)."""
        self.z.put(self.keys.insert(), encode(values))

    def raise_event(self, name: str, value: Any) -> None:
        """Raise an ALMemory event: subscribers get it directly, ALMemory records it."""
        self.z.put(self.keys.event(name), encode(value))

    def publish(self, key_expr: str, value: Any) -> None:
        self.z.put(key_expr, encode(value))


class Service:
    """Base of the four services."""

    name: ClassVar[str] = "Service"
    config_model: ClassVar[type[ServiceConfig]] = ServiceConfig
    default_config: ClassVar[str | None] = None
    #: subscribe to the DCM sensor frame (always done under the sim clock, for the ticks)
    wants_frames: ClassVar[bool] = False
    #: stop and safety methods: answered in a lane of their own, never behind blocking calls
    urgent_methods: ClassVar[tuple[str, ...]] = ()

    def __init__(self, config: ServiceConfig, stack: StackConfig, config_dir: Path | None = None) -> None:
        self.config = config
        self.stack = stack
        #: where this service's config file lives: files it names are relative to it
        self.config_dir = config_dir or default_config_dir()
        self.ctx: Context | None = None
        self.frame: dict | None = None

    # lifecycle hooks -------------------------------------------------------------------
    def start(self, ctx: Context) -> None:
        self.ctx = ctx

    def stop(self) -> None:
        pass

    def on_frame(self, frame: dict) -> None:
        self.frame = frame

    def step(self, cycle: int, t: float) -> None:
        pass

    def make_clock(self, z: zenoh.Session, keys: Keys) -> Clock | None:
        """A service that owns time (the DCM) returns its own clock; others get the default."""
        return None

    def on_stats(self, stats: CycleStats) -> None:
        """Publish cycle statistics as ALMemory keys ``<Service>/CycleStats/<field>``."""
        if self.ctx is not None:
            self.ctx.memory_insert({f"{self.name}/CycleStats/{k}": v for k, v in stats.summary().items()})


class Shell:
    """Runs one :class:`Service` until SIGINT/SIGTERM or :meth:`stop`."""

    def __init__(self, service: Service) -> None:
        self.service = service
        self.stack = service.stack
        self.keys = Keys(self.stack.namespace)
        self.lock = threading.RLock()
        self._stopped = threading.Event()
        self.scheduler: Scheduler | None = None
        self.clock: Clock | None = None
        self.z: zenoh.Session | None = None
        self._decl: list = []

    def _make_clock(self) -> Clock:
        if self.stack.clock == "sim":
            name = self.service.name
            return SimClock(lambda c: self.z.put(self.keys.tick_done(name), encode(c)),
                            timeout=self.service.config.sim_tick_timeout_s)
        return WallClock()

    def _on_frame(self, sample: zenoh.Sample) -> None:
        if why := refuse_wide(str(sample.key_expr), self.keys.sensors()):
            log.warning("%s: dropped a sensor frame: %s", self.service.name, why)
            return
        try:
            frame = decode(sample.payload.to_bytes(), self.service.config.max_payload_bytes)
            cycle, t = int(frame["cycle"]), float(frame["time"])
            values = frame["values"]
            if not isinstance(values, dict) or not all(
                    isinstance(v, (int, float)) and not isinstance(v, bool) for v in values.values()):
                raise ValueError("'values' must map NAOqi keys to numbers")
        except (CodecError, KeyError, TypeError, ValueError) as exc:
            log.warning("%s: dropped a bad sensor frame: %s", self.service.name, exc)
            return
        with self.lock:
            self.service.on_frame(frame)
        if isinstance(self.clock, SimClock):
            self.clock.on_tick(cycle, t)

    def open(self) -> None:
        svc = self.service
        self.z = self.stack.zenoh_for(svc.name).open()
        cfg = svc.config
        if cfg.period_ms is not None:  # before start: the DCM's start needs its lockstep clock
            self.clock = svc.make_clock(self.z, self.keys) or self._make_clock()
            self.scheduler = Scheduler(cfg.period_ms / 1000.0, self.clock)
        with self.lock:
            svc.start(Context(self.z, self.keys, svc.name, self.lock))
        if svc.wants_frames or isinstance(self.clock, SimClock):
            self._decl.append(self.z.declare_subscriber(self.keys.sensors(), self._on_frame))
        # the identity token before the queryable: a reply must never come before its proof
        self._decl.append(self.z.liveliness().declare_token(self.keys.identity(svc.name, str(self.z.zid()))))
        self.rpc = RpcServer(self.z, self.keys.rpc(svc.name), svc.name, rpc_methods(svc), self.lock,
                             workers=cfg.rpc_workers, max_bytes=cfg.max_payload_bytes, urgent=svc.urgent_methods)
        # liveliness last: "alive" means ready to answer
        self._decl.append(self.z.liveliness().declare_token(self.keys.alive(svc.name)))
        log.info("%s up (clock %s, period %s ms)", svc.name, self.stack.clock, cfg.period_ms)

    def run(self, max_cycles: int | None = None) -> None:
        if self.scheduler is None:
            self._stopped.wait()
            return
        every = max(1, round(self.service.config.stats_every_s / self.scheduler.period))

        def step(k: int, t: float) -> None:
            with self.lock:
                self.service.step(k, t)

        def after(stats: CycleStats) -> None:
            if stats.count % every == 0:
                self.service.on_stats(stats)

        self.scheduler.run(step, max_cycles=max_cycles, after_cycle=after)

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
    shell = Shell(service)
    signal.signal(signal.SIGTERM, lambda *_: shell.stop())
    signal.signal(signal.SIGINT, lambda *_: shell.stop())
    shell.open()
    try:
        shell.run()
    finally:
        shell.close()
    return 0
