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
import math
import threading
import time
from collections import OrderedDict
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
    def of(cls, values: Mapping[str, Any]) -> Schema:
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
    def from_wire(cls, msg: Any) -> Schema:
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
    a second) to go and get it. It keeps the ``max_schemas`` used or added last (anyone may
    put a schema: content-addressed, a forged one misreads no frame, but kept for ever they
    grew each service by 50 MB per 100 of them)."""

    max_schemas: int = 8

    def __init__(self, request: Callable[[], None] | None = None) -> None:
        self._schemas: OrderedDict[int, Schema] = OrderedDict()
        self.request = request
        self._asked = -1.0
        self._lock = threading.Lock()
        #: the schema of the last packed frame read: what the DCM sends now
        self.latest: Schema | None = None

    def add(self, schema: Schema) -> None:
        with self._lock:
            self._schemas.setdefault(schema.id, schema)
            self._schemas.move_to_end(schema.id)
            while len(self._schemas) > self.max_schemas:
                oldest = next(iter(self._schemas))
                if self.latest is not None and oldest == self.latest.id:  # the DCM's own, in use: kept
                    self._schemas.move_to_end(oldest)
                    oldest = next(iter(self._schemas))
                del self._schemas[oldest]

    def add_wire(self, msg: Any) -> Schema:
        schema = Schema.from_wire(msg)
        self.add(schema)
        return schema

    def schema(self, sid: int) -> Schema | None:
        with self._lock:
            found = self._schemas.get(sid)
            if found is not None:
                self._schemas.move_to_end(sid)
            request = self.request if found is None and time.monotonic() - self._asked >= 1.0 else None
            if request is not None:
                self._asked = time.monotonic()
        if request is not None:
            request()
        return found

    def read(self, msg: Any) -> dict[str, Any]:
        """``{"cycle", "time", "values"}`` of a decoded frame message."""
        if not isinstance(msg, dict):
            raise FrameError("a frame must be a map")
        if "values" in msg:
            return self._check_map(msg)
        sid, packed = msg.get("schema"), msg.get("packed")
        if not isinstance(sid, int) or not isinstance(packed, (bytes, bytearray)):
            raise FrameError("a frame needs 'values', or 'schema' (an id) and 'packed' (bytes)")
        schema = self.schema(sid)
        if schema is None:
            raise UnknownSchema(f"frame packed with schema {sid}, which is not known (yet)")
        values = schema.unpack(bytes(packed))
        self.latest = schema
        return {"cycle": msg.get("cycle"), "time": msg.get("time"), "values": values}

    def _check_map(self, msg: dict) -> dict[str, Any]:
        """A frame as a map holds every key of the schema the DCM sends now: a frame of a few
        keys would set those keys alone, as if the robot had measured them."""
        values, schema = msg["values"], self.latest
        if not isinstance(values, dict):
            raise FrameError("'values' must be a map of NAOqi keys to numbers")
        if schema is None:
            raise FrameError("a frame as a map is read only beside the DCM's packed frames (no schema known yet)")
        missing = [k for k in schema.keys if k not in values]
        if missing:
            raise FrameError(f"the frame lacks {len(missing)} of the schema's {len(schema.keys)} keys "
                             f"(first: {missing[0]})")
        return msg


@dataclass
class FrameJudge:
    """Decides whether a frame is believed: the DCM's frame is the one clock of the stack, so a
    frame whose cycle or time jumps, or whose values are not finite numbers, is refused rather
    than waited on.

    A frame ``(c, t)`` after the last believed one ``(c0, t0)``, received ``w`` seconds of this
    machine's monotonic clock later, is believed when

    - every value is a finite number, and ``c`` an integer, ``t`` a finite number;
    - it goes forward: ``c > c0`` and ``t > t0``, at most ``max_period_s`` of DCM time per cycle
      and at least ``min_period_s`` (a DCM paced by LoLA's frames runs a burst of buffered
      frames back to back, under a millisecond a cycle: the floor only keeps a frame from
      jumping the cycle count far ahead of its time);
    - it does not run ahead: ``t - t0 <= max_speedup * w + slack_s`` (under the sim clock the
      DCM may run faster than the wall, never 50 times; a stalled DCM's frames come after as
      long a wait, so their jump is allowed).

    The same frame again (``c == c0``, ``t == t0``: the DCM resends a tick whose ack was lost)
    is ``"again"``: not refused, not believed twice. A DCM that restarted with a new clock (its
    cycles from 0) is followed once ``resync_after`` refused frames in a row go forward among
    themselves as a DCM's do, or 3 of them after ``resync_quiet_s`` with no frame believed; a
    refused frame sent again counts in the row (the sim clock's DCM resends the tick it waits
    for, and that wait would otherwise never end).
    """

    max_speedup: float = 50.0
    slack_s: float = 0.05
    min_period_s: float = 0.0001
    max_period_s: float = 0.1
    resync_after: int = 25
    resync_quiet_s: float = 1.0
    last: tuple[int, float, float] | None = None     # (cycle, time, when received)
    refused: int = 0
    last_refusal: str = ""
    #: how many times a new clock was followed
    resyncs: int = 0
    _run: list = None  # type: ignore[assignment]    # refused frames that follow each other

    def __post_init__(self) -> None:
        self._run = []

    @staticmethod
    def _shape(frame: Mapping[str, Any]) -> str | None:
        c, t, values = frame.get("cycle"), frame.get("time"), frame.get("values")
        if not isinstance(c, int) or isinstance(c, bool) or c < 0:
            return f"cycle {c!r} is not a cycle number (an integer >= 0)"
        if not isinstance(t, (int, float)) or isinstance(t, bool) or not math.isfinite(t) or t < 0:
            return f"time {t!r} is not a DCM time (a finite number of seconds >= 0)"
        if not isinstance(values, Mapping):
            return "'values' is not a map"
        for k, v in values.items():
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
                return f"{k} = {v!r} is not a finite number"
        return None

    def _follows(self, prev: tuple[int, float, float], c: int, t: float, now: float) -> str | None:
        c0, t0, w0 = prev
        if c <= c0 or t <= t0:
            return f"cycle {c} at {t:.3f} s goes back from cycle {c0} at {t0:.3f} s"
        per = (t - t0) / (c - c0)
        if not self.min_period_s <= per <= self.max_period_s:
            return f"cycle {c} at {t:.3f} s: {per * 1000:.2f} ms a cycle since cycle {c0} at {t0:.3f} s"
        ahead = self.max_speedup * max(now - w0, 0.0) + self.slack_s
        if t - t0 > ahead:
            return (f"cycle {c} at {t:.3f} s jumps {t - t0:.3f} s of DCM time ahead of cycle {c0} "
                    f"in {now - w0:.3f} s")
        return None

    def judge(self, frame: Mapping[str, Any], now: float | None = None) -> str | None:
        """None: believed (and now the last); ``"again"``: the last one resent; otherwise why
        it was refused (counted in :attr:`refused`, said in :attr:`last_refusal`)."""
        now = time.monotonic() if now is None else now
        why = self._shape(frame)
        if why is None:
            c, t = frame["cycle"], float(frame["time"])
            if self.last is not None and c == self.last[0] and t == self.last[1]:
                return "again"
            why = None if self.last is None else self._follows(self.last, c, t, now)
            if why is None:
                self.last, self._run = (c, t, now), []
                return None
            # a DCM that restarted on a clock of its own: refused frames that follow each other,
            # or the same one again (under the sim clock it resends the tick it waits an ack for)
            if self._run and self._run[-1][:2] != (c, t) and self._follows(self._run[-1], c, t, now) is not None:
                self._run = []
            self._run.append((c, t, now))
            # 25 in a row, or (under the sim clock, whose DCM waits for acks that refused ticks
            # never get: a tick every ack timeout) 3 in a row after a second with none believed
            assert self.last is not None  # else the frame was believed above (why is None)
            quiet = now - self.last[2] >= self.resync_quiet_s and len(self._run) >= 3
            if len(self._run) >= self.resync_after or quiet:
                log.warning("frames: following the DCM's new clock from cycle %d at %.3f s (%s)", c, t, why)
                self.last, self._run = (c, t, now), []
                self.resyncs += 1
                return None
        self.refused += 1
        self.last_refusal = why
        return why


def follow_schemas(z, key: str, reader: FrameReader, wait_s: float = 0.5) -> Any:
    """Keep ``reader`` fed from a Zenoh session: the schema topic, and a query (``wait_s`` at
    most, on a thread of its own: nothing waits for it) now and whenever a frame names an unknown
    schema. Returns the subscriber (undeclare it to stop)."""
    from .codec import CodecError, decode
    from .zconf import refuse_wide

    def take(key_expr, payload) -> None:
        if why := refuse_wide(str(key_expr), key):  # a schema put on a wildcard over the topic
            log.warning("ignored a frame schema: %s", why)
            return
        try:
            reader.add_wire(decode(payload.to_bytes()))
        except (CodecError, FrameError) as exc:
            log.warning("ignored a bad frame schema on %s: %s", key, exc)

    def query() -> None:
        try:
            for reply in z.get(key, timeout=wait_s):
                if reply.ok is not None:
                    take(reply.ok.key_expr, reply.ok.payload)
        except Exception as exc:  # a closing session: the next frame asks again
            log.debug("frame schema query failed: %s", exc)

    sub = z.declare_subscriber(key, lambda sample: take(sample.key_expr, sample.payload))
    reader.request = lambda: threading.Thread(target=query, name="frame-schema", daemon=True).start()
    reader.request()
    return sub
