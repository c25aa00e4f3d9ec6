"""Typed remote errors: what a caller sees when a remote call fails.

Each error travels as ``{"type": <class name>, "message": <text>}`` and is rebuilt on the
client side as the same class, so ``except UnknownMethodError`` works across processes.
"""
from __future__ import annotations


class ZenoqiError(Exception):
    """Base of every error a zenoqi service sends back."""

    def to_wire(self) -> dict:
        return {"type": type(self).__name__, "message": str(self)}


class UnknownServiceError(ZenoqiError):
    """No live service of that name answers."""


class UnknownMethodError(ZenoqiError):
    """The service has no method of that name."""


class BadArgumentsError(ZenoqiError):
    """The arguments do not fit the method's signature or types."""


class RemoteException(ZenoqiError):
    """The method raised while running; the message carries the original error."""


class CallTimeoutError(ZenoqiError):
    """The service is alive but did not answer in time."""


class ServiceLostError(ZenoqiError):
    """The service went away (died, restarted, its session cut) while the call was in it:
    the call may have run in part, so it is not sent again."""


class KeyNotFoundError(ZenoqiError, KeyError):
    """An ALMemory key that does not exist."""

    def __str__(self) -> str:  # KeyError quotes its message; we want it readable
        return str(self.args[0]) if self.args else ""


class BadPayloadError(ZenoqiError):
    """A payload that is not valid msgpack, too large, or of the wrong shape."""


class MotionRefused(ZenoqiError):
    """A motion command refused because of the robot's state (fallen, limp, reflex running)."""


class AccessDenied(ZenoqiError):
    """The caller's login (or lack of one) does not allow this call."""


_BY_NAME = {
    cls.__name__: cls
    for cls in (
        UnknownServiceError, UnknownMethodError, BadArgumentsError, RemoteException,
        CallTimeoutError, ServiceLostError, KeyNotFoundError, BadPayloadError, MotionRefused, AccessDenied,
    )
}


def from_wire(obj: object) -> ZenoqiError:
    """Rebuild an error sent by :meth:`ZenoqiError.to_wire` (unknown shapes stay readable)."""
    if isinstance(obj, dict):
        cls = _BY_NAME.get(str(obj.get("type")), RemoteException)
        return cls(str(obj.get("message", "")))
    return RemoteException(str(obj))
