"""Zenoh session settings and the key layout every process agrees on."""
from __future__ import annotations

import json
from typing import Literal

import zenoh
from pydantic import BaseModel, ConfigDict, Field, field_validator


class ZenohSettings(BaseModel):
    """How a process joins the Zenoh network (validated; unknown fields are errors)."""

    model_config = ConfigDict(extra="forbid")

    mode: Literal["peer", "client", "router"] = "peer"
    listen: list[str] = Field(default_factory=list)
    connect: list[str] = Field(default_factory=list)
    multicast_scouting: bool = False
    #: how long opening waits for the connect endpoints: -1 retries for ever (services, which
    #: start in any order), 0 fails at once (a CLI client); None: -1 for peers, 0 for clients
    connect_timeout_ms: int | None = None
    #: the largest message this session takes off a link [bytes]: a bigger one is dropped by
    #: Zenoh's transport as its fragments come, before it is reassembled or decoded, and the link
    #: stays up (Zenoh's own default is 1 GiB: one 64 MB message took 100 ms from the cycles of the
    #: service it reached). Above the services' payload limit (4 MiB), which says why it refuses
    max_message_bytes: int = Field(default=8 * 1024 * 1024, ge=64 * 1024, le=1024 ** 3)
    #: extra Zenoh configuration merged in as JSON5 paths, e.g. {"transport/link/tls": {...}}
    extra: dict[str, object] = Field(default_factory=dict)

    @field_validator("listen", "connect")
    @classmethod
    def _endpoints(cls, v: list[str]) -> list[str]:
        for e in v:
            proto, sep, rest = e.partition("/")
            if not sep or not rest or proto not in {"tcp", "udp", "tls", "quic", "unixsock-stream", "ws"}:
                raise ValueError(f"bad Zenoh endpoint {e!r}: expected PROTO/ADDRESS, e.g. tcp/127.0.0.1:7447")
        return v

    def to_config(self) -> zenoh.Config:
        conf = zenoh.Config()
        conf.insert_json5("mode", json.dumps(self.mode))
        conf.insert_json5("scouting/multicast/enabled", json.dumps(self.multicast_scouting))
        conf.insert_json5("transport/link/rx/max_message_size", json.dumps(self.max_message_bytes))
        if self.listen:
            conf.insert_json5("listen/endpoints", json.dumps(self.listen))
        if self.connect:
            conf.insert_json5("connect/endpoints", json.dumps(self.connect))
            # keep retrying a peer that is not up yet (the launcher starts them in any order)
            timeout = self.connect_timeout_ms
            if timeout is None:
                timeout = -1 if self.mode != "client" else 0
            conf.insert_json5("connect/timeout_ms", json.dumps(timeout))
        for path, value in self.extra.items():
            conf.insert_json5(path, json.dumps(value))
        return conf

    def open(self) -> zenoh.Session:
        return zenoh.open(self.to_config())


#: characters that make a Zenoh key expression match more than one key
WILDCARDS = "*$?#"


def is_concrete(key_expr: str) -> bool:
    """A single key, no wildcard (``*``, ``**``, ``$*``). Access rules name concrete keys and a
    wider expression escapes them, so every receiver of commands, frames and calls takes only
    concrete keys."""
    return bool(key_expr) and not any(c in key_expr for c in WILDCARDS)


def refuse_wide(key_expr: str, expected: str | None = None) -> str | None:
    """Why a sample on ``key_expr`` is refused (a wildcard, or not ``expected``), or None."""
    if not is_concrete(key_expr):
        return f"refused a message on {key_expr!r}: a wildcard key expression, not one concrete key"
    if expected is not None and key_expr != expected:
        return f"refused a message on {key_expr!r}: expected {expected!r}"
    return None


class Keys:
    """The Zenoh key layout under one robot namespace (``nao`` by default)."""

    def __init__(self, namespace: str = "nao") -> None:
        if not namespace or any(c in namespace for c in "*$#?/ "):
            raise ValueError(f"bad robot namespace {namespace!r}")
        self.ns = namespace

    def everything(self) -> str:
        """Every key of this robot."""
        return f"{self.ns}/**"

    def service(self, service: str) -> str:
        """Every key under a service's own namespace (``nao/ALRobotPose/**``)."""
        return f"{self.ns}/{service}/**"

    def alive(self, service: str) -> str:
        return f"{self.ns}/alive/{service}"

    def alive_any(self) -> str:
        """Every liveliness token of this robot's services, at any depth."""
        return f"{self.ns}/alive/**"

    def alive_all(self) -> str:
        return f"{self.ns}/alive/*"

    def identity(self, service: str, zid: str) -> str:
        """A liveliness token naming the Zenoh session that *is* ``service``: a client takes a
        service's replies only from a session holding one (access control lets only the
        service's own login declare it)."""
        return f"{self.ns}/id/{service}/{zid}"

    def identities(self, service: str, depth: str = "*") -> str:
        return f"{self.ns}/id/{service}/{depth}"

    def rpc(self, service: str, method: str = "*") -> str:
        return f"{self.ns}/{service}/rpc/{method}"

    def data(self, key: str = "**") -> str:
        return f"{self.ns}/ALMemory/data/{key}"

    def event(self, name: str = "**") -> str:
        return f"{self.ns}/ALMemory/event/{name}"

    def insert(self) -> str:
        """Batched inserts (a msgpack map of key -> value) into ALMemory, fire and forget."""
        return f"{self.ns}/ALMemory/insert"

    def sensors(self) -> str:
        return f"{self.ns}/DCM/sensors"

    def frame_schema(self) -> str:
        """The key schema of the packed sensor frames (``shared_memory/frame.py``): published by
        the DCM when it changes and once a second, and answered as a query."""
        return f"{self.ns}/DCM/schema"

    def actuators(self) -> str:
        return f"{self.ns}/DCM/actuators"

    def pose(self) -> str:
        """ALRobotPose's classification, every cycle (ALMotion's posture pre-filter reads it)."""
        return f"{self.ns}/ALRobotPose/state"

    def truth(self) -> str:
        """The simulator's ground truth, published by the DCM when asked (evaluation only)."""
        return f"{self.ns}/sim/truth"

    def heartbeat(self, service: str) -> str:
        """A service's cycle saying it runs, every cycle (the DCM's watchdog hears ALMotion's:
        a wedged commander keeps its liveliness token but stops beating)."""
        return f"{self.ns}/heartbeat/{service}"

    def log_topic(self, stream: str) -> str:
        """The topic of a DCM stream (``sensors``, ``commands``) in an MCAP log: this layout's,
        rooted as ROS's topics are (``/nao/DCM/sensors``)."""
        return f"/{self.ns}/DCM/{stream}"

    def tick_done(self, service: str = "*") -> str:
        return f"{self.ns}/clock/done/{service}"

    def is_data(self, key_expr: str) -> bool:
        """Whether ``key_expr`` is an ALMemory data key's topic."""
        return key_expr.startswith(self.data(""))

    def strip_data(self, key_expr: str) -> str:
        prefix = self.data("")
        return key_expr[len(prefix):] if key_expr.startswith(prefix) else key_expr

    def strip_event(self, key_expr: str) -> str:
        prefix = self.event("")
        return key_expr[len(prefix):] if key_expr.startswith(prefix) else key_expr
