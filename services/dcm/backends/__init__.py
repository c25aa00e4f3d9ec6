"""DCM backends, chosen by name in the DCM config."""
from __future__ import annotations

from .base import Backend, BackendError

KINDS = ("mujoco", "mock", "replay", "lola")


def create(kind: str) -> Backend:
    if kind == "mujoco":
        from .mujoco_backend import MujocoBackend
        return MujocoBackend()
    if kind == "mock":
        from .mock import MockBackend
        return MockBackend()
    if kind == "replay":
        from .replay import ReplayBackend
        return ReplayBackend()
    if kind == "lola":
        from .lola import LolaBackend
        return LolaBackend()
    raise ValueError(f"unknown DCM backend {kind!r}; available: {', '.join(KINDS)}")


__all__ = ["Backend", "BackendError", "create"]
