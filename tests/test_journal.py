"""ALMemory's journal (services/almemory/journal.py): records, a torn tail, replay."""
from zenoqi.services.almemory import journal as wal
from zenoqi.shared_memory.store import KeyStore


def test_records_replay_in_order_over_the_snapshot(tmp_path):
    path = tmp_path / "mem.journal"
    j = wal.Journal(path)
    j.append("i", [["a", 1], ["b", [1.5, "x"]]], 100.0)
    j.append("i", [["a", 2]], 101.0)
    j.append("r", "b")
    j.append("r", "b")  # removed twice: replay goes on
    j.append("d", "myEvent")
    j.append("e", "myEvent", {"v": 3})
    j.close()
    records, torn = wal.read(path)
    assert torn == 0 and len(records) == 6
    store = KeyStore()
    store.insert("kept", True)
    assert wal.replay(store, records) == 6
    assert store.get("a") == 2 and store.entry("a").timestamp == 101.0
    assert "b" not in store and store.get("kept") is True
    assert store.get("myEvent") == {"v": 3} and store.events() == ["myEvent"]


def test_a_write_cut_short_by_a_kill_is_left_out_and_the_rest_kept(tmp_path):
    path = tmp_path / "mem.journal"
    j = wal.Journal(path)
    for i in range(3):
        j.append("i", [[f"k{i}", i]], 1.0)
    j.close()
    whole = path.read_bytes()
    path.write_bytes(whole + whole[:7])  # a fourth record, torn
    records, torn = wal.read(path)
    assert len(records) == 3 and torn == 7
    assert wal.read(tmp_path / "none.journal") == ([], 0)


def test_truncate_empties_and_appends_go_on(tmp_path):
    path = tmp_path / "mem.journal"
    j = wal.Journal(path)
    j.append("i", [["a", 1]], 1.0)
    j.truncate()
    j.append("i", [["b", 2]], 2.0)
    j.close()
    records, _ = wal.read(path)
    assert records == [["i", [["b", 2]], 2.0]]
