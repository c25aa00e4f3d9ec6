"""The DCM's timed-command semantics, pinned by a table of cases."""
import pytest

from zenoqi.services.dcm.commands import MAX_PENDING, CommandError, Timeline, parse_commands

# (pending before, update type, new commands, now, expected pending after) ; times in ms
CASES = [
    ([(100, 1.0), (200, 2.0)], "Merge", [(150, 5.0)], 0, [(100, 1.0), (150, 5.0), (200, 2.0)]),
    ([(100, 1.0), (200, 2.0)], "Merge", [(200, 9.0)], 0, [(100, 1.0), (200, 9.0)]),
    ([(100, 1.0), (200, 2.0)], "ClearAll", [(300, 3.0)], 0, [(300, 3.0)]),
    ([(100, 1.0), (200, 2.0)], "ClearAll", [], 0, []),
    ([(100, 1.0), (200, 2.0), (300, 3.0)], "ClearAfter", [(150, 5.0)], 0, [(100, 1.0), (150, 5.0)]),
    ([(100, 1.0), (200, 2.0), (300, 3.0)], "ClearBefore", [(250, 5.0)], 0, [(250, 5.0), (300, 3.0)]),
    ([(100, 1.0), (200, 2.0)], "ClearBefore", [(50, 5.0)], 0, [(50, 5.0), (100, 1.0), (200, 2.0)]),
]


@pytest.mark.parametrize("before,update,new,now,after", CASES)
def test_update_types(before, update, new, now, after):
    tl = Timeline(value=0.0, pending=list(before))
    tl.add(update, list(new), now)
    assert tl.pending == after


def test_linear_interpolation_and_resend():
    tl = Timeline(value=0.0, time=0.0)
    tl.add("ClearAll", [(100.0, 1.0), (200.0, -1.0)], now=0.0)
    assert [tl.advance(t) for t in (0, 50, 100, 150, 200, 250, 1000)] == pytest.approx(
        [0.0, 0.5, 1.0, 0.0, -1.0, -1.0, -1.0])
    assert tl.pending == []


def test_interpolation_starts_from_current_value_not_old_command():
    tl = Timeline(value=0.0, time=0.0)
    tl.advance(5000)  # long idle
    tl.add("ClearAll", [(6000.0, 1.0)], now=5000.0)
    assert tl.advance(5500) == pytest.approx(0.5)


def test_pending_limit():
    tl = Timeline(value=0.0)
    tl.add("Merge", [(float(t), 0.0) for t in range(1, MAX_PENDING + 1)], 0)
    with pytest.raises(CommandError, match="512"):
        tl.add("Merge", [(10000.0, 0.0)], 0)
    assert len(tl.pending) == MAX_PENDING  # the failed add changed nothing


def test_unknown_update_type():
    with pytest.raises(CommandError, match="ClearSome"):
        Timeline(0.0).add("ClearSome", [(1.0, 1.0)], 0)


@pytest.mark.parametrize("raw,msg", [
    ("x", "must be a list"), ([[1.0]], "command 0"), ([[1.0, "t"]], "numbers"),
    ([[float("nan"), 1]], "NaN"), ([[True, 1]], "numbers"),
])
def test_parse_errors(raw, msg):
    with pytest.raises(CommandError, match=msg):
        parse_commands(raw, "HeadYaw/Position/Actuator/Value")


def test_parse_accepts_importance():
    assert parse_commands([[0.5, 100, 0]], "x") == [(100.0, 0.5)]
