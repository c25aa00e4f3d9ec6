"""Several hosts for real: a router, the four services split over two hosts, a client on a
third (network namespaces on one bridge), and the router restarting under them."""
import json
import sys
import time

import netns
import pytest
from conftest import write_stack

WHY = netns.available()
pytestmark = pytest.mark.skipif(WHY is not None, reason=WHY or "")
PY = sys.executable


def wait_file(path, text, timeout=30.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if path.exists() and text in path.read_text(errors="replace"):
            return
        time.sleep(0.1)
    raise AssertionError(
        f"{text!r} never appeared in {path}: {path.read_text(errors='replace') if path.exists() else '(none)'}"
    )


class Remote:
    """The zenoqi CLI run on the client host, parsing its --json output."""

    def __init__(self, hosts, stack):
        self.hosts, self.stack = hosts, stack

    def __call__(self, *args, ok=True):
        r = self.hosts.run(
            "c", [PY, "-m", "zenoqi.services.cli", "--stack", str(self.stack), "--json", "--timeout", "10", *args]
        )
        if ok and r.returncode != 0:
            raise AssertionError(f"zenoqi {' '.join(args)} failed ({r.returncode}): {r.stderr[-800:]}")
        return json.loads(r.stdout) if r.returncode == 0 else None

    def until(self, pred, *args, timeout=40.0):
        end = time.monotonic() + timeout
        last = None
        while time.monotonic() < end:
            last = self(*args, ok=False)
            if last is not None and pred(last):
                return last
            time.sleep(0.5)
        raise AssertionError(f"zenoqi {' '.join(args)}: condition never met (last {last!r})")


def test_services_on_two_hosts_a_client_on_a_third_and_a_router_restart(tmp_path):
    hosts = netns.Hosts({"r": 1, "a": 2, "b": 3, "c": 4})
    try:
        router = "tcp/10.77.0.1:7447"
        stack = write_stack(tmp_path, ["ALMemory", "DCM", "ALRobotPose", "ALMotion"], clock="wall",
                            overrides={"router": router, "ports": {}, "host": "0.0.0.0"})
        rlog = tmp_path / "router.log"
        cli = [PY, "-m", "zenoqi.services.cli", "--stack", str(stack)]
        r = hosts.popen("r", [*cli, "router"], rlog)
        wait_file(rlog, "router up")
        for host, names in (("a", ["ALMemory", "DCM"]), ("b", ["ALRobotPose", "ALMotion"])):
            (tmp_path / f"run_{host}").mkdir()
            hosts.popen(host, [*cli, "up", "--only", *names, "--log-dir", str(tmp_path / f"logs_{host}")],
                        tmp_path / f"up_{host}.log", env={"ZENOQI_RUN_DIR": str(tmp_path / f"run_{host}")})
        for host in "ab":
            wait_file(tmp_path / f"up_{host}.log", "up: ", timeout=90)
        zq = Remote(hosts, stack)
        # the four processes, and ALRobotPosture answered by the ALMotion one
        assert sorted(zq.until(lambda v: len(v) == 5, "services")) == ["ALMemory", "ALMotion", "ALRobotPose",
                                                                        "ALRobotPosture", "DCM"]
        # a client on host c calls ALMotion on host b, which commands the DCM on host a
        zq("call", "ALMotion", "wakeUp")
        assert zq("call", "ALMotion", "robotIsWakeUp") is True
        angles = zq("call", "ALMotion", "getAngles", "Body", "true")
        assert len(angles) == 26  # Body as NAOqi 2.8 lists it on a V6, RHipYawPitch too
        key = "Device/SubDeviceList/LKneePitch/Hardness/Actuator/Value"
        assert zq("memory", "get", key)[key] == pytest.approx(1.0, abs=0.01)
        before = zq("memory", "get", "DCM/CycleStats/Count")["DCM/CycleStats/Count"]

        # the router goes away and comes back: sessions reconnect, cycles go on
        r.terminate()
        r.wait(10)
        time.sleep(1.0)
        assert zq("services", ok=False) is None  # no router: the CLI says it cannot connect
        rlog2 = tmp_path / "router2.log"
        hosts.popen("r", [*cli, "router"], rlog2)
        wait_file(rlog2, "router up")
        assert len(zq.until(lambda v: len(v) == 5, "services")) == 5
        count = "DCM/CycleStats/Count"
        after = zq.until(lambda v: v.get(count, 0) > before, "memory", "get", count)[count]
        later = zq.until(lambda v: v.get(count, 0) > after, "memory", "get", count)[count]
        assert later > after > before  # published once a second: the DCM cycle kept going
        assert zq("call", "ALMotion", "robotIsWakeUp") is True
        # with the router gone, the DCM (host a) lost its commander (ALMotion, host b): its
        # watchdog crouched the robot, and has the commander back now
        assert zq.until(lambda v: v["commander"] == "commanded", "call", "DCM", "getStatus")["commander"] == "commanded"
        pose = zq.until(lambda v: v.get("robotPose") == "Crouch", "memory", "get", "robotPose")
        assert pose["robotPose"] == "Crouch"  # ALRobotPose (host b) still reads the DCM's frames (host a)
    finally:
        hosts.close()
