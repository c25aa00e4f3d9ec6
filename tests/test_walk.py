"""The walk engine: footstep rules, the stop, and a walk of the simulated NAO in this process."""

import numpy as np
import pytest

from zenoqi.robot_sim.description.postures import get
from zenoqi.services.bench.walk_sim import DIRECTIONS, NOISE, SEQUENCE, walk
from zenoqi.services.motion.walk.engine import (
    HEADING_FIX_MAX,
    MIN_SEPARATION,
    MoveConfig,
    WalkEngine,
    compose,
    next_footstep,
    relative_pose,
)
from zenoqi.services.motion.walk.feedback import Sensed


def test_footsteps_never_cross_and_respect_the_move_config():
    cfg = MoveConfig(MaxStepX=0.04, step_period_s=0.4)
    sup = np.array([0.0, -0.05, 0.0])  # right foot supports, the left swings
    to = next_footstep(sup, +1, np.array([0.1, 0.0, 0.0]), cfg, 0.1)
    assert to == pytest.approx([0.04, 0.05, 0.0])  # vx*T = 0.04: MaxStepX
    wide = next_footstep(sup, +1, np.array([0.0, 0.5, 0.0]), cfg, 0.1)
    assert wide[1] - sup[1] == pytest.approx(cfg.MaxStepY)  # clipped to the widest separation
    inward = next_footstep(sup, -1, np.array([0.0, 0.5, 0.0]), cfg, 0.1)  # the other foot only follows
    assert sup[1] - inward[1] == pytest.approx(0.1)
    turn = next_footstep(sup, +1, np.array([0.0, 0.0, 2.0]), cfg, 0.1)
    assert turn[2] == pytest.approx(cfg.MaxStepTheta)
    assert next_footstep(sup, +1, np.array([0.1, 0.1, 0.3]), cfg, 0.1, stop=True) == pytest.approx([0.0, 0.05, 0.0])
    back = next_footstep(sup, +1, np.array([-1.0, 0.0, 0.0]), cfg, 0.1)
    assert back[0] == pytest.approx(-cfg.back_share * cfg.MaxStepX)


def test_planar_poses_compose_and_invert():
    a, b = np.array([1.0, 2.0, 0.5]), np.array([0.3, -0.1, 0.2])
    assert relative_pose(a, compose(a, b)) == pytest.approx(b)


def test_engine_plans_a_stop_that_ends_feet_together_and_the_com_between_them():
    eng = WalkEngine()
    eng.start(get("StandInit").angles)
    eng.set_velocity(np.array([0.1, 0.0, 0.0]))
    for _ in range(150):
        eng.advance()
    eng.stop()
    for _ in range(500):
        if not eng.active:
            break
        eng.advance()
    assert not eng.active
    rel = relative_pose(eng.feet["RFoot"], eng.feet["LFoot"])
    assert rel == pytest.approx([0.0, eng.separation, 0.0], abs=1e-6)
    mid = (eng._zp(eng.feet["LFoot"]) + eng._zp(eng.feet["RFoot"])) / 2
    assert eng.pc.state[0] == pytest.approx(mid, abs=2e-3)
    assert eng.odometry[0] > 0.1


def test_explicit_footsteps_land_where_asked_then_the_walk_stops():
    eng = WalkEngine()
    eng.start(get("StandInit").angles)
    sep = eng.separation
    eng.queue_steps([("LFoot", np.array([0.03, sep, 0.0]), 0.5), ("RFoot", np.array([0.03, -sep, 0.0]), 0.5),
                     ("LFoot", np.array([0.0, sep + 0.03, 0.1]), 0.6)])
    landed = []
    for _ in range(600):
        if not eng.active:
            break
        before = len(eng.steps)
        eng.advance()
        if eng.steps and len(eng.steps) < before:
            landed.append(dict(eng.feet))
    assert not eng.active and eng.queue == []
    first = landed[0]  # the left foot 3 cm ahead of the right, as asked
    assert relative_pose(first["RFoot"], first["LFoot"]) == pytest.approx([0.03, sep, 0.0], abs=1e-6)
    third = landed[2]
    assert relative_pose(third["RFoot"], third["LFoot"]) == pytest.approx([0.0, sep + 0.03, 0.1], abs=1e-6)
    # a velocity command replaces what was queued
    eng.start(get("StandInit").angles)
    eng.queue_steps([("LFoot", np.array([0.03, sep, 0.0]), 0.5)])
    eng.set_velocity(np.array([0.05, 0.0, 0.0]))
    assert eng.queue == []


