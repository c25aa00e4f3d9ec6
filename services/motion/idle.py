r"""ALMotion's idle control (NAOqi's Idle API): what a chain does when no command moves it.

Per chain, one of three modes, the last call deciding: none (it holds), **idle posture** (it
goes back, slowly, to the reference posture of the family the robot is in: StandInit's arms
when standing, Crouch's when crouching...) or **breathing** (a slow sway around where it was
when it began: :math:`q = q_0 + w\,a\,\sin(2\pi f t)`, :math:`f` = Bpm / 60, the per-joint
weights :math:`w` and amplitude :math:`a` = 5 deg + Amplitude x 10 deg).

An idle motion is a motion task like any other, so any command on the chain replaces it at
once; it comes back after the chain has been free for ``RESUME_MS``. It runs only with the
robot up and watched (the fall manager Monitoring, frames coming, not walking) and on stiff
joints. The units are the head and each arm: the legs hold still, their stiffness and balance
being the walk's and the fall manager's business ("Body" means the head and the arms).
"""
from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from zenoqi.robot_sim.description.postures import get as get_posture
from zenoqi.robot_sim.description.postures import of_pose
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import BadArgumentsError

from .bus import MotionBus
from .commands import JointLimits
from .tasks import POSITION, Task, resources

UNITS: dict[str, tuple[str, ...]] = {
    "Head": ("HeadYaw", "HeadPitch"),
    "LArm": ("LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw"),
    "RArm": ("RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw"),
}
CHAINS: dict[str, tuple[str, ...]] = {"Body": ("Head", "LArm", "RArm"), "Arms": ("LArm", "RArm"),
                                      "Head": ("Head",), "LArm": ("LArm",), "RArm": ("RArm",)}
#: how much of the breathing amplitude each joint takes (the rest do not move)
WEIGHTS = {"HeadPitch": 0.5, "LShoulderPitch": 1.0, "RShoulderPitch": 1.0, "LElbowRoll": -0.6, "RElbowRoll": 0.6}
#: a chain free for this long [ms] goes back to its idle mode
RESUME_MS = 1000.0
#: the idle posture's pace: its slowest joint at this share of its top speed
IDLE_SPEED = 0.1
NONE, POSTURE, BREATH = "none", "posture", "breath"


def breath_limits(bpm: float) -> float:
    """NAOqi's rule: at 5 Bpm any amplitude, at 30 only the least; linear between."""
    return 1.0 - (bpm - 5.0) / 25.0


