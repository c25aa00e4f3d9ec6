"""Fall detection (the patent's virtual polygon and two baselines) and the protective reflex.

Pure logic: observations in, decisions and DCM commands out; ALMotion's shell does the I/O.

- :class:`FootContact`: a foot is in contact when its 4 FSRs weigh more than ``on_kg``,
  and stays so until they weigh less than ``off_kg`` (hysteresis).
- :class:`VirtualPolygonDetector`: the invention: CoM projection outside the virtual
  polygon, only in the postures that allow detection.
- :class:`PriorArtDetector`: CoM projection outside the polygon of the feet in contact
  (Figs. 1-2 of the patent), no posture filter.
- :class:`ExtrapolatedComDetector`: beyond the patent, on the CoM's motion: Hof's
  extrapolated centre of mass outside the virtual polygon, with the same pre-filter.
- :class:`TiltDetector`: the inertial unit's tilt over a threshold, as RoboCup teams do.
- :class:`FallManager`: runs every detector each cycle (shadow mode), lets the chosen one
  act, and drives the reflex: legs limp at once, the sector's protective posture, then
  arms, head and pelvis limp when the movement is done.
"""
from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from zenoqi.robot_sim.description.geometry import clockwise_angle, locate, trunk_tilt
from zenoqi.shared_memory import keys as K

from .. import commands as dcm
from .sectors import DEFAULT_SECTORS, sector
from .support import Support

#: leg joints whose stiffness is cut at once (the pelvis, HipYawPitch, is not a leg joint here)
LEG_JOINTS = tuple(j for s in "LR" for j in (f"{s}HipRoll", f"{s}HipPitch", f"{s}KneePitch",
                                               f"{s}AnklePitch", f"{s}AnkleRoll"))
#: cut when the protective movement is done
UPPER_JOINTS = tuple(j for c in ("LArm", "RArm") for j in K.CHAINS[c] if j not in ("LHand", "RHand"))
PELVIS = ("LHipYawPitch",)
#: per sector, how long the protective movement takes and how long it then holds the posture,
#: stiff, before the arms go limp [ms] (other sectors: ``move_ms``, no hold). With the early
#: (XCoM) decision the limbs went limp before the robot reached the floor: forward, the arms now
#: reach quickly and stay to take the landing; backward, the squat holds a little longer
DEFAULT_TIMING: dict[str, tuple[float, float]] = {"Forward": (200.0, 200.0), "Back": (300.0, 100.0)}
#: the head keeps its posture (back on a forward fall, chin to chest on a backward one) until the
#: robot has landed, then goes limp too: limp with the arms, it met the floor more often
HEAD_JOINTS = tuple(K.CHAINS["Head"])

#: Protective postures per sector [rad]; arms symmetric unless a side is named. A leg joint a
#: sector names moves there, stiff, during the movement instead of going limp at once; every
#: joint goes limp when the movement is done.
DEFAULT_REFLEXES: dict[str, dict[str, float]] = {
    # head back, arms forward, pelvis closed
    "Forward": {"HeadPitch": -0.6, "LShoulderPitch": -0.2, "RShoulderPitch": -0.2, "LShoulderRoll": 0.1,
                "RShoulderRoll": -0.1, "LElbowRoll": -0.3, "RElbowRoll": 0.3, "LElbowYaw": -1.5,
                "RElbowYaw": 1.5, "LHipYawPitch": 0.0},
    # head forward, arms back, pelvis closed; the legs squat before they go limp, so that the
    # robot sits down and then rolls back (legs limp at once, it fell straight back and its head
    # came down faster than with no reflex at all: bench protect)
    "Back": {"HeadPitch": 0.5, "LShoulderPitch": 2.0, "RShoulderPitch": 2.0, "LShoulderRoll": 0.3,
             "RShoulderRoll": -0.3, "LElbowRoll": -0.1, "RElbowRoll": 0.1, "LHipYawPitch": 0.0,
             "LKneePitch": 1.6, "RKneePitch": 1.6, "LHipPitch": -0.9, "RHipPitch": -0.9,
             "LAnklePitch": -0.7, "RAnklePitch": -0.7},
    # head forward, the arms held as they stand (down, elbows bent: the shoulder and the upper arm
    # land first; tucked against the body, they let the head reach the floor faster), pelvis closed
    "Left": {"HeadPitch": 0.5, "LShoulderPitch": 1.4, "RShoulderPitch": 1.4, "LShoulderRoll": 0.25,
             "RShoulderRoll": -0.25, "LElbowRoll": -1.0, "RElbowRoll": 1.0, "LElbowYaw": -1.39,
             "RElbowYaw": 1.39, "LHipYawPitch": 0.0},
    "Right": {"HeadPitch": 0.5, "LShoulderPitch": 1.4, "RShoulderPitch": 1.4, "LShoulderRoll": 0.25,
              "RShoulderRoll": -0.25, "LElbowRoll": -1.0, "RElbowRoll": 1.0, "LElbowYaw": -1.39,
              "RElbowYaw": 1.39, "LHipYawPitch": 0.0},
}


