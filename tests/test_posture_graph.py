"""goToPosture's planner: plans over the posture groups, keyframe expansion, validation, and
each keyframed transition played open-loop on the simulated NAO."""
import numpy as np
import pytest

from zenoqi.lab.transitions import expectations, run_open_loop
from zenoqi.robot_sim.description.postures import both_sides
from zenoqi.robot_sim.sim import NaoSim, rpy_from_quat
from zenoqi.services.motion.postures.graph import (
    Expect,
    Keyframe,
    PostureGraph,
    Transition,
    default_graph,
    keyframe_trajectory,
    load,
)

G = default_graph()
FEET, SEAT, RELAX, BACK, BELLY = (G.group_of[p] for p in ("Stand", "Sit", "SitRelax", "LyingBack", "LyingBelly"))


def _plan(start, target):
    return [(s.kind, s.posture, s.transition.name if s.transition else None) for s in G.plan(start, target)]


def test_plans_inside_a_group_are_one_interpolation():
    assert _plan(FEET, "StandZero") == [("interpolate", "StandZero", None)]



def test_the_two_sitting_postures_are_keyframed_both_ways():
    # one interpolation from SitRelax to Sit lifts the hands while the torso leans back: it
    # falls on its back; legs first, then arms
    assert _plan(RELAX, "Sit") == [("interpolate", "SitRelax", None), ("keyframes", "Sit", "SitUp")]
    assert _plan(SEAT, "SitRelax") == [("interpolate", "Sit", None), ("keyframes", "SitRelax", "SitBack")]


def test_sitting_down_goes_through_crouch_and_the_sit_down_move():
    assert _plan(FEET, "SitRelax") == [("interpolate", "Crouch", None), ("keyframes", "SitRelax", "SitDown")]
    assert _plan(FEET, "Sit") == [("interpolate", "Crouch", None), ("keyframes", "SitRelax", "SitDown"),
                                  ("interpolate", "SitRelax", None), ("keyframes", "Sit", "SitUp")]


def test_lying_on_the_back_is_reached_by_sitting_first():
    assert _plan(FEET, "LyingBack") == [("interpolate", "Crouch", None), ("keyframes", "SitRelax", "SitDown"),
                                        ("interpolate", "SitRelax", None), ("keyframes", "Sit", "SitUp"),
                                        ("interpolate", "Sit", None), ("keyframes", "LyingBack", "LieBack")]
    assert _plan(FEET, "LyingBelly") == [("interpolate", "Crouch", None), ("keyframes", "LyingBelly", "LieDownBelly")]


def test_getting_up_from_the_back_rolls_onto_the_belly_first():
    assert _plan(BACK, "Stand") == [("interpolate", "LyingBack", None), ("keyframes", "LyingBelly", "RollOntoBelly"),
                                    ("interpolate", "LyingBelly", None), ("keyframes", "Crouch", "StandUpFromBelly"),
                                    ("interpolate", "Stand", None)]
    # every posture is reachable from every group
    for g in range(len(G.groups)):
        for p in G.postures:
            assert G.plan(g, p)[-1].posture == p


def test_a_missing_transition_is_named():
    g = PostureGraph(
        [["Stand", "Crouch"], ["LyingBack"]], [Transition("Down", "Crouch", "LyingBack", (Keyframe(1.0, {}),))]
    )
    with pytest.raises(LookupError, match="no transition leads from LyingBack to Stand/Crouch"):
        g.plan(1, "Stand")
    with pytest.raises(KeyError):
        G.plan(FEET, "Handstand")


def test_keyframes_hold_the_joints_they_do_not_name_and_times_add_up():
    t = Transition("T", "Crouch", "Sit", (Keyframe(1.0, {"LKneePitch": 1.0}), Keyframe(0.5, {"HeadYaw": 0.2})))
    angles, times = keyframe_trajectory({"LKneePitch": 2.0, "HeadYaw": 0.0, "LHipPitch": -0.5}, t,
                                        ["LKneePitch", "HeadYaw", "LHipPitch"])
    assert angles == [[1.0, 1.0], [0.0, 0.2], [-0.5, -0.5]]
    assert times == [[1.0, 1.5]] * 3


def test_both_sides_mirrors_the_signed_joints_only():
    out = both_sides({"LShoulderRoll": 0.3, "LHipPitch": -1.0, "HeadPitch": 0.1})
    assert out == {"LShoulderRoll": 0.3, "RShoulderRoll": -0.3, "LHipPitch": -1.0, "RHipPitch": -1.0, "HeadPitch": 0.1}


