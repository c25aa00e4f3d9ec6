"""``zenoqi``: the command line for a running stack.

    zenoqi memory get KEY...          zenoqi memory list [SUBSTRING]
    zenoqi memory set KEY VALUE       zenoqi watch KEY_OR_EVENT
    zenoqi call SERVICE METHOD ARGS   zenoqi services
    zenoqi info SERVICE [METHOD]      (qicli's info: methods, signatures, help)
    zenoqi up [--stack FILE]          zenoqi down
    zenoqi init DIR                   (an editable copy of the shipped configuration)

Values and arguments are read as YAML scalars or flow collections (``1``, ``0.5``, ``true``,
``[1, 2]``, ``{a: 1}``); anything else is a string. ``--json`` prints machine-readable output.
"""
from __future__ import annotations

import argparse
import json
import logging
import os
import signal
import sys
import threading
import time
from pathlib import Path
from typing import Any

import yaml

from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import ZenoqiError

from .runtime.config import ConfigError, StackConfig, load_model, resolve_file


class UsageError(Exception):
    """A mistake in the command line: said in one line, exit 2, no traceback."""


def parse_value(text: str) -> Any:
    try:
        return yaml.safe_load(text) if text.strip() else text
    except yaml.YAMLError as exc:
        first = str(exc).splitlines()[0]
        raise UsageError(f"argument {text!r} is not valid YAML ({first}); quote a string that holds "
                         f"YAML's special characters") from None


def positive_seconds(text: str) -> float:
    """``--timeout``: a finite number of seconds above 0."""
    import math
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not math.isfinite(v) or v <= 0:
        raise argparse.ArgumentTypeError(f"must be a number of seconds above 0, got {text!r}")
    return v


def namespace(text: str) -> str:
    """``--namespace``: a robot's namespace, as the key layout takes it."""
    from zenoqi.shared_memory.zconf import Keys
    try:
        return Keys(text).ns
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"{exc}: one name, without '/', spaces or wildcards") from None


def count_of(text: str) -> int:
    """``--count``: a whole number >= 0 (0: no limit)."""
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if v < 0:
        raise argparse.ArgumentTypeError(f"must be 0 (no limit) or more, got {text!r}")
    return v


#: Zenoh's endpoint form: protocol/address (``tcp/192.168.1.12:7447``, ``tls/robot.local:7447``)
ENDPOINT_PROTOCOLS = ("tcp", "udp", "tls", "quic", "ws", "unixsock-stream", "unixpipe", "serial", "vsock")


def endpoint(text: str) -> str:
    proto, sep, addr = text.partition("/")
    if not sep or proto not in ENDPOINT_PROTOCOLS or not addr:
        raise argparse.ArgumentTypeError(f"{text!r} is not a Zenoh endpoint: protocol/address, e.g. "
                                         f"tcp/192.168.1.12:7447 (protocols: {', '.join(ENDPOINT_PROTOCOLS)})")
    if proto in ("tcp", "udp", "tls", "quic", "ws"):
        host, colon, port = addr.rpartition(":")
        if not colon or not host or not port.isdigit() or not 0 < int(port) < 65536:
            raise argparse.ArgumentTypeError(f"{text!r}: the address must be host:port with a port in 1..65535")
    return text


def _jsonable(v: Any) -> Any:
    if isinstance(v, bytes):
        return {"binary": v.hex()}
    if isinstance(v, dict):
        return {str(k): _jsonable(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_jsonable(x) for x in v]
    return v


def _show(args: argparse.Namespace, value: Any, human: str | None = None) -> None:
    if args.json:
        print(json.dumps(_jsonable(value)))
    else:
        print(human if human is not None else _fmt(value))


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, (list, dict)):
        return json.dumps(_jsonable(v))
    return str(v)


def session_for(args: argparse.Namespace):
    from zenoqi.shared_memory.client import Session
    stack = _stack(args)
    password = None
    if args.password_file:
        try:
            password = Path(args.password_file).read_text().strip()
        except OSError as exc:
            raise UsageError(f"cannot read --password-file {args.password_file}: {exc.strerror or exc}") from None
    settings = stack.client_zenoh(args.user, password) if args.user else stack.client_zenoh()
    if args.connect:
        settings = settings.model_copy(update={"connect": [args.connect]})
    where = ", ".join(settings.connect) or "(no endpoint)"
    try:
        z = settings.open()
    except Exception as exc:  # Zenoh's own error for an endpoint it cannot open
        raise UsageError(f"cannot open a Zenoh session to {where}: {exc}") from None
    # a session that reached nothing is not an empty robot: said, and a non-zero exit
    end = time.monotonic() + min(args.timeout, 3.0)
    while not (list(z.info.routers_zid()) or list(z.info.peers_zid())):
        if time.monotonic() > end:
            z.close()
            raise Unreachable(f"nothing answered at {where} within {min(args.timeout, 3.0):.1f} s: "
                              f"is the stack up, and is that its address?")
        time.sleep(0.02)
    return Session(z, namespace=args.namespace or stack.namespace, timeout=args.timeout)