class FootContact:
    """Per-foot contact from the FSR total weight, with hysteresis."""

    def __init__(self, on_kg: float = 0.3, off_kg: float = 0.15) -> None:
        if not 0 <= off_kg <= on_kg:
            raise ValueError(f"foot contact thresholds need 0 <= off_kg <= on_kg, got on {on_kg}, off {off_kg}")
        self.on_kg, self.off_kg = on_kg, off_kg
        self.state = {f: False for f in K.FEET}

    def update(self, weights: Mapping[str, float]) -> list[str]:
        """Feed ``{foot: kg}``; returns the feet in contact."""
        for f in K.FEET:
            w = float(weights.get(f, 0.0))
            self.state[f] = w > self.off_kg if self.state[f] else w > self.on_kg
        return [f for f in K.FEET if self.state[f]]


@dataclass
class Observation:
    """What the detectors see in one cycle."""

    time_ms: float
    support: Support | None      # with the virtual polygon of the posture's extremities
    angle_x: float               # inertial roll [rad]
    angle_y: float               # inertial pitch [rad]
    detection_allowed: bool      # the posture pre-filter (claim 6)
    walking: bool = False        # ALMotion walks (a step under way may be support to come)


@dataclass
class Decision:
    falling: bool
    direction: float | None = None  # clockwise deg, x forward
    margin: float | None = None     # m outside the polygon (negative inside) or rad over threshold

    def to_dict(self) -> dict:
        return {"falling": self.falling, "direction": self.direction, "margin": self.margin}


class Detector(ABC):
    """A fall detector: one decision per cycle, confirmed over ``confirm_cycles`` cycles."""

    name: str = "detector"

    def __init__(self, confirm_cycles: int = 1) -> None:
        if confirm_cycles < 1:
            raise ValueError(f"confirm_cycles must be >= 1, got {confirm_cycles}")
        self.confirm_cycles = confirm_cycles
        self._count = 0

    @abstractmethod
    def raw(self, obs: Observation) -> Decision:
        """The condition in this cycle alone."""

    def decide(self, obs: Observation) -> Decision:
        d = self.raw(obs)
        self._count = self._count + 1 if d.falling else 0
        d.falling = self._count >= self.confirm_cycles
        return d

    def reset(self) -> None:
        self._count = 0


class PolygonDetector(Detector):
    """CoM projection more than ``margin_m`` outside a support polygon."""

    def __init__(self, margin_m: float = 0.0, confirm_cycles: int = 1) -> None:
        super().__init__(confirm_cycles)
        self.margin_m = margin_m

    @abstractmethod
    def polygon(self, s: Support) -> np.ndarray: ...

    def applies(self, obs: Observation) -> bool:
        return True

    def raw(self, obs: Observation) -> Decision:
        s = obs.support
        if s is None or not self.applies(obs):
            return Decision(False)
        m, direction = locate(self.polygon(s), s.com)
        return Decision(m > self.margin_m, direction, m)


class VirtualPolygonDetector(PolygonDetector):
    name = "virtual"

    def polygon(self, s: Support) -> np.ndarray:
        return s.virtual_polygon

    def applies(self, obs: Observation) -> bool:
        return obs.detection_allowed


class PriorArtDetector(PolygonDetector):
    name = "prior_art"

    def polygon(self, s: Support) -> np.ndarray:
        return s.first_polygon


