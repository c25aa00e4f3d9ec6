"""Detectors, the reflex state machine, foot contact and the FK model against MuJoCo."""
import numpy as np
import pytest

from zenoqi.robot_sim.description.geometry import locate
from zenoqi.robot_sim.sim import NaoSim
from zenoqi.services.motion.fall_manager.config import FallManagerConfig
from zenoqi.services.motion.fall_manager.detectors import (
    LEG_JOINTS,
    UPPER_JOINTS,
    ExtrapolatedComDetector,
    FallManager,
    FootContact,
    Observation,
    PriorArtDetector,
    TiltDetector,
    VirtualPolygonDetector,
)
from zenoqi.services.motion.fall_manager.kinematics import Kinematics, relative
from zenoqi.services.motion.fall_manager.pipeline import FallPipeline
from zenoqi.services.motion.fall_manager.sectors import sector
from zenoqi.services.motion.fall_manager.support import Support
from zenoqi.shared_memory import keys as K

SQ = np.array([[0, 0], [0.1, 0], [0.1, 0.1], [0, 0.1]], float)
WIDE = np.array([[0, -0.1], [0.1, -0.1], [0.1, 0.1], [0, 0.1]], float)


def obs(com, first=SQ, virtual=WIDE, allowed=True, t=0.0, ax=0.0, ay=0.0):
    s = Support(["LFoot"], first, virtual, np.array(com, float), 0.3, {}, [], 0.0, np.array([0, 0, 1.0]))
    return Observation(t, s, ax, ay, allowed)


def test_virtual_polygon_keeps_quiet_where_the_prior_art_fires():
    o = obs([0.05, -0.05])  # outside the single foot, inside foot + near extremities
    assert PriorArtDetector().decide(o).falling
    assert not VirtualPolygonDetector().decide(o).falling
    d = VirtualPolygonDetector().decide(obs([0.05, -0.15]))
    assert d.falling and d.direction == pytest.approx(90.0) and d.margin == pytest.approx(0.05)


def test_posture_prefilter_and_confirmation():
    assert not VirtualPolygonDetector().decide(obs([0.5, 0.0], allowed=False)).falling
    d = VirtualPolygonDetector(confirm_cycles=2)
    assert not d.decide(obs([0.5, 0])).falling and d.decide(obs([0.5, 0])).falling
    assert not d.decide(obs([0.05, 0])).falling


def test_tilt_baseline():
    t = TiltDetector(0.6)
    assert not t.decide(obs([0, 0], ay=0.5)).falling
    d = t.decide(obs([0, 0], ay=0.7))
    assert d.falling and d.direction == pytest.approx(0.0)
    assert t.decide(obs([0, 0], ax=0.7)).direction == pytest.approx(90.0)  # rolled right
    with pytest.raises(ValueError, match="tilt threshold"):
        TiltDetector(2.0)


def test_the_extrapolated_com_calls_a_fast_com_early_and_a_still_one_never():
    """A CoM 3 cm inside the virtual polygon's edge moving at 0.5 m/s towards it, 0.3 m up:
    w0 = 5.7 /s, XCoM 8.7 cm ahead: outside already, while the position is inside. Standing
    still at the same place, never. A change of the feet in contact does not difference across
    the jump of the ground frame's origin."""
    x = ExtrapolatedComDetector(tau_ms=0.0)
    d = None
    for k in range(5):
        d = x.decide(obs([0.07 + 0.005 * k, 0.0], first=WIDE, t=10.0 * k))  # 0.5 m/s in +x
    assert x.velocity == pytest.approx([0.5, 0.0]) and d.falling and d.direction == pytest.approx(0.0)
    assert not VirtualPolygonDetector().decide(obs([0.09, 0.0], first=WIDE)).falling
    still = ExtrapolatedComDetector()
    assert not any(still.decide(obs([0.07, 0.0], first=WIDE, t=10.0 * k)).falling for k in range(20))
    jump = ExtrapolatedComDetector(tau_ms=0.0)
    jump.decide(obs([0.05, 0.0], t=0.0))
    s = Support(["LFoot", "RFoot"], WIDE, WIDE, np.array([0.0, 0.08]), 0.3, {}, [], 0.0, np.array([0, 0, 1.0]))
    assert not jump.decide(Observation(10.0, s, 0.0, 0.0, True)).falling and jump.velocity == pytest.approx([0, 0])
    assert not ExtrapolatedComDetector().decide(obs([0.5, 0.0], allowed=False)).falling  # the pre-filter
    with pytest.raises(ValueError, match="tau_ms >= 0"):
        ExtrapolatedComDetector(tau_ms=-1)