class IdleControl:
    def __init__(self, bus: MotionBus, limits: JointLimits, may_run: Callable[[], bool]) -> None:
        """``may_run()``: whether idle motions may play now (the robot up, watched, not walking)."""
        self.bus, self.limits, self._may_run = bus, limits, may_run
        self.mode = {u: NONE for u in UNITS}
        self.config = {"Bpm": 12.0, "Amplitude": 0.5}
        self._task: dict[str, Task | None] = {u: None for u in UNITS}
        self._free_since: dict[str, float | None] = {u: None for u in UNITS}
        self._origin: dict[str, dict[str, float]] = {}
        self._t0: dict[str, float] = {}

    # -- NAOqi's calls ---------------------------------------------------------------------------
    def units(self, chain: Any, what: str) -> tuple[str, ...]:
        if chain in ("Legs", "LLeg", "RLeg"):
            raise BadArgumentsError(f"ALMotion.{what}: not supported on the legs: zenoqi's idle control moves the "
                                    "head and the arms only (the legs hold; their balance is the walk's)")
        if chain not in CHAINS:
            raise BadArgumentsError(f"ALMotion.{what}: chain must be one of {', '.join(CHAINS)}, got {chain!r}")
        return CHAINS[chain]

    def set_mode(self, chain: Any, mode: str, enable: bool, what: str) -> None:
        for u in self.units(chain, what):
            if enable:
                self.mode[u] = mode
            elif self.mode[u] == mode:
                self.mode[u] = NONE
            self._stop(u)

    def enabled(self, chain: Any, mode: str, what: str) -> bool:
        return all(self.mode[u] == mode for u in self.units(chain, what))

    def set_config(self, config: Any) -> None:
        if isinstance(config, dict):
            pairs = dict(config)
        elif isinstance(config, (list, tuple)) and all(isinstance(p, (list, tuple)) and len(p) == 2 for p in config):
            pairs = {p[0]: p[1] for p in config}
        else:
            pairs = {None: None}  # refused below, naming the form
        new = dict(self.config)
        for name, value in pairs.items():
            if name not in ("Bpm", "Amplitude"):
                raise BadArgumentsError(f"ALMotion.setBreathConfig: settings are [['Bpm', 5..30], ['Amplitude', "
                                        f"0..1]], got {config!r}")
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise BadArgumentsError(f"ALMotion.setBreathConfig: {name} must be a finite number, got {value!r}")
            lo, hi = (5.0, 30.0) if name == "Bpm" else (0.0, 1.0)
            if not lo <= value <= hi:
                raise BadArgumentsError(f"ALMotion.setBreathConfig: {name} must be in [{lo:g}, {hi:g}], got {value}")
            new[name] = float(value)
        new["Amplitude"] = min(new["Amplitude"], breath_limits(new["Bpm"]))  # clipped, as NAOqi does
        self.config = new

    def get_config(self) -> list[list[Any]]:
        return [["Bpm", self.config["Bpm"]], ["Amplitude", self.config["Amplitude"]]]

    # -- the cycle ---------------------------------------------------------------------------------
    def cycle(self) -> None:
        snap, now = self.bus.snapshot, self.bus.snapshot.time_ms
        run = self._may_run()
        for u, joints in UNITS.items():
            task = self._task[u]
            if task is not None and not task.running:  # replaced by a command, or ended
                self._task[u] = None
                self._free_since[u] = None
            if self.mode[u] == NONE or not run or snap.limp(list(joints), below=0.5):
                self._stop(u)
                continue
            if self._task[u] is None:
                if self.bus.busy(joints):
                    self._free_since[u] = None
                    continue
                since = self._free_since[u]
                if since is None:
                    since = self._free_since[u] = now
                if now - since < RESUME_MS:
                    continue
                self._begin(u, joints)
            self._play(u, joints, now)

    def _begin(self, u: str, joints: tuple[str, ...]) -> None:
        snap = self.bus.snapshot
        name = "breath" if self.mode[u] == BREATH else "idlePosture"
        task = self._task[u] = self.bus.start(name, resources(joints, POSITION))
        self._origin[u] = {j: a for j, a in snap.angles(sensors=False).items() if j in joints}
        self._t0[u] = snap.time_ms
        if self.mode[u] == POSTURE:
            ref = self._reference(joints)
            if ref is not None:
                t = max(self.limits.duration(j, self._origin[u][j], ref[j], IDLE_SPEED) for j in joints)
                t = max(t, 0.5)
                self.bus.send(task, [K.position_command(j, [[self._origin[u][j], snap.time_ms],
                                                            [ref[j], snap.time_ms + t * 1000.0]]) for j in joints])

    def _reference(self, joints: tuple[str, ...]) -> dict[str, float] | None:
        names = of_pose(self.bus.snapshot.pose)
        if not names:
            return None
        posture = get_posture("StandInit" if "StandInit" in names else names[0]).angles
        return {j: posture[j] for j in joints}

    def _play(self, u: str, joints: tuple[str, ...], now: float) -> None:
        task = self._task[u]
        if self.mode[u] != BREATH or task is None:
            return  # the idle posture was sent whole when it began; the task holds it
        c = self.config
        amp = math.radians(5.0 + 10.0 * c["Amplitude"])
        s = math.sin(2 * math.pi * c["Bpm"] / 60.0 * (now + self.bus.period_ms - self._t0[u]) / 1000.0)
        self.bus.send(task, [K.position_command(j, [[self._origin[u][j] + WEIGHTS.get(j, 0.0) * amp * s,
                                               now + self.bus.period_ms]]) for j in joints if j in WEIGHTS])

    def _stop(self, u: str) -> None:
        task = self._task[u]
        if task is not None and task.running:
            self.bus.end(task, "idle control stopped")
            self.bus.hold(list(UNITS[u]))
        self._task[u] = None
        self._free_since[u] = None
