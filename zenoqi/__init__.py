"""zenoqi: NAOqi's programming model and fall manager over Eclipse Zenoh.

The one public import. A NAOqi script changes its import and its connect line::

    import zenoqi
    session = zenoqi.connect("tcp/127.0.0.1:7447")
    motion = session.service("ALMotion")
    motion.getPosition("LArm", zenoqi.motion.FRAME_ROBOT, True)

``connect``, ``Session``, ``ALMemoryFastAccess``, NAOqi's ``motion`` constants and the typed
errors load on first use (PEP 562): importing a part of zenoqi (the robot's description, a pure
algorithm) does not start the network stack. The concerns live in subpackages, each a folder
of the checkout: ``zenoqi.services`` (the four processes and their runtime),
``zenoqi.shared_memory`` (the client, NAOqi's names, the wire), ``zenoqi.robot_sim`` (the NAO
description and the MuJoCo simulator), ``zenoqi.lab`` (offline tools) and ``configs/`` (the
shipped configuration, package data).
"""
from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any

from .shared_memory import __all__ as _client_names

__version__ = "0.1.0"

#: the shipped configuration: stack, services, posture references (``zenoqi init`` copies it)
CONFIGS = Path(__file__).resolve().parent / "configs"

#: the client's names: shared_memory's (its __init__ loads nothing heavy)
_CLIENT = tuple(_client_names)
__all__ = ["__version__", "CONFIGS", *_CLIENT]


def __getattr__(name: str) -> Any:
    if name not in _CLIENT:
        raise AttributeError(f"module 'zenoqi' has no attribute {name!r}")
    return getattr(importlib.import_module(".shared_memory", __name__), name)


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_CLIENT))