@pytest.mark.parametrize("groups,transitions,match", [
    ([["Stand"], ["Stand"]], [], "posture 'Stand' is in two groups"),
    ([["Stand", "Headstand"]], [], "unknown posture 'Headstand'"),
    ([["Stand", "Crouch"]], [Transition("X", "Stand", "Crouch", (Keyframe(1.0, {}),))], "stays inside one group"),
    ([["Crouch"], ["Sit"]], [Transition("X", "Crouch", "Sit", (Keyframe(0.0, {}),))], "keyframe 0 has duration 0.0"),
    ([["Crouch"], ["Sit"]], [Transition("X", "Crouch", "Sit", (Keyframe(1.0, {"LKneePitch": 3.0}),))],
     r"LKneePitch = 3.0 is outside \[-0.09"),
    ([["Crouch"]], [Transition("X", "Crouch", "Sit", (Keyframe(1.0, {}),))], "uses 'Sit', which is in no group"),
])
def test_bad_graphs_are_refused_with_what_is_wrong(groups, transitions, match):
    limits = {"LKneePitch": (-0.0923279, 2.11255)}
    with pytest.raises(ValueError, match=match):
        PostureGraph(groups, transitions, limits)


def test_a_bad_keyframe_file_names_the_transition_and_keyframe(tmp_path):
    p = tmp_path / "t.yaml"
    p.write_text("interpolate: [[Crouch], [Sit]]\ntransitions:\n"
                 "  - {name: X, from: Crouch, to: Sit, keyframes: [{t: 1.0, joints: {LTail: 1.0}}]}\n")
    with pytest.raises(ValueError, match="X keyframe 0: unknown joint 'LTail'"):
        load(p)
    p.write_text("interpolate: [[Crouch], [Sit]]\ntransitions:\n"
                 "  - {name: X, from: Crouch, to: Sit, keyframes: [{t: 1.0, speed: 2}]}\n")
    with pytest.raises(ValueError, match=r"X keyframe 0: unknown fields \['speed'\]"):
        load(p)


def test_a_keyframe_knows_where_it_should_leave_the_robot():
    upright = Expect((0.0, 0.0), feet=True)
    assert upright.deviation(0.05, -0.1, 5.0) is None
    assert "feet carry 0.4 kg" in upright.deviation(0.05, -0.1, 0.4)
    assert "from where it should be" in upright.deviation(0.0, 1.4, 5.0)  # on its belly
    belly = Expect((-3.14, 1.39))  # roll flips near a pitch of 90 degrees: the attitude does not
    assert belly.deviation(3.12, 1.35, 0.0) is None
    assert belly.deviation(0.0, -1.4, 0.0) is not None  # on its back


def test_every_get_up_keyframe_is_checked_and_a_bad_expect_is_named(tmp_path):
    for name in ("StandUpFromBelly", "RollOntoBelly", "RollOntoBackFromLeft", "RollOntoBackFromRight"):
        t = next(t for t in G.transitions if t.name == name)
        assert all(k.expect is not None for k in t.keyframes), name
    t = next(t for t in G.transitions if t.name == "StandUpFromBelly")
    assert t.keyframes[-1].expect.feet and t.keyframes[0].expect.feet is False  # standing at the end only
    p = tmp_path / "t.yaml"
    p.write_text("interpolate: [[Crouch], [Sit]]\ntransitions:\n"
                 "  - {name: X, from: Crouch, to: Sit, keyframes: [{t: 1.0, expect: {trunk: [0, 0], hands: 1}}]}\n")
    with pytest.raises(ValueError, match="X keyframe 0: expect is"):
        load(p)


def test_the_recorded_expectations_are_where_the_roll_leaves_the_robot():
    t = next(t for t in G.transitions if t.name == "RollOntoBackFromLeft")
    got = expectations("RollOntoBackFromLeft")
    assert [e.deviation(*k.expect.trunk, 0.0) for e, k in zip(got, t.keyframes)] == [None, None]


def _play(name):
    """The transition open-loop from its start posture: the sim, each body's first floor
    contact [s] and peak floor force [N], the final roll and pitch."""
    t = next(t for t in G.transitions if t.name == name)
    sim = NaoSim(seed=3)
    sim.set_posture(t.source)
    first: dict[str, float] = {}
    peak: dict[str, float] = {}

    def watch(s):
        for body, f in s.floor_contacts().items():
            if f > 1.0:
                first.setdefault(body, s.time)
            peak[body] = max(peak.get(body, 0.0), f)

    run_open_loop(sim, t, after=1.5, on_step=watch)
    roll, pitch, _ = rpy_from_quat(sim.d.qpos[3:7])
    return sim, first, peak, roll, pitch


