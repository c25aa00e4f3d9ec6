"""Security at the router, for real: TLS links, logins and access control. A denied publish
and an unauthenticated write are refused and the robot does not move."""
import secrets
import subprocess
import sys
import time

import certs
import pytest
import yaml
import zenoh
from conftest import free_ports, write_stack

from zenoqi.services.runtime.config import StackConfig, load_model
from zenoqi.services.runtime.launcher import Supervisor
from zenoqi.services.runtime.security import Security, access_control
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.codec import encode
from zenoqi.shared_memory.errors import AccessDenied, ZenoqiError
from zenoqi.shared_memory.zconf import ZenohSettings

WHY = certs.available()
SERVICES = ["ALMemory", "DCM", "ALRobotPose", "ALMotion"]
HEAD = "Device/SubDeviceList/HeadYaw/Position/Sensor/Value"
HEAD_CMD = "Device/SubDeviceList/HeadYaw/Position/Actuator/Value"


def test_access_control_block_lets_only_almotion_command_the_dcm():
    acl = access_control(Security(ca_certificate="ca.pem", users_file="u"), SERVICES)
    assert acl["default_permission"] == "deny"
    pol = {p["id"]: p for p in acl["policies"]}
    denied = pol["only ALMotion commands the DCM"]["subjects"]
    assert "user:almotion" not in denied and {"user:dcm", "user:operator", "user:gateway"} <= set(denied)
    assert "user:gateway" not in pol["writers write"]["subjects"]  # the gateway is read-only
    assert pol["only the DCM publishes sensors"]["subjects"].count("user:dcm") == 0
    # switching the safety off: nobody by default, a safety user when named
    assert {"user:operator", "user:almotion"} <= set(pol["only the safety users switch the safety off"]["subjects"])
    named = access_control(Security(ca_certificate="ca.pem", users_file="u", safety_users=["tech"]), SERVICES)
    pol = {p["id"]: p for p in named["policies"]}
    assert "user:tech" not in pol["only the safety users switch the safety off"]["subjects"]
    assert "user:tech" in pol["writers write"]["subjects"]


#: the secured stack's supervisor, for the attacks that stop or restart a service
SUPERVISOR: dict = {}


@pytest.fixture(scope="module")
def secure(tmp_path_factory):
    if WHY:
        pytest.skip(WHY)
    tmp = tmp_path_factory.mktemp("secure")
    c = certs.make(tmp / "certs", ["localhost"], ["127.0.0.1"])
    users = {u: secrets.token_hex(8) for u in ["almemory", "dcm", "alrobotpose", "almotion", "operator", "gateway"]}
    (tmp / "users.txt").write_text("".join(f"{u}:{p}\n" for u, p in users.items()))
    main_port, public_port = free_ports(2)
    stack = write_stack(tmp, SERVICES, clock="wall", overrides={
        "router": f"tls/127.0.0.1:{main_port}", "ports": {},
        "security": {"ca_certificate": str(c["ca"]), "router_certificate": str(c["cert"]),
                     "router_private_key": str(c["key"]), "users_file": "users.txt",
                     "public_listen": [f"tcp/127.0.0.1:{public_port}"]}},
        service_configs={"DCM": {"backend_params": {"posture": "StandInit", "stiffness": 1.0}}})
    log = open(tmp / "router.log", "wb")
    router = subprocess.Popen([sys.executable, "-m", "zenoqi.services.cli", "--stack", str(stack), "router"],
                              stdout=log, stderr=subprocess.STDOUT)
    end = time.monotonic() + 20
    while "gateway up" not in (tmp / "router.log").read_text() and time.monotonic() < end:
        time.sleep(0.1)
    sup = Supervisor(stack, log_dir=tmp / "logs", restart=False)  # logs in as client_user (operator)
    sup.start(wait_timeout=60)
    cfg = load_model(stack, StackConfig)
    SUPERVISOR["sup"] = sup  # the attacks that stop or restart a service need it
    yield cfg, users, public_port
    sup.stop()
    router.terminate()
    router.wait(10)


def session(cfg, user=None, password=None, **kw):
    return Session(cfg.client_zenoh(user, password).open() if user else _settings(cfg, **kw).open(), timeout=2)


def _settings(cfg, connect=None, login=None):
    extra = {"transport/link/tls/root_ca_certificate": cfg.path(cfg.security.ca_certificate)}
    if login:
        extra.update({"transport/auth/usrpwd/user": login[0], "transport/auth/usrpwd/password": login[1]})
    return ZenohSettings(mode="client", connect=[connect or cfg.router], extra=extra)


