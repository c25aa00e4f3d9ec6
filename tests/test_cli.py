"""The zenoqi CLI against a real ALMemory process."""
import json
import subprocess
import sys
import time

import pytest
from conftest import cli

from zenoqi.shared_memory.errors import ZenoqiError


def test_memory_set_get_list(almemory):
    stack, _, _ = almemory
    r = cli("memory", "set", "cli/value", "[1, 2.5]", stack=stack)
    assert r.returncode == 0, r.stderr
    r = cli("--json", "memory", "get", "cli/value", stack=stack)
    assert json.loads(r.stdout) == {"cli/value": [1, 2.5]}
    r = cli("memory", "list", "cli/", stack=stack)
    assert r.stdout.split() == ["cli/value"]


def test_call_and_services(almemory):
    stack, _, _ = almemory
    r = cli("call", "ALMemory", "insertData", "x", "3", stack=stack)
    assert r.returncode == 0, r.stderr
    r = cli("--json", "call", "ALMemory", "getType", "x", stack=stack)
    assert json.loads(r.stdout) == "int"
    r = cli("--json", "services", stack=stack)
    assert json.loads(r.stdout) == {"ALMemory": {}}  # alive, and no cycle to schedule


def test_options_go_before_or_after_the_subcommand(almemory):
    stack, _, _ = almemory
    assert cli("call", "ALMemory", "insertData", "opts/x", "7", stack=stack).returncode == 0
    for args in (
        ["--json", "call", "ALMemory", "getData", "opts/x"],
        ["call", "--json", "ALMemory", "getData", "opts/x"],
        ["call", "ALMemory", "getData", "opts/x", "--json", "--timeout", "3"],
    ):
        r = cli(*args, stack=stack)
        assert r.returncode == 0 and json.loads(r.stdout) == 7, (args, r.stderr)
    r = cli("memory", "get", "opts/x", "--json", stack=stack)  # a nested subcommand too
    assert json.loads(r.stdout) == {"opts/x": 7}


def test_errors_are_readable(almemory):
    stack, _, _ = almemory
    r = cli("memory", "get", "no/such/key", stack=stack)
    assert r.returncode == 1 and "KeyNotFoundError" in r.stderr and "no/such/key" in r.stderr
    r = cli("call", "ALMemory", "frobnicate", stack=stack)
    assert r.returncode == 1 and "no method 'frobnicate'" in r.stderr


def test_watch_prints_changes(almemory):
    stack, s, _ = almemory
    p = subprocess.Popen([sys.executable, "-m", "zenoqi.services.cli", "--stack", str(stack), "--json",
                          "watch", "watched", "--count", "2", "--seconds", "20"],
                         stdout=subprocess.PIPE, text=True)
    m = s.service("ALMemory")
    for _ in range(100):  # until the watcher has registered
        if m.getSubscribers("watched"):
            break
        time.sleep(0.1)
    m.insertData("watched", 1)
    m.insertData("watched", 2)
    out, _ = p.communicate(timeout=20)
    assert [json.loads(ln)["value"] for ln in out.splitlines()] == [1, 2]


