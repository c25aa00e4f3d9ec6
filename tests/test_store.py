import pytest

from zenoqi.shared_memory.errors import BadArgumentsError, KeyNotFoundError
from zenoqi.shared_memory.store import KeyStore


def make():
    t = [100.0]
    store = KeyStore(history_size=3, clock=lambda: t[0])
    return store, t


def test_insert_get_timestamp():
    s, t = make()
    assert s.insert("a", 1) is True
    t[0] = 101.5
    assert s.insert("a", 2) is False
    assert s.get("a") == 2 and s.entry("a").timestamp == 101.5


def test_missing_key_error_names_key():
    s, _ = make()
    with pytest.raises(KeyNotFoundError, match="'nope'"):
        s.get("nope")
    with pytest.raises(KeyNotFoundError, match="'x', 'y'"):
        s.get_many(["x", "y"])


def test_insert_many_is_all_or_nothing():
    s, _ = make()
    s.insert("a", 1)
    with pytest.raises(BadArgumentsError):
        s.insert_many([("b", 2), (3, 4)])
    assert "b" not in s and s.get("a") == 1


@pytest.mark.parametrize("bad", ["", " a", 5, None])
def test_bad_keys(bad):
    s, _ = make()
    with pytest.raises(BadArgumentsError):
        s.insert(bad, 1)


def test_event_history_is_bounded():
    s, t = make()
    for i in range(5):
        t[0] = float(i)
        s.raise_event("ev", i)
    assert s.history("ev") == [[2, 2.0], [3, 3.0], [4, 4.0]]
    assert s.get("ev") == 4 and s.events() == ["ev"]


def test_remove_and_snapshot_roundtrip():
    s, _ = make()
    s.insert("a", [1, 2])
    s.declare_event("e")
    snap = s.snapshot()
    s.remove("a")
    assert "a" not in s
    s2 = KeyStore()
    s2.restore(snap)
    assert s2.get("a") == [1, 2] and s2.events() == ["e"]


def test_history_size_validated():
    with pytest.raises(ValueError, match="history_size"):
        KeyStore(history_size=0)


@pytest.mark.parametrize("bad, said", [("a/*/b", r"'\*' may not appear"), ("a/**", r"'\*' may not appear"),
                                       ("x$*", r"'\$' '\*' may not appear"), ("k?sel=1", r"'\?' may not appear"),
                                       ("a#b", "'#'"), ("@admin", "'@'"), ("a//b", "an empty part"),
                                       ("/a", "leading or trailing"), ("a/", "leading or trailing")])
def test_a_key_is_a_name_not_a_pattern(bad, said):
    s, _ = make()
    for op in (lambda: s.insert(bad, 1), lambda: s.declare_event(bad), lambda: s.insert_many([("ok", 1), (bad, 2)])):
        with pytest.raises(BadArgumentsError, match=said):
            op()
    assert "ok" not in s
    s.insert("Device/SubDeviceList/HeadYaw/Position/Sensor/Value", 0.1)  # NAOqi's names stay names