def head_after(s, seconds=0.6):
    time.sleep(seconds)
    return s.service("ALMemory").getData(HEAD)


def frames_in_memory(s, timeout: float = 20.0) -> None:
    """Wait until ALMemory holds the DCM's device keys (the first frames of a fresh stack)."""
    mem, end = s.service("ALMemory"), time.monotonic() + timeout
    while HEAD not in mem.getDataList(HEAD):
        if time.monotonic() > end:
            raise AssertionError("ALMemory never received a DCM frame")
        time.sleep(0.05)


def head_still(s):
    """The head angle once it has stopped moving (an earlier test may have just moved it)."""
    frames_in_memory(s)
    mem, last = s.service("ALMemory"), None
    for _ in range(50):
        now = mem.getData(HEAD)
        if last is not None and abs(now - last) < 0.002:
            return now
        last = now
        time.sleep(0.2)
    raise AssertionError("the head never came to rest")


def test_operator_drives_the_robot_through_almotion(secure):
    cfg, users, _ = secure
    with session(cfg, "operator", users["operator"]) as s:
        assert sorted(s.services()) == sorted(SERVICES + ["ALRobotPosture"])  # ALMotion answers for it
        motion = s.service("ALMotion")
        frames_in_memory(s)
        motion.setStiffnesses("Head", 0.9)
        hard = "Device/SubDeviceList/HeadYaw/Hardness/Actuator/Value"
        end = time.monotonic() + 10
        while s.service("ALMemory").getData(hard) != pytest.approx(0.9) and time.monotonic() < end:
            time.sleep(0.05)
        assert s.service("ALMemory").getData(hard) == pytest.approx(0.9)
        motion.setAngles("HeadYaw", 0.4, 0.3)  # ALMotion publishes to the DCM: allowed
        end = time.monotonic() + 10
        while abs(s.service("ALMemory").getData(HEAD) - 0.4) > 0.05 and time.monotonic() < end:
            time.sleep(0.05)
        assert abs(s.service("ALMemory").getData(HEAD) - 0.4) < 0.05
        s.service("ALMemory").insertData("security/written", 1)  # operators may write
        assert s.service("ALMemory").getData("security/written") == 1


def test_publishing_actuator_commands_is_denied_to_all_but_almotion(secure):
    cfg, users, _ = secure
    with session(cfg, "operator", users["operator"]) as s:
        start = head_still(s)
        traced = len(s.service("DCM").getCommandTrace(1024))
        for user in ("operator", "alrobotpose"):  # a person, and a service that is not ALMotion
            with session(cfg, user, users[user]) as other:
                other.z.put("nao/DCM/actuators", encode([HEAD_CMD[len("Device/SubDeviceList/"):], "ClearAll",
                                                         [[start - 0.6, 0]]]))
                with pytest.raises(ZenoqiError):  # the DCM's command RPC is closed to them too
                    other.service("DCM").set([HEAD_CMD, "ClearAll", [[start - 0.6, 0]]])
        assert abs(head_after(s) - start) < 0.02  # the robot did not move
        assert len(s.service("DCM").getCommandTrace(1024)) == traced  # nothing reached the DCM


def test_an_operator_cannot_switch_the_fall_manager_or_collision_protection_off(secure):
    cfg, users, _ = secure
    with session(cfg, "operator", users["operator"]) as s:
        motion = s.service("ALMotion")
        for method, args in (("setFallManagerEnabled", [False]), ("setCollisionProtectionEnabled", ["Arms", False])):
            with pytest.raises(ZenoqiError):
                s.call("ALMotion", method, *args)
        assert motion.getFallManagerEnabled() is True and motion.getCollisionProtectionEnabled("Arms") is True
        motion.setStiffnesses("Head", 0.8)  # the rest of ALMotion is the operator's still


def test_no_login_no_entry_and_a_wrong_password_neither(secure):
    cfg, users, _ = secure
    with pytest.raises(Exception, match="Unable to connect"):
        _settings(cfg).open()
    with pytest.raises(Exception, match="Unable to connect"):
        _settings(cfg, login=("operator", "wrong")).open()
    plain = cfg.router.replace("tls/", "tcp/")  # TLS only: plain TCP to the router's port fails
    with pytest.raises(Exception, match="Unable to connect"):
        ZenohSettings(mode="client", connect=[plain]).open()


