"""The fall manager through the real processes: ALMemory, DCM (MuJoCo), ALRobotPose, ALMotion.

Each case resets the simulated robot to StandInit, waits for the fall manager to re-arm,
wakes the robot with ALMotion and then pushes it (or holds it, or loses a foot's FSRs).
Impact is read from the simulator's ground truth, which only the test sees.
"""
import math
import threading
import time

import pytest
from conftest import write_stack

from zenoqi.services.runtime.config import StackConfig, load_model
from zenoqi.services.runtime.launcher import Supervisor
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.errors import BadArgumentsError, MotionRefused

FEET_BODIES = {"LAnkleRoll", "RAnkleRoll"}


class Rig:
    def __init__(self, tmp):
        self.path = write_stack(tmp, ["ALMemory", "DCM", "ALRobotPose", "ALMotion"],
                                service_configs={"DCM": {"publish_truth": True}})
        self.sup = Supervisor(self.path, log_dir=tmp / "logs", restart=False)
        self.sup.start(wait_timeout=60)
        self.s = Session(load_model(self.path, StackConfig).client_zenoh().open(), timeout=30)
        self.mem, self.dcm = self.s.service("ALMemory"), self.s.service("DCM")
        self.motion, self.pose = self.s.service("ALMotion"), self.s.service("ALRobotPose")
        self.lock = threading.Lock()
        self.events: list = []
        self.impact_ms: float | None = None
        self.truth_time = 0.0
        for ev in ("ALMotion/RobotIsFalling", "robotHasFallen"):
            self.mem.subscriber(ev).signal.connect(lambda v, ev=ev: self._event(ev, v))
        self._truth = self.s.subscribe("nao/sim/truth", self._on_truth)
        self.actuator_cmds: list = []
        self._act = self.s.subscribe("nao/DCM/actuators", lambda _k, v: self.actuator_cmds.append(v))

    def _event(self, ev, v):
        with self.lock:
            self.events.append((ev, v))

    def _on_truth(self, _k, gt):
        with self.lock:
            self.truth_time = gt["time"]
            if self.impact_ms is None and set(b for b, f in gt["contacts"].items() if f > 1.0) - FEET_BODIES:
                self.impact_ms = self.dcm_now()

    def dcm_now(self):
        return self._last_dcm

    def wait(self, ms):
        t0 = self.dcm.getTime()
        while self.dcm.getTime() < t0 + ms:
            time.sleep(0.02)

    def wait_for(self, cond, ms=5000, what=""):
        t0 = self.dcm.getTime()
        while not cond():
            if self.dcm.getTime() > t0 + ms:
                st = self.motion.getFallManagerState()
                raise AssertionError(f"timed out waiting for {what}: fall manager {st['state']} (fall {st['fall']}), "
                                     f"ALMotion's pose {st['pose']}, ALRobotPose {self.pose.getActualPoseAndTime()} "
                                     f"raw {self.mem.getData('ALRobotPose/RawPose')}")
            time.sleep(0.02)

    def standing(self):
        up = lambda: self.motion.getFallManagerState()["state"] == "Monitoring" and self.pose.getPosture() == "Stand"  # noqa: E731
        for _ in range(2):
            self.dcm.injectFault("posture", {"name": "StandInit"})
            try:
                self.wait_for(up, 8000, "re-arm standing")
                break
            except AssertionError:
                # placed with its legs limp from the last fall, the robot folded: stiffen, place again
                try:
                    self.motion.wakeUp()
                except Exception:
                    pass
        else:
            self.wait_for(up, 100, "re-arm standing")
        self.motion.wakeUp()
        self.wait(300)
        with self.lock:
            self.events.clear()
            self.impact_ms = None
        self.actuator_cmds.clear()

    def close(self):
        self.s.close()
        self.sup.stop()


def started(rig_class, tmp, standing: bool = False):
    """A rig of ``rig_class`` up, with the DCM time of the sensor frames tracked (the truth
    subscriber stamps its samples with it), optionally put standing."""
    r = rig_class(tmp)
    r._last_dcm = 0
    r._frames = r.s.subscribe("nao/DCM/sensors", lambda _k, f: setattr(r, "_last_dcm", f["time"] * 1000.0))
    if standing:
        r.standing()
    return r