def _steps_planned(eng, seconds):
    seen = {}
    for _ in range(int(seconds / eng.dt)):
        eng.advance()
        for s in eng.steps:
            seen.setdefault(s.t0, s)
    return [seen[t] for t in sorted(seen)]


def test_a_velocity_is_reached_over_steps_and_a_reversal_passes_through_standing_still():
    cfg = MoveConfig(ramp_x=0.05)
    eng = WalkEngine(cfg)
    eng.start(get("StandInit").angles)
    eng.set_velocity(np.array([0.25, 0.0, 0.0]))
    steps = _steps_planned(eng, 3.0)
    vx = [s.v[0] for s in steps]
    assert vx[0] == pytest.approx(0.05) and vx[-1] == pytest.approx(0.25)
    assert np.all(np.diff(vx) <= 0.05 + 1e-9) and np.all(np.diff(vx) >= -1e-9)
    eng.set_velocity(np.array([-0.1, 0.0, 0.0]))  # full reverse: replanned from the step under way
    later = [s for s in _steps_planned(eng, 4.0) if s.t0 > eng.t - 4.0]
    back = [s.v[0] for s in later]
    assert back[-1] == pytest.approx(-0.1) and np.all(np.abs(np.diff(back)) <= 0.05 + 1e-9)
    assert min(back) < 0 < max(back)


class _Frame:
    """A Sensed with chosen loads: the support foot light, or the swing foot not down."""

    @staticmethod
    def of(left_kg, right_kg):
        return Sensed((0.0, 0.0), (0.0, 0.1), {"LFoot": (left_kg, 0.02, 0.0), "RFoot": (right_kg, 0.02, 0.0)})


def test_fsr_step_switching_holds_the_lift_off_until_the_weight_has_moved():
    cfg = MoveConfig(switch_wait_s=0.05, switch_share=0.7)
    eng = WalkEngine(cfg)
    eng.start(get("StandInit").angles)
    eng.set_velocity(np.array([0.1, 0.0, 0.0]))
    eng.advance(_Frame.of(2.7, 2.7))
    first = eng.steps[0]
    planned_lift, planned_land = first.t_ds, first.t1
    second_t0 = eng.steps[1].t0
    # the left foot swings first: its support (the right) carries little: the lift waits, then goes
    while eng.t < planned_lift + 0.1:
        eng.advance(_Frame.of(4.0, 1.4))
    assert first.held_lift == pytest.approx(0.05) and first.t_ds == pytest.approx(planned_lift + 0.05)
    assert eng.steps[1].t0 == pytest.approx(second_t0 + 0.05)  # the steps after it moved as well
    # the weight is on the right foot and the left foot not yet down at the planned landing
    while eng.t < planned_land + 0.05 + 0.05 + 0.02:  # the lift's hold, the landing's, a margin
        eng.advance(_Frame.of(0.0, 5.4))
    assert first.held_land == pytest.approx(0.05)
    assert first.t1 == pytest.approx(planned_land + 0.1)