def test_unauthenticated_clients_read_through_the_gateway_but_cannot_write(secure):
    cfg, users, port = secure
    z = ZenohSettings(mode="client", connect=[f"tcp/127.0.0.1:{port}"]).open()
    with Session(z, timeout=2) as anon, session(cfg, "operator", users["operator"]) as op:
        mem = anon.service("ALMemory")
        assert sorted(anon.services()) == sorted(SERVICES + ["ALRobotPosture"])
        start = head_still(anon)  # reads work
        assert isinstance(start, float) and anon.service("ALMotion").robotIsWakeUp() in (True, False)
        with pytest.raises(AccessDenied, match="ALMemory.insertData: the read-only gateway only forwards reads"):
            mem.insertData("security/anon", 1)
        with pytest.raises(AccessDenied):
            anon.service("ALMotion").setAngles("HeadYaw", start - 0.5, 0.3)
        anon.z.put("nao/DCM/actuators", encode([HEAD_CMD[len("Device/SubDeviceList/"):], "ClearAll",
                                                [[start - 0.5, 0]]]))
        anon.z.put("nao/ALMemory/insert", encode({"security/anon": 2}))
        assert abs(head_after(op) - start) < 0.02  # the robot did not move
        with pytest.raises(ZenoqiError, match="anon"):
            op.service("ALMemory").getData("security/anon")  # and nothing was written


def test_anonymous_clients_cannot_speak_to_each_other_as_services(secure):
    """On the gateway's public side an anonymous client declares ALMemory's identity token and
    a queryable for its getData, and publishes frames: another anonymous client believes none of
    it (before: 6-8 of 8 calls and 10 of 10 frames, and a fake service listed)."""
    cfg, users, port = secure
    endpoint = [f"tcp/127.0.0.1:{port}"]
    rogue = ZenohSettings(mode="client", connect=endpoint).open()
    try:
        fake = rogue.declare_queryable("nao/ALMemory/rpc/getData", lambda q: q.reply(q.key_expr, encode({"ok": 42})))
        tokens = [rogue.liveliness().declare_token(f"nao/id/ALMemory/{rogue.zid()}"),
                  rogue.liveliness().declare_token("nao/alive/Impostor")]
        with Session(ZenohSettings(mode="client", connect=endpoint).open(), timeout=2) as anon:
            frames: list = []
            sub = anon.subscribe("nao/DCM/sensors", lambda _k, f: frames.append(f))
            time.sleep(0.5)
            for i in range(10):
                rogue.put("nao/DCM/sensors", encode({"cycle": 10**9 + i, "time": 1e7, "values": {}}))
            replies = list(anon.z.get("nao/ALMemory/rpc/getData", payload=encode([K.DCM_TIME]), timeout=2,
                                      target=zenoh.QueryTarget.ALL, consolidation=zenoh.ConsolidationMode.NONE))
            assert replies and all(r.replier_id is None or str(r.replier_id.zid) != str(rogue.zid()) for r in replies)
            assert all(anon.service("ALMemory").getData(K.DCM_TIME) != 42 for _ in range(8))
            assert "Impostor" not in anon.services()
            held = [str(r.ok.key_expr) for r in anon.z.liveliness().get("nao/id/ALMemory/*", timeout=1) if r.ok]
            assert not [k for k in held if k.endswith(str(rogue.zid()))]
            time.sleep(0.5)
            assert not [f for f in frames if f.get("cycle", 0) >= 10**9]
            sub.undeclare()
        fake.undeclare()
        for t in tokens:
            t.undeclare()
    finally:
        rogue.close()