def test_the_extrapolated_com_sees_a_rigid_tip_from_its_first_frame():
    """A body tipping over its sole's edge as one piece: the joints do not move, so the CoM
    stands still in the sole's frame until the tilt passes claim 7's tolerance, while along the
    inertial vertical it moves at once (here 0.5 m/s forward). The inertial velocity (default)
    sees it and calls the fall; the polygons' frame (``velocity_from="support"``) does not."""
    def tipping(k, t=None):
        s = Support(["LFoot"], SQ, WIDE, np.array([0.07, 0.0]), 0.3, {}, [], 0.0, np.array([0, 0, 1.0]))
        s.com_inertial = np.array([0.07 + 0.005 * k, 0.0])  # against the middle of both soles
        return Observation(10.0 * k if t is None else t, s, 0.0, 0.0, True)

    inertial, support = (
        ExtrapolatedComDetector(tau_ms=0.0),
        ExtrapolatedComDetector(tau_ms=0.0, velocity_from="support"),
    )
    got = [(inertial.decide(tipping(k)).falling, support.decide(tipping(k)).falling) for k in range(5)]
    assert inertial.velocity == pytest.approx([0.5, 0.0]) and got[-1] == (True, False)
    assert support.velocity == pytest.approx([0.0, 0.0])
    with pytest.raises(ValueError, match="velocity_from must be 'inertial' or 'support'"):
        ExtrapolatedComDetector(velocity_from="gyro")
    # a reading that jumps (the robot placed kneeling: 13 m/s in one frame in the simulator)
    # is no motion: not differenced, no alarm
    placed = ExtrapolatedComDetector(tau_ms=0.0)
    placed.decide(tipping(0))
    assert not placed.decide(tipping(20, t=10.0)).falling and placed.velocity == pytest.approx([0.0, 0.0])


def test_the_extrapolated_com_stays_silent_on_a_sideways_walk():
    """The walk engine on the simulated NAO (encoder and FSR noise), the pipeline in shadow
    mode: the XCoM never leaves the virtual polygon (its worst margin stays inside)."""
    from zenoqi.robot_sim.description.postures import get
    from zenoqi.services.motion.walk.engine import WalkEngine
    from zenoqi.services.motion.walk.feedback import Sensed
    sim = NaoSim(seed=1, encoder_noise=0.002, fsr_noise=0.02)
    sim.set_posture("StandInit", settle=1.0, stiffness=1.0)
    eng = WalkEngine()
    prev = dict(get("StandInit").angles)
    eng.start(prev)
    eng.set_velocity(np.array([0.0, 0.05, 0.0]))
    pipe = FallPipeline(FallManagerConfig())
    worst = -1.0
    for k in range(450):
        v = sim.read_sensors()
        a = eng.advance(Sensed.from_values(v.__getitem__)) if eng.active else prev
        sim.set_targets(prev)
        prev = a
        sim.step(0.01)
        if k % 2 == 0:
            d = pipe.manager.detectors["xcom"].decide(pipe.observe(v, k * 10.0, "Stand"))
            assert not d.falling, f"xcom alarm at {k * 10} ms"
            worst = max(worst, d.margin if d.margin is not None else -1.0)
    assert sim.d.qpos[2] > 0.28 and -0.07 < worst < 0.0  # it did walk, and came within 7 cm of the edge