class ExtrapolatedComDetector(Detector):
    r"""Hof's extrapolated centre of mass outside the virtual polygon (the patent's frame, its
    pre-filter and contact rules), the earliest principled moment to call a fall: a robot whose
    XCoM has left its support cannot recover without a step.

    .. math:: \xi = c + \frac{\dot c}{\omega_0}, \qquad \omega_0 = \sqrt{g / z}

    with :math:`c` the CoM projection on the ground (along the inertial vertical when the foot
    is not flat, claim 7), :math:`z` the CoM's height over the ground and :math:`\dot c` its
    velocity: the projection's frame-to-frame difference, low-passed with time constant
    ``tau_ms``. It covers both the joints' motion and the whole body tipping over a sole edge.
    The CoM is differenced against the middle of both soles, which moves with the robot but not
    with the feet in contact (the ground frame's origin). ``velocity_from="inertial"``: along the
    inertial vertical throughout (:attr:`Support.com_inertial`), so the tipping shows from its
    first frame; ``"support"``: in the polygons' own ground frame, whose vertical is the sole's
    normal until the tilt passes claim 7's tolerance (then the velocity is kept, not differenced
    across the jump), so a body tipping rigidly shows no velocity before that. A reading that
    moves faster than ``max_speed`` [m/s] is no motion of the body but a jump (the robot placed
    by hand or by the simulator, an encoder's jump; a 6 N*s push gives the CoM about 1.1 m/s):
    the velocity is kept, not differenced across it.
    """

    name = "xcom"
    #: on a support without feet, the direction is the velocity's above this speed [m/s]
    DIRECTION_SPEED = 0.05

    def __init__(self, margin_m: float = 0.0, confirm_cycles: int = 1, tau_ms: float = 30.0,
                 gravity: float = 9.81, velocity_from: str = "inertial", max_speed: float = 3.0,
                 walk_margin_m: float | None = None) -> None:
        super().__init__(confirm_cycles)
        if tau_ms < 0 or gravity <= 0 or max_speed <= 0:
            raise ValueError(
                f"xcom needs tau_ms >= 0, gravity > 0 and max_speed > 0, got {tau_ms}, {gravity}, {max_speed}"
            )
        if velocity_from not in ("inertial", "support"):
            raise ValueError(f"xcom: velocity_from must be 'inertial' or 'support', got {velocity_from!r}")
        self.margin_m, self.tau_ms, self.gravity = margin_m, tau_ms, gravity
        self.velocity_from, self.max_speed = velocity_from, max_speed
        #: the margin while the robot walks (None: the same)
        self.walk_margin_m = margin_m if walk_margin_m is None else walk_margin_m
        self.velocity = np.zeros(2)
        #: the last extrapolated CoM in the ground frame (None while not tested)
        self.point: np.ndarray | None = None
        self._last: tuple[float, np.ndarray, tuple[str, ...], np.ndarray] | None = None

    def raw(self, obs: Observation) -> Decision:
        s = obs.support
        if s is None or not obs.detection_allowed:
            self.reset()
            return Decision(False)
        # the CoM against the feet's middle: differenced, that does not jump when the feet in
        # contact (the ground frame's origin) change; without it, the contact set must not change
        last = self._last
        feet: tuple[str, ...]
        if self.velocity_from == "inertial" and s.com_inertial is not None:
            rel, feet = s.com_inertial, ("inertial",)  # one frame throughout: nothing jumps
            same_frame = last is not None and last[2] == feet
        else:
            rel = s.com - s.feet_centre if s.feet_centre is not None else s.com
            feet = () if s.feet_centre is not None else tuple(s.contact_feet)
            same_frame = last is not None and last[2] == feet and float(np.dot(last[3], s.axis)) > np.cos(0.01)
        if last is not None and same_frame and obs.time_ms > last[0]:
            dt = obs.time_ms - last[0]
            step = (rel - last[1]) / (dt / 1000.0)
            if float(np.linalg.norm(step)) <= self.max_speed:
                k = dt / (self.tau_ms + dt)
                self.velocity = (1 - k) * self.velocity + k * step
        self._last = (obs.time_ms, np.array(rel, float), feet, np.array(s.axis, float))
        w0 = np.sqrt(self.gravity / max(s.com_height, 0.05))
        self.point = s.com + self.velocity / w0
        m, direction = locate(s.virtual_polygon, self.point)
        if not s.contact_feet and float(np.linalg.norm(self.velocity)) > self.DIRECTION_SPEED:
            # on the floor's support (kneeling) the CoM stands at the knees' edge of a long
            # polygon (knees ahead, insteps behind): any exit is near a knee and bends towards
            # forward; where the body goes is the motion's direction
            direction = clockwise_angle(self.velocity)
        return Decision(m > (self.walk_margin_m if obs.walking else self.margin_m), direction, m)

    def reset(self) -> None:
        super().reset()
        self.velocity = np.zeros(2)
        self.point = None
        self._last = None


class TiltDetector(Detector):
    """Torso tilt from the vertical over ``threshold`` rad; direction is where the trunk leans."""

    name = "tilt"

    def __init__(self, threshold: float = 0.6, confirm_cycles: int = 1) -> None:
        super().__init__(confirm_cycles)
        if not 0 < threshold < np.pi / 2:
            raise ValueError(f"tilt threshold must be in (0, pi/2) rad, got {threshold}")
        self.threshold = threshold

    def raw(self, obs: Observation) -> Decision:
        lean = np.array([np.sin(obs.angle_y), -np.sin(obs.angle_x)])
        tilt = trunk_tilt(obs.angle_x, obs.angle_y)
        return Decision(tilt > self.threshold, clockwise_angle(lean), tilt - self.threshold)


@dataclass
class FallEvent:
    """What the fall manager wants said this cycle."""

    commands: list[list] = field(default_factory=list)
    events: dict[str, object] = field(default_factory=dict)


