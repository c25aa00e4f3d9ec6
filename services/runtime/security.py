"""TLS, logins and access control for a stack behind a Zenoh router.

Everything goes through the router (services and clients are Zenoh clients of it), so the
router is where the rules hold:

- **TLS** on the router's links: it presents a certificate, services and clients check it
  against the stack's CA.
- **Logins** (Zenoh's user/password authentication): one ``user:password`` line per user in
  ``users_file``, which is also the router's dictionary. A service logs in as its name in
  lower case (``almotion``); tools on the robot as ``client_user``; remote people with
  their own line. A session without a valid login is refused by the router.
- **Access control** (:func:`access_control`, Zenoh's ACL, deny by default): everybody may
  subscribe and call the read-only methods (``get*``); the services and the operators may
  publish and call the rest; only the ``actuator_users`` (ALMotion) may publish DCM actuator
  commands or call the DCM's command methods; only the ``safety_users`` (nobody by default)
  may switch the fall manager or collision protection; only the DCM may publish sensor frames; only a
  service's login may be that service (declare its queryable, reply under its keys, hold its
  alive and identity tokens, publish what it alone publishes).
- **A read-only gateway** (``public_listen``, :mod:`.gateway`): in the router process, a
  second router that accepts clients without a login, fed by a session logged in to the
  main router as ``gateway``, whose rights are read-only. It forwards data and read calls
  one way. (Zenoh's logins are all-or-nothing per router, hence two.)
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from zenoqi.shared_memory.zconf import Keys

#: the DCM's RPC methods that move the robot (the actuator topic's other door)
DCM_COMMAND_METHODS = ("set", "setAlias", "createAlias", "injectFault")
#: what switches off what keeps the robot safe: only ``safety_users`` may call these (on or
#: off: the router sees the method, not its arguments)
SAFETY_METHODS = {"ALMotion": ("setFallManagerEnabled", "setCollisionProtectionEnabled")}
#: read-only RPC methods besides get*: open to every login, the gateway included
READ_METHODS = ("robotIsWakeUp", "getSummary", "version")
GATEWAY_USER = "gateway"


class Security(BaseModel):
    model_config = ConfigDict(extra="forbid")
    #: the CA certificate that signed the router's (services and clients check it)
    ca_certificate: str
    #: the router's certificate and key (read by the router only)
    router_certificate: str | None = None
    router_private_key: str | None = None
    #: ``user:password`` per line: the router's dictionary, and where services find their own
    users_file: str
    #: the user tools on the robot log in as (``zenoqi`` CLI, the launcher) when none is given
    client_user: str = "operator"
    #: users (besides the services) with the services' rights: publishing, calling anything
    operators: list[str] = Field(default_factory=lambda: ["operator"])
    #: the only users who may command the DCM (actuator topic and command methods)
    actuator_users: list[str] = Field(default_factory=lambda: ["almotion"])
    #: the only users who may switch the fall manager or collision protection (SAFETY_METHODS):
    #: nobody by default, operators included (a person who must, gets a login named here)
    safety_users: list[str] = Field(default_factory=list)
    #: endpoints of the read-only gateway for clients without a login (none: no gateway)
    public_listen: list[str] = Field(default_factory=list)


def read_users(path: str | Path) -> dict[str, str]:
    """``user:password`` lines (blank lines and ``#`` comments skipped)."""
    users: dict[str, str] = {}
    for n, line in enumerate(Path(path).read_text().splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        user, sep, password = line.partition(":")
        if not sep or not user or not password:
            raise ValueError(f"{path}:{n}: expected user:password")
        users[user] = password
    return users


def login(user: str, password: str) -> dict[str, Any]:
    return {"transport/auth/usrpwd/user": user, "transport/auth/usrpwd/password": password}


def tls_client(ca: str) -> dict[str, Any]:
    return {"transport/link/tls/root_ca_certificate": ca}


def tls_server(ca: str, certificate: str, key: str) -> dict[str, Any]:
    return {"transport/link/tls/root_ca_certificate": ca,
            "transport/link/tls/listen_certificate": certificate,
            "transport/link/tls/listen_private_key": key}


def _rule(rid: str, permission: str, messages: list[str], keys: list[str], flows: list[str]) -> dict[str, Any]:
    return {"id": rid, "permission": permission, "messages": messages, "key_exprs": keys, "flows": flows}


def public_access_control(ns: str = "nao") -> dict[str, Any]:
    """The gateway's public router: what an anonymous client may send is subscriptions and
    queries under the namespace (read calls, answered by the gateway, which refuses the rest),
    nothing else: no publication, queryable, reply or liveliness token of its own, so no
    anonymous client can speak to another as a service (before, one declared ALMemory's and
    ALMotion's identity tokens and queryables there and was believed). What the gateway itself
    sends (forwarded data, replies, the services' tokens) leaves from the router's own session."""
    k = Keys(ns)
    rules = [
        _rule("anonymous-read", "allow",
              ["declare_subscriber", "declare_liveliness_subscriber", "liveliness_query", "query"],
              [k.everything()], ["ingress"]),
        _rule("to-anonymous", "allow",
              ["put", "delete", "reply", "query", "liveliness_token", "declare_subscriber", "declare_queryable",
               "declare_liveliness_subscriber", "liveliness_query"],
              [k.everything()], ["egress"]),
    ]
    subject = {"id": "anyone"}  # no attribute: every remote session of this router
    return {"enabled": True, "default_permission": "deny", "rules": rules, "subjects": [subject],
            "policies": [{"id": "anonymous clients read", "rules": ["anonymous-read", "to-anonymous"],
                          "subjects": ["anyone"]}]}


def access_control(sec: Security, services: list[str], ns: str = "nao") -> dict[str, Any]:
    """Zenoh's ``access_control`` block for the router (deny wins over allow; default deny)."""
    k = Keys(ns)
    service_users = [s.lower() for s in services]
    writers = sorted(set(service_users) | set(sec.operators) | set(sec.actuator_users))
    writers = sorted(set(writers) | set(sec.safety_users))
    everyone = sorted(set(writers) | {GATEWAY_USER})
    rules = [
        # what anyone logged in may receive and ask for: subscriptions, liveliness, replies
        _rule("observe", "allow", ["declare_subscriber", "declare_liveliness_subscriber", "liveliness_query"],
              [k.everything()], ["ingress", "egress"]),
        _rule("deliver", "allow", ["put", "delete", "query", "reply", "liveliness_token"], [k.everything()],
              ["egress"]),
        _rule("read-rpc", "allow", ["query"],
              [k.rpc("*", "get$*"), k.data(), k.frame_schema(), *[k.rpc("*", m) for m in READ_METHODS]],
              ["ingress"]),
        # what the services and operators may send
        _rule("write", "allow", ["put", "delete", "query", "reply", "declare_queryable", "liveliness_token"],
              [k.everything()], ["ingress", "egress"]),
        _rule("no-actuators", "deny", ["put", "delete"], [k.actuators()], ["ingress"]),
        _rule("no-dcm-commands", "deny", ["query"], [k.rpc("DCM", m) for m in DCM_COMMAND_METHODS], ["ingress"]),
        _rule("no-sensors", "deny", ["put", "delete"], [k.sensors(), k.frame_schema()], ["ingress"]),
        _rule("no-safety-switches", "deny", ["query"],
              [k.rpc(svc, m) for svc, methods in SAFETY_METHODS.items() for m in methods], ["ingress"]),
    ]
    # only a service may be that service: its calls' queryable and replies, its alive and
    # identity tokens, and what it alone publishes, are its own login's
    owners = {s: s.lower() for s in services}
    if "ALMotion" in owners:
        owners["ALRobotPosture"] = owners["ALMotion"]  # answered by the ALMotion process
    published = {
        "DCM": [k.sensors(), k.frame_schema(), k.truth()],
        "ALRobotPose": [k.service("ALRobotPose")],
        "ALMotion": [k.heartbeat("ALMotion")],
    }  # a forged beat would hide a wedged ALMotion
    for s in owners:
        own = (
            [k.rpc(s, "**"), k.alive(s), k.identities(s, "**")]
            + ([k.data()] if s == "ALMemory" else [])
            + ([k.frame_schema()] if s == "DCM" else [])
        )
        rules.append(_rule(f"be-{s}", "deny", ["declare_queryable", "reply", "liveliness_token"], own, ["ingress"]))
        rules.append(_rule(f"publish-as-{s}", "deny", ["put", "delete"],
                           published.get(s, []) + [k.tick_done(s)], ["ingress"]))
    subjects = [{"id": f"user:{u}", "usernames": [u]} for u in everyone]
    ids = lambda users: [f"user:{u}" for u in users]  # noqa: E731
    policies = [
        {"id": "everyone observes", "rules": ["observe", "deliver", "read-rpc"], "subjects": ids(everyone)},
        {"id": "writers write", "rules": ["write"], "subjects": ids(writers)},
        {"id": "only ALMotion commands the DCM", "rules": ["no-actuators", "no-dcm-commands"],
         "subjects": ids([u for u in everyone if u not in sec.actuator_users])},
        {"id": "only the safety users switch the safety off", "rules": ["no-safety-switches"],
         "subjects": ids([u for u in everyone if u not in sec.safety_users])},
        {"id": "only the DCM publishes sensors", "rules": ["no-sensors"],
         "subjects": ids([u for u in everyone if u != "dcm"])},
        *({"id": f"only {s} is {s}", "rules": [f"be-{s}", f"publish-as-{s}"],
           "subjects": ids([u for u in everyone if u != login])} for s, login in owners.items()),
    ]
    return {"enabled": True, "default_permission": "deny", "rules": rules, "subjects": subjects, "policies": policies}
