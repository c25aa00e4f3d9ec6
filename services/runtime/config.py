"""Validated configuration: one stack file plus one file per service, all in one folder: the
shipped one (``configs/``, package data of the wheel), ``$ZENOQI_CONFIG_DIR``, or a copy that
``zenoqi init DIR`` wrote and ``--stack DIR/stack.yaml`` names.

A bad file raises :class:`ConfigError` naming the file and the field; service entry points
turn it into exit status 2.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Literal, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, ValidationError, field_validator, model_validator

from zenoqi import CONFIGS
from zenoqi.shared_memory.zconf import Keys, ZenohSettings

from . import security as sec


def config_dir() -> Path:
    """Where a config not given by path is looked for: ``$ZENOQI_CONFIG_DIR``, else the shipped one."""
    return Path(os.environ.get("ZENOQI_CONFIG_DIR", CONFIGS))


class ConfigError(Exception):
    """A config file is missing, unreadable or invalid; the message names file and field."""


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class ServiceEntry(Strict):
    module: str
    config: str | None = None

    @field_validator("module")
    @classmethod
    def _zenoqi_module(cls, v: str) -> str:
        head = v.split(".")[0]
        if head in ("services", "shared_memory", "robot_sim"):  # the checkout's folder, not an import name
            raise ValueError(f"module {v!r}: zenoqi's modules are imported under zenoqi; write 'zenoqi.{v}'")
        return v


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
    #: TLS, logins and access control at the router (docs/DEPLOYMENT.md); needs ``router``
    security: sec.Security | None = None
    #: the stack file's folder: relative paths in it are relative to this
    _dir: Path = PrivateAttr(default_factory=Path.cwd)

    @model_validator(mode="after")
    def _security_needs_router(self) -> StackConfig:
        if self.security is not None and not self.router:
            raise ValueError("security: needs a 'router' endpoint (the rules are enforced there)")
        return self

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

    def path(self, p: str) -> str:
        """A path from the stack file, made absolute against the stack file's folder."""
        return str(Path(p) if Path(p).is_absolute() else (self._dir / p).resolve())

    def _users(self) -> dict[str, str]:
        s = self.security
        if s is None:
            raise ConfigError("no security section: there is no users file to read")
        try:
            return sec.read_users(self.path(s.users_file))
        except OSError as exc:
            raise ConfigError(f"security.users_file: cannot read {s.users_file}: {exc.strerror}") from None

    def _secure(self, user: str | None, password: str | None) -> dict[str, object]:
        extra: dict[str, object] = dict(self.zenoh_extra)
        if self.security is not None:
            extra.update(sec.tls_client(self.path(self.security.ca_certificate)))
            if user is not None:
                extra.update(sec.login(user, password or ""))
        return extra

    def zenoh_for(self, service: str) -> ZenohSettings:
        if self.router:  # a service waits for the router, however late it comes up
            user = password = None
            if self.security is not None:
                user = service.lower()
                password = self._users().get(user)
                if password is None:
                    raise ConfigError(f"security.users_file has no line for {user!r} (service {service})")
            return ZenohSettings(mode="client", connect=[self.router, *self.connect],
                                 extra=self._secure(user, password), connect_timeout_ms=-1)
        listen = [self.endpoint(service)] if service in self.ports else []
        connect = [self.endpoint(s) for s in self.ports if s != service] + list(self.connect)
        return ZenohSettings(mode="peer", listen=listen, connect=connect, extra=self.zenoh_extra)

    def client_zenoh(self, user: str | None = None, password: str | None = None) -> ZenohSettings:
        """A client's settings. Under ``security`` it logs in as ``user`` (else $ZENOQI_USER /
        $ZENOQI_PASSWORD, else ``client_user`` from the users file when this host can read it,
        else not at all: then only the read-only gateway lets it in)."""
        if self.router:
            if self.security is not None and user is None:
                user, password = os.environ.get("ZENOQI_USER"), os.environ.get("ZENOQI_PASSWORD")
                if user is None:
                    try:
                        users = sec.read_users(self.path(self.security.users_file))
                    except (OSError, ValueError):
                        users = {}
                    if self.security.client_user in users:
                        user, password = self.security.client_user, users[self.security.client_user]
            return ZenohSettings(
                mode="client", connect=[self.router, *self.connect], extra=self._secure(user, password)
            )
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
        extra: dict[str, object] = dict(self.zenoh_extra)
        s = self.security
        if s is not None:
            if not (s.router_certificate and s.router_private_key):
                raise ConfigError("security: the router needs router_certificate and router_private_key")
            extra.update(sec.tls_server(self.path(s.ca_certificate), self.path(s.router_certificate),
                                        self.path(s.router_private_key)))
            self._users()  # readable and well formed, or a clear error now
            extra["transport/auth/usrpwd/dictionary_file"] = self.path(s.users_file)
            extra["access_control"] = sec.access_control(s, list(self.services), self.namespace)
        return ZenohSettings(mode="router", listen=listen, extra=extra)

    def gateway_zenoh(self) -> tuple[ZenohSettings, ZenohSettings] | None:
        """The read-only gateway's two sessions: a router for clients without a login on
        ``public_listen``, and a client of the main router logged in as ``gateway``."""
        s = self.security
        if s is None or not s.public_listen:
            return None
        password = self._users().get(sec.GATEWAY_USER)
        if password is None:
            raise ConfigError(f"security.public_listen needs a {sec.GATEWAY_USER!r} line in the users file")
        public_extra: dict[str, object] = {}
        if s.router_certificate and s.router_private_key:  # a tls/ public endpoint shows the same certificate
            public_extra = sec.tls_server(self.path(s.ca_certificate), self.path(s.router_certificate),
                                          self.path(s.router_private_key))
        public_extra["access_control"] = sec.public_access_control(self.namespace)
        public = ZenohSettings(mode="router", listen=list(s.public_listen), extra=public_extra)
        if not self.router:
            raise ConfigError("security.public_listen: the gateway needs the stack's router")
        upstream = ZenohSettings(mode="client", connect=[self.router], extra=self._secure(sec.GATEWAY_USER, password),
                                 connect_timeout_ms=-1)
        return public, upstream


