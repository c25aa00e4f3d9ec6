"""ALMemory's key store: latest value and timestamp of every key, events and their history.

Pure data structure (no I/O, no threads of its own; callers hold :attr:`lock`).
"""
from __future__ import annotations

import threading
import time
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

from .errors import BadArgumentsError, KeyNotFoundError


@dataclass
class Entry:
    value: Any
    timestamp: float  # seconds since the epoch, as NAOqi's getTimestamp


#: characters a key name may not hold: Zenoh's wildcards (``*``, ``$*``), its selector (``?``)
#: and verbatim chunk (``#``, ``@``)
PATTERN_CHARS = frozenset("*$?#@")


@dataclass
class KeyStore:
    """Key -> (value, timestamp); declared events with a bounded history."""

    history_size: int = 100
    clock: Callable[[], float] = time.time
    _data: dict[str, Entry] = field(default_factory=dict)
    _events: set[str] = field(default_factory=set)
    _history: dict[str, deque] = field(default_factory=dict)
    lock: threading.RLock = field(default_factory=threading.RLock)

    def __post_init__(self) -> None:
        if self.history_size < 1:
            raise ValueError(f"history_size must be >= 1, got {self.history_size}")

    # -- keys ---------------------------------------------------------------------------
    @staticmethod
    def check_key(key: Any) -> str:
        if not isinstance(key, str):
            raise BadArgumentsError(f"key must be a string, got {type(key).__name__}")
        if not key or key != key.strip():
            raise BadArgumentsError(f"invalid key {key!r}: empty or surrounded by spaces")
        # a key is a name, not a pattern: on the wire it is a Zenoh key, where these characters
        # are wildcards or selectors (an event "a/*/b" reached a subscriber of "a/x/b")
        bad = sorted(set(key) & PATTERN_CHARS)
        if bad:
            raise BadArgumentsError(
                f"invalid key {key!r}: {' '.join(repr(c) for c in bad)} may not appear in a key "
                f"name (Zenoh's wildcard and selector characters: {''.join(sorted(PATTERN_CHARS))})"
            )
        if key.startswith("/") or key.endswith("/") or "//" in key:
            raise BadArgumentsError(f"invalid key {key!r}: an empty part between '/' (or a leading or trailing '/')")
        return key

    def insert(self, key: str, value: Any, timestamp: float | None = None) -> bool:
        """Store ``value``; return True when the key is new."""
        self.check_key(key)
        new = key not in self._data
        self._data[key] = Entry(value, self.clock() if timestamp is None else timestamp)
        return new

    def insert_many(self, items: Iterable[tuple[str, Any]], timestamp: float | None = None) -> list[str]:
        """Insert all pairs or none: every key is validated before the first write."""
        pairs = list(items)
        for k, _ in pairs:
            self.check_key(k)
        ts = self.clock() if timestamp is None else timestamp
        added = [k for k, _ in pairs if k not in self._data]
        for k, v in pairs:
            self._data[k] = Entry(v, ts)
        return added

    def get(self, key: str) -> Any:
        return self.entry(key).value

    def entry(self, key: str) -> Entry:
        self.check_key(key)
        try:
            return self._data[key]
        except KeyError:
            raise KeyNotFoundError(f"ALMemory has no key {key!r}") from None

    def get_many(self, keys: list[str]) -> list[Any]:
        missing = [k for k in keys if k not in self._data]
        if missing:
            raise KeyNotFoundError(f"ALMemory has no key(s) {', '.join(map(repr, missing))}")
        return [self._data[k].value for k in keys]

    def remove(self, key: str) -> None:
        self.entry(key)
        del self._data[key]
        self._events.discard(key)
        self._history.pop(key, None)

    def __contains__(self, key: object) -> bool:
        return key in self._data

    def __len__(self) -> int:
        return len(self._data)

    def keys(self) -> list[str]:
        return list(self._data)

    def items(self) -> list[tuple[str, Entry]]:
        return list(self._data.items())

    # -- events -------------------------------------------------------------------------
    def declare_event(self, name: str) -> bool:
        self.check_key(name)
        new = name not in self._events
        self._events.add(name)
        self._history.setdefault(name, deque(maxlen=self.history_size))
        if name not in self._data:
            self._data[name] = Entry(None, self.clock())
        return new

    def raise_event(self, name: str, value: Any) -> float:
        """Record an event occurrence (declares it if needed); returns its timestamp."""
        self.declare_event(name)
        ts = self.clock()
        self._data[name] = Entry(value, ts)
        self._history[name].append([value, ts])
        return ts

    def remove_event(self, name: str) -> None:
        """Forget an event: its declaration, history and value."""
        self.check_key(name)
        if name not in self._events:
            raise KeyNotFoundError(f"ALMemory has no event {name!r}")
        self._events.discard(name)
        self._history.pop(name, None)
        self._data.pop(name, None)

    def events(self) -> list[str]:
        return sorted(self._events)

    def history(self, name: str) -> list[list[Any]]:
        self.check_key(name)
        if name not in self._events:
            raise KeyNotFoundError(f"ALMemory has no event {name!r}")
        return list(self._history[name])

    # -- persistence --------------------------------------------------------------------
    def snapshot(self) -> dict:
        return {
            "data": {k: [e.value, e.timestamp] for k, e in self._data.items()},
            "events": sorted(self._events),
        }

    def restore(self, snap: dict) -> None:
        data = snap.get("data", {})
        events = snap.get("events", [])
        if not isinstance(data, dict) or not isinstance(events, list):
            raise ValueError("snapshot must hold a 'data' map and an 'events' list")
        self._data = {str(k): Entry(v[0], float(v[1])) for k, v in data.items()}
        for e in events:
            self._events.add(str(e))
            self._history.setdefault(str(e), deque(maxlen=self.history_size))