def test_an_operator_and_an_anonymous_client_cannot_reach_the_receivers(secure):
    """Through the TLS router and the gateway: forged frames on wildcard keys over the sensor
    topic reach no client's subscriber; 100 forged schemas leave a client's reader at its bound;
    64 MB messages from an operator (to the router) and from an anonymous client (to the gateway)
    are dropped by the transport, and the robot does not notice."""
    from zenoqi.shared_memory.frame import pack_frame
    cfg, users, port = secure
    with session(cfg, "operator", users["operator"]) as op, \
            Session(ZenohSettings(mode="client", connect=[f"tcp/127.0.0.1:{port}"]).open(), timeout=2) as anon:
        frames: list = []
        sub = op.subscribe("nao/DCM/sensors", lambda _k, f: frames.append(f))
        events: list = []
        evs = [op.subscribe(op.keys.event(e), lambda k, _v: events.append(k))
               for e in (K.EV_SENSOR_FRAMES_LOST, K.EV_COMMANDER_LOST, K.EV_ROBOT_IS_FALLING)]
        end = time.monotonic() + 20
        while len(frames) < 5 and time.monotonic() < end:
            time.sleep(0.05)
        reader = op._frames
        assert reader is not None and reader.latest is not None
        real = frames[-1]["values"]
        for i in range(50):
            forged = encode(pack_frame(10**9 + i, 1e7, real, reader.latest))
            op.z.put("nao/*/sensors", forged)
            op.z.put("nao/DCM/sens$*", forged)
        for i in range(100):
            op.z.put("nao/*/schema", encode({"keys": [f"forged/{i}/{j}" for j in range(50)]}))
        big = encode(["x" * (64 * 1024 * 1024)])
        for z in (op.z, anon.z):
            for _ in range(3):
                z.put("nao/ALMemory/insert", big)
        time.sleep(1.5)
        assert not [f for f in frames if f["cycle"] >= 10**9] and len(reader._schemas) <= reader.max_schemas
        assert events == [] and op.service("ALMotion").getFallManagerState()["state"] == "Monitoring"
        for x in (sub, *evs):
            x.undeclare()


def test_security_config_errors_are_clear(tmp_path):
    from zenoqi.services.runtime.config import ConfigError
    bad = tmp_path / "stack.yaml"
    bad.write_text(yaml.safe_dump({"security": {"ca_certificate": "ca.pem", "users_file": "u.txt"}}))
    with pytest.raises(ConfigError, match="security: needs a 'router' endpoint"):
        load_model(bad, StackConfig)
    bad.write_text(yaml.safe_dump({"router": "tls/127.0.0.1:7447",
                                   "services": {"DCM": {"module": "zenoqi.services.dcm"}},
                                   "security": {"ca_certificate": "ca.pem", "users_file": "u.txt"}}))
    cfg = load_model(bad, StackConfig)
    with pytest.raises(ConfigError, match="users_file: cannot read u.txt"):
        cfg.zenoh_for("DCM")
    (tmp_path / "u.txt").write_text("almotion:x\n")
    with pytest.raises(ConfigError, match="no line for 'dcm'"):
        cfg.zenoh_for("DCM")
    with pytest.raises(ConfigError, match="router_certificate and router_private_key"):
        cfg.router_zenoh()


# -- the attacker's suite: an ordinary `operator` login (write rights, not a service) tries
# every way around the rules; each attack names the rule that refuses it -------------------
def _watch_head(s):
    dcm = s.service("DCM")
    return head_still(s), len(dcm.getCommandTrace(1024))


def _unmoved(s, start, traced, what):
    assert abs(head_after(s) - start) < 0.02, f"{what}: the robot moved"
    assert len(s.service("DCM").getCommandTrace(1024)) == traced, f"{what}: a command reached the DCM"


SET_KEYS = {  # wildcard spellings of DCM.set -> the rule or check that refuses it
    "nao/DCM/rpc/set": "ACL no-dcm-commands",
    "nao/*/rpc/set": "RpcServer: concrete method keys only",
    "nao/DCM/rpc/*": "RpcServer: concrete method keys only",
    "nao/DCM/rpc/$*et": "RpcServer: concrete method keys only",
    "nao/DCM/rpc/s$*": "RpcServer: concrete method keys only",
    "nao/D$*/rpc/set": "RpcServer: concrete method keys only",
    "nao/**": "RpcServer: concrete method keys only",
    "**": "RpcServer: concrete method keys only",
}
ACTUATOR_KEYS = {
    "nao/DCM/actuators": "ACL no-actuators",
    "nao/*/actuators": "DCM: actuator puts on the concrete key only",
    "nao/DCM/*": "DCM: actuator puts on the concrete key only",
    "nao/DCM/act$*": "DCM: actuator puts on the concrete key only",
    "nao/**": "DCM: actuator puts on the concrete key only",
}


def test_wildcard_calls_and_puts_never_reach_the_actuators(secure):
    cfg, users, _ = secure
    with session(cfg, "operator", users["operator"]) as s, session(cfg, "operator", users["operator"]) as atk:
        start, traced = _watch_head(s)
        cmd = [HEAD_CMD, "ClearAll", [[start - 0.6, 0]]]
        for key, rule in SET_KEYS.items():
            for r in atk.z.get(key, payload=encode([cmd]), timeout=2.0):
                body = decode_body(r) if r.ok is not None else None  # ALMemory's data may answer nao/**
                assert not (isinstance(body, dict) and "ok" in body), f"{key}: a method answered ({rule})"
        for key in ACTUATOR_KEYS:
            atk.z.put(key, encode([HEAD_CMD[len("Device/SubDeviceList/"):], "ClearAll", [[start - 0.6, 0]]]))
        _unmoved(s, start, traced, "wildcard calls and puts")


