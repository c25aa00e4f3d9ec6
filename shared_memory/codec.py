"""msgpack codec for every payload on the wire.

Types survive a round trip exactly: floats stay 64-bit (NAOqi truncates to 32-bit), strings
stay ``str``, bytes stay ``bytes``. Oversized or malformed payloads raise :class:`CodecError`
with a message naming what was wrong, never a bare msgpack exception.
"""
from __future__ import annotations

from typing import Any

import msgpack
import numpy as np

#: Default ceiling for one payload; a DCM sensor frame is about 8 KiB.
MAX_PAYLOAD_BYTES = 4 * 1024 * 1024


class CodecError(ValueError):
    """A payload could not be encoded or decoded."""


def _default(obj: Any) -> Any:
    # numpy scalars and arrays appear all over the algorithms; send them as plain values.
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, (set, frozenset)):
        return sorted(obj)
    raise TypeError(f"cannot encode object of type {type(obj).__name__}")


def encode(value: Any) -> bytes:
    """Encode ``value`` as msgpack (bin type on, 64-bit floats)."""
    try:
        return msgpack.packb(value, use_bin_type=True, default=_default)
    except (TypeError, ValueError, OverflowError) as exc:
        raise CodecError(f"cannot encode value: {exc}") from exc


def decode(data: bytes | bytearray | memoryview, max_bytes: int = MAX_PAYLOAD_BYTES) -> Any:
    """Decode one msgpack object; reject payloads over ``max_bytes`` or with trailing data."""
    n = len(data)
    if n > max_bytes:
        raise CodecError(f"payload of {n} bytes exceeds the limit of {max_bytes} bytes")
    if n == 0:
        raise CodecError("empty payload: expected one msgpack object")
    try:
        return msgpack.unpackb(
            bytes(data), raw=False, use_list=True, strict_map_key=False,
        )
    except msgpack.ExtraData as exc:
        raise CodecError("malformed msgpack: trailing bytes after the first object") from exc
    except msgpack.StackError as exc:  # says nothing of itself
        raise CodecError("malformed msgpack: nested deeper than the decoder's limit (1024 levels)") from exc
    except (msgpack.UnpackException, ValueError, TypeError) as exc:
        # some of msgpack's errors carry no text (a byte no type begins with): name it and the bytes
        why = str(exc) or f"{type(exc).__name__} in the bytes {bytes(data[:16]).hex(' ')}{' ...' if n > 16 else ''}"
        raise CodecError(f"malformed msgpack: {why}") from exc


def type_name(value: Any) -> str:
    """ALMemory.getType's name for a stored value."""
    if value is None:
        return "none"
    if isinstance(value, bool):
        return "bool"
    if isinstance(value, int):
        return "int"
    if isinstance(value, float):
        return "float"
    if isinstance(value, str):
        return "string"
    if isinstance(value, (bytes, bytearray)):
        return "binary"
    if isinstance(value, list):
        return "list"
    if isinstance(value, dict):
        return "map"
    return type(value).__name__
