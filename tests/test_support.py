"""First and virtual polygons, near contact and the IMU-corrected projection (claims 1-5, 7)."""
import numpy as np
import pytest

from zenoqi.services.motion.fall_manager.support import analyse, ground_rotation, imu_vertical, projection_axis


def foot(x0, y0, z=-0.3, lx=0.16, ly=0.08):
    return np.array([[x0 + dx, y0 + dy, z] for dx in (0, lx) for dy in (0, ly)])


POINTS = {"LFoot": foot(-0.05, 0.02), "RFoot": foot(-0.05, -0.10), "LHand": np.array([[0.25, 0.15, -0.28]]),
          "Buttocks": np.array([[-0.2, 0.0, -0.25]])}
RADII = {"LHand": 0.02, "Buttocks": 0.04}
UP = np.array([0.0, 0.0, 1.0])


def test_first_polygon_is_the_feet_in_contact():
    s = analyse(POINTS, RADII, np.array([0.03, -0.06, 0.0]), ["RFoot"], UP, [], 0.045)
    assert s.first_polygon.shape == (4, 2)
    # origin under the support sole, x forward: the sole spans 0.16 x 0.08 around it
    assert np.ptp(s.first_polygon[:, 0]) == pytest.approx(0.16) and np.ptp(s.first_polygon[:, 1]) == pytest.approx(0.08)
    assert s.com_height == pytest.approx(0.3)


def test_near_contact_extremities_join_the_virtual_polygon():
    s = analyse(POINTS, RADII, np.zeros(3), ["LFoot", "RFoot"], UP, ["LHand", "Buttocks"], 0.045)
    # hand: 0.30 - 0.28 - 0.02 = 0.00 m above ground -> near; buttocks 0.3 - 0.25 - 0.04 = 0.01 -> near
    assert s.heights["LHand"] == pytest.approx(0.0, abs=1e-9) and s.heights["Buttocks"] == pytest.approx(0.01)
    assert set(s.near) == {"LHand", "Buttocks"}
    assert len(s.virtual_polygon) > len(s.first_polygon)
    s2 = analyse(POINTS, RADII, np.zeros(3), ["LFoot", "RFoot"], UP, ["LHand", "Buttocks"], 0.005)
    assert s2.near == ["LHand"]


def test_lifted_foot_within_h0_counts_whole_sole():
    pts = dict(POINTS, LFoot=foot(-0.05, 0.02, z=-0.27))  # 3 cm up
    s = analyse(pts, RADII, np.zeros(3), ["RFoot"], UP, ["LFoot"], 0.045)
    assert s.near == ["LFoot"] and len(s.virtual_polygon) == 4
    assert np.ptp(s.virtual_polygon[:, 1]) == pytest.approx(0.20)  # both feet side to side
    s = analyse(pts, RADII, np.zeros(3), ["RFoot"], UP, ["LFoot"], 0.02)
    assert s.near == []


def test_no_foot_in_contact_has_no_support():
    assert analyse(POINTS, RADII, np.zeros(3), [], UP, ["LHand"], 0.045) is None


def test_imu_vertical_and_claim_7_axis():
    assert np.allclose(imu_vertical(0, 0), [0, 0, 1])
    # trunk pitched forward by 0.3 rad: up leans back in torso axes
    assert np.allclose(imu_vertical(0, 0.3), [-np.sin(0.3), 0, np.cos(0.3)])
    # roll to the right (+AngleX): up has +y in torso axes
    assert imu_vertical(0.2, 0)[1] > 0
    sole = np.array([0.0, 0.0, 1.0])
    axis, tilt = projection_axis(sole, imu_vertical(0, 0.02), 0.05)
    assert np.allclose(axis, sole) and tilt == pytest.approx(0.02)
    axis, tilt = projection_axis(sole, imu_vertical(0, 0.2), 0.05)
    assert np.allclose(axis, imu_vertical(0, 0.2)) and tilt == pytest.approx(0.2)
    axis, _ = projection_axis(sole, None, 0.05)
    assert np.allclose(axis, sole)


def test_projection_along_a_tilted_vertical_moves_the_com():
    """A foot on its edge: the sole says the CoM is over the foot, the IMU says it is beyond."""
    com = np.array([0.0, 0.0, 0.0])  # 0.3 m above the soles along the trunk
    flat = analyse(POINTS, RADII, com, ["LFoot", "RFoot"], UP, [], 0.045)
    up = imu_vertical(0.0, 0.3)  # trunk pitched forward 0.3 rad
    tilted = analyse(POINTS, RADII, com, ["LFoot", "RFoot"], up, [], 0.045)
    # relative to the feet, the CoM projection moves forward by about h * tan(0.3)
    d = (tilted.com - tilted.first_polygon.mean(0))[0] - (flat.com - flat.first_polygon.mean(0))[0]
    assert d == pytest.approx(0.3 * np.sin(0.3), abs=0.02)
    R = ground_rotation(up)
    assert np.allclose(R.T @ R, np.eye(3)) and np.allclose(R[:, 2], up)