def decode_body(reply):
    from zenoqi.shared_memory.codec import decode
    try:
        return decode(reply.ok.payload.to_bytes())
    except Exception:
        return None


def test_spoofed_frames_and_poses_are_refused_on_every_key(secure):
    """ACL no-sensors (the concrete key), the services' concrete-key check (wider keys)."""
    cfg, users, _ = secure
    fake = {"cycle": 1, "time": 1.0, "values": {HEAD: 42.0}}
    pose = {"pose": "Belly", "raw": "Belly", "family": "LyingBelly"}
    with session(cfg, "operator", users["operator"]) as s, session(cfg, "operator", users["operator"]) as atk:
        mem, motion = s.service("ALMemory"), s.service("ALMotion")
        seen_head, seen_pose = [], []
        for _ in range(40):
            for key in ("nao/DCM/sensors", "nao/*/sensors", "nao/DCM/*", "nao/**"):
                atk.z.put(key, encode(fake))
            for key in ("nao/ALRobotPose/state", "nao/*/state", "nao/ALRobotPose/*"):
                atk.z.put(key, encode(pose))
            time.sleep(0.003)
            seen_head.append(mem.getData(HEAD))
            seen_pose.append(motion.getFallManagerState()["pose"])
        assert 42.0 not in seen_head, "a spoofed frame reached ALMemory"
        assert "Belly" not in seen_pose, "a spoofed pose reached ALMotion's pre-filter"


SERVICE_GETTERS = {"ALMemory": ("getData", [HEAD]), "DCM": ("getTime", []), "ALRobotPose": ("getPostureFamily", []),
                   "ALMotion": ("getStiffnesses", ["Head"]), "ALRobotPosture": ("getPosture", [])}


@pytest.mark.parametrize("service", sorted(SERVICE_GETTERS))
def test_an_impostor_queryable_is_never_believed(secure, service):
    """ACL be-<Service> (its queryable and replies on its keys); the client's identity check
    (replies only from the session holding the service's identity token, on the concrete key)."""
    cfg, users, _ = secure
    method, args = SERVICE_GETTERS[service]
    with session(cfg, "operator", users["operator"]) as atk, session(cfg, "operator", users["operator"]) as s:
        lie = encode({"ok": "impostor"})
        decls = [atk.z.declare_queryable(f"nao/{service}/rpc/{method}", lambda q: q.reply(q.key_expr, lie)),
                 atk.z.declare_queryable(f"nao/*/rpc/{method}", lambda q: q.reply(q.key_expr, lie)),
                 atk.z.declare_queryable(f"nao/{service}/rpc/*", lambda q: q.reply(f"nao/{service}/rpc/*", lie))]
        tokens = [atk.z.liveliness().declare_token(f"nao/id/{service}/{atk.z.zid()}"),
                  atk.z.liveliness().declare_token(f"nao/id/*/{atk.z.zid()}"),
                  atk.z.liveliness().declare_token(f"nao/alive/{service}")]
        time.sleep(0.3)
        try:
            got = [s.call(service, method, *args) for _ in range(20)]
            assert "impostor" not in got, f"{service}.{method} believed an impostor"
            assert str(atk.z.zid()) not in s.identities.lookup(service)  # its identity tokens went nowhere
            assert s.identities.lookup(service)  # the service's own is there
        finally:
            for d in decls + tokens:
                d.undeclare()


def test_replayed_and_malformed_messages_change_nothing(secure):
    cfg, users, _ = secure
    with session(cfg, "operator", users["operator"]) as s, session(cfg, "operator", users["operator"]) as atk:
        captured = []
        sub = atk.z.declare_subscriber("nao/DCM/actuators", lambda smp: captured.append(smp.payload.to_bytes()))
        motion = s.service("ALMotion")
        start = head_still(s)
        motion.setAngles("HeadYaw", start + 0.3, 0.3)  # ALMotion's own command, which the attacker records
        end = time.monotonic() + 5
        while not captured and time.monotonic() < end:
            time.sleep(0.05)
        assert captured, "the attacker saw ALMotion's command (it may subscribe)"
        motion.setAngles("HeadYaw", start, 0.3)
        start, traced = _watch_head(s)
        for payload in captured:  # replayed: ACL no-actuators (a put by the operator)
            atk.z.put("nao/DCM/actuators", payload)
        for key, junk in (("nao/DCM/rpc/getTime", b"\xc1\xff"), ("nao/ALMemory/insert", b"\x00garbage"),
                          ("nao/ALMotion/rpc/setAngles", encode({"args": ["HeadYaw", float("nan"), 0.5]}))):
            for r in atk.z.get(key, payload=junk, timeout=2.0) if "/rpc/" in key else []:
                assert r.ok is None  # a clear error, never a result
            if "/rpc/" not in key:
                atk.z.put(key, junk)
        sub.undeclare()
        _unmoved(s, start, traced, "replays and malformed messages")
        assert sorted(s.services()) == sorted(SERVICES + ["ALRobotPosture"])  # everyone still up


