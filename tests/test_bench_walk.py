"""bench walk's arithmetic and its picture (the runs themselves go through the processes)."""
import math

import pytest

from zenoqi.services.bench.walk import PUSH_DIRECTIONS, PUSHES, TARGETS, cases, in_frame, picture
from zenoqi.services.bench.walk_sim import odometry_error


def test_a_move_is_seen_from_where_the_robot_stood_and_turns_add_up():
    start = (1.0, 2.0, math.pi / 2)  # facing +y
    assert in_frame(start, (1.0, 3.0, math.pi / 2)) == pytest.approx([1.0, 0.0, 0.0])  # 1 m forward
    assert in_frame(start, (0.0, 2.0, math.pi / 2)) == pytest.approx([0.0, 1.0, 0.0])  # 1 m to its left
    assert in_frame((0, 0, 0), (0, 0, 5.0))[2] == pytest.approx(5.0)  # unwrapped headings stay so


def test_odometry_error_is_a_share_of_what_was_walked_in_the_world_lined_up_at_the_start():
    # the odometry's world is turned 90 degrees from the simulator's: lined up where the robot stood
    start_true, start_odo = (5.0, 5.0, math.pi / 2), (0.0, 0.0, 0.0)
    walked = ((5.0, 6.0, math.pi / 2), (5.0, 7.0, math.pi / 2))  # 1 m along the world's +y
    assert odometry_error(start_true, start_odo, *walked, (1.0, 0.0, 0.0), (1.96, 0.03, 0.0)) == pytest.approx(0.05)
    # a heading the odometry lost before the window counts: it saw the same metre 0.1 rad off
    off = (math.cos(0.1), math.sin(0.1), 0.0)
    assert odometry_error(start_true, start_odo, *walked, (0.0, 0.0, 0.0), off) == pytest.approx(0.1, rel=0.01)
    # a turn: the heading's error over the true turn
    assert odometry_error((0, 0, 0), (0, 0, 0), (0, 0, 0), (0, 0, 4.0), (0, 0, 0), (0, 0, 3.8)) == pytest.approx(0.05)


def test_the_suite_has_every_case_the_issue_asks_for():
    kinds = [c.kind for c in cases()]
    assert {"sequence", "reversal", "moveTo", "stop"} <= set(kinds)
    assert kinds.count("stop") == 4
    for imp in PUSHES:
        assert kinds.count(f"push {imp}") == len(PUSH_DIRECTIONS) == 8


def test_the_picture_is_drawn(tmp_path):
    speeds = [{"name": n, "fell": False, "speed": t * 1.1} for n, t in TARGETS.items()]
    rows = [{"name": f"push {imp} N*s from {d} deg", "kind": f"push {imp}", "up": d != 90, "silent": True}
            for imp in PUSHES for d in PUSH_DIRECTIONS]
    path = picture(speeds, rows, tmp_path / "walk.png")
    assert path.exists() and path.stat().st_size > 10_000