def test_reflex_sequence_legs_first_then_upper_body():
    fm = FallManager([VirtualPolygonDetector()], "virtual", move_ms=300, settle_ms=200)
    assert fm.step(obs([0.05, 0.0], t=0), {}).commands == []
    out = fm.step(obs([-0.05, 0.0], t=20), {})  # CoM behind: backward fall
    assert fm.state == "Falling" and fm.fall_sector == "Back"
    assert "ALMotion/RobotIsFalling" in out.events
    limp = {c[0].split("/")[0] for c in out.commands if "/Hardness/" in c[0] and c[2][-1][0] == 0.0}
    squat = {f"{s}{j}" for s in "LR" for j in ("KneePitch", "HipPitch", "AnklePitch")}
    # backwards, the legs squat (the robot sits down before it rolls back); the rolls go limp
    assert limp == set(LEG_JOINTS) - squat and "LHipYawPitch" not in limp
    moves = {c[0].split("/")[0]: c[2][-1] for c in out.commands if "/Position/" in c[0]}
    assert moves["LShoulderPitch"] == [2.0, 320.0] and moves["HeadPitch"][0] > 0  # arms back, head forward
    assert moves["LKneePitch"] == [1.6, 320.0] and moves["RHipPitch"][0] < 0
    assert fm.step(obs([-0.05, 0], t=320), {}).commands == []  # reached at 320, held 100 ms more
    out = fm.step(obs([-0.05, 0], t=420), {})  # the movement done: everything but the head limp
    assert {c[0].split("/")[0] for c in out.commands} == set(UPPER_JOINTS) | {"LHipYawPitch"} | squat
    assert all(c[2][-1][0] == 0.0 for c in out.commands)
    assert fm.step(obs([-0.05, 0], t=600), {}).commands == []
    out = fm.step(obs([-0.05, 0], t=620), {})  # landed: the head, held till now, goes limp too
    assert fm.state == "Fallen" and "robotHasFallen" in out.events
    assert {c[0].split("/")[0] for c in out.commands} == {"HeadYaw", "HeadPitch"}
    assert fm.step(obs([-0.05, 0], t=640), {}).commands == []  # no second reflex
    fm.rearm()
    assert fm.state == "Monitoring"


def test_forwards_every_leg_joint_goes_limp_at_once():
    """The patent's cut: a fall in a sector whose reflex names no leg joint."""
    fm = FallManager([VirtualPolygonDetector()], "virtual")
    fm.step(obs([0.05, 0.0], t=0), {})
    out = fm.step(obs([0.15, 0.05], t=20), {})
    assert fm.fall_sector == "Forward"
    limp = {c[0].split("/")[0] for c in out.commands if "/Hardness/" in c[0] and c[2][-1][0] == 0.0}
    assert limp == set(LEG_JOINTS)


def test_disabled_fall_manager_does_nothing_but_still_decides():
    fm = FallManager([VirtualPolygonDetector()], "virtual")
    fm.enabled = False
    out = fm.step(obs([1.0, 0.0]), {})
    assert out.commands == [] and out.events == {} and fm.state == "Monitoring"
    assert fm.decisions["virtual"].falling


def test_bad_fall_manager_configs():
    with pytest.raises(ValueError, match="acting detector 'wobble'"):
        FallManager([VirtualPolygonDetector()], "wobble")
    with pytest.raises(ValueError, match="off_kg"):
        FootContact(0.1, 0.2)
    with pytest.raises(ValueError, match="unknown extremity 'Tail'"):
        FallManagerConfig(extremities={"default": ["Tail"]})
    with pytest.raises(ValueError, match="each direction once"):
        FallManagerConfig(sectors={"Forward": [-60, 60], "Back": [120, -120]})
    with pytest.raises(ValueError, match="unknown joint 'Nose'"):
        FallManagerConfig(reflexes={"Forward": {"Nose": 1.0}})
    with pytest.raises(ValueError, match="reflex_timing.Up: not a sector"):
        FallManagerConfig(reflex_timing={"Up": (200, 0)})
    with pytest.raises(ValueError, match=r"reflex_timing.Back: \(move_ms, hold_ms\) need 0 < move_ms"):
        FallManagerConfig(reflex_timing={"Back": (0, 100)})
    with pytest.raises(ValueError, match="detection_poses is gone.*rearm_poses"):
        FallManagerConfig(detection_poses=["Stand"])  # an old config: told what replaced it


