"""docs/NAOQI_API.md stays true: every method it calls implemented (or partly) is an RPC of
that service, every one it calls missing is not, the counts at its top are its tables', and
every NAOqi-named RPC of the services is on the page."""
import inspect
import re
from pathlib import Path

import pytest

from zenoqi.services.almemory.service import ALMemory
from zenoqi.services.dcm.service import DCM
from zenoqi.services.motion.postures.robot_posture import ALRobotPosture
from zenoqi.services.motion.service import ALMotion

DOC = Path(__file__).resolve().parents[1] / "docs" / "NAOQI_API.md"
#: NAOqi 2.8's method names per module, from its C++ SDK's proxy headers: the page's denominator
SDK = Path(__file__).resolve().parent / "data" / "naoqi28_api.txt"
SERVICES = {"ALMotion": ALMotion, "ALRobotPosture": ALRobotPosture, "ALMemory": ALMemory, "DCM": DCM}
#: client-side NAOqi calls (qi's subscriber object), not RPCs of the service
CLIENT_SIDE = {"ALMemory": {"subscriber", "getDataOnChange"}}


def rpcs(cls) -> set[str]:
    return {n for n, f in inspect.getmembers(cls) if getattr(f, "__zenoqi_rpc__", False)}


def tables() -> dict[str, dict[str, str]]:
    out: dict[str, dict[str, str]] = {}
    service = None
    for line in DOC.read_text().splitlines():
        if m := re.match(r"^## (\w+)", line):
            service = m.group(1) if m.group(1) in SERVICES else None
        elif service and (m := re.match(r"^\| `(\w+)` \| (yes|partly|no) \|", line)):
            assert m.group(1) not in out.setdefault(service, {}), f"{m.group(1)} twice in {service}"
            out[service][m.group(1)] = m.group(2)
    return out


@pytest.mark.parametrize("service", list(SERVICES))
def test_the_page_matches_the_service(service):
    rows, have = tables()[service], rpcs(SERVICES[service]) | CLIENT_SIDE.get(service, set())
    for name, status in rows.items():
        assert (name in have) == (status != "no"), f"{service}.{name} is marked {status!r}"
    counts = re.search(rf"^\| {service} \| (\d+) \| (\d+) \| (\d+) \| (\d+) \|$", DOC.read_text(), re.M)
    got = [sum(s == k for s in rows.values()) for k in ("yes", "partly", "no")] + [len(rows)]
    assert [int(g) for g in counts.groups()] == got, f"the counts of {service} at the top are {got}"


def sdk_names() -> dict[str, set[str]]:
    out: dict[str, set[str]] = {}
    for line in SDK.read_text().splitlines():
        if m := re.match(r"^\[(\w+)[^\]]*\]\s+(.*)", line):
            out.setdefault(m.group(1), set()).update(m.group(2).split())
    return out


def test_the_rows_are_the_sdk_s_names():
    """Each service's table is NAOqi 2.8's SDK names, every one of them and no other (names of
    other versions and zenoqi's own are listed apart, not counted)."""
    sdk, rows = sdk_names(), tables()
    assert set(sdk) == set(SERVICES)
    assert sum(len(v) for v in sdk.values()) == 104 + 32 + 8 + 8
    for service, names in sdk.items():
        assert set(rows[service]) == names, (f"{service}: not rows {sorted(names - set(rows[service]))}, "
                                             f"rows beyond the SDK {sorted(set(rows[service]) - names)}")


def test_every_rpc_is_on_the_page():
    text = DOC.read_text()
    for service, cls in SERVICES.items():
        for name in rpcs(cls):
            assert f"`{name}`" in text, f"{service}.{name} is not on docs/NAOQI_API.md"


def test_at_least_80_percent_of_almotion_is_implemented():
    rows = tables()["ALMotion"]
    assert sum(s == "yes" for s in rows.values()) / len(rows) >= 0.8


@pytest.mark.parametrize("service", list(SERVICES))
def test_what_is_not_served_says_why_as_the_page_does(service):
    """Every "no" row is a name the service refuses with its reason (``not_served``), and
    every name it refuses so is a "no" row: a caller is told why, not only "no method"."""
    rows = tables()[service]
    missing = {n for n, status in rows.items() if status == "no"}
    assert set(getattr(SERVICES[service], "not_served", {})) == missing