def test_a_users_mistakes_get_one_line_and_no_traceback(almemory, tmp_path):
    """As a user would make them, each in a fresh subprocess: the error is one line naming
    the mistake, never a Python traceback."""
    stack, s, _ = almemory
    s.service("ALMemory").insertListData([[f"cli/k{i}", i] for i in range(400)])
    cases = [
        (["--connect", "nonsense", "services"], 2, "'nonsense' is not a Zenoh endpoint"),
        (["--connect", "tcp/127.0.0.1:99999", "services"], 2, "port in 1..65535"),
        (["--timeout", "-1", "services"], 2, "must be a number of seconds above 0"),
        (["--timeout", "soon", "services"], 2, "'soon' is not a number of seconds"),
        (["--connect", "tcp/127.0.0.1:1", "services"], 1, "nothing answered at tcp/127.0.0.1:1"),
        (["call", "ALMotion", "setAngles", "[HeadYaw", "0.1", "0.1"], 2, "argument '[HeadYaw' is not valid YAML"),
        (["--namespace", "a/b", "services"], 2, "bad robot namespace 'a/b': one name, without '/'"),
        (["--user", "u", "--password-file", str(tmp_path / "none"), "services"], 2, "cannot read --password-file"),
        (["watch", "a*", "--seconds", "2"], 1, "invalid key 'a*': '*' may not appear in a key name"),
        (["watch", "k", "--count", "-1"], 2, "--count: must be 0 (no limit) or more, got '-1'"),
        (["watch", "k", "--count", "x"], 2, "--count: 'x' is not a whole number"),
        (["watch", "k", "--seconds", "0"], 2, "--seconds: must be a number of seconds above 0"),
        (["memory", "set", "k", "[1,"], 2, "argument '[1,' is not valid YAML"),
        (["memory", "set", "a*b", "1"], 1, "invalid key 'a*b'"),
        (["memory", "remove", "k"], 2, "invalid choice: 'remove' (choose from 'get', 'list', 'set')"),
        (["call", "ALMemory", "getData"], 1, "ALMemory.getData: argument key: Missing required argument"),
        (["call", "ALMemory", "getData", "k", "extra"], 1, "argument 1: Unexpected positional argument"),
        (["call", "ALMemory", "nope"], 1, "ALMemory has no method 'nope'"),
        (["--json", "call", "ALMemory", "getData", "no/key"], 1, "ALMemory has no key 'no/key'"),
        (["bogus"], 2, "invalid choice: 'bogus'"),
        (["bench", "nosuch"], 2, "invalid choice: 'nosuch'"),
    ]
    for argv, code, said in cases:
        r = cli(*argv, stack=stack)
        assert r.returncode == code and said in r.stderr, (argv, r.returncode, r.stderr)
        assert "Traceback" not in r.stderr, (argv, r.stderr)
    # an unknown service fails within the timeout given, and says which are alive
    t = time.monotonic()
    r = cli("--timeout", "2", "call", "Nope", "x", stack=stack)
    assert r.returncode == 1 and "no live service named 'Nope'" in r.stderr and "ALMemory" in r.stderr
    assert time.monotonic() - t < 2 + 3.0, f"took {time.monotonic() - t:.1f} s on a 2 s timeout"  # interpreter start-up
    # a reader that goes away ends the listing quietly
    for reader in ("head -1", "true"):
        p = subprocess.run(["bash", "-c", f"set -o pipefail; {sys.executable} -m zenoqi.services.cli --stack {stack} "
                            f"memory list cli/ | {reader}"], capture_output=True, text=True, timeout=60)
        assert p.returncode == 0 and "Traceback" not in p.stderr and "BrokenPipe" not in p.stderr, (reader, p.stderr)


def test_info_lists_a_services_methods_with_signatures_as_qicli_does(almemory):
    """Introspection on every service (NAOqi's getMethodList, getMethodHelp, version), and
    ``zenoqi info`` printing it, each run in a fresh subprocess."""
    stack, s, _ = almemory
    mem = s.service("ALMemory")
    assert {"getData", "insertData", "getMethodList", "getMethodHelp", "version"} <= set(mem.getMethodList())
    help_ = mem.getMethodHelp("insertData")
    assert help_["signature"] == "insertData(key: str, value: Any) -> None"
    with pytest.raises(ZenoqiError, match="ALMemory has no method 'nope'"):
        mem.getMethodHelp("nope")
    assert mem.version() == __import__("importlib.metadata").metadata.version("zenoqi")
    listed = cli("info", "ALMemory", stack=stack)
    assert listed.returncode == 0 and "  getData(key: str) -> Any" in listed.stdout, listed.stdout
    assert listed.stdout.startswith("ALMemory (zenoqi ")
    one = cli("info", "ALMemory", "getListData", stack=stack)
    assert one.returncode == 0 and one.stdout.startswith("getListData(keys: list[str])"), one.stdout
    bad = cli("info", "ALMemory", "nope", stack=stack)
    assert bad.returncode == 1 and "ALMemory has no method 'nope'" in bad.stderr and "Traceback" not in bad.stderr
