"""Record the DCM's frames and commands to an MCAP file, and read them back.

MCAP is the log container ROS 2 and Foxglove read. Messages are JSON with a JSON schema, so a
log opens as is in Foxglove Studio or ``mcap cat``: topic ``/<robot>/DCM/sensors`` (one message
per DCM frame: cycle, time, values under NAOqi keys) and ``/<robot>/DCM/commands`` (each accepted
``set``-style command with the DCM time it arrived), ``<robot>`` the stack's namespace. A log is
read back by its messages' schemas, whatever robot recorded it.

The DCM's cycle only hands a message over (a queue put); a writer thread encodes and writes it,
so no file I/O and no JSON encoding happen in the cycle.
"""
from __future__ import annotations

import json
import queue
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from mcap.reader import make_reader
from mcap.writer import Writer

from zenoqi.shared_memory.zconf import Keys

FRAME, COMMAND = "zenoqi.DCMFrame", "zenoqi.DCMCommand"
_FRAME_SCHEMA = {"type": "object", "title": FRAME,
                 "properties": {"cycle": {"type": "integer"}, "time": {"type": "number"},
                                "values": {"type": "object"}}}
_COMMAND_SCHEMA = {"type": "object", "title": COMMAND,
                   "properties": {"time": {"type": "number"}, "command": {"type": "array"}}}


class Recorder:
    """Writes frames and commands as they happen, on a thread of its own; :meth:`close`
    writes what is queued and finishes the file."""

    def __init__(self, path: str | Path, keys: Keys | None = None) -> None:
        keys = keys or Keys()
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._f = open(self.path, "wb")
        self._w = Writer(self._f)
        self._w.start(profile="", library="zenoqi")
        fs = self._w.register_schema(FRAME, "jsonschema", json.dumps(_FRAME_SCHEMA).encode())
        cs = self._w.register_schema(COMMAND, "jsonschema", json.dumps(_COMMAND_SCHEMA).encode())
        self._frames = self._w.register_channel(keys.log_topic("sensors"), "json", fs)
        self._commands = self._w.register_channel(keys.log_topic("commands"), "json", cs)
        self.frames = self.commands = 0
        self._queue: queue.SimpleQueue = queue.SimpleQueue()
        self._thread = threading.Thread(target=self._write, name="dcm-recorder", daemon=True)
        self._thread.start()

    def frame(self, cycle: int, time_s: float, values: dict[str, Any]) -> None:
        self._queue.put((self._frames, time_s, cycle, {"cycle": cycle, "time": time_s, "values": dict(values)}))
        self.frames += 1

    def command(self, time_s: float, command: list) -> None:
        self._queue.put((self._commands, time_s, self.commands, {"time": time_s, "command": command}))
        self.commands += 1

    def _write(self) -> None:
        while (item := self._queue.get()) is not None:
            channel, time_s, sequence, message = item
            ns = int(round(time_s * 1e9))
            self._w.add_message(channel, log_time=ns, publish_time=ns, sequence=sequence,
                                data=json.dumps(message).encode())

    def close(self) -> None:
        if self._f.closed:
            return
        self._queue.put(None)
        self._thread.join()
        self._w.finish()
        self._f.close()


def _read(path: str | Path, schema: str) -> Iterator[dict[str, Any]]:
    with open(path, "rb") as f:
        for s, _channel, msg in make_reader(f).iter_messages():
            if s is not None and s.name == schema:
                yield json.loads(msg.data)


def read_frames(path: str | Path) -> Iterator[dict[str, Any]]:
    """The recorded DCM frames in order (``{"cycle", "time", "values"}``)."""
    yield from _read(path, FRAME)


def read_commands(path: str | Path) -> list[dict[str, Any]]:
    """The recorded commands in order (``{"time", "command"}``)."""
    return list(_read(path, COMMAND))
