"""The DCM's watchdog (services/dcm/watchdog.py) and the lockstep's dead participants."""
import threading
import time

import pytest
from pydantic import ValidationError

from zenoqi.robot_sim.description.geometry import trunk_tilt
from zenoqi.robot_sim.description.postures import lying_pose
from zenoqi.services.dcm.watchdog import COMMANDED, LIMP, LOST, NONE, Watchdog, WatchdogConfig
from zenoqi.services.motion.fall_manager.start import judge_start
from zenoqi.services.runtime.lockstep import LockstepClock


def test_nothing_is_taken_over_before_a_commander_was_seen():
    w = Watchdog(WatchdogConfig())
    assert w.update(0.0, False, 1.2, 1.0) is None and w.state == NONE


def test_a_lost_commander_is_said_once_then_the_tipping_robot_goes_limp_and_control_returns():
    w = Watchdog(WatchdogConfig(tilt_limit_rad=0.6))
    assert w.update(0.0, True, 0.0, 1.0) is None and w.state == COMMANDED
    assert w.update(10.0, False, 0.1, 1.0) == "lost" and w.state == LOST and w.lost_at_ms == 10.0
    assert w.update(20.0, False, 0.5, 0.6) is None  # leaning, not tipping yet
    assert w.update(30.0, False, 0.7, 0.6) == "limp" and w.state == LIMP
    assert w.update(40.0, False, 1.5, 0.0) is None  # once
    assert w.update(50.0, True, 1.5, 0.0) == "returned" and w.state == COMMANDED
    assert w.lost_count == 1


def test_a_limp_robot_losing_its_commander_is_said_but_left_limp():
    w = Watchdog(WatchdogConfig())
    w.update(0.0, True, 0.0, 0.0)
    assert w.update(10.0, False, 0.0, 0.05) == "lost" and w.state == LIMP
    assert w.update(20.0, False, 1.4, 0.0) is None


def test_disabled_watchdog_does_nothing():
    w = Watchdog(WatchdogConfig(enabled=False))
    w.update(0.0, True, 0.0, 1.0)
    assert w.update(10.0, False, 1.0, 1.0) is None


@pytest.mark.parametrize("bad", [{"action": "sit"}, {"tilt_limit_rad": 2.0}, {"leg_stiffness": 1.5},
                                 {"move_s": 0}, {"commandr": "ALMotion"}])
def test_bad_watchdog_config_names_the_field(bad):
    with pytest.raises(ValidationError, match=next(iter(bad))):
        WatchdogConfig(**bad)


def test_trunk_tilt_and_lying_pose():
    assert trunk_tilt(0.0, 0.0) == 0.0
    assert trunk_tilt(0.3, 0.0) == pytest.approx(0.3) and trunk_tilt(0.0, -0.4) == pytest.approx(0.4)
    assert lying_pose(0.0, -1.5) == "Back" and lying_pose(0.1, 1.4) == "Belly"
    assert lying_pose(-1.85, -0.59) == "Back"  # on its side, rolled back
    assert lying_pose(0.2, 0.3) is None and lying_pose(0.0, 0.8) is None
    assert lying_pose(-1.54, -0.28) == "Left" and lying_pose(1.54, -0.28) == "Right"  # on a side
    assert lying_pose(-0.6, 0.1) is None  # leaning, not lying


@pytest.mark.parametrize("pose,tilt,waited,verdict", [
    ("Back", 1.5, 0, "Fallen"), ("Belly", 1.5, 0, "Fallen"), ("Left", 1.3, 0, "Fallen"),
    ("Unknown", 1.3, 0, "Fallen"), ("Stand", 0.02, 0, "Monitoring"), ("Sit", 0.3, 0, "Monitoring"),
    ("Crouch", 0.1, 0, "Monitoring"), (None, 0.05, 100, None), (None, 0.05, 1000, "Monitoring"),
    (None, 1.4, 0, "Fallen")])
def test_a_started_fall_manager_judges_the_robot_it_finds(pose, tilt, waited, verdict):
    assert judge_start(pose, tilt, waited, 1000.0) == verdict


def test_the_lockstep_does_not_wait_for_a_dead_participant_and_waits_again_once_it_is_back():
    clock = LockstepClock(["ALMotion", "ALRobotPose"], ack_timeout=5.0)
    clock.published(0)
    clock.on_ack("ALRobotPose", 0)
    assert clock.waiting_for() == ["ALMotion"]
    t = threading.Timer(0.05, clock.set_alive, ("ALMotion", False))
    t.start()
    t0 = time.monotonic()
    clock.sleep_until(0.01)
    assert time.monotonic() - t0 < 1.0 and clock.timeouts == 0
    clock.published(1)
    clock.on_ack("ALRobotPose", 1)
    assert clock.waiting_for() == []
    clock.set_alive("ALMotion", True)
    assert clock.waiting_for() == ["ALMotion"]
    clock.set_alive("Stranger", False)  # not a participant: ignored
    assert clock.gone == set()