class FallManager:
    """Shadow-runs every detector; the ``acting`` one triggers the reflex when enabled.

    States: ``Monitoring`` -> ``Falling`` (reflex running) -> ``Fallen`` (everything limp,
    until :meth:`rearm`).
    """

    def __init__(self, detectors: Sequence[Detector], acting: str, move_ms: float = 300.0,
                 settle_ms: float = 200.0, sectors: Mapping[str, tuple[float, float]] = DEFAULT_SECTORS,
                 reflexes: Mapping[str, Mapping[str, float]] = DEFAULT_REFLEXES,
                 timing: Mapping[str, tuple[float, float]] | None = None) -> None:
        self.detectors = {d.name: d for d in detectors}
        if acting not in self.detectors:
            raise ValueError(f"acting detector {acting!r} is not one of {sorted(self.detectors)}")
        missing = set(sectors) - set(reflexes)
        if missing:
            raise ValueError(f"no protective posture for sector(s) {sorted(missing)}")
        if move_ms <= 0 or settle_ms < 0:
            raise ValueError("move_ms must be > 0 and settle_ms >= 0")
        timing = dict(DEFAULT_TIMING if timing is None else timing)
        for name, (move, hold) in timing.items():
            if name not in sectors or move <= 0 or hold < 0:
                raise ValueError(
                    f"reflex timing of {name!r}: a sector's (move_ms > 0, hold_ms >= 0), got {(move, hold)}"
                )
        self.acting = acting
        self.move_ms, self.settle_ms, self.timing = move_ms, settle_ms, timing
        #: this fall's protective movement: how long it moves, then holds, before the limbs go limp [ms]
        self._move, self._hold = move_ms, 0.0
        self.sectors, self.reflexes = dict(sectors), {k: dict(v) for k, v in reflexes.items()}
        self.enabled = True
        self.state = "Monitoring"
        self.decisions: dict[str, Decision] = {}
        self.fall_time_ms: float | None = None
        self.fall_direction: float | None = None
        self.fall_sector: str | None = None
        #: falls begun (and robots found fallen): a count, so a fall seen only between two of a
        #: reader's looks is still seen
        self.falls = 0
        self._phase = 0

    def found_fallen(self, now_ms: float) -> FallEvent:
        """A robot found on the floor (at start): ``Fallen`` with everything limp, said once."""
        self.state, self._phase = "Fallen", 0
        self.falls += 1
        self.fall_time_ms, self.fall_direction, self.fall_sector = now_ms, None, None
        out = FallEvent()
        out.commands += dcm.stiffness(LEG_JOINTS + UPPER_JOINTS + PELVIS + HEAD_JOINTS, 0.0, now_ms)
        out.events[K.EV_ROBOT_HAS_FALLEN] = {"sector": None, "time": now_ms / 1000.0, "found": "at start"}
        return out

    def rearm(self) -> None:
        self.state, self._phase = "Monitoring", 0
        for d in self.detectors.values():
            d.reset()

    @property
    def busy(self) -> bool:
        """A reflex is running (it preempts every other motion task)."""
        return self.state == "Falling"

    def step(self, obs: Observation, current: Mapping[str, float]) -> FallEvent:
        out = FallEvent()
        self.decisions = {n: d.decide(obs) for n, d in self.detectors.items()}
        now = obs.time_ms
        if self.state == "Monitoring":
            d = self.decisions[self.acting]
            if self.enabled and d.falling:
                self.state, self._phase = "Falling", 1
                self.falls += 1
                self.fall_time_ms, self.fall_direction = now, d.direction
                self.fall_sector = sector(d.direction if d.direction is not None else 0.0, self.sectors)
                targets = self.reflexes[self.fall_sector]
                out.commands += dcm.stiffness([j for j in LEG_JOINTS if j not in targets], 0.0, now)
                out.commands += dcm.stiffness(list(targets), 1.0, now)
                self._move, self._hold = self.timing.get(self.fall_sector, (self.move_ms, 0.0))
                out.commands += dcm.ramp(targets, now, now + self._move, current)
                out.events[K.EV_ROBOT_IS_FALLING] = {"direction": d.direction, "sector": self.fall_sector,
                                                         "detector": self.acting, "time": now / 1000.0}
        elif self.state == "Falling" and self.fall_time_ms is not None and self.fall_sector is not None:
            t = now - self.fall_time_ms
            if self._phase == 1 and t >= self._move + self._hold:
                self._phase = 2
                braced = tuple(j for j in LEG_JOINTS if j in self.reflexes[self.fall_sector])
                out.commands += dcm.stiffness(UPPER_JOINTS + PELVIS + braced, 0.0, now)
            if self._phase == 2 and t >= self._move + self._hold + self.settle_ms:
                self.state = "Fallen"
                out.commands += dcm.stiffness(HEAD_JOINTS, 0.0, now)
                out.events[K.EV_ROBOT_HAS_FALLEN] = {"sector": self.fall_sector, "time": now / 1000.0}
        return out