def test_a_login_is_bound_to_its_password_and_names_no_one_else(secure):
    cfg, users, _ = secure
    for user, password in (("almotion", users["operator"]), ("dcm", users["almotion"]), ("operator", users["dcm"])):
        with pytest.raises(Exception, match="Unable to connect"):
            _settings(cfg, login=(user, password)).open()


# the two attacks below stop or restart a service of the shared stack: they come last, the
# restart the very last


def test_an_operators_heartbeat_on_a_wildcard_does_not_hide_a_wedged_almotion(secure):
    """ALMotion stopped while an operator puts an empty payload every 5 ms on nao/heartbeat/*
    (the ACL's rule names the concrete key; the wildcard passed it, and the DCM took it)."""
    import os
    import signal
    import threading
    cfg, users, _ = secure
    sup = SUPERVISOR["sup"]
    with session(cfg, "operator", users["operator"]) as op:
        events: list = []
        subs = [op.subscribe(op.keys.event(e), lambda k, v: events.append((k, v)))
                for e in (K.EV_COMMANDER_LOST, K.EV_COMMANDER_RETURNED)]
        stop = threading.Event()

        def forge() -> None:
            while not stop.is_set():
                op.z.put("nao/heartbeat/*", b"")
                time.sleep(0.005)
        forger = threading.Thread(target=forge, daemon=True)
        forger.start()
        pid = sup.pids()["ALMotion"]
        os.kill(pid, signal.SIGSTOP)
        try:
            end = time.monotonic() + 5
            while not any(K.EV_COMMANDER_LOST in k for k, _ in events) and time.monotonic() < end:
                time.sleep(0.05)
        finally:
            os.kill(pid, signal.SIGCONT)
            stop.set()
            forger.join(2)
        lost = [v for k, v in events if K.EV_COMMANDER_LOST in k]
        assert lost and lost[0]["why"].startswith("no heartbeat for"), events
        end = time.monotonic() + 10
        while not any(K.EV_COMMANDER_RETURNED in k for k, _ in events) and time.monotonic() < end:
            time.sleep(0.05)
        assert any(K.EV_COMMANDER_RETURNED in k for k, _ in events)
        for sub in subs:
            sub.undeclare()


def test_a_restarted_dcm_takes_its_clock_from_almemory_not_from_an_operator(secure):
    """An operator's queryable over ALMemory's data keys, and its insertData of the DCM's clock,
    while the DCM restarts: the DCM's time goes on from ALMemory's record of its frames."""
    cfg, users, _ = secure
    sup = SUPERVISOR["sup"]
    with session(cfg, "operator", users["operator"]) as op:
        mem = op.service("ALMemory")
        frames_in_memory(op)
        before = mem.getData(K.DCM_TIME)

        def answer(query) -> None:
            key = str(query.key_expr)
            query.reply(key, encode(1_000_000.0 if key.endswith("Time") else 100_000_000))
        rogue = op.z.declare_queryable("nao/*/data/DCM/*", answer)
        try:
            sup.kill("DCM")
            with pytest.raises(ZenoqiError, match="the DCM's clock"):
                mem.insertData(K.DCM_TIME, 1_000_000.0)
            sup.respawn("DCM")
            sup.wait_alive(["DCM"], 60)
            end = time.monotonic() + 20
            while mem.getData(K.DCM_TIME) <= before and time.monotonic() < end:
                time.sleep(0.05)
            after = mem.getData(K.DCM_TIME)
            assert before < after < before + 60, (before, after)
        finally:
            rogue.undeclare()
    # the last test on the shared stack (keep it last): the DCM it respawned ends with the stack
    # here, not as a process the test left behind
    sup.stop()