def test_foot_contact_hysteresis():
    c = FootContact(0.3, 0.15)
    assert c.update({"LFoot": 0.2, "RFoot": 0.4}) == ["RFoot"]
    assert c.update({"LFoot": 0.2, "RFoot": 0.2}) == ["RFoot"]  # above off: stays
    assert c.update({"LFoot": 0.31, "RFoot": 0.1}) == ["LFoot"]


def test_fk_matches_the_simulator_and_relative_transform():
    sim = NaoSim()
    sim.set_posture("StandInit", settle=0.5)
    k = Kinematics()
    k.update_from_frame(sim.read_sensors())
    torso = sim.d.xpos[sim.torso]
    Rt = sim.d.xmat[sim.torso].reshape(3, 3)
    site = sim.d.site("LLeg").xpos
    H = k.placement("LAnkleRoll")
    assert np.allclose(Rt.T @ (sim.d.body("LAnkleRoll").xpos - torso), H[:3, 3], atol=1e-5)
    assert np.allclose(Rt.T @ (sim.com() - torso), k.com(), atol=1e-5)
    # 4H1 = 0H4^-1 0H1: the left sole in the right foot's frame
    F = relative(k.placement("RAnkleRoll"), H)
    assert F[1, 3] == pytest.approx(0.1, abs=0.005)  # feet 10 cm apart
    assert np.allclose(relative(H, H), np.eye(4))
    assert np.allclose(k.points()["LFoot"].mean(0)[:2], (Rt.T @ (site - torso))[:2], atol=0.04)


def test_pipeline_on_the_simulator_standing_is_quiet_and_push_is_caught():
    pipe = FallPipeline(FallManagerConfig())
    sim = NaoSim()
    sim.set_posture("StandInit")
    first = {}
    for k in range(200):
        if k == 50:
            sim.push(0.0, 3.0)
        v = sim.read_sensors()
        if k % 2 == 0:
            pipe.step(v, k * 10.0, "Stand")
            for n, d in pipe.manager.decisions.items():
                if d.falling:
                    first.setdefault(n, (k, d.direction))
        if k == 40:
            assert first == {}, "standing raised an alarm"
            assert pipe.support is not None and len(pipe.support.first_polygon) >= 4
        sim.step(0.01)
    assert abs(first["virtual"][1]) < 60  # forward
    assert first["virtual"][0] <= first["tilt"][0]  # the polygon sees it before the tilt does
    # the CoM's motion, along the inertial vertical: earlier by 50 ms at least (here 120)
    assert first["xcom"][0] + 5 <= first["virtual"][0] and abs(first["xcom"][1]) < 60, first


def _push_frames(unload_from: int | None = None) -> list[tuple[float, dict]]:
    """A 3 N*s forward push from StandInit, 10 ms frames; from ``unload_from`` on the FSRs
    read nothing (the feet unloaded, as when a hard push launches the robot)."""
    sim = NaoSim()
    sim.set_posture("StandInit")
    frames = []
    for k in range(120):
        if k == 50:
            sim.push(0.0, 3.0)
        v = dict(sim.read_sensors())
        if unload_from is not None and k >= unload_from:
            for f in K.FEET:
                v[K.fsr_total(f)] = 0.0
        frames.append((k * 10.0, v))
        sim.step(0.01)
    return frames


def _first_virtual(frames, memory_ms: float, feet: set | None = None) -> float | None:
    """The virtual detector's first decision; ``feet`` collects the feet the supports stood on."""
    pipe = FallPipeline(FallManagerConfig(contact_memory_ms=memory_ms))
    for t, v in frames[::2]:
        pipe.step(v, t, "Stand")
        if feet is not None and pipe.support is not None:
            feet.add(tuple(pipe.support.contact_feet))
        if pipe.manager.decisions["virtual"].falling:
            return t
    return None


