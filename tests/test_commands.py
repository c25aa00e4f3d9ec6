"""ALMotion's command builder: NAOqi's timed commands, clamping, speed limits, bad numbers refused."""
import math

import pytest

from zenoqi.services.motion import commands as dcm
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.errors import BadArgumentsError

LIM = dcm.JointLimits()


def test_an_interpolation_starts_where_the_joint_is_and_is_clamped_to_its_range():
    cmds, end = dcm.interpolation(LIM, ["HeadYaw"], [[0.5, 9.0]], [[1.0, 5.0]], True, {"HeadYaw": 0.1}, 1000.0, "t")
    hi = LIM.range["HeadYaw"][1]
    assert cmds == [["HeadYaw/Position/Actuator/Value", "ClearAll", [[0.1, 1000.0], [0.5, 2000.0], [hi, 6000.0]]]]
    assert end == 6000.0


def test_relative_angles_add_up_and_too_fast_is_refused_naming_the_joint():
    cmds, _ = dcm.interpolation(LIM, ["HeadPitch"], [[0.1, 0.1]], [[1.0, 2.0]], False, {"HeadPitch": 0.0}, 0.0, "t")
    assert [p[0] for p in cmds[0][2]] == pytest.approx([0.0, 0.1, 0.2])
    with pytest.raises(BadArgumentsError, match="HeadYaw would move at .* over its limit"):
        dcm.interpolation(LIM, ["HeadYaw"], [[2.0]], [[0.01]], True, {"HeadYaw": 0.0}, 0.0, "t")


@pytest.mark.parametrize("bad", [math.nan, math.inf, "1.0", True])
def test_non_finite_angles_and_times_are_refused(bad):
    with pytest.raises(BadArgumentsError, match="must be finite numbers"):
        dcm.interpolation(LIM, ["HeadYaw"], [[bad]], [[1.0]], True, {"HeadYaw": 0.0}, 0.0, "setAngles")
    with pytest.raises(BadArgumentsError, match="times of HeadYaw must be finite"):
        dcm.interpolation(LIM, ["HeadYaw"], [[0.1]], [[bad]], True, {"HeadYaw": 0.0}, 0.0, "setAngles")


def test_times_must_increase_and_lists_must_match():
    with pytest.raises(BadArgumentsError, match="positive and increasing"):
        dcm.interpolation(LIM, ["HeadYaw"], [[0.1, 0.2]], [[1.0, 1.0]], True, {"HeadYaw": 0.0}, 0.0, "t")
    with pytest.raises(BadArgumentsError, match="2 joints need as many"):
        dcm.interpolation(LIM, ["HeadYaw", "HeadPitch"], [[0.1]], [[1.0]], True, {}, 0.0, "t")


def test_stiffness_hold_and_ramp_use_the_one_wire_form():
    assert dcm.stiffness(["LKneePitch"], 0.0, 40.0) == [K.hardness_command("LKneePitch", [[0.0, 40.0]])]
    assert dcm.hold({"HeadYaw": 0.3}, 10.0) == [["HeadYaw/Position/Actuator/Value", "ClearAll", [[0.3, 10.0]]]]
    assert dcm.ramp({"HeadYaw": 0.5}, 0.0, 300.0, {"HeadYaw": 0.1})[0][2] == [[0.1, 0.0], [0.5, 300.0]]


def test_set_angles_plan_takes_at_least_a_cycle_at_the_speed_asked():
    angles, times = dcm.at_speed(
        LIM, ["HeadYaw", "HeadPitch"], [1.0, 0.0], 0.5, {"HeadYaw": 0.0, "HeadPitch": 0.0}, 0.02
    )
    assert angles == [[1.0], [0.0]]
    assert times[0][0] == pytest.approx(1.0 / (LIM.speed["HeadYaw"] * 0.5)) and times[1] == [0.02]


def test_bezier_keys_pass_through_their_angles_and_bend_between():
    from zenoqi.services.motion.commands import BEZIER_POINTS, bezier
    # a key at 1 s with flat handles, then one at 2 s: the curve ends on each key
    keys = [[0.5, [3, -0.3, 0.0], [3, 0.3, 0.0]], [0.0, [3, -0.3, 0.0], [3, 0.3, 0.0]]]
    al, tl = bezier(["HeadYaw"], [[1.0, 2.0]], [keys], {"HeadYaw": 0.0})
    assert len(al[0]) == 2 * BEZIER_POINTS
    assert al[0][BEZIER_POINTS - 1] == pytest.approx(0.5) and tl[0][BEZIER_POINTS - 1] == pytest.approx(1.0)
    assert al[0][-1] == pytest.approx(0.0) and tl[0][-1] == pytest.approx(2.0)
    assert all(b > a for a, b in zip(tl[0], tl[0][1:]))
    # flat handles: the curve eases in and out, never overshooting the key's angle
    assert max(al[0]) == pytest.approx(0.5)
    with pytest.raises(BadArgumentsError, match="control point of HeadYaw is \\[angle"):
        bezier(["HeadYaw"], [[1.0]], [[[0.1, "x"]]], {"HeadYaw": 0.0})
    with pytest.raises(BadArgumentsError, match="must be finite"):
        bezier(["HeadYaw"], [[1.0]], [[[float("nan"), [3, 0, 0], [3, 0, 0]]]], {"HeadYaw": 0.0})
