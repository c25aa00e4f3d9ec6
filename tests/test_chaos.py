"""``zenoqi bench chaos`` in small: each service SIGKILLed once mid-motion, through the real
processes with the launcher restarting them; what the full bench reports must hold on each."""
import pytest

from zenoqi.services.bench.chaos import VICTIMS, bench_chaos


def test_one_kill_of_each_service_leaves_no_hung_call_no_lost_key_and_the_right_state(capsys):
    trials = bench_chaos(kills=4, seed=3)
    assert [t.victim for t in trials] == list(VICTIMS)
    for t in trials:
        assert t.hung == 0, t.calls
        assert t.keys_lost == 0 and t.events_lost == 0, t
        assert t.state_ok, t.state_note
        assert t.answer_s is not None and t.answer_s < 15.0
        assert not t.fell or t.softened, t  # a fall after a kill lands with the legs limp
    motion = trials[0]
    assert any(c.startswith("moveTo: ") for c in motion.calls)  # the walk was the activity
    out = capsys.readouterr().out
    assert "chaos: 4 kills (SIGKILL), seed 3" in out and "ALMotion" in out


def test_unknown_victims_are_named():
    with pytest.raises(ValueError, match="unknown service"):
        bench_chaos(kills=1, victims=("NAOqi",))
