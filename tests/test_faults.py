"""injectFault's parameters (services/dcm/faults.py): checked at the boundary, pure and
through the DCM as a process; fault injection exists only where the configuration says so."""
from __future__ import annotations

import math
import time

import pytest
from conftest import running_stack

from zenoqi import connect
from zenoqi.services.dcm.faults import FAULTS, fault_params
from zenoqi.shared_memory.errors import BadArgumentsError


def test_defaults_fill_in_and_good_values_pass():
    assert fault_params("push", {"direction": 90, "impulse": 3}) == {
        "direction": 90.0,
        "impulse": 3.0,
        "duration": 0.05,
    }
    assert fault_params("fsr_dropout", {"foot": "LFoot"}) == {"foot": "LFoot"}
    assert fault_params("clear", None) == {}
    assert fault_params("hold", {"lift": 0.1}) == {"on": True, "lift": 0.1}
    assert fault_params("posture", {"name": "StandInit"})["settle"] == 1.0


@pytest.mark.parametrize(
    "kind, params, said",
    [
        (
            "push",
            {"direction": math.nan, "impulse": 3.0},
            r"push\): direction must be a number in \[-360, 360\], got nan",
        ),
        ("push", {"direction": 0.0, "impulse": math.inf}, r"impulse must be a number in \[0, 50\], got inf"),
        ("push", {"direction": 0.0, "impulse": "x"}, r"impulse must be a number .*got 'x' \(str\)"),
        ("push", {}, r"missing parameter 'direction'"),
        (
            "push",
            {"direction": 0, "impulse": 1, "force": 2},
            r"unknown parameter 'force'; it takes direction, impulse, duration",
        ),
        ("encoder", {"joint": "LKneePitch", "amount": math.nan}, r"amount must be a number in \[-1, 1\], got nan"),
        ("encoder", {"joint": "Knee", "amount": 0.1}, r"joint must be one of HeadYaw"),
        ("inertial_spike", {"sensor": "AngleY", "value": math.nan}, r"value must be a number"),
        ("inertial_spike", {"sensor": "AngleY", "cycles": 2.5}, r"cycles must be an integer in \[1, 10000\], got 2.5"),
        ("drop_frames", {"count": True}, r"count must be an integer .*got True \(bool\)"),
        ("hold", {"on": "yes"}, r"on must be true or false, got 'yes' \(str\)"),
        ("posture", {"name": "Upside"}, r"name must be one of StandInit"),
        ("posture", {"name": "StandInit", "settle": -1}, r"settle must be a number in \[0, 10\]"),
        ("teleport", {}, r"unknown fault 'teleport'; the faults are clear, fsr_dropout"),
        ("push", [0, 3], r"params must be a map"),
    ],
)
def test_every_bad_parameter_is_refused_by_name(kind, params, said):
    with pytest.raises(BadArgumentsError, match=said):
        fault_params(kind, params)


def test_every_fault_is_listed_with_its_parameters():
    assert set(FAULTS) == {"clear", "fsr_dropout", "inertial_spike", "drop_frames", "late_frame",
                           "push", "encoder", "hold", "posture"}


def test_through_the_dcm_nan_never_reaches_the_simulator_and_the_switch_turns_faults_off(tmp_path):
    with running_stack(tmp_path, ["ALMemory", "DCM"], clock="sim") as (cfg, _sup):
        with connect(f"tcp/127.0.0.1:{cfg.ports['ALMemory']}") as s:
            dcm, mem = s.service("DCM"), s.service("ALMemory")
            knee_key = "Device/SubDeviceList/LKneePitch/Position/Sensor/Value"
            end = time.monotonic() + 30
            while knee_key not in mem.getDataList("LKneePitch") and time.monotonic() < end:
                time.sleep(0.05)  # ALMemory's first frame (a busy machine takes its time)
            before = mem.getData(knee_key)
            for kind, params in (("push", {"direction": math.nan, "impulse": 3.0}),
                                 ("encoder", {"joint": "LKneePitch", "mode": "drift", "amount": math.nan}),
                                 ("inertial_spike", {"sensor": "AngleY", "value": math.nan})):
                with pytest.raises(BadArgumentsError, match="got nan"):
                    dcm.injectFault(kind, params)
            t = dcm.getTime()
            while dcm.getTime() < t + 300:  # 0.3 s of DCM time
                time.sleep(0.02)
            knee = mem.getData("Device/SubDeviceList/LKneePitch/Position/Sensor/Value")
            assert math.isfinite(knee) and abs(knee - before) < 0.05  # the robot where it was
            assert dcm.getStatus()["status"] == "ok"
    off = tmp_path / "off"
    off.mkdir()
    with running_stack(off, ["ALMemory", "DCM"], clock="sim",
                       service_configs={"DCM": {"fault_injection": False}}) as (cfg, _sup):
        with connect(f"tcp/127.0.0.1:{cfg.ports['ALMemory']}") as s:
            with pytest.raises(BadArgumentsError, match=r"fault injection is off in this DCM's configuration"):
                s.service("DCM").injectFault("push", {"direction": 0.0, "impulse": 3.0})
