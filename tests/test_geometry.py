"""Support-polygon geometry on hand-computed cases."""
import numpy as np
import pytest

from zenoqi.robot_sim.description.geometry import (
    clockwise_angle,
    closest_point,
    contains,
    convex_hull,
    exit_direction,
    locate,
    signed_distance,
)

SQUARE = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)


def test_hull_drops_inner_and_collinear_points_counter_clockwise():
    pts = np.array([[0, 0], [1, 0], [0.5, 0], [1, 1], [0, 1], [0.5, 0.5], [0, 0]])
    h = convex_hull(pts)
    assert len(h) == 4
    area = 0.5 * sum(h[i, 0] * h[(i + 1) % 4, 1] - h[(i + 1) % 4, 0] * h[i, 1] for i in range(4))
    assert area == pytest.approx(1.0)  # positive: counter-clockwise


def test_contains_and_signed_distance():
    assert contains(SQUARE, [0.5, 0.5]) and contains(SQUARE, [1.0, 0.5])
    assert not contains(SQUARE, [1.2, 0.5])
    assert signed_distance(SQUARE, [0.5, 0.5]) == pytest.approx(-0.5)
    assert signed_distance(SQUARE, [1.3, 0.5]) == pytest.approx(0.3)
    assert signed_distance(SQUARE, [2.0, 2.0]) == pytest.approx(np.sqrt(2))
    # a segment has no inside
    seg = np.array([[0, 0], [1, 0]], float)
    assert signed_distance(seg, [0.5, 0.0]) == pytest.approx(0.0)
    assert closest_point([0.5, 2.0], seg).tolist() == [0.5, 0.0]


@pytest.mark.parametrize("v,angle", [((1, 0), 0.0), ((0, -1), 90.0), ((0, 1), -90.0), ((-1, 0), 180.0),
                                     ((1, -1), 45.0), ((-1, 1), -135.0)])
def test_clockwise_angles(v, angle):
    assert clockwise_angle(np.array(v, float)) == pytest.approx(angle)


def test_exit_direction_is_the_edge_crossed():
    # x forward, y left: beyond the front edge -> 0 deg; beyond the right edge (y < 0) -> +90
    assert exit_direction(SQUARE, [1.5, 0.5]) == pytest.approx(0.0)
    assert exit_direction(SQUARE, [0.5, -0.5]) == pytest.approx(90.0)
    assert exit_direction(SQUARE, [0.5, 1.5]) == pytest.approx(-90.0)
    assert exit_direction(SQUARE, [-0.5, 0.5]) == pytest.approx(180.0)


def test_locate_is_distance_and_direction_in_one_pass():
    for p in ([1.5, 0.5], [0.5, -0.5], [0.5, 0.5], [2.0, 2.0]):
        assert locate(SQUARE, p) == pytest.approx((signed_distance(SQUARE, p), exit_direction(SQUARE, p)))
