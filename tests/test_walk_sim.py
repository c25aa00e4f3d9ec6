"""walk_sim's command line: a setting it does not know, or a bad value, is refused by name."""
import pytest

from zenoqi.services.bench.walk_sim import main


@pytest.mark.parametrize("setting, named", [("nope=1", "nope"), ("push_gain=9", "push_gain")])
def test_a_bad_setting_is_refused_naming_it(setting, named, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--set", setting])
    assert exc.value.code == 2 and named in capsys.readouterr().err
