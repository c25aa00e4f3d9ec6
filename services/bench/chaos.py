"""``zenoqi bench chaos``: SIGKILL each service in turn, at seeded moments, while the robot
walks, changes posture or stands, and see what the robot and the stack do.

The four processes run on the sim clock (the kill moments are DCM times, so the same seed
kills at the same point of the motion) with the launcher restarting what dies, the DCM
publishing the simulator's truth, and ALMemory persisting with its journal. Each trial:

1. the robot put back standing, awake, the fall manager monitoring;
2. 20 keys inserted and one event raised through ALMemory (each call answered);
3. the activity starts as a blocking ALMotion call on a thread of its own: ``moveTo`` 0.6 m
   (walk), ``goToPosture("Crouch")`` (posture) or a 3 s head ``angleInterpolation`` (stand);
   another thread calls the victim's own cheapest method in a loop;
4. at a seeded 0.3-2.0 s of DCM time into it, the victim is killed.

Scored per trial: whether the robot fell (truth: the torso below 0.2 m) and, if so, whether
the legs were limp before the impact (the first floor contact of a body other than the feet
and hands); how long until the victim answered again; whether the state after the restart is
right (the fall manager ``Fallen`` exactly when the robot lies, no walk reported running, the
DCM ok with its commander back); keys and events lost; and client calls that hung (not ended
15 s past their own timeout) rather than ending with a value or a typed error.

A killed DCM takes the simulated robot with it (the simulator lives in the DCM's process):
the restarted one places it standing again, so its kills score the stack's recovery, not a
fall.
"""
from __future__ import annotations

import sys
import tempfile
import threading
import time
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import ZenoqiError

from .harness import SUPPORT_BODIES
from .rig import FOUR, Stack, stack

VICTIMS = ("ALMotion", "ALRobotPose", "ALMemory", "DCM")
ACTIVITIES = ("walk", "posture", "stand")
#: each service's cheapest call: the one that says it answers again
PROBES: dict[str, tuple[str, tuple]] = {"ALMotion": ("robotIsWakeUp", ()), "ALRobotPose": ("getActualPoseAndTime", ()),
                                         "ALMemory": ("version", ()), "DCM": ("getTime", (0,))}
#: the leg joints a reflex cuts at once (the fall manager keeps the pelvis, LHipYawPitch, 300 ms more)
LEGS = [j for j in K.MOTOR_JOINTS if j in K.CHAINS["LLeg"] + K.CHAINS["RLeg"] and j != "LHipYawPitch"]
CALL_TIMEOUT_S = 15.0


@dataclass
class Trial:
    victim: str
    activity: str
    offset_s: float
    fell: bool = False
    softened: bool | None = None  # legs limp before impact (a fall only)
    answer_s: float | None = None
    state_ok: bool = False
    state_note: str = ""
    keys_lost: int = 0
    events_lost: int = 0
    hung: int = 0
    calls: list[str] = field(default_factory=list)  # how each watched call ended


class Taps:
    """DCM time, the legs' stiffness and the simulator's truth, from the topics."""

    def __init__(self, st: Stack) -> None:
        self.lock = threading.Lock()
        self.now = 0.0
        self.armed_at: float | None = None
        self.impact: float | None = None
        self.min_torso = 1.0
        self.legs: list[tuple[float, float]] = []  # (DCM s, max leg stiffness)
        self._subs = [st.session.subscribe(st.keys.sensors(), self._frame),
                      st.session.subscribe(st.keys.truth(), self._truth)]

    def arm(self) -> None:
        """Score falls from now on."""
        with self.lock:
            self.armed_at, self.impact, self.min_torso, self.legs = self.now, None, 1.0, []

    def _frame(self, _k: str, f: dict) -> None:
        v = f["values"]
        with self.lock:
            self.now = float(f["time"])
            if self.armed_at is not None:
                self.legs.append((self.now, max(float(v.get(K.joint_hardness_actuator(j), 0.0)) for j in LEGS)))

    def _truth(self, _k: str, gt: dict) -> None:
        with self.lock:
            if self.armed_at is None:
                return
            self.min_torso = min(self.min_torso, gt["torso_pos"][2])
            touching = {b for b, f in gt["contacts"].items() if f > 1.0}
            if self.impact is None and touching - SUPPORT_BODIES:
                self.impact = self.now

    def limp_before_impact(self) -> bool:
        with self.lock:
            return self.impact is not None and any(t <= self.impact and s == 0.0 for t, s in self.legs)

    def close(self) -> None:
        for s in self._subs:
            s.undeclare()


def _until(pred: Callable[[], bool], timeout: float, every: float = 0.05) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        try:
            if pred():
                return True
        except ZenoqiError:
            pass
        time.sleep(every)
    return False