class Unreachable(Exception):
    """No router or peer could be reached at the endpoint given."""


def _stack(args: argparse.Namespace) -> StackConfig:
    return load_model(resolve_file(args.stack, "stack.yaml"), StackConfig)


# -- commands ---------------------------------------------------------------------------
def cmd_memory(args: argparse.Namespace) -> int:
    with session_for(args) as s:
        mem = s.service("ALMemory")
        if args.op == "get":
            values = mem.getListData(args.keys)
            if args.json:
                print(json.dumps(_jsonable(dict(zip(args.keys, values)))))
            else:
                for k, v in zip(args.keys, values):
                    print(f"{k} = {_fmt(v)}" if len(args.keys) > 1 else _fmt(v))
        elif args.op == "list":
            keys = mem.getDataList(args.substring or "")
            _show(args, keys, "\n".join(keys))
        elif args.op == "set":
            value = parse_value(args.value)
            mem.insertData(args.key, value)
            _show(args, {"key": args.key, "value": value}, f"{args.key} = {_fmt(value)}")
    return 0


def cmd_watch(args: argparse.Namespace) -> int:
    done = threading.Event()
    count = [0]
    with session_for(args) as s:
        mem = s.service("ALMemory")

        def on_change(key: str, value: Any, _msg: str) -> None:
            count[0] += 1
            if args.json:
                print(json.dumps({"key": key, "value": _jsonable(value), "time": time.time()}), flush=True)
            else:
                print(f"{time.strftime('%H:%M:%S')} {key} = {_fmt(value)}", flush=True)
            if args.count and count[0] >= args.count:
                done.set()

        mem.subscribeToEvent(args.key, on_change)
        signal.signal(signal.SIGINT, lambda *_: done.set())
        signal.signal(signal.SIGTERM, lambda *_: done.set())
        done.wait(args.seconds)
    return 0


def cmd_info(args: argparse.Namespace) -> int:
    """As qicli's info: a service's methods with their signatures, or one method's help."""
    with session_for(args) as s:
        if args.method:
            help_ = s.call(args.service, "getMethodHelp", args.method)
            _show(args, help_, f"{help_['signature']}\n\n{help_['doc']}".rstrip())
            return 0
        names = s.call(args.service, "getMethodList")
        helps = [s.call(args.service, "getMethodHelp", n) for n in names]
        version = s.call(args.service, "version")
        text = "\n".join([f"{args.service} (zenoqi {version}), {len(names)} methods:"]
                         + [f"  {h['signature']}" for h in helps])
        _show(args, {"service": args.service, "version": version, "methods": helps}, text)
    return 0


def cmd_call(args: argparse.Namespace) -> int:
    with session_for(args) as s:
        result = s.call(args.service, args.method, *[parse_value(a) for a in args.args])
        _show(args, result)
    return 0


SCHED_KEYS = ("SchedPolicy", "SchedPriority", "MemoryLocked", "Cpu", "RealtimeRefused", "FramesRefused", "Stalled",
              "LastFrameRefusal")


def cmd_services(args: argparse.Namespace) -> int:
    """The live services and how each one's cycle is scheduled (its CycleStats keys)."""
    with session_for(args) as s:
        names = s.services()
        sched: dict[str, dict] = {n: {} for n in names}
        if "ALMemory" in names:
            keys = [K.cycle_stats(n, k) for n in names for k in SCHED_KEYS]
            have = set(s.call("ALMemory", "getDataList", f"/{K.CYCLE_STATS}/"))
            wanted = [k for k in keys if k in have]
            for k, v in zip(wanted, s.call("ALMemory", "getListData", wanted) if wanted else []):
                sched[k.split("/")[0]][k.rsplit("/", 1)[1]] = v
        lines = []
        for n in names:
            d = sched[n]
            if not d:
                lines.append(f"{n:14s} (no cycle)" if n == "ALMemory" else f"{n:14s} (no cycle statistics yet)")
                continue
            how = f"{d.get('SchedPolicy', '?')} {d.get('SchedPriority', 0)}"
            how += ", memory locked" if d.get("MemoryLocked") else ""
            how += f", cpu {d['Cpu']}" if d.get("Cpu", -1) >= 0 else ""
            how += f" (refused: {d['RealtimeRefused']})" if d.get("RealtimeRefused") else ""
            if d.get("Stalled"):  # its cycle stopped while frames came (said, and recovered under the sim clock)
                how += f"; CYCLE STALLED: {d['Stalled']}"
            if d.get("FramesRefused"):  # forged or broken frames it would not believe
                how += f"; {d['FramesRefused']} sensor frames refused (last: {d.get('LastFrameRefusal', '?')})"
            lines.append(f"{n:14s} {how}")
        _show(args, sched, "\n".join(lines) if names else "(no service alive)")
    return 0