def test_a_robot_knocked_off_its_feet_is_judged_on_the_feet_it_just_stood_on():
    t_loaded = _first_virtual(_push_frames(), 150.0)
    assert t_loaded is not None
    # both feet unload 60 ms before the CoM would have left the polygon
    frames = _push_frames(unload_from=int(t_loaded / 10) - 6)
    kept, floor = set(), set()
    assert _first_virtual(frames, 150.0, kept) == pytest.approx(t_loaded, abs=20.0)
    assert () not in kept  # the memory: judged on the feet throughout
    # without the memory the trunk is still upright: judged on what touches the floor (the
    # soles hang lowest), which decides as well
    assert _first_virtual(frames, 0.0, floor) == pytest.approx(t_loaded, abs=20.0)
    assert () in floor


def _recorded(tmp_path, name, frames):
    """``frames`` written by the DCM's recorder, read back through the replay backend."""
    from zenoqi.services.dcm.backends import create
    from zenoqi.services.dcm.recorder import Recorder
    rec = Recorder(tmp_path / f"{name}.mcap")
    for k, v in enumerate(frames):
        rec.frame(k, k * 0.01, v)
    rec.close()
    b = create("replay")
    b.configure({"path": str(tmp_path / f"{name}.mcap")})
    b.activate()
    out = [b.read()]
    for _ in range(len(frames) - 1):
        b.step(0.01)
        out.append(b.read())
    return out


def test_on_recorded_frames_the_xcom_fires_on_a_push_before_the_virtual_polygon_and_never_on_a_walk(tmp_path):
    """The push and the walk recorded as the DCM records them, replayed by the replay backend,
    judged frame by frame by the pipeline ALMotion runs (every detector in shadow mode)."""
    from zenoqi.robot_sim.description.postures import get
    from zenoqi.services.motion.walk.engine import WalkEngine
    from zenoqi.services.motion.walk.feedback import Sensed
    sim = NaoSim(seed=2, encoder_noise=0.002, fsr_noise=0.02)
    sim.set_posture("StandInit", settle=1.0, stiffness=1.0)
    push = []
    for k in range(150):
        if k == 30:
            sim.push(180.0, 3.0)
        push.append(dict(sim.read_sensors()))
        sim.step(0.01)
    sim = NaoSim(seed=2, encoder_noise=0.002, fsr_noise=0.02)
    sim.set_posture("StandInit", settle=1.0, stiffness=1.0)
    eng, walk = WalkEngine(), []
    prev = dict(get("StandInit").angles)
    eng.start(prev)
    eng.set_velocity(np.array([0.06, 0.0, 0.0]))
    for _ in range(500):
        v = sim.read_sensors()
        walk.append(dict(v))
        a = eng.advance(Sensed.from_values(v.__getitem__)) if eng.active else prev
        sim.set_targets(prev)
        prev = a
        sim.step(0.01)
    assert sim.d.qpos[0] > 0.1  # it walked

    def first(frames):
        pipe, seen = FallPipeline(FallManagerConfig()), {}
        for k, v in enumerate(frames):
            obs = pipe.observe(v, k * 10.0, "Stand")
            for n, d in pipe.manager.detectors.items():
                if d.decide(obs).falling:
                    seen.setdefault(n, k * 10.0)
        return seen
    pushed, walked = first(_recorded(tmp_path, "push", push)), first(_recorded(tmp_path, "walk", walk))
    assert "xcom" in pushed and pushed["xcom"] + 50 <= pushed["virtual"], pushed
    assert "xcom" not in walked and "virtual" not in walked, walked