class Watched(threading.Thread):
    """A client call on its own thread: how it ended (value, typed error), or that it hung."""

    def __init__(self, label: str, fn: Callable[[], Any]) -> None:
        super().__init__(daemon=True, name=f"chaos-{label}")
        self.label, self.fn = label, fn
        self.outcome: str | None = None
        self.start()

    def run(self) -> None:
        try:
            self.outcome = f"{self.label}: returned {self.fn()!r:.40}"
        except Exception as exc:  # noqa: BLE001 - the error's type is the result
            self.outcome = f"{self.label}: {type(exc).__name__}"

    def ended(self, timeout: float) -> bool:
        self.join(timeout)
        return not self.is_alive()


class Chaos:
    def __init__(self, st: Stack, watchdog: bool = True) -> None:
        self.st, self.watchdog = st, watchdog
        self.s = st.session
        self.taps = Taps(st)

    def svc(self, name: str):
        return self.s.service(name)

    def alive_all(self) -> None:
        self.st.supervisor.wait_alive(list(FOUR), 60)

    def sim_wait(self, seconds: float, timeout: float = 60.0) -> None:
        end = self.taps.now + seconds
        _until(lambda: self.taps.now >= end, timeout, 0.01)

    def prepare(self) -> None:
        """The robot standing, awake, watched; retried while services are still coming back."""
        self.alive_all()
        motion, dcm = self.svc("ALMotion"), self.svc("DCM")
        for _ in range(4):
            try:
                dcm.injectFault("clear")
                dcm.injectFault("posture", {"name": "StandInit"})
                motion.setFallManagerEnabled(True)
                if _until(lambda: motion.getFallManagerState()["state"] == "Monitoring"
                          and self.svc("ALRobotPose").getActualPoseAndTime()[0] == "Stand", 20):
                    motion.wakeUp()
                    return
            except ZenoqiError as exc:
                print(f"    (prepare: {type(exc).__name__}: {exc}; again)", file=sys.stderr)
                time.sleep(1.0)
                self.alive_all()
        raise RuntimeError("the robot could not be put back standing and watched")

    def activity(self, kind: str) -> Watched:
        motion = self.svc("ALMotion")
        if kind == "walk":
            return Watched("moveTo", lambda: motion.moveTo(0.6, 0.0, 0.0, _timeout=CALL_TIMEOUT_S))
        if kind == "posture":
            return Watched("goToPosture", lambda: motion.goToPosture("Crouch", 0.4, _timeout=CALL_TIMEOUT_S))
        return Watched("angleInterpolation", lambda: motion.angleInterpolation(
            "HeadYaw", [0.5, -0.5, 0.0], [1.0, 2.0, 3.0], True, _timeout=CALL_TIMEOUT_S))

    def trial(self, i: int, victim: str, kind: str, offset: float) -> Trial:
        tr = Trial(victim, kind, offset)
        self.prepare()
        mem = self.svc("ALMemory")
        keys = [f"chaos/{i}/k{j}" for j in range(20)]
        for j, k in enumerate(keys):
            mem.insertData(k, j)
        event = f"chaos/{i}/event"
        mem.raiseEvent(event, i)
        self.taps.arm()
        act = self.activity(kind)
        method, args = PROBES[victim]
        stop = threading.Event()

        def probe_loop() -> str:
            n = 0
            while not stop.is_set():
                try:
                    self.s.call(victim, method, *args, _timeout=5.0)
                except ZenoqiError:
                    pass
                n += 1
            return f"{n} calls"
        probe = Watched(f"{victim}.{method} loop", probe_loop)
        self.sim_wait(offset)
        self.st.supervisor.kill(victim)
        killed = time.monotonic()
        def answers() -> bool:
            self.s.call(victim, method, *args, _timeout=2.0)
            return True
        if _until(answers, 60, 0.02):
            tr.answer_s = time.monotonic() - killed
        stop.set()
        for w in (act, probe):
            if not w.ended(CALL_TIMEOUT_S + 15.0):
                tr.hung += 1
                tr.calls.append(f"{w.label}: HUNG")
            else:
                tr.calls.append(w.outcome or f"{w.label}: no outcome")
        self.alive_all()
        self.sim_wait(3.0)
        tr.fell = self.taps.min_torso < 0.2
        tr.softened = self.taps.limp_before_impact() if tr.fell else None
        tr.state_ok, tr.state_note = self.check_state(tr.fell)
        present = set(mem.getDataList(f"chaos/{i}/"))
        tr.keys_lost = sum(k not in present for k in keys)
        tr.events_lost = int(event not in present or event not in mem.getEventList())
        return tr

    def check_state(self, fell: bool) -> tuple[bool, str]:
        motion, dcm = self.svc("ALMotion"), self.svc("DCM")
        want = "Fallen" if fell else "Monitoring"
        ok = _until(lambda: motion.getFallManagerState()["state"] == want, 10)
        notes = [] if ok else [f"fall manager {motion.getFallManagerState()['state']}, not {want}"]
        if motion.moveIsActive():
            notes.append("a walk still reported running")
        status = dcm.getStatus()
        if status["status"] != "ok" or (self.watchdog and status["commander"] != "commanded"):
            notes.append(f"DCM {status['status']}, commander {status['commander']}")
        return not notes, "; ".join(notes)

    def close(self) -> None:
        self.taps.close()


