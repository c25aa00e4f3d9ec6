"""bench protect's harness: the fall pipeline and the simulated NAO in one process, the reflex
played through the DCM's timelines; the protective movement against no fall manager at all."""
import pytest

from zenoqi.services.bench.protect import play, summary
from zenoqi.services.motion.fall_manager.config import FallManagerConfig


@pytest.mark.parametrize("direction,impulse", [(180.0, 3.0), (0.0, 4.5)], ids=["backward squat", "forward arms"])
def test_the_reflex_brings_the_head_down_slower_than_no_fall_manager(direction, impulse):
    """Backward, the legs squat before they go limp; forward, the arms reach in 200 ms and hold:
    the head meets the floor at well under the speed of an unprotected fall (measured: 0.50
    against 0.89 m/s; forward it never touched, against 1.60)."""
    on, off = play(direction, impulse, FallManagerConfig()), play(direction, impulse, None)
    assert off.fell and off.head_speed > 0.8 and off.decided_ms is None
    assert on.decided_ms is not None and on.decided_ms <= 150  # the XCoM: soon after the push
    assert on.head_speed <= 0.6 * off.head_speed, (on, off)
    assert on.head_peak_accel < off.head_peak_accel or on.head_speed == 0.0


def test_the_summary_counts_a_head_that_never_touched_as_zero():
    from zenoqi.services.bench.protect import Landing
    res = {"on": [Landing(True, 0.0, 10.0, 50.0), Landing(True, 1.0, 30.0, 50.0), Landing(True, 0.4, 20.0, 60.0)],
           "off": [Landing(True, 1.5, 40.0, None), Landing(True, 1.0, 50.0, None), Landing(False, 0.0, 5.0, None)]}
    line = summary(res)
    assert line.startswith("2 falls:") and "median 0.50 m/s with the fall manager, 1.25 without (40 %)" in line
    assert "touched in 1 and 2" in line
