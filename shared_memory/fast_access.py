"""NAOqi's ALMemoryFastAccess for a remote client: chosen keys mirrored in the client.

NAOqi's fast access reads ALMemory's variables by pointer, inside the robot's process. A
zenoqi client is elsewhere, so the mirror is fed by what already flows: the DCM's sensor frames
(every device value, each cycle), the services' ALMemory inserts and the chosen keys' events.
``getValues`` then reads the latest values in microseconds, with no round trip::

    fast = ALMemoryFastAccess(session)
    fast.connectToVariables(["Device/SubDeviceList/InertialSensor/AngleX/Sensor/Value",
                             "ALMotion/FallManager/State"])
    angle_x, state = fast.getValues()

A value is as recent as the last frame or insert that carried it (a DCM period, 10 ms, for the
devices); keys are seeded with one getListData when connected.
"""
from __future__ import annotations

import threading
from collections.abc import Callable, Sequence
from typing import Any

from .client import Session
from .errors import KeyNotFoundError


class ALMemoryFastAccess:
    def __init__(self, session: Session) -> None:
        self._session = session
        self._lock = threading.Lock()
        self._keys: list[str] = []
        self._index: dict[str, int] = {}
        self._values: list[Any] = []
        self._subs: list = []

    def connectToVariables(self, keys: Sequence[str], allowMissing: bool = False) -> None:
        """Mirror ``keys`` from now on (replacing any mirrored before). A key ALMemory does not
        have is an error, unless ``allowMissing`` (it is then None until it appears)."""
        keys = list(keys)
        if not all(isinstance(k, str) and k for k in keys):
            raise ValueError(f"keys must be non-empty strings, got {keys!r}")
        self.close()
        memory = self._session.service("ALMemory")
        known = set(memory.getDataListName())
        missing = [k for k in keys if k not in known]
        if missing and not allowMissing:
            raise KeyNotFoundError(f"ALMemoryFastAccess: ALMemory has no key {missing[0]!r}"
                                   + (f" (and {len(missing) - 1} more)" if len(missing) > 1 else ""))
        present = [k for k in keys if k in known]
        seeded = dict(zip(present, memory.getListData(present))) if present else {}
        with self._lock:
            self._keys, self._index = keys, {k: i for i, k in enumerate(keys)}
            self._values = [seeded.get(k) for k in keys]
        keys_ns = self._session.keys
        self._subs = [self._session.subscribe(keys_ns.sensors(), lambda _k, f: self._take(f.get("values"))),
                      self._session.subscribe(keys_ns.insert(), lambda _k, batch: self._take(batch))]
        for k in keys:
            self._subs.append(self._session.subscribe(keys_ns.event(k), self._event_of(k)))

    def _event_of(self, key: str) -> Callable[[str, Any], None]:
        """The callback of ``key``'s event: its value taken as the key's."""
        return lambda _k, v: self._take({key: v})

    def _take(self, values: Any) -> None:
        if not isinstance(values, dict):
            return
        index = self._index
        with self._lock:
            for k, v in values.items():
                i = index.get(k)
                if i is not None:
                    self._values[i] = v

    def getValues(self) -> list[Any]:
        """The mirrored keys' latest values, in connectToVariables' order."""
        with self._lock:
            return list(self._values)

    def close(self) -> None:
        for s in self._subs:
            try:
                s.undeclare()
            except Exception:
                pass
        self._subs = []
