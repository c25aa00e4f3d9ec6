"""The DCM's sensor frame on the wire: the key schema once, the values as one packed array.

A frame of the simulated NAO holds 196 values under NAOqi's key names; sent as a msgpack map
it was 12.8 KB, the names repeated every 10 ms (1.3 MB/s to each subscriber). On the wire a
frame is now::

    {"cycle": 1234, "time": 12.34, "schema": 2870952214, "packed": <8 bytes a value>}

the values as little-endian float64 in the schema's key order (about 1.6 KB). The schema (the
keys in order, and which of them are integers, so types survive) goes on its own topic when it
changes and once a second for late joiners, and is answered by a queryable: ``{"id", "keys",
"ints"}``. Its id is a digest of its content, so a frame names the schema it was packed with
and a reader never applies the wrong one (and keeps the first schema of an id). A frame as a
map (``"values"``) is still read: old recordings and publishers.

:class:`FrameReader` turns either form back into ``{"cycle", "time", "values"}``.
"""
from __future__ import annotations

import hashlib
import logging
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

log = logging.getLogger("zenoqi.frame")

_F64 = np.dtype("<f8")


class FrameError(ValueError):
    """A frame or schema that cannot be read; the message says what was wrong."""


class UnknownSchema(FrameError):
    """A frame packed with a schema this reader has not got yet (it has asked for it)."""


@dataclass(frozen=True)
class Schema:
    keys: tuple[str, ...]
    ints: tuple[int, ...] = ()

    def __post_init__(self) -> None:
        if len(set(self.keys)) != len(self.keys):
            raise FrameError("schema: duplicate keys")
        if any(not isinstance(k, str) or not k for k in self.keys):
            raise FrameError("schema: every key must be a non-empty string")
        if any(not 0 <= i < len(self.keys) for i in self.ints):
            raise FrameError(f"schema: integer index out of range 0..{len(self.keys) - 1}")

    @property
    def id(self) -> int:
        """A 64-bit BLAKE2b digest of the content: a forged schema cannot take a real one's id."""
        text = "\n".join(self.keys).encode() + b"\0" + ",".join(map(str, self.ints)).encode()
        return int.from_bytes(hashlib.blake2b(text, digest_size=8).digest(), "little")

    @classmethod
    def of(cls, values: Mapping[str, Any]) -> "Schema":
        """The schema of one frame's values (their order kept)."""
        keys = tuple(values)
        return cls(keys, tuple(i for i, k in enumerate(keys) if isinstance(values[k], int)
                               and not isinstance(values[k], bool)))

    def fits(self, values: Mapping[str, Any]) -> bool:
        """Same keys in the same order, integers where the schema has them."""
        return tuple(values) == self.keys and all(
            isinstance(values[self.keys[i]], int) for i in self.ints)

    def pack(self, values: Mapping[str, Any]) -> bytes:
        return np.fromiter((values[k] for k in self.keys), _F64, len(self.keys)).tobytes()

    def unpack(self, packed: bytes) -> dict[str, Any]:
        if len(packed) != 8 * len(self.keys):
            raise FrameError(f"packed values: {len(packed)} bytes, the schema needs {8 * len(self.keys)}")
        vals = np.frombuffer(packed, _F64).tolist()
        for i in self.ints:
            vals[i] = int(vals[i])
        return dict(zip(self.keys, vals))

    def to_wire(self) -> dict[str, Any]:
        return {"id": self.id, "keys": list(self.keys), "ints": list(self.ints)}

    @classmethod
    def from_wire(cls, msg: Any) -> "Schema":
        if not isinstance(msg, dict) or not isinstance(msg.get("keys"), list):
            raise FrameError("schema message must be a map with a 'keys' list")
        ints = msg.get("ints", [])
        if not isinstance(ints, list) or not all(isinstance(i, int) for i in ints):
            raise FrameError("schema 'ints' must be a list of indices")
        schema = cls(tuple(msg["keys"]), tuple(ints))
        if msg.get("id") != schema.id:
            raise FrameError(f"schema id {msg.get('id')!r} does not match its content ({schema.id})")
        return schema


def pack_frame(cycle: int, time_s: float, values: Mapping[str, Any], schema: Schema) -> dict[str, Any]:
    return {"cycle": cycle, "time": time_s, "schema": schema.id, "packed": schema.pack(values)}


class FrameReader:
    """Reads frames of either form; schemas come from :meth:`add` (the schema topic, a query).
    A frame whose schema is not known yet is refused, and ``request()`` is called (at most once
    a second) to go and get it."""

    def __init__(self, request: Callable[[], None] | None = None) -> None:
        self._schemas: dict[int, Schema] = {}
        self.request = request
        self._asked = -1.0
        self._lock = threading.Lock()

    def add(self, schema: Schema) -> None:
        with self._lock:
            self._schemas.setdefault(schema.id, schema)

    def add_wire(self, msg: Any) -> Schema:
        schema = Schema.from_wire(msg)
        self.add(schema)
        return schema

    def schema(self, sid: int) -> Schema | None:
        with self._lock:
            found = self._schemas.get(sid)
            ask = found is None and self.request is not None and time.monotonic() - self._asked >= 1.0
            if ask:
                self._asked = time.monotonic()
        if ask:
            self.request()
        return found

    def read(self, msg: Any) -> dict[str, Any]:
        """``{"cycle", "time", "values"}`` of a decoded frame message."""
        if not isinstance(msg, dict):
            raise FrameError("a frame must be a map")
        if "values" in msg:
            return msg
        sid, packed = msg.get("schema"), msg.get("packed")
        if not isinstance(sid, int) or not isinstance(packed, (bytes, bytearray)):
            raise FrameError("a frame needs 'values', or 'schema' (an id) and 'packed' (bytes)")
        schema = self.schema(sid)
        if schema is None:
            raise UnknownSchema(f"frame packed with schema {sid}, which is not known (yet)")
        return {"cycle": msg.get("cycle"), "time": msg.get("time"), "values": schema.unpack(bytes(packed))}


def follow_schemas(z, key: str, reader: FrameReader, wait_s: float = 0.5) -> Any:
    """Keep ``reader`` fed from a Zenoh session: the schema topic, and a query (``wait_s`` at
    most, on a thread of its own: nothing waits for it) now and whenever a frame names an unknown
    schema. Returns the subscriber (undeclare it to stop)."""
    from .codec import CodecError, decode

    def take(payload) -> None:
        try:
            reader.add_wire(decode(payload.to_bytes()))
        except (CodecError, FrameError) as exc:
            log.warning("ignored a bad frame schema on %s: %s", key, exc)

    def query() -> None:
        try:
            for reply in z.get(key, timeout=wait_s):
                if reply.ok is not None:
                    take(reply.ok.payload)
        except Exception as exc:  # a closing session: the next frame asks again
            log.debug("frame schema query failed: %s", exc)

    sub = z.declare_subscriber(key, lambda sample: take(sample.payload))
    reader.request = lambda: threading.Thread(target=query, name="frame-schema", daemon=True).start()
    reader.request()
    return sub