@pytest.fixture(scope="module")
def rig(tmp_path_factory):
    r = started(Rig, tmp_path_factory.mktemp("fallstack"))
    try:
        yield r
    finally:
        r.close()


def test_wake_up_from_crouch_to_stand_and_stay_quiet(rig):
    rig.wait_for(lambda: rig.pose.getPosture() == "Crouch", 5000, "Crouch")
    rig.motion.wakeUp()
    assert rig.motion.robotIsWakeUp()
    rig.wait(1000)
    assert rig.pose.getPosture() == "Stand"
    st = rig.motion.getFallManagerState()
    assert st["state"] == "Monitoring" and not any(d["falling"] for d in st["decisions"].values())
    assert rig.events == []
    poly = rig.motion.getSupportPolygon(2, True)
    assert len(poly) >= 4 and rig.motion.getCOM("Body", 2, True)[2] > 0.2


@pytest.mark.parametrize("direction,impulse,sector", [(0, 3.0, "Forward"), (180, 3.0, "Back"),
                                                      (90, 6.0, "Right"), (-90, 6.0, "Left")])
def test_push_is_caught_before_impact_in_its_sector_and_legs_go_limp(rig, direction, impulse, sector):
    rig.standing()
    rig.dcm.injectFault("push", {"direction": direction, "impulse": impulse})
    rig.wait_for(lambda: any(e == "robotHasFallen" for e, _ in rig.events), 4000, "robotHasFallen")
    rig.wait_for(lambda: rig.impact_ms is not None, 3000, "impact")
    falling = [v for e, v in rig.events if e == "ALMotion/RobotIsFalling"]
    assert len(falling) == 1 and falling[0]["sector"] == sector
    assert falling[0]["time"] * 1000.0 < rig.impact_ms, "detected after impact"
    legs = rig.motion.getStiffnesses("LLeg") + rig.motion.getStiffnesses("RLeg")
    assert max(legs[1:6] + legs[7:]) == 0.0  # every leg joint but the pelvis
    cut = [c for batch in rig.actuator_cmds for c in batch if "/Hardness/" in c[0] and c[0].startswith("LKneePitch")]
    # cut at once (the patent), but for a backward fall: the legs squat first, then go limp
    assert cut and [c[2][-1][0] for c in cut][:2] == ([1.0, 0.0] if sector == "Back" else [0.0]), cut
    # the sector's protective movement, every joint of it commanded to its posture
    from zenoqi.services.motion.fall_manager.detectors import DEFAULT_REFLEXES
    moved = {c[0].split("/")[0]: c[2][-1][0] for batch in rig.actuator_cmds for c in batch if "/Position/" in c[0]}
    posture = DEFAULT_REFLEXES[sector]
    assert {j: moved.get(j) for j in posture} == pytest.approx(posture), (sector, moved)
    rig.motion.setAngles("HeadYaw", 0.3, 0.1)  # as NAOqi: a joint command after a fall is taken (limp: no move)
    with pytest.raises(MotionRefused, match="fall manager"):
        rig.motion.move(0.1, 0.0, 0.0)  # walking while fallen is not


def test_held_robot_and_lost_foot_contact_raise_no_alarm(rig):
    rig.standing()
    # Fig. 1c: one foot's FSRs read nothing (a foot lifted or its contact lost) while FK puts it on the floor
    rig.dcm.injectFault("fsr_dropout", {"foot": "LFoot"})
    rig.wait(600)
    st = rig.motion.getFallManagerState()
    assert st["support"]["contactFeet"] == ["RFoot"] and "LFoot" in st["support"]["near"]
    assert st["decisions"]["prior_art"]["falling"] and not st["decisions"]["virtual"]["falling"]
    rig.dcm.injectFault("clear")
    rig.wait(200)
    lifted = []
    rig.mem.subscriber(K.EV_LIFTED).signal.connect(lifted.append)
    rig.mem.subscriber(K.EV_FOOT_CONTACT_CHANGED).signal.connect(lambda v: lifted.append(("contact", v)))
    rig.dcm.injectFault("hold", {"on": True, "lift": 0.15})
    rig.wait(1500)
    assert rig.pose.getPosture() == "Unknown"
    st = rig.motion.getFallManagerState()
    assert st["support"] is None and st["state"] == "Monitoring"
    assert st["lifted"] is True and st["prefilter"] == "lifted" and rig.mem.getData(K.FOOT_CONTACT) == 0.0
    rig.dcm.injectFault("hold", {"on": False})
    rig.wait_for(lambda: len(lifted) >= 4, 2000, "put down")
    # NAOqi's footContactChanged, and ours, once each way (the two of one frame in either order)
    assert len(lifted) == 4 and set(lifted[:2]) == {("contact", False), True} \
        and set(lifted[2:]) == {("contact", True), False}, lifted
    assert rig.events == []


