"""Real-time scheduling of a service's cycle thread, configured per service.

The cycle thread of the DCM, ALMotion and ALRobotPose may run under ``SCHED_FIFO`` (or
``SCHED_RR``) at a priority of its own, with the process's memory locked (``mlockall``, no page
fault in a cycle) and optionally pinned to one core. Only the thread that calls :func:`apply`
changes: the RPC workers and Zenoh's own threads, started by other threads, stay at normal
priority, so a flood of client calls cannot starve a cycle. Where the process may not (no
``CAP_SYS_NICE``, a container without it), :func:`apply` says what was refused, once, and the
service runs as before.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import logging
import os
import re
import threading
from dataclasses import dataclass

from .config import RealtimeConfig

log = logging.getLogger("zenoqi.realtime")
POLICIES = {"other": os.SCHED_OTHER, "fifo": os.SCHED_FIFO, "rr": os.SCHED_RR}
NAMES = {v: f"SCHED_{k.upper()}" for k, v in POLICIES.items()}
MCL_CURRENT, MCL_FUTURE = 1, 2


@dataclass(frozen=True)
class RealtimeState:
    """What the cycle thread got."""

    policy: str
    priority: int
    memory_locked: bool
    cpu: int | None
    #: what was asked for and refused, and why ("" when all was granted)
    refused: str = ""

    def keys(self) -> dict[str, object]:
        """The CycleStats keys that report it."""
        return {"SchedPolicy": self.policy, "SchedPriority": self.priority, "MemoryLocked": self.memory_locked,
                "Cpu": -1 if self.cpu is None else self.cpu, "RealtimeRefused": self.refused}


def current(locked: bool = False, cpu: int | None = None) -> RealtimeState:
    policy = os.sched_getscheduler(0)
    return RealtimeState(NAMES.get(policy, str(policy)), os.sched_getparam(0).sched_priority, locked, cpu)


def _mlockall() -> str:
    libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
    if libc.mlockall(MCL_CURRENT | MCL_FUTURE) != 0:
        return os.strerror(ctypes.get_errno())
    return ""


def apply(cfg: RealtimeConfig, who: str = "") -> RealtimeState:
    """Put the calling thread under ``cfg``; refusals are logged once and reported."""
    refused = []
    cpu = None
    if cfg.cpu is not None:
        try:
            os.sched_setaffinity(0, {cfg.cpu})
            cpu = cfg.cpu
        except OSError as exc:
            refused.append(f"cpu {cfg.cpu}: {exc.strerror or exc}")
    locked = False
    if cfg.lock_memory:
        why = _mlockall()
        locked = not why
        if why:
            refused.append(f"mlockall: {why}")
    if cfg.policy != "other":
        try:
            os.sched_setscheduler(0, POLICIES[cfg.policy], os.sched_param(cfg.priority))
        except OSError as exc:
            refused.append(f"{NAMES[POLICIES[cfg.policy]]} priority {cfg.priority}: {exc.strerror or exc} "
                           "(needs CAP_SYS_NICE; running at normal priority)")
    state = current(locked, cpu)
    state = RealtimeState(state.policy, state.priority, locked, cpu, "; ".join(refused))
    if refused:
        log.warning("%s: real-time scheduling refused: %s", who or "cycle", state.refused)
    elif cfg.policy != "other" or cfg.lock_memory or cfg.cpu is not None:
        log.info("%s: cycle thread under %s priority %d%s%s", who or "cycle", state.policy, state.priority,
                 ", memory locked" if locked else "", f", on cpu {cpu}" if cpu is not None else "")
    return state


def renice_process(cfg: RealtimeConfig, who: str = "") -> str:
    """Give this thread, and so every thread it starts afterwards, ``cfg.nice`` (called by the
    main thread before the service opens its session and pools). "" when done or not asked
    (no real-time policy), else why not."""
    if cfg.policy == "other" or cfg.nice == 0:
        return ""
    try:
        os.setpriority(os.PRIO_PROCESS, 0, cfg.nice)  # the calling thread: Linux nice is per thread
    except OSError as exc:
        log.warning("%s: nice %d refused: %s", who or "service", cfg.nice, exc.strerror or exc)
        return f"nice {cfg.nice}: {exc.strerror or exc}"
    return ""


def promote_caller(cfg: RealtimeConfig, below: int = 1) -> str:
    """Put the calling thread (one of Zenoh's, delivering the sensor frames) under ``cfg``'s
    policy, ``below`` steps under the cycle's priority: frames must reach a real-time cycle
    however busy the normal-priority rest of the machine is (a telemetry flood starved them for
    over 100 ms). "" when done, else why not (no real-time policy asked, or refused)."""
    if cfg.policy == "other":
        return "no real-time policy"
    try:
        os.sched_setscheduler(0, POLICIES[cfg.policy], os.sched_param(max(1, cfg.priority - below)))
    except OSError as exc:
        return f"{exc.strerror or exc}"
    return ""


class CallbackThreads:
    """Puts each thread that calls it (Zenoh's, delivering what a real-time cycle needs: the
    frames, the pose) under the cycle's policy once, ``below`` steps under the cycle. A
    normal-priority thread holding the interpreter lock while the machine is saturated
    otherwise holds up the real-time ones behind it (priority inversion through the GIL)."""

    def __init__(self, cfg: RealtimeConfig, who: str, enabled: bool, below: int = 1) -> None:
        self.cfg, self.who, self.enabled, self.below = cfg, who, enabled and cfg.policy != "other", below
        self._seen: set[int] = set()

    def __call__(self) -> None:
        if not self.enabled:
            return
        me = threading.get_ident()
        if me in self._seen:
            return
        self._seen.add(me)
        why = promote_caller(self.cfg, self.below)
        if why:
            log.info("%s: callback thread stays at normal priority: %s", self.who, why)
        else:
            log.info("%s: callback thread %d real-time, %d below the cycle", self.who, me, self.below)


#: Zenoh's transport threads (its runtimes name them rx-N, tx-N and net-N): they carry the frames
#: and the commands between the cycles. With net-N left at normal priority, a telemetry flood held
#: frames on ALMotion's side for 40-180 ms though the DCM had sent them on time (tcpdump showed)
TRANSPORT = re.compile(r"^(rx|tx|net)-\d+$")


def promote_transport(cfg: RealtimeConfig, done: set[int], below: int = 1) -> int:
    """Put Zenoh's transport threads of this process under ``cfg``'s policy, ``below`` steps
    under the cycle (a frame written by the real-time DCM waited in a normal-priority TX thread
    while a telemetry flood held both cores). Threads already in ``done`` are skipped; returns
    how many are real-time now. Our own RPC workers and Zenoh's other runtimes (app, acc) stay
    normal."""
    if cfg.policy == "other":
        return 0
    for tid in os.listdir("/proc/self/task"):
        t = int(tid)
        if t in done:
            continue
        try:
            with open(f"/proc/self/task/{tid}/comm") as f:
                name = f.read().strip()
        except OSError:
            continue
        if TRANSPORT.match(name):
            try:
                os.sched_setscheduler(t, POLICIES[cfg.policy], os.sched_param(max(1, cfg.priority - below)))
                done.add(t)
            except OSError:
                pass
    return len(done)
