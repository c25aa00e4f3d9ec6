"""The NAO's kinematic and inertial model for Pinocchio, built once from the generated MJCF.

Every controller that needs kinematics (the fall manager's forward model, the walk's leg IK)
shares this one model: the same file, parsed once per process. A :class:`pinocchio.Model` is
read-only during computations; each user makes its own :class:`pinocchio.Data`.
"""
from __future__ import annotations

from functools import lru_cache

import pinocchio as pin

from .mjcf import MJCF


@lru_cache(maxsize=1)
def pinocchio_model() -> pin.Model:
    """The NAO V6 with a free-flyer root, from ``nao_v6.xml``."""
    return pin.buildModelFromMJCF(str(MJCF))
