"""The suite's housekeeping, as a pytest plugin (conftest.py loads it):

- **Nothing left behind.** Every process a test (or a module's fixtures) started and did not
  end is ended when the test (or the module) is over, however it failed: SIGTERM, then SIGKILL
  after 5 s. The summary names what had to be ended, so a leak is seen and mended at its test.
- **A busy machine on demand.** ``pytest --load N`` runs N CPU-bound processes beside the
  suite, at normal priority, for the whole session: the way to check that a test holds on a
  machine that is doing other work.
- **Where the time goes.** At the end, one line per slow part: each test file that took 20 s or
  more, and the parts a test names itself with :func:`record_part` (the image build, the browser).
"""
from __future__ import annotations

import os
import signal
import time
from collections import defaultdict
from pathlib import Path

import pytest

SLOW_FILE_S = 20.0
_parts: list[tuple[str, float]] = []           # (what, seconds), as the tests recorded them
_file_s: dict[str, float] = defaultdict(float)  # test file -> seconds of setup, call and teardown
_file_n: dict[str, int] = defaultdict(int)
_ended: list[str] = []                          # "<where>: pid comm" of the processes ended for a test


def _adopt_orphans() -> None:
    """Make this process the subreaper of its descendants: a process whose parent dies (podman
    compose's ``podman wait`` when compose is killed at its timeout, a double-forked helper)
    is adopted here instead of by init, so the reaper below still finds it."""
    import ctypes
    PR_SET_CHILD_SUBREAPER = 36
    try:
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0)
    except (OSError, AttributeError):
        pass  # not Linux: orphans go to init, as before


_adopt_orphans()


def record_part(what: str, seconds: float) -> None:
    """Name a slow part of the run (``what``) for the closing summary."""
    _parts.append((what, seconds))


def descendants(root: int | None = None) -> dict[int, str]:
    """The live (not zombie) processes below ``root`` (this process): pid -> command name."""
    root = os.getpid() if root is None else root
    children: dict[int, list[tuple[int, str]]] = defaultdict(list)
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            stat = Path(f"/proc/{entry}/stat").read_text()
        except OSError:
            continue
        comm = stat[stat.index("(") + 1:stat.rindex(")")]
        state, ppid = stat[stat.rindex(")") + 2:].split()[:2]
        if state != "Z":
            children[int(ppid)].append((int(entry), comm))
    out: dict[int, str] = {}
    todo = [root]
    while todo:
        for pid, comm in children.get(todo.pop(), []):
            out[pid] = comm
            todo.append(pid)
    return out


def end_processes(pids: dict[int, str], grace_s: float = 5.0) -> None:
    """SIGTERM ``pids``, then SIGKILL those still alive after ``grace_s``."""
    for sig, wait_s in ((signal.SIGTERM, grace_s), (signal.SIGKILL, 1.0)):
        for pid in pids:
            try:
                os.kill(pid, sig)
            except ProcessLookupError:
                pass
        end = time.monotonic() + wait_s
        while time.monotonic() < end and any(p in descendants() for p in pids):
            time.sleep(0.05)
        pids = {p: c for p, c in pids.items() if p in descendants()}
        if not pids:
            return


#: helpers that live as long as pytest itself, by design (multiprocessing's, started by the
#: first test that spawns a process): not a test's leftovers
KEPT = ("multiprocessing.resource_tracker", "multiprocessing.forkserver")


def _kept(pid: int) -> bool:
    try:
        cmd = Path(f"/proc/{pid}/cmdline").read_bytes().decode(errors="replace")
    except OSError:
        return False
    return any(k in cmd for k in KEPT)


def _reap(where: str, before: dict[int, str]) -> None:
    # a process still on its way out gets a moment to end by itself
    end = time.monotonic() + 2.0
    while (left := {p: c for p, c in descendants().items() if p not in before and not _kept(p)}) \
            and time.monotonic() < end:
        time.sleep(0.05)
    if left:
        _ended.extend(f"{where}: {pid} {comm}" for pid, comm in sorted(left.items()))
        end_processes(left)


@pytest.fixture(autouse=True, scope="module")
def _module_leaves_no_process(request):
    before = descendants()
    yield
    _reap(request.node.nodeid, before)


@pytest.fixture(autouse=True)
def _test_leaves_no_process(request):
    before = descendants()
    yield
    _reap(request.node.nodeid, before)


def pytest_addoption(parser):
    parser.addoption("--load", type=int, default=0, metavar="N",
                     help="run N CPU-bound processes beside the suite (a busy machine)")


_load: list = []


def pytest_sessionstart(session):
    import subprocess
    import sys
    n = session.config.getoption("--load")
    for _ in range(n):
        _load.append(subprocess.Popen([sys.executable, "-c", "while True: pass"]))
    if n:
        session.config.pluginmanager.get_plugin("terminalreporter").write_line(
            f"housekeeping: {n} CPU-bound processes run beside the suite (--load {n})")


def pytest_sessionfinish(session):
    for p in _load:
        p.kill()
        p.wait()


def pytest_runtest_logreport(report):
    path = report.nodeid.split("::")[0]
    _file_s[path] += report.duration
    if report.when == "call":
        _file_n[path] += 1


def pytest_terminal_summary(terminalreporter):
    tr = terminalreporter
    slow = sorted(((s, f) for f, s in _file_s.items() if s >= SLOW_FILE_S), reverse=True)
    if slow or _parts:
        tr.section("where the time went")
        for what, s in _parts:
            tr.write_line(f"{what}: {s:.0f} s")
        for s, f in slow:
            tr.write_line(f"{f}: {_file_n[f]} tests in {s:.0f} s")
        tr.write_line(f"all {sum(_file_n.values())} tests: {sum(_file_s.values()) / 60:.1f} min")
    if _ended:
        tr.section("processes a test left running (ended by the suite)")
        for line in _ended:
            tr.write_line(line)