def test_the_heading_the_gyro_measures_is_turned_back_step_by_step():
    cfg = MoveConfig(heading_gain=0.5)
    eng = WalkEngine(cfg)
    eng.start(get("StandInit").angles)
    eng.set_velocity(np.array([0.1, 0.0, 0.0]))
    spin = Sensed((0.0, 0.0), (0.0, 0.1), {"LFoot": (2.7, 0.02, 0.0), "RFoot": (2.7, 0.02, 0.0)}, yaw_rate=0.2)
    turns = []
    for _ in range(200):  # the robot turns left 0.2 rad/s on its feet, unasked
        before = {id(s) for s in eng.steps}
        eng.advance(spin)
        turns += [relative_pose(s.support_pose, s.swing_to)[2] for s in eng.steps if id(s) not in before]
    assert eng.balance.yaw == pytest.approx(0.4, abs=0.011)
    assert min(turns) < -0.05 and all(t >= -HEADING_FIX_MAX - 1e-9 for t in turns)  # to the right, bounded


def test_heading_hold_cancels_a_steady_spin_without_winding_up():
    """The robot turns as the plan's feet turn, plus 0.1 rad/s it spins on its own: the
    corrections settle at turning 0.1 rad/s back, and the heading stays near the commanded one
    (an error taken against the corrected plan would grow without bound)."""
    eng = WalkEngine(MoveConfig(heading_gain=0.6))
    eng.start(get("StandInit").angles)
    eng.set_velocity(np.array([0.0, 0.1, 0.0]))
    feet = {"LFoot": (2.7, 0.02, 0.0), "RFoot": (2.7, 0.02, 0.0)}
    planned = float(eng.odometry[2])
    errors = []
    for _ in range(2000):  # 20 s
        turn_rate = (float(eng.odometry[2]) - planned) / eng.dt
        planned = float(eng.odometry[2])
        eng.advance(Sensed((0.0, 0.0), (0.0, 0.1), feet, yaw_rate=0.1 + turn_rate))
        errors.append(eng.balance.yaw - (planned - eng.yaw0 - eng._fixed))  # measured less commanded
    assert eng._fixed < -1.0  # the steps turned back more than a radian in all
    assert max(abs(e) for e in errors[1000:]) < 0.3  # while the heading stayed within 0.3 rad


def test_after_a_push_the_walk_stops_when_told():
    """A push from behind, then stopMove: the step adjustment, measuring each foot's steps
    against their own sway, settles, the feet close and the walk ends (measured against one
    mean of both feet's steps, the wider steps it made widened the sway: it stepped on)."""
    r = walk(None, [(0.0, (0.15, 0.0, 0.0)), (5.0, (0.0, 0.0, 0.0))], [(2.5, 0.0, 1.0)], settle=4.0, noise=NOISE)
    assert r.fell is None and not r.engine.active


def test_a_push_moves_the_swing_foot_where_the_body_tips_never_across_the_other():
    cfg = MoveConfig(push_gain=1.0, push_threshold_m=0.015)
    eng = WalkEngine(cfg)
    eng.start(get("StandInit").angles)
    eng.set_velocity(np.array([0.1, 0.0, 0.0]))
    calm = _Frame.of(2.7, 2.7)
    while not (eng.steps and eng.steps[0].t0 <= eng.t):
        eng.advance(calm)
    s = eng.steps[0]
    planned = relative_pose(s.support_pose, s.swing_to)
    tipping_left = Sensed((-1.0, 0.0), (-0.1, 0.1), calm.feet)  # rolling left fast: the CoM to +y
    for _ in range(10):
        eng.advance(tipping_left)
    moved = relative_pose(s.support_pose, s.swing_to)
    assert s.swing == "LFoot" and moved[1] > planned[1] + 0.01  # the left foot steps out further left
    assert abs(moved[0] - planned[0]) < 0.02
    eng.start(get("StandInit").angles)
    eng.set_velocity(np.array([0.1, 0.0, 0.0]))
    while not (eng.steps and eng.steps[0].t0 <= eng.t):
        eng.advance(calm)
    s = eng.steps[0]
    tipping_right = Sensed((1.0, 0.0), (0.1, 0.1), calm.feet)
    for _ in range(20):  # the left foot would have to cross the right: it stops beside it
        eng.advance(tipping_right)
    assert relative_pose(s.support_pose, s.swing_to)[1] >= MIN_SEPARATION - 1e-9


