r"""The walk's closed loop on what the robot senses: pure, one call per engine step.

:class:`Sensed` is one frame's worth of the sensors the walk uses; :class:`Balance` turns it
into joint offsets added to the planned legs:

- **gyro damping**: ankle pitch / roll :math:`\mathrel{+}= k_\omega\,\omega_{y/x}`;
- **tilt**: ankle pitch / roll (and hip pitch) :math:`\mathrel{+}= k_\phi\,(\phi - \phi_0)`,
  :math:`\phi_0` the trunk's angles when the walk began: the compliant ankles let the body
  rock on its feet, and nothing else in the plan sees it;
- **foot damping** (Kajita et al., 2010): per loaded foot an ankle offset :math:`\theta` with
  :math:`\dot\theta = k\, s\, (p - p_\mathrm{ref}) - \theta/\tau`, :math:`p` the foot's centre
  of pressure from its FSRs, :math:`s` its share of the weight: the ankle yields towards the
  edge the foot presses on, so the sole stays flat instead of rolling onto that edge (where
  it has no grip against turning);
- **servo lead**: the swing leg's joints commanded :math:`q + \tau_s \dot q` (a first-order
  servo of time constant :math:`\tau_s` then tracks :math:`q`; the simulator's lags ~60 ms,
  and a swing foot still travelling when it touches lands short).
"""
from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from zenoqi.shared_memory import keys as K

FEET = ("LFoot", "RFoot")
#: a foot carrying less than this share of the weight is not steered by its FSRs
LOADED_SHARE = 0.3
#: the foot damping's offset at most [rad]
FLAT_LIMIT = 0.15


@dataclass(frozen=True)
class Sensed:
    """One frame: gyro (GyroscopeX/Y, rad/s), trunk angles (AngleX/Y, rad), and per foot its
    FSR weight [kg] and centre of pressure (x, y) [m] in the ankle frame."""

    gyro: tuple[float, float]
    tilt: tuple[float, float]
    feet: Mapping[str, tuple[float, float, float]]
    #: GyroscopeZ [rad/s]: the heading's rate (LoLA has no yaw angle, every NAO has this)
    yaw_rate: float = 0.0

    @classmethod
    def from_values(cls, value: Callable[[str], float]) -> Sensed:
        """From NAOqi's keys, ``value(key)`` (a DCM frame, a snapshot)."""
        return cls((value(K.inertial("GyroscopeX")), value(K.inertial("GyroscopeY"))),
                   (value(K.inertial("AngleX")), value(K.inertial("AngleY"))),
                   {f: (value(K.fsr_total(f)), value(K.fsr_cop(f, "X")), value(K.fsr_cop(f, "Y"))) for f in FEET},
                   value(K.inertial("GyroscopeZ")))

    def share(self, foot: str) -> float:
        """The foot's share of the weight on both feet (0.5 when neither carries any)."""
        total = sum(v[0] for v in self.feet.values())
        return self.feet[foot][0] / total if total > 1e-6 else 0.5


class Balance:
    """The offsets above; state: the tilt reference, the feet's damping offsets, the last legs."""

    def __init__(self, dt: float) -> None:
        if dt <= 0:
            raise ValueError(f"Balance: dt must be positive, got {dt}")
        self.dt = dt
        self.tilt_ref: tuple[float, float] | None = None
        self.flat = {f: np.zeros(2) for f in FEET}
        self._last: dict[str, float] | None = None
        #: the heading turned since the walk began, by the gyro [rad]
        self.yaw = 0.0

    def capture_offset(self, sensed: Sensed, height: float) -> np.ndarray:
        """How far the capture point has moved from the plan's [m, torso frame x and y]: the
        body taken as tipping rigidly about its feet, the CoM displaced by ``height`` times the
        tilt and moving at ``height`` times the tilt rate, :math:`\\xi = p + \\dot p/\\omega`."""
        if self.tilt_ref is None:
            return np.zeros(2)
        w = np.sqrt(9.81 / height)
        ex, ey = sensed.tilt[0] - self.tilt_ref[0], sensed.tilt[1] - self.tilt_ref[1]
        gx, gy = sensed.gyro
        # pitching forward (AngleY up) moves the CoM forward; rolling right (AngleX up) to -y
        return height * np.array([ey + gy / w, -(ex + gx / w)])

    def lead(self, legs: dict[str, float], swing: str | None, cfg: Any) -> dict[str, float]:
        """The servo lead on the swing leg's joints (``swing``: "LFoot", "RFoot" or None)."""
        raw, last = dict(legs), self._last
        self._last = raw
        if last is None:
            return legs
        side = swing[0] if swing else None
        return {n: q + (cfg.lead_s if n[0] == side else cfg.lead_support_s) * (q - last[n]) / self.dt
                for n, q in raw.items()}

    def apply(self, legs: dict[str, float], sensed: Sensed, zmp_x: float, cfg: Any) -> None:
        """Add the gyro, tilt and foot damping offsets to ``legs`` in place; ``zmp_x``: where the
        plan puts the centre of pressure on a foot, ahead of its ankle [m]."""
        gx, gy = sensed.gyro
        self.yaw += sensed.yaw_rate * self.dt
        if self.tilt_ref is None:
            self.tilt_ref = sensed.tilt
        ex, ey = sensed.tilt[0] - self.tilt_ref[0], sensed.tilt[1] - self.tilt_ref[1]
        for side in "LR":
            legs[f"{side}AnklePitch"] += cfg.gyro_pitch_gain * gy + cfg.tilt_pitch_gain * ey
            legs[f"{side}AnkleRoll"] += cfg.gyro_roll_gain * gx + cfg.tilt_roll_gain * ex
            legs[f"{side}HipPitch"] += cfg.tilt_hip_gain * ey + cfg.gyro_hip_pitch_gain * gy
            legs[f"{side}HipRoll"] += cfg.gyro_hip_roll_gain * gx
        gains = np.array([cfg.cop_roll_gain, cfg.cop_pitch_gain])
        if not gains.any():
            return
        for f in FEET:
            kg, cx, cy = sensed.feet[f]
            share = sensed.share(f)
            err = np.array([cy, cx - zmp_x]) if share > LOADED_SHARE else np.zeros(2)
            theta = self.flat[f]
            self.flat[f] = np.clip(theta + self.dt * (share * gains * err - theta / cfg.cop_decay_s),
                                   -FLAT_LIMIT, FLAT_LIMIT)
            legs[f"{f[0]}AnkleRoll"] += float(self.flat[f][0])
            legs[f"{f[0]}AnklePitch"] += float(self.flat[f][1])