ALMOTION_MOVE_ARM = {"LShoulderPitch": math.radians(-40), "LShoulderRoll": math.radians(25), "LElbowYaw": 0.0,
                     "LElbowRoll": math.radians(-40)}  # where NAOqi's almotion_move example holds the left arm


def test_a_pushed_robot_with_an_arm_raised_is_caught(rig):
    """The arm does not blind the fall manager: ALRobotPose still says Stand (the legs and the
    trunk tell the posture) and the pre-filter asks what carries the robot, not the pose."""
    rig.standing()
    rig.motion.setAngles(list(ALMOTION_MOVE_ARM), list(ALMOTION_MOVE_ARM.values()), 0.3)
    rig.wait(1500)  # the arm there, and ALRobotPose's 500 ms debouncing past
    assert rig.pose.getPosture() == "Stand" and rig.mem.getData(K.FM_PREFILTER) == "detecting"
    assert rig.motion.getAngles("LShoulderPitch", True)[0] == pytest.approx(ALMOTION_MOVE_ARM["LShoulderPitch"],
                                                                            abs=0.05)
    rig.dcm.injectFault("push", {"direction": 0, "impulse": 6.0})
    rig.wait_for(lambda: any(e == "robotHasFallen" for e, _ in rig.events), 4000, "robotHasFallen")
    rig.wait_for(lambda: rig.impact_ms is not None, 3000, "impact")
    falling = [v for e, v in rig.events if e == "ALMotion/RobotIsFalling"]
    assert len(falling) == 1 and falling[0]["sector"] == "Forward"
    assert falling[0]["time"] * 1000.0 < rig.impact_ms, "detected after impact"


def test_sitting_down_and_getting_up_are_let_go_and_a_seated_robot_is_watched(rig):
    """ALMotion's own moves to and from the floor are the pre-filter's one exception: nothing
    raised while they run; once seated, upright on its loaded feet, the robot is watched again."""
    rig.standing()
    seen: set = set()

    def go(posture):
        done = threading.Event()
        t = threading.Thread(target=lambda: (rig.motion.goToPosture(posture, 0.8), done.set()), daemon=True)
        t.start()
        while not done.is_set():
            seen.add(rig.mem.getData(K.FM_PREFILTER))
            time.sleep(0.02)
        t.join()

    go("Sit")
    assert rig.pose.getPosture() == "Sit" and "deliberate move" in seen
    rig.wait(1000)
    assert rig.mem.getData(K.FM_PREFILTER) == "detecting" and rig.events == []
    seen.clear()
    go("Stand")
    assert "deliberate move" in seen
    rig.wait(1000)
    assert rig.pose.getPosture() == "Stand"
    assert rig.mem.getData(K.FM_PREFILTER) == "detecting" and rig.events == []
    assert rig.motion.getFallManagerState()["state"] == "Monitoring"


def test_disabled_fall_manager_does_nothing(rig):
    rig.standing()
    rig.motion.setFallManagerEnabled(False)
    try:
        assert rig.motion.getFallManagerEnabled() is False
        rig.dcm.injectFault("push", {"direction": 0, "impulse": 3.0})
        rig.wait_for(lambda: rig.impact_ms is not None, 3000, "impact")
        rig.wait(300)
        assert rig.events == []
        assert min(rig.motion.getStiffnesses("LLeg")[1:]) == 1.0
    finally:
        rig.motion.setFallManagerEnabled(True)