def bench_chaos(kills: int = 40, seed: int = 0, victims: tuple[str, ...] = VICTIMS,
                watchdog: bool = True) -> list[Trial]:
    """``kills`` trials, the victims in turn; ``watchdog`` False: the DCM holds the last targets
    when ALMotion dies (what the watchdog is measured against)."""
    unknown = set(victims) - set(VICTIMS)
    if unknown:
        raise ValueError(f"unknown service(s) {sorted(unknown)}: the victims are {', '.join(VICTIMS)}")
    rng = np.random.default_rng(seed)
    plan = [(victims[i % len(victims)], ACTIVITIES[(i // len(victims)) % 3], float(rng.uniform(0.3, 2.0)))
            for i in range(kills)]
    db = Path(tempfile.mkdtemp()) / "almemory.msgpack"
    configs = {"DCM": {"publish_truth": True, "backend_params": {"posture": "StandInit", "stiffness": 1.0},
                       "watchdog": {"enabled": watchdog}},
               "ALMemory": {"persist_path": str(db), "persist_every_s": 5.0}}
    trials: list[Trial] = []
    t_start = time.monotonic()
    with stack(FOUR, "sim", configs, timeout=CALL_TIMEOUT_S, restart=True) as st:
        chaos = Chaos(st, watchdog)
        try:
            for i, (victim, kind, offset) in enumerate(plan):
                tr = chaos.trial(i, victim, kind, offset)
                trials.append(tr)
                print(f"  kill {i + 1}/{kills}: {victim} during {kind} at +{offset:.2f} s: "
                      f"{'fell' if tr.fell else 'stayed up'}{', legs limp before impact' if tr.softened else ''}"
                      f", answered again in {tr.answer_s:.1f} s, state {'ok' if tr.state_ok else tr.state_note}, "
                      f"lost {tr.keys_lost} keys {tr.events_lost} events, {tr.hung} hung; {' | '.join(tr.calls)}",
                      file=sys.stderr, flush=True)
        finally:
            chaos.close()
    report(trials, time.monotonic() - t_start, seed, watchdog)
    return trials


def report(trials: list[Trial], seconds: float, seed: int, watchdog: bool) -> None:
    by: dict[str, list[Trial]] = defaultdict(list)
    for t in trials:
        by[t.victim].append(t)
    print(f"\nchaos: {len(trials)} kills (SIGKILL), seed {seed}, sim clock, the DCM's watchdog "
          f"{'on' if watchdog else 'off'}, {seconds / 60:.1f} min")
    print(f"{'killed':<12} {'kills':>5} {'falls':>5} {'softened':>8} {'answers again p50/max':>22} "
          f"{'state ok':>8} {'keys lost':>9} {'events lost':>11} {'hung calls':>10}")
    for v in VICTIMS:
        ts = by.get(v, [])
        if not ts:
            continue
        ans = [t.answer_s for t in ts if t.answer_s is not None]
        falls = [t for t in ts if t.fell]
        print(f"{v:<12} {len(ts):>5} {len(falls):>5} {sum(bool(t.softened) for t in falls):>8} "
              f"{(f'{np.median(ans):.1f} / {max(ans):.1f} s' if ans else 'never'):>22} "
              f"{sum(t.state_ok for t in ts):>5}/{len(ts):<2} {sum(t.keys_lost for t in ts):>9} "
              f"{sum(t.events_lost for t in ts):>11} {sum(t.hung for t in ts):>10}")
    ends: dict[str, int] = defaultdict(int)
    for t in trials:
        for c in t.calls:
            ends[c.split(": ", 1)[0] + ": " + c.split(": ", 1)[1].split(" ", 1)[0] if ": " in c else c] += 1
    print("how the watched calls ended: " + ", ".join(f"{k} x{n}" for k, n in sorted(ends.items())))
    bad = [t for t in trials if not t.state_ok]
    for t in bad:
        print(f"  state wrong after killing {t.victim} during {t.activity}: {t.state_note}")
