"""Validated configuration: one stack file plus one file per service, all in ``configs/``.

A bad file raises :class:`ConfigError` naming the file and the field; service entry points
turn it into exit status 2.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Literal, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from shared_memory.zconf import Keys, ZenohSettings

REPO_CONFIGS = Path(__file__).resolve().parents[2] / "configs"


def config_dir() -> Path:
    return Path(os.environ.get("ZENOQI_CONFIG_DIR", REPO_CONFIGS))


class ConfigError(Exception):
    """A config file is missing, unreadable or invalid; the message names file and field."""


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class ServiceEntry(Strict):
    module: str
    config: str | None = None


class StackConfig(Strict):
    """What every process of one robot shares: namespace, clock, network, who runs."""

    namespace: str = "nao"
    clock: Literal["wall", "sim"] = "wall"
    host: str = "127.0.0.1"
    #: each service listens on its port and connects to all the others (a full mesh)
    ports: dict[str, int] = Field(default_factory=dict)
    #: extra endpoints every service also connects to (a router on another host, say)
    connect: list[str] = Field(default_factory=list)
    #: a Zenoh router's endpoint: when set, services and clients are Zenoh clients of it
    #: (several hosts; all traffic through the router, where access control applies)
    #: instead of the peer mesh on ``ports``
    router: str | None = None
    services: dict[str, ServiceEntry] = Field(default_factory=dict)
    zenoh_extra: dict[str, object] = Field(default_factory=dict)
    #: the services the DCM waits for on each tick under the sim clock
    sim_participants: list[str] = Field(default_factory=list)

    @field_validator("namespace")
    @classmethod
    def _ns(cls, v: str) -> str:
        Keys(v)
        return v

    @field_validator("ports")
    @classmethod
    def _ports(cls, v: dict[str, int]) -> dict[str, int]:
        for name, p in v.items():
            if not 0 <= p <= 65535:
                raise ValueError(f"port of {name} must be in 0..65535, got {p}")
        if len(set(v.values())) != len(v):
            raise ValueError("two services share one port")
        return v

    @field_validator("router")
    @classmethod
    def _router(cls, v: str | None) -> str | None:
        if v is not None:
            ZenohSettings(connect=[v])  # the endpoint check, with its message
        return v

    def endpoint(self, service: str) -> str:
        return f"tcp/{self.host}:{self.ports[service]}"

    def zenoh_for(self, service: str) -> ZenohSettings:
        if self.router:  # a service waits for the router, however late it comes up
            return ZenohSettings(mode="client", connect=[self.router, *self.connect], extra=self.zenoh_extra,
                                 connect_timeout_ms=-1)
        listen = [self.endpoint(service)] if service in self.ports else []
        connect = [self.endpoint(s) for s in self.ports if s != service] + list(self.connect)
        return ZenohSettings(mode="peer", listen=listen, connect=connect, extra=self.zenoh_extra)

    def client_zenoh(self) -> ZenohSettings:
        if self.router:
            return ZenohSettings(mode="client", connect=[self.router, *self.connect], extra=self.zenoh_extra)
        connect = [self.endpoint(s) for s in self.ports] + list(self.connect)
        return ZenohSettings(mode="peer", connect=connect, extra=self.zenoh_extra)

    def router_zenoh(self, listen: list[str] | None = None) -> ZenohSettings:
        """The router's own settings: it listens on ``listen`` (default: every interface, at
        the port of ``router``)."""
        if listen is None:
            if not self.router:
                raise ValueError("the stack has no 'router' endpoint; give the router --listen endpoints")
            proto, _, addr = self.router.partition("/")
            listen = [f"{proto}/0.0.0.0:{addr.rsplit(':', 1)[-1]}"]
        return ZenohSettings(mode="router", listen=listen, extra=self.zenoh_extra)


class ServiceConfig(Strict):
    """Fields every service has; each service subclasses it with its own parameters."""

    period_ms: float | None = Field(default=None, gt=0, le=10000)
    stats_every_s: float = Field(default=1.0, gt=0)
    rpc_workers: int = Field(default=4, ge=1, le=64)
    max_payload_bytes: int = Field(default=4 * 1024 * 1024, ge=1024)
    #: seconds a sim-clock service waits for a tick before declaring the DCM gone
    sim_tick_timeout_s: float = Field(default=30.0, gt=0)


M = TypeVar("M", bound=BaseModel)


def _format(exc: ValidationError) -> str:
    lines = []
    for err in exc.errors():
        loc = ".".join(str(p) for p in err["loc"]) or "(top level)"
        lines.append(f"{loc}: {err['msg']}")
    return "; ".join(lines)


def load_model(path: str | Path | None, model: type[M]) -> M:
    """Read YAML at ``path`` (None: all defaults) and validate it as ``model``."""
    if path is None:
        return model()
    p = Path(path)
    try:
        raw = yaml.safe_load(p.read_text()) if p.exists() else None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{p}: not valid YAML: {exc}") from None
    except OSError as exc:
        raise ConfigError(f"{p}: cannot read: {exc}") from None
    if raw is None:
        if not p.exists():
            raise ConfigError(f"{p}: no such config file")
        raw = {}
    if not isinstance(raw, dict):
        raise ConfigError(f"{p}: top level must be a mapping, got {type(raw).__name__}")
    try:
        return model.model_validate(raw)
    except ValidationError as exc:
        raise ConfigError(f"{p}: {_format(exc)}") from None


def resolve(path: str | None, default_name: str | None) -> Path | None:
    """A config path as given, else ``configs/<default_name>`` when that exists."""
    if path:
        return Path(path)
    if default_name and (config_dir() / default_name).exists():
        return config_dir() / default_name
    return None
