"""NAOqi's moveConfig, pure: the settings change a copy of the defaults, each within the range
getMoveConfig("Min")/("Max") report; bad settings are refused naming what was wrong."""
import math

import pytest

from zenoqi.services.motion.walk.engine import MoveConfig
from zenoqi.services.motion.walk.move_config import NAMES, apply, rows
from zenoqi.shared_memory.errors import BadArgumentsError

BASE = MoveConfig()


def test_rows_report_defaults_and_the_real_bounds():
    assert [n for n, _ in rows(BASE, "Default")] == list(NAMES)
    lo, hi, default = (dict(rows(BASE, w)) for w in ("Min", "Max", "Default"))
    for n in ("MaxStepX", "MaxStepY", "MaxStepTheta", "MaxStepFrequency", "StepHeight"):
        assert lo[n] <= default[n] <= hi[n]
    assert hi["MaxStepX"] == 0.08 and lo["MaxStepFrequency"] == 0.5 and hi["StepHeight"] == 0.04
    with pytest.raises(BadArgumentsError, match="Default, Max or Min"):
        rows(BASE, "Fast")


def test_apply_changes_a_copy_and_keeps_the_rest():
    c = apply(BASE, [["MaxStepX", 0.02], ["StepHeight", 0.015]], "move")
    assert (c.MaxStepX, c.StepHeight, c.MaxStepY) == (0.02, 0.015, BASE.MaxStepY)
    assert BASE.MaxStepX == MoveConfig().MaxStepX  # the defaults untouched
    assert apply(BASE, {"MaxStepTheta": 0.2}, "moveTo").MaxStepTheta == 0.2
    assert apply(BASE, None, "move") is BASE
    assert apply(BASE, [["Frequency", 0.0]], "moveToward", frequency=True).MaxStepFrequency == 0.5
    assert apply(BASE, [["TorsoWx", 0.0]], "move") == BASE


@pytest.mark.parametrize("config, message", [
    ([["MaxStepX", 0.5]], r"MaxStepX must be in \(0, 0.08\], got 0.5"),
    ([["StepHeight", math.nan]], "StepHeight must be a finite number"),
    ([["MaxStepX", "far"]], "MaxStepX must be a finite number"),
    ([["LeftMaxStepX", 0.02]], "per-foot settings are not supported"),
    ([["Speed", 1]], "unknown moveConfig setting 'Speed'"),
    ([["TorsoWy", 0.1]], "TorsoWy is not supported"),
    ([["Frequency", 0.5]], "unknown moveConfig setting 'Frequency'"),
    ("MaxStepX=0.02", "list of \\[name, value\\] pairs"),
])
def test_bad_settings_are_refused_naming_them(config, message):
    with pytest.raises(BadArgumentsError, match=message):
        apply(BASE, config, "move")
