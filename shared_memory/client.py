"""The qi-style client: ``connect()`` -> ``session.service("ALMemory").getData(key)``.

A NAOqi user's ALMemory code ports by changing the import and the connect line::

    from zenoqi.shared_memory import connect
    session = connect("tcp/127.0.0.1:7447")
    memory = session.service("ALMemory")
    memory.insertData("myKey", 42)
    sub = memory.subscriber("myEvent")
    sub.signal.connect(lambda value: print(value))
"""
from __future__ import annotations

from .memory_proxy import ALMemoryProxy, Signal, Subscriber
from .proxy import BLOCKING_CALLS, ServiceProxy
from .session import Session
from .zconf import ZenohSettings

__all__ = ["connect", "Session", "ServiceProxy", "ALMemoryProxy", "Signal", "Subscriber", "BLOCKING_CALLS"]


def connect(url: str = "tcp/127.0.0.1:7447", namespace: str = "nao", timeout: float = 5.0,
            settings: ZenohSettings | None = None) -> Session:
    """Open a session to the robot whose Zenoh endpoint is ``url``."""
    if settings is None:
        settings = ZenohSettings(mode="peer", connect=[url])
    return Session(settings.open(), namespace=namespace, timeout=timeout)