def test_the_simulated_nao_walks_forward_on_the_engine():
    r = walk(None, [(0.0, (0.1, 0.0, 0.0)), (4.5, (0.0, 0.0, 0.0))])
    assert r.fell is None
    eng = r.engine
    moved = r.track[-1, 1:3] - r.track[0, 1:3]
    assert not eng.active  # stopped, the CoM settled
    assert 0.75 * eng.odometry[0] < moved[0] < 1.3 * eng.odometry[0]
    assert abs(r.track[-1, 3] - r.track[0, 3]) < 0.15 and abs(moved[1]) < 0.08
    assert abs(eng.odometry[1]) < 0.02  # the plan strays only by its corrections (heading, pushes)


@pytest.mark.parametrize("direction", list(DIRECTIONS))
def test_every_direction_at_full_speed_for_eight_seconds(direction):
    *v, axis = DIRECTIONS[direction]
    r = walk(None, [(0.0, tuple(v)), (8.0, (0.0, 0.0, 0.0))])
    assert r.fell is None, f"fell at {r.fell:.2f} s"
    sign = np.sign(sum(v))
    assert sign * r.speed(2.0, 8.0, axis) > (0.3 if axis == 2 else 0.03)  # it went that way
    # the sensor odometry (ALMotion's, on the same frames) kept within 5 % of the robot frame
    assert r.odometry_error(2.0, 8.0) < 0.05
    if axis != 2:  # and it kept its heading (heading hold): a sideways walk spun 0.6 rad without
        assert abs(r.move(2.0, 8.0)[2]) < 0.15


def test_any_command_at_any_time_reversals_combined_moves_a_stop_and_a_restart():
    r = walk(None, SEQUENCE)
    assert r.fell is None, f"fell at {r.fell:.2f} s"
    assert not r.engine.active


@pytest.mark.parametrize("quarter", range(4))
def test_stop_in_each_quarter_of_a_step_ends_standing_feet_together(quarter):
    period = MoveConfig().period()
    t = 2.5 + quarter * period / 4
    r = walk(None, [(0.0, (0.3, 0.0, 0.0)), (t, (0.0, 0.0, 0.0))], settle=3.0)
    eng = r.engine
    assert r.fell is None and not eng.active
    assert relative_pose(eng.feet["RFoot"], eng.feet["LFoot"]) == pytest.approx([0.0, eng.separation, 0.0], abs=1e-6)


@pytest.mark.parametrize("direction", [0, 90, 180, 270])
def test_a_push_while_walking_is_walked_off(direction):
    r = walk(None, [(0.0, (0.15, 0.0, 0.0)), (5.0, (0.0, 0.0, 0.0))], [(3.0, float(direction), 1.0)])
    assert r.fell is None, f"fell at {r.fell:.2f} s"


def test_move_config_validates():
    with pytest.raises(ValueError, match="MaxStepX"):
        MoveConfig(MaxStepX=0.5)
    with pytest.raises(ValueError, match="Extra inputs"):
        MoveConfig(StepLength=0.1)


def test_the_engine_says_where_the_swing_foot_will_land_in_the_torso_frame():
    eng = WalkEngine()
    eng.start(get("StandInit").angles)
    eng.set_velocity(np.array([0.2, 0.0, 0.0]))
    eng.advance()
    assert eng.landing is None  # standing still: no step under way
    while not (eng.steps and eng.steps[0].t0 <= eng.t):
        eng.advance()
    for _ in range(5):
        eng.advance()
    s, sole = eng.steps[0], eng.landing
    assert sole.shape == (4, 3)
    # the sole's centre in the torso frame is where the plan puts it relative to the torso
    centre = sole.mean(axis=0)
    assert centre[2] < -0.25  # on the floor, a leg below the torso
    side = 1 if s.swing == "LFoot" else -1
    assert side * centre[1] > 0.03 and centre[0] > 0.0  # beside, and ahead of the torso
