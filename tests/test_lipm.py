"""ZMP preview control: the CoM follows a ZMP step, and starts before it (the preview)."""
import numpy as np
import pytest

from zenoqi.services.motion.walk.lipm import PreviewController, preview_gains


def test_com_follows_a_zmp_step_and_anticipates_it():
    g = preview_gains(0.01, 0.26, 100)
    pc = PreviewController(g, np.zeros(2))
    ref = np.zeros((400, 2))
    ref[150:, 0] = 0.05
    ref[150:, 1] = -0.03
    com, zmp = [], []
    for k in range(300):
        com.append(pc.step(ref[k:k + 100]))
        zmp.append(pc.zmp())
    com, zmp = np.array(com), np.array(zmp)
    assert 0.002 < com[120, 0] < com[145, 0] < 0.05  # moving before the step: it saw it coming
    assert abs(com[90, 0]) < 1e-3  # and not long before
    assert np.allclose(com[-1], [0.05, -0.03], atol=1e-3) and np.allclose(zmp[-1], [0.05, -0.03], atol=1e-3)
    assert np.abs(zmp[200:, 0] - 0.05).max() < 0.003  # tracks once there


def test_the_same_step_far_from_the_origin_gives_the_same_motion():
    """A walk's odometry goes on across walks: 50 m out, the CoM must move as at the origin."""
    g = preview_gains(0.01, 0.26, 100)
    ref = np.zeros((400, 2))
    ref[150:, 0] = 0.05
    runs = []
    for origin in (np.zeros(2), np.array([50.0, -20.0])):
        pc = PreviewController(g, origin)
        runs.append(np.array([pc.step(ref[k:k + 100] + origin) - origin for k in range(300)]))
    assert np.abs(runs[0] - runs[1]).max() < 1e-9


def test_preview_gains_validate_and_the_window_is_checked():
    with pytest.raises(ValueError, match="zc > 0"):
        preview_gains(0.01, 0.0, 100)
    pc = PreviewController(preview_gains(0.01, 0.26, 50), np.zeros(2))
    with pytest.raises(ValueError, match=r"\(50, 2\)"):
        pc.step(np.zeros((10, 2)))


def test_shared_gains_are_computed_once_per_millimetre_of_height_and_read_only():
    from zenoqi.services.motion.walk.lipm import shared_gains
    a, b = shared_gains(0.01, 0.2601, 100), shared_gains(0.01, 0.2604, 100)
    assert a is b  # the same height to the millimetre: no second Riccati iteration
    exact = preview_gains(0.01, 0.2604, 100)
    assert np.allclose(a.Gd, exact.Gd, rtol=0, atol=2e-3 * np.max(np.abs(exact.Gd)))
    assert np.allclose(a.Gx, exact.Gx, rtol=2e-3) and abs(a.Gi - exact.Gi) < 2e-3 * abs(exact.Gi)
    assert shared_gains(0.01, 0.262, 100) is not a
    with pytest.raises(ValueError, match="read-only"):
        a.Gd[0] = 0.0
    with pytest.raises(ValueError, match="zc > 0"):
        shared_gains(0.01, -0.1, 100)
