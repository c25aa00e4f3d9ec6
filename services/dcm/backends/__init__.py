"""DCM backends, chosen by name in the DCM config."""
from __future__ import annotations

from .base import Backend, BackendError


def create(kind: str) -> Backend:
    if kind == "mujoco":
        from .mujoco_backend import MujocoBackend
        return MujocoBackend()
    if kind == "mock":
        from .mock import MockBackend
        return MockBackend()
    raise ValueError(f"unknown DCM backend {kind!r}; available: mujoco, mock")


__all__ = ["Backend", "BackendError", "create"]