def cmd_up(args: argparse.Namespace) -> int:
    from .runtime.launcher import Supervisor, pid_file
    stack_path = resolve_file(args.stack, "stack.yaml")
    sup = Supervisor(stack_path, names=args.only or None, log_dir=args.log_dir)
    print("config: " + ", ".join(map(str, sup.config_files())), flush=True)
    pf = pid_file(sup.stack.namespace)
    if pf.exists():
        try:
            os.kill(int(pf.read_text()), 0)
            print(f"a stack for {sup.stack.namespace!r} is already up (pid {pf.read_text().strip()}); "
                  "run 'zenoqi down' first", file=sys.stderr)
            return 1
        except (ProcessLookupError, ValueError):
            pf.unlink()
    stop = threading.Event()
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    pf.write_text(str(os.getpid()))
    try:
        sup.start(wait_timeout=args.timeout_start)
        print(f"up: {', '.join(sup.names)} (logs in {args.log_dir}); 'zenoqi down' or Ctrl-C stops", flush=True)
        stop.wait()
    finally:
        codes = sup.stop()
        pf.unlink(missing_ok=True)
        print("down: " + ", ".join(f"{n} ({c})" for n, c in codes.items()), flush=True)
    return 0


def cmd_down(args: argparse.Namespace) -> int:
    from .runtime.launcher import pid_file
    stack = _stack(args)
    pf = pid_file(stack.namespace)
    if not pf.exists():
        print(f"no stack is up for {stack.namespace!r} ({pf} not found)", file=sys.stderr)
        return 1
    pid = int(pf.read_text())
    try:
        os.kill(pid, signal.SIGTERM)
    except ProcessLookupError:
        pf.unlink(missing_ok=True)
        print("the launcher was already gone", file=sys.stderr)
        return 1
    for _ in range(300):
        if not pf.exists():
            print("down")
            return 0
        time.sleep(0.1)
    print(f"launcher {pid} did not stop in 30 s", file=sys.stderr)
    return 1


def cmd_init(args: argparse.Namespace) -> int:
    """An editable copy of the configuration zenoqi ships (stack, services, posture references):
    the way to make a robot's own; ``--stack DIR/stack.yaml`` (or ``ZENOQI_CONFIG_DIR=DIR``) uses it."""
    import shutil

    from zenoqi import CONFIGS
    dest = Path(args.dir)
    shipped = sorted(CONFIGS.glob("*.yaml"))
    there = [f.name for f in shipped if (dest / f.name).exists()]
    if there and not args.force:
        raise UsageError(f"{dest} already holds {', '.join(there)}: give --force to overwrite them")
    try:
        dest.mkdir(parents=True, exist_ok=True)
        for f in shipped:
            shutil.copyfile(f, dest / f.name)
    except OSError as exc:
        raise UsageError(f"cannot write the configuration to {dest}: {exc.strerror or exc}") from None
    print(f"wrote {len(shipped)} files to {dest.resolve()}: {', '.join(f.name for f in shipped)}\n"
          f"edit them, then: zenoqi --stack {dest / 'stack.yaml'} up")
    return 0


def cmd_router(args: argparse.Namespace) -> int:
    from .runtime.router import run
    try:
        return run(_stack(args), args.listen)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


def cmd_compose(args: argparse.Namespace) -> int:
    import yaml

    from .runtime.compose import render
    header = "# Generated by `zenoqi compose` from configs/stack.compose.yaml: edit that, then regenerate.\n"
    compose = render(resolve_file(args.compose_stack, "stack.compose.yaml"))
    print(header + yaml.safe_dump(compose, sort_keys=False), end="")
    return 0


def _common(p: argparse.ArgumentParser, suppress: bool = False) -> None:
    """The options every command takes; ``suppress``: no defaults (a subcommand's copy, so
    that an option given after the subcommand wins and one not given leaves the main one)."""
    d = (lambda v: argparse.SUPPRESS) if suppress else (lambda v: v)
    p.add_argument("--stack", default=d(None),
                   help="stack config (default: $ZENOQI_CONFIG_DIR's stack.yaml, else the shipped one)")
    p.add_argument(
        "--connect", type=endpoint, default=d(None), help="Zenoh endpoint of the robot, e.g. tcp/192.168.1.12:7447"
    )
    p.add_argument("--namespace", type=namespace, default=d(None), help="robot namespace (default from the stack file)")
    p.add_argument("--timeout", type=positive_seconds, default=d(5.0), help="seconds to wait for a reply")
    p.add_argument("--json", action="store_true", default=d(False), help="machine-readable output")
    p.add_argument("--user", default=d(None), help="log in as this user (a stack with security)")
    p.add_argument("--password-file", default=d(None), help="file holding the password of --user")