class RealtimeConfig(Strict):
    """A service's cycle scheduling (``realtime:`` in its config file)."""

    policy: Literal["other", "fifo", "rr"] = "other"
    #: 1..99 for fifo and rr (higher runs first), 0 for other
    priority: int = Field(default=0, ge=0, le=99)
    lock_memory: bool = False
    #: pin the cycle thread to this core (None: any)
    cpu: int | None = Field(default=None, ge=0)
    #: the niceness of the service's other threads (RPC workers, an IK solve), set before any
    #: starts, with a real-time policy on the wall clock: a normal thread preempted by the
    #: machine's other work while it holds Python's interpreter lock holds up the real-time
    #: ones with it (a busy machine and a long IK call put ALMotion in its safe state)
    nice: int = Field(default=-10, ge=-20, le=19)

    @model_validator(mode="after")
    def _priority_fits(self) -> RealtimeConfig:
        if self.policy == "other" and self.priority != 0:
            raise ValueError(f"priority must be 0 with policy 'other', got {self.priority}")
        if self.policy != "other" and self.priority == 0:
            raise ValueError(f"policy {self.policy!r} needs a priority in 1..99")
        return self


class ServiceConfig(Strict):
    """Fields every service has; each service subclasses it with its own parameters."""

    period_ms: float | None = Field(default=None, gt=0, le=10000)
    stats_every_s: float = Field(default=1.0, gt=0)
    rpc_workers: int = Field(default=4, ge=1, le=64)
    max_payload_bytes: int = Field(default=4 * 1024 * 1024, ge=1024)
    #: seconds without a tick after which a sim-clock service says the DCM is silent (it waits on)
    sim_tick_timeout_s: float = Field(default=30.0, gt=0)
    #: the cycle thread's scheduling under the wall clock (services/runtime/realtime.py)
    realtime: RealtimeConfig = Field(default_factory=RealtimeConfig)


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
        m = model.model_validate(raw)
    except ValidationError as exc:
        raise ConfigError(f"{p}: {_format(exc)}") from None
    if isinstance(m, StackConfig):
        m._dir = p.resolve().parent
    return m


def resolve_file(path: str | None, default_name: str) -> Path:
    """:func:`resolve` for a file that must be there: :class:`ConfigError` naming it otherwise."""
    found = resolve(path, default_name)
    if found is None:
        raise ConfigError(f"no {default_name}: give its path, or put one in {config_dir()}")
    return found


def resolve(path: str | None, default_name: str | None) -> Path | None:
    """A config path as given, else ``configs/<default_name>`` when that exists."""
    if path:
        return Path(path)
    if default_name and (config_dir() / default_name).exists():
        return config_dir() / default_name
    return None