def test_a_step_under_way_counts_where_it_will_land():
    """While walking, the swing foot's planned landing joins the virtual polygon (within h0 of
    the ground, as an extremity): a push the next step will catch is not a fall."""
    sim = NaoSim(seed=1)
    sim.set_posture("StandInit", settle=1.0, stiffness=1.0)
    v = sim.read_sensors()
    pipe = FallPipeline(FallManagerConfig())
    plain = pipe.observe(v, 0.0, "Stand").support
    landing = pipe.kin.points()["LFoot"] + np.array([0.0, 0.08, 0.0])  # 8 cm further left, on the floor
    stepping = pipe.observe(v, 10.0, "Stand", landing).support
    assert "Landing" in stepping.near
    assert stepping.virtual_polygon[:, 1].max() > plain.virtual_polygon[:, 1].max() + 0.07
    up = pipe.observe(v, 20.0, "Stand", landing + np.array([0.0, 0.0, 0.1])).support  # 10 cm up: not yet
    assert "Landing" not in up.near
    assert up.virtual_polygon[:, 1].max() == pytest.approx(plain.virtual_polygon[:, 1].max(), abs=1e-6)


def test_while_walking_the_xcom_has_its_walking_margin():
    """A fast gait's XCoM leads its CoM by centimetres: 2 cm past the polygon is a fall standing,
    not while ALMotion walks (3 cm), and 4 cm past is one either way."""
    x = ExtrapolatedComDetector(margin_m=0.01, tau_ms=0.0, walk_margin_m=0.03)
    edge = float(WIDE[:, 0].max())
    for past, standing, walking in ((0.02, True, False), (0.04, True, True)):
        o = obs([edge + past, 0.0])
        assert x.raw(o).falling is standing
        assert x.raw(Observation(o.time_ms, o.support, 0.0, 0.0, True, walking=True)).falling is walking


ALMOTION_MOVE_ARM = {"LShoulderPitch": np.radians(-40), "LShoulderRoll": np.radians(25), "LElbowYaw": 0.0,
                     "LElbowRoll": np.radians(-40)}  # where NAOqi's almotion_move example holds the left arm


def _run(sim, pipe, frames, pose="Stand", deliberate=False, t0=0.0, push_at=None):
    """Step ``sim`` and ``pipe`` (every 20 ms) for ``frames`` 10 ms frames; the first detection
    of the acting detector's decision, the events and the pre-filter verdicts seen."""
    first, events, verdicts = None, {}, set()
    for k in range(frames):
        if push_at is not None and k == push_at:
            sim.push(0.0, 6.0)
        if k % 2 == 0:
            out = pipe.step(sim.read_sensors(), t0 + k * 10.0, pose, deliberate=deliberate)
            events.update(out.events)
            verdicts.add(pipe.prefilter)
            if first is None and pipe.manager.decisions["xcom"].falling:
                first = t0 + k * 10.0
        sim.step(0.01)
    return first, events, verdicts


@pytest.mark.parametrize("pose", ["Stand", "Unknown", None])
def test_the_prefilter_does_not_ask_the_pose_an_arm_raised_robot_is_watched(pose):
    """What carries the robot decides, not the classifier: an arm held as NAOqi's example holds
    it, ALRobotPose's verdict whatever it is, and a forward push is caught."""
    sim = NaoSim()
    sim.set_posture("StandInit")
    sim.set_targets(ALMOTION_MOVE_ARM)
    sim.step(1.0)
    pipe = FallPipeline(FallManagerConfig())
    first, _, verdicts = _run(sim, pipe, 40, pose)
    assert first is None and verdicts == {"detecting"}  # standing: quiet, watched
    first, events, _ = _run(sim, pipe, 120, pose, t0=400.0, push_at=0)
    assert first is not None and K.EV_ROBOT_IS_FALLING in events


def test_a_deliberate_move_is_let_go_and_a_lifted_robot_is_said_lifted():
    sim = NaoSim()
    sim.set_posture("StandInit")
    pipe = FallPipeline(FallManagerConfig())
    first, _, verdicts = _run(sim, pipe, 120, deliberate=True, push_at=10)
    assert first is None and verdicts == {"deliberate move"}
    sim.set_posture("StandInit")
    pipe = FallPipeline(FallManagerConfig())
    _run(sim, pipe, 20)
    sim.hold(True, lift=0.1)
    first, events, verdicts = _run(sim, pipe, 100, t0=200.0)
    # the feet unload at once; for lifted_ms (500) it could be a push knocking the robot off
    # them: detecting, then lifted, said once by each event
    assert first is None and pipe.prefilter == "lifted" and verdicts == {"detecting", "lifted"}
    assert pipe.support is None  # nothing touches the floor: no support drawn from what hangs lowest
    assert events == {K.EV_FOOT_CONTACT_CHANGED: False, K.EV_LIFTED: True}
    sim.hold(False)
    _, events, _ = _run(sim, pipe, 60, t0=1200.0)
    assert events[K.EV_LIFTED] is False and events[K.EV_FOOT_CONTACT_CHANGED] is True
    assert pipe.prefilter == "detecting"