def test_encoder_fault_engages_the_protective_posture(rig):
    """An MRE fault on an ankle: the measured CoM leaves the polygon and the reflex runs."""
    rig.standing()
    rig.dcm.injectFault("encoder", {"joint": "LAnklePitch", "mode": "jump", "amount": 0.5})
    rig.dcm.injectFault("encoder", {"joint": "RAnklePitch", "mode": "jump", "amount": 0.5})
    rig.wait_for(lambda: any(e == "ALMotion/RobotIsFalling" for e, _ in rig.events), 3000, "reflex")


def test_bad_motion_calls_are_clear_errors(rig):
    with pytest.raises(BadArgumentsError, match="unknown joint or chain name 'Tail'"):
        rig.motion.setAngles("Tail", 0.1, 0.1)
    with pytest.raises(BadArgumentsError, match="fractionMaxSpeed"):
        rig.motion.setAngles("HeadYaw", 0.1, 3.0)
    with pytest.raises(BadArgumentsError, match="unknown posture 'Handstand'"):
        rig.motion.goToPosture("Handstand", 0.5)
    assert rig.motion.getLimits("HeadYaw")[0][:2] == pytest.approx([-2.08567, 2.08567])


@pytest.mark.parametrize("flood", [0, 2], ids=["quiet", "telemetry flood"])
def test_the_fall_is_decided_in_the_first_frame_that_shows_it(tmp_path, flood):
    """Locked to the frames: ALMotion decides the fall in the very frame in which the condition
    first holds (it judges every 10 ms frame as it arrives; on its 20 ms cycle it saw every other
    one), and the DCM applies the cut in the very next cycle, exactly (its command inbox is drained
    when a cycle starts; under the sim clock that cycle waits for ALMotion's ack, which follows
    the cut). The first frame is found by replaying the DCM's own recording. The same while
    ``flood`` clients put 32 KB ALMemory inserts as fast as they can (``bench flood``'s load):
    the cut is neither delayed nor lost behind the telemetry."""
    from contextlib import nullcontext

    from zenoqi.services.bench.rig import FOUR, Flood, stack
    from zenoqi.services.dcm.recorder import read_commands, read_frames
    from zenoqi.services.motion.fall_manager.config import FallManagerConfig
    from zenoqi.services.motion.fall_manager.pipeline import FallPipeline
    from zenoqi.shared_memory import keys as K
    rec = tmp_path / "push.mcap"
    with stack(FOUR, "sim", {"DCM": {"record": str(rec)}}) as st:
        st.session.service("ALMotion").wakeUp()
        dcm = st.session.service("DCM")
        with Flood(st, flood) if flood else nullcontext() as load:
            t0 = dcm.getTime()
            while dcm.getTime() < t0 + 1500:  # standing still, pose Stand reported and debounced
                time.sleep(0.02)
            dcm.injectFault("push", {"direction": 0.0, "impulse": 3.0})
            t0 = dcm.getTime()
            while dcm.getTime() < t0 + 1500:
                time.sleep(0.02)
        assert not flood or load.sent.value > 10000, "the flood did not run"
        t0 = dcm.getTime()
        while dcm.getTime() < t0 + 200:  # ALMotion's keys again, past any insert the flood made it drop
            time.sleep(0.02)
        decided_by_almotion = st.session.service("ALMemory").getData(K.FM_DECISION_TIME)
    pipe, first = FallPipeline(FallManagerConfig()), None
    for f in read_frames(rec):
        pipe.step(f["values"], f["time"] * 1000.0, "Stand")
        if pipe.manager.state == "Falling":
            first = f["time"]
            break
    assert first is not None, "the replayed fall manager saw no fall"
    assert abs(decided_by_almotion - first) < 1e-6, (
        f"ALMotion decided at {decided_by_almotion:.3f} s, first frame {first:.3f} s"
    )
    cuts = [c["time"] for c in read_commands(rec)
            if c["command"][0] == "LKneePitch/Hardness/Actuator/Value" and c["command"][2][-1][0] == 0.0]
    assert cuts and abs(cuts[0] - (first + 0.010)) < 1e-6, (cuts[:1], first)