def _common_everywhere(p: argparse.ArgumentParser) -> None:
    """Give every subcommand (nested ones too) the common options, as git and qicli users
    expect: ``zenoqi call --json DCM getTime`` as well as ``zenoqi --json call DCM getTime``."""
    for action in p._actions:
        if isinstance(action, argparse._SubParsersAction):
            for child in set(action.choices.values()):
                try:
                    _common(child, suppress=True)
                except argparse.ArgumentError:
                    pass  # a command with an option of that name of its own keeps it
                _common_everywhere(child)


def build_parser() -> argparse.ArgumentParser:
    import zenoqi
    p = argparse.ArgumentParser(prog="zenoqi", description="NAOqi's programming model over Zenoh.")
    p.add_argument("--version", action="version", version=f"zenoqi {zenoqi.__version__}")
    _common(p)
    sub = p.add_subparsers(dest="command", required=True)

    m = sub.add_parser("memory", help="read and write ALMemory")
    msub = m.add_subparsers(dest="op", required=True)
    g = msub.add_parser("get", help="values of keys")
    g.add_argument("keys", nargs="+")
    ls = msub.add_parser("list", help="keys containing a substring")
    ls.add_argument("substring", nargs="?")
    st = msub.add_parser("set", help="insert a value")
    st.add_argument("key")
    st.add_argument("value")
    m.set_defaults(func=cmd_memory)

    w = sub.add_parser("watch", help="print a key's changes or an event's occurrences")
    w.add_argument("key")
    w.add_argument("--count", type=count_of, default=0, help="stop after N updates")
    w.add_argument("--seconds", type=positive_seconds, default=None, help="stop after S seconds")
    w.set_defaults(func=cmd_watch)

    i = sub.add_parser("info", help="a service's methods with their signatures (as qicli info), or one's help")
    i.add_argument("service")
    i.add_argument("method", nargs="?")
    i.set_defaults(func=cmd_info)

    c = sub.add_parser("call", help="call a service method")
    c.add_argument("service")
    c.add_argument("method")
    c.add_argument("args", nargs="*")
    c.set_defaults(func=cmd_call)

    sv = sub.add_parser("services", help="services that are alive")
    sv.set_defaults(func=cmd_services)

    up = sub.add_parser("up", help="start the configured services, supervised")
    up.add_argument("--only", nargs="*", help="start only these services")
    up.add_argument("--log-dir", default="out/logs")
    up.add_argument("--timeout-start", type=float, default=60.0)
    up.set_defaults(func=cmd_up)
    dn = sub.add_parser("down", help="stop a stack started with 'zenoqi up'")
    dn.set_defaults(func=cmd_down)
    ini = sub.add_parser("init", help="write an editable copy of the shipped configuration to DIR")
    ini.add_argument("dir")
    ini.add_argument("--force", action="store_true", help="overwrite the files DIR holds")
    ini.set_defaults(func=cmd_init)
    rt = sub.add_parser("router", help="run a Zenoh router for a stack over several hosts")
    rt.add_argument("--listen", nargs="*", help="endpoints (default: all interfaces at the stack's router port)")
    rt.set_defaults(func=cmd_router)
    cp = sub.add_parser("compose", help="print docker/compose.yaml for a stack with a router")
    cp.add_argument("compose_stack", nargs="?", help="stack file (default configs/stack.compose.yaml)")
    cp.set_defaults(func=cmd_compose)

    _extend(sub)
    _common_everywhere(p)
    return p


def _extend(sub: argparse._SubParsersAction) -> None:
    """Commands of the other packages (simulator, benchmarks) register here when present."""
    import importlib
    import importlib.util
    for mod in ("zenoqi.robot_sim.cli", "zenoqi.services.bench", "zenoqi.services.view.cli"):
        if importlib.util.find_spec(mod) is not None:
            importlib.import_module(mod).register(sub)


def main(argv: list[str] | None = None) -> int:
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    args = build_parser().parse_args(argv)
    try:
        code = args.func(args)
        sys.stdout.flush()  # here, where a closed pipe is caught, not at the interpreter's exit
        return code
    except ZenoqiError as exc:
        print(f"error: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 1
    except ConfigError as exc:
        print(f"error: bad config: {exc}", file=sys.stderr)
        return 2
    except (UsageError, Unreachable) as exc:  # a mistake in the command line: 2; nothing there: 1
        print(f"error: {exc}", file=sys.stderr)
        return 2 if isinstance(exc, UsageError) else 1
    except BrokenPipeError:
        # the reader went away (`zenoqi memory list | head -1`): end quietly, as Unix tools do;
        # stdout is pointed at /dev/null so that the interpreter's final flush says nothing
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