def test_a_kneeling_robot_is_not_said_lifted():
    """Its feet carry nothing and its trunk is upright, as a lifted robot's; ALRobotPose's Knee
    tells them apart (the classifier may only keep detection on, never switch it off here)."""
    sim = NaoSim()
    sim.set_posture("Knee", settle=2.0)
    pipe = FallPipeline(FallManagerConfig())
    _, events, verdicts = _run(sim, pipe, 120, "Knee")
    assert verdicts == {"detecting"} and K.EV_LIFTED not in events and not pipe.lifted


def test_a_robot_lying_is_on_the_floor_and_one_sitting_upright_is_watched():
    sim = NaoSim()
    sim.set_posture("LyingBack")
    pipe = FallPipeline(FallManagerConfig())
    first, _, verdicts = _run(sim, pipe, 60, "Back")
    assert first is None and verdicts == {"on the floor"}
    sim.set_posture("Sit")
    pipe = FallPipeline(FallManagerConfig())
    first, _, verdicts = _run(sim, pipe, 100, "Sit")
    # the feet carry some weight, the trunk is upright: watched, and the buttocks within h0
    # keep the CoM inside the virtual polygon
    assert first is None and verdicts == {"detecting"}


def _kneeling_push(direction: float, impulse: float):
    """Kneel, push at 400 ms; the acting detector's first decision (ms, sector) and the impact
    (ms of the first floor contact of a body that did not touch at the push, hands aside)."""
    sim = NaoSim()
    sim.set_posture("Knee", settle=2.0)
    pipe = FallPipeline(FallManagerConfig())
    first = impact = base = None
    for k in range(250):
        touching = {b for b, f in sim.floor_contacts().items() if f > 1.0}
        if k == 40:
            base = touching | {"LWristYaw", "RWristYaw"}
            sim.push(direction, impulse)
        elif base is not None and impact is None and touching - base:
            impact = k * 10.0
        if k % 2 == 0:
            pipe.step(sim.read_sensors(), k * 10.0, "Knee")
            d = pipe.manager.decisions["xcom"]
            if first is None and d.falling:
                first = (k * 10.0, sector(d.direction or 0.0))
            assert first is not None or pipe.prefilter == "detecting"  # watched until it goes
        sim.step(0.01)
    return first, impact


@pytest.mark.parametrize("direction, name", [(0.0, "Forward"), (90.0, "Right"), (-90.0, "Left")])
def test_a_kneeling_robot_is_judged_on_what_touches_the_floor(direction, name):
    """No foot carries weight: the knees and insteps make the support, along the inertial
    vertical; a push that topples it is caught before it lands, in the sector it falls to."""
    first, impact = _kneeling_push(direction, 3.0)
    assert impact is not None and first is not None and first[0] < impact and first[1] == name
    assert _kneeling_push(direction, 1.0) == (None, None)  # rocked, not felled: quiet


def test_a_kneeling_robots_support_is_its_knees_and_insteps():
    sim = NaoSim()
    sim.set_posture("Knee", settle=2.0)
    pipe = FallPipeline(FallManagerConfig())
    pipe.step(sim.read_sensors(), 0.0, "Knee")
    s = pipe.support
    assert s is not None and s.contact_feet == []
    assert set(s.near) == {"LKnee", "RKnee", "LAnkle", "RAnkle"} and s.heights["LFoot"] > 0.02
    assert len(s.first_polygon) == 4 and locate(s.first_polygon, s.com)[0] < -0.02  # the CoM well inside
    assert 0.15 < s.com_height < 0.25
