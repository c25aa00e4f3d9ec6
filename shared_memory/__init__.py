"""The ALMemory data model and client: key store, NAOqi names, codec, Zenoh helpers.

The client's names (``connect``, ``Session``, ...) load on first use: ``shared_memory.keys``
and the other data modules import without Zenoh, so the robot's description and the pure
algorithms that use NAOqi's names do not need the network stack.
"""
from __future__ import annotations

import importlib
from typing import Any

#: each public name and the module that defines it
_LAZY = {
    "connect": "client", "Session": "client", "ALMemoryFastAccess": "fast_access", "motion": None,
    **{n: "errors" for n in ("ZenoqiError", "UnknownServiceError", "UnknownMethodError", "BadArgumentsError",
                             "RemoteException", "CallTimeoutError", "ServiceLostError", "KeyNotFoundError",
                             "BadPayloadError", "MotionRefused", "AccessDenied")},
}
__all__ = list(_LAZY)


def __getattr__(name: str) -> Any:
    if name not in _LAZY:
        raise AttributeError(f"module 'zenoqi.shared_memory' has no attribute {name!r}")
    where = _LAZY[name]
    module = importlib.import_module(f".{where or name}", __name__)
    return module if where is None else getattr(module, name)
