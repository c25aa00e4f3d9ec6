"""The patent's fall-direction sectors: which protective reflex a fall direction calls for.

Angles follow the patent: measured from x (forward), **clockwise positive**, in degrees in
(-180, 180]: 0 forward, +90 right, -90 left, 180 backward
(:func:`zenoqi.robot_sim.description.geometry.clockwise_angle`).
"""
from __future__ import annotations

from collections.abc import Mapping

import numpy as np

#: The patent's default sectors [deg]: name -> (low, high), clockwise positive; a sector
#: whose low bound is above its high bound wraps through 180.
DEFAULT_SECTORS: dict[str, tuple[float, float]] = {
    "Forward": (-60.0, 60.0),
    "Right": (60.0, 120.0),
    "Back": (120.0, -120.0),
    "Left": (-120.0, -60.0),
}


def _wrap(a: float) -> float:
    a = (float(a) + 180.0) % 360.0 - 180.0
    return 180.0 if a == -180.0 else a


def _in_sector(a: float, lo: float, hi: float) -> bool:
    if lo <= hi:
        return lo <= a < hi or (hi == 180.0 and a == 180.0)
    return a >= lo or a < hi  # wraps through 180


def sector(angle_deg: float, sectors: Mapping[str, tuple[float, float]] = DEFAULT_SECTORS) -> str:
    """The name of the sector holding ``angle_deg``; bounds are inclusive low, exclusive high.

    Raises ``ValueError`` when the sectors leave the angle uncovered.
    """
    a = _wrap(angle_deg)
    for name, (lo, hi) in sectors.items():
        if _in_sector(a, lo, hi):
            return name
    raise ValueError(f"angle {angle_deg} deg is in no sector of {dict(sectors)}")


def validate_sectors(sectors: Mapping[str, tuple[float, float]]) -> None:
    """Check the sectors cover every direction exactly once (1-degree sampling plus bounds)."""
    bounds = [b for lo_hi in sectors.values() for b in lo_hi]
    for a in np.concatenate([np.arange(-179.5, 180.0, 1.0), bounds]):
        x = _wrap(a)
        hits = [n for n, (lo, hi) in sectors.items() if _in_sector(x, lo, hi)]
        if len(hits) != 1:
            raise ValueError(f"fall sectors must cover each direction once; {a:g} deg is in {hits or 'none'}")