def test_sit_down_lands_on_the_buttocks_with_the_forearms_braking_and_the_head_untouched():
    sim, first, peak, roll, pitch = _play("SitDown")
    assert "HeadPitch" not in first and "Torso" not in first
    # the forearms are on the floor no later than the buttocks (the thighs' backs)
    assert first["LElbowRoll"] <= first["LHipPitch"] and first["RElbowRoll"] <= first["RHipPitch"]
    placed = NaoSim()
    placed.set_posture("SitRelax", settle=3.0)  # the posture put down and left to settle
    assert abs(pitch - rpy_from_quat(placed.d.qpos[3:7])[1]) < 0.1 and abs(roll) < 0.05
    assert float(np.linalg.norm(sim.d.qvel[:6])) < 0.05  # at rest


def test_lying_down_on_the_belly_lets_the_head_graze_the_floor_at_most():
    sim, first, peak, roll, pitch = _play("LieDownBelly")
    assert peak.get("HeadPitch", 0.0) < 5.0  # N, a tenth of the robot's weight, as the chest lands
    assert pitch > 1.3  # face down
    assert first["LElbowRoll"] < first["Torso"]  # the arms take the chest down


def test_lying_back_from_sitting_keeps_the_head_off_the_floor():
    sim, first, peak, roll, pitch = _play("LieBack")
    assert "HeadPitch" not in first
    assert pitch < -1.3  # on the back


def test_rolling_from_the_back_ends_face_down():
    sim, first, peak, roll, pitch = _play("RollOntoBelly")
    assert pitch > 1.3  # on the belly
    assert float(np.linalg.norm(sim.d.qvel[:6])) < 0.05


@pytest.mark.parametrize("name", ["SitUp", "SitBack"])
def test_between_the_sitting_postures_the_robot_stays_seated(name):
    sim, first, peak, roll, pitch = _play(name)
    target = NaoSim()
    target.set_posture(G.transitions[[t.name for t in G.transitions].index(name)].target, settle=3.0)
    assert "Torso" not in first and "HeadPitch" not in first  # it did not fall back
    assert abs(pitch - rpy_from_quat(target.d.qpos[3:7])[1]) < 0.1 and abs(roll) < 0.05


def test_standing_up_from_the_belly_ends_in_a_crouch_on_the_feet_only():
    t = next(t for t in G.transitions if t.name == "StandUpFromBelly")
    sim = NaoSim(seed=3)
    sim.set_posture("LyingBelly")
    head_last = [0.0]

    def watch(s):
        if s.floor_contacts().get("HeadPitch", 0.0) > 1.0:
            head_last[0] = s.time

    run_open_loop(sim, t, after=1.5, on_step=watch)
    gt = sim.ground_truth()
    assert {b for b, f in gt["contacts"].items() if f > 1.0} == {"LAnkleRoll", "RAnkleRoll"}
    crouch = NaoSim()
    crouch.set_posture("Crouch", settle=2.0)
    assert gt["torso_pos"][2] == pytest.approx(crouch.ground_truth()["torso_pos"][2], abs=0.01)
    roll, pitch, _ = rpy_from_quat(sim.d.qpos[3:7])
    assert abs(pitch) < 0.15 and abs(roll) < 0.05
    # the forehead is a point of support while the hips go up (about 20 N), then leaves the floor
    assert head_last[0] < 1.0
    assert float(np.linalg.norm(sim.d.qvel[:6])) < 0.05  # at rest


@pytest.mark.parametrize("name", ["RollOntoBackFromLeft", "RollOntoBackFromRight"])
def test_from_a_side_straightening_the_body_rolls_it_onto_its_back(name):
    sim, first, peak, roll, pitch = _play(name)
    assert pitch < -1.3  # on the back
    assert float(np.linalg.norm(sim.d.qvel[:6])) < 0.05


def test_the_sides_are_where_plans_start_not_where_goToPosture_goes():
    left, right = G.group_of["LyingLeft"], G.group_of["LyingRight"]
    assert _plan(left, "Stand")[:2] == [("interpolate", "LyingLeft", None),
                                        ("keyframes", "LyingBack", "RollOntoBackFromLeft")]
    assert _plan(right, "Stand")[1] == ("keyframes", "LyingBack", "RollOntoBackFromRight")
    assert _plan(right, "Stand")[-1] == ("interpolate", "Stand", None)
    assert "LyingLeft" not in G.postures and "LyingRight" not in G.postures and len(G.postures) == 8
    with pytest.raises(ValueError, match="start-only posture 'Knee' is in no group"):
        PostureGraph([["Stand"]], [], start_only=["Knee"])
