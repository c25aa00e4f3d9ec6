"""ALMemory's write-ahead journal: what was acknowledged survives a kill.

The snapshot (``persist_path``, every ``persist_every_s``) alone loses every write made since
the last one: 300 answered ``insertData`` calls and a SIGKILL inside the period left none of
them. With the journal, each acknowledged write (an RPC that changes the store) is appended to
``<persist_path>.journal`` and handed to the operating system before the reply goes out, so a
killed process loses nothing it answered; ``fsync`` adds the power cut, at a price per batch.
Each snapshot compacts the journal: snapshot written, journal emptied, in one critical section.

A record is a 4-byte big-endian length and one msgpack list ``[op, ...]``:

=======  ==========================================  ===================================
op       fields                                      replayed as
=======  ==========================================  ===================================
``i``    ``[[key, value], ...], timestamp``          insert_many
``r``    ``key``                                     remove (gone already: nothing)
``d``    ``name``                                    declare_event
``e``    ``name, value``                             raise_event
``x``    ``name``                                    remove_event (gone already: nothing)
=======  ==========================================  ===================================

A record cut short by the kill (the last one, never answered) is dropped on replay.
"""
from __future__ import annotations

import os
import struct
from pathlib import Path
from typing import Any

from zenoqi.shared_memory.codec import CodecError, decode, encode
from zenoqi.shared_memory.errors import KeyNotFoundError
from zenoqi.shared_memory.store import KeyStore

_LEN = struct.Struct(">I")


class Journal:
    """Append-only records next to the snapshot; the caller holds the store's lock."""

    def __init__(self, path: str | Path, fsync: bool = False) -> None:
        self.path = Path(path)
        self.fsync = fsync
        self.appended = 0
        self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)

    def append(self, *record: Any) -> None:
        """One record, written through to the OS (and to the disk with ``fsync``) at once."""
        body = encode(list(record))
        os.write(self._fd, _LEN.pack(len(body)) + body)
        if self.fsync:
            os.fsync(self._fd)
        self.appended += 1

    def truncate(self) -> None:
        """Empty it: everything in it is in the snapshot just written."""
        os.ftruncate(self._fd, 0)

    def close(self) -> None:
        os.close(self._fd)


def read(path: str | Path) -> tuple[list[list], int]:
    """The records of a journal file and the bytes of a torn tail left out (0 when none)."""
    data = Path(path).read_bytes() if Path(path).exists() else b""
    out, i = [], 0
    while i + _LEN.size <= len(data):
        (n,) = _LEN.unpack_from(data, i)
        if i + _LEN.size + n > len(data):
            break
        try:
            rec = decode(data[i + _LEN.size:i + _LEN.size + n], 1 << 30)
        except CodecError:
            break
        if isinstance(rec, list) and rec:
            out.append(rec)
        i += _LEN.size + n
    return out, len(data) - i


def replay(store: KeyStore, records: list[list]) -> int:
    """Apply ``records`` in order on ``store`` (restored from the snapshot); how many applied."""
    applied = 0
    for rec in records:
        op, args = rec[0], rec[1:]
        try:
            if op == "i":
                store.insert_many([(k, v) for k, v in args[0]], args[1])
            elif op == "r":
                store.remove(args[0])
            elif op == "d":
                store.declare_event(args[0])
            elif op == "e":
                store.raise_event(args[0], args[1])
            elif op == "x":
                store.remove_event(args[0])
            else:
                continue
        except KeyNotFoundError:
            pass  # removed twice: the snapshot had it gone already
        applied += 1
    return applied
