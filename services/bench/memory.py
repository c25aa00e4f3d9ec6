"""``zenoqi bench memory``: remote getData latency, insertData throughput, batched inserts, getListData(100),
the fast access mirror's read time, and what persistence's journal costs a write."""
from __future__ import annotations

import tempfile
import time
from pathlib import Path

import numpy as np

from zenoqi.shared_memory.codec import encode

from .rig import pct, stack


def bench_memory(n: int = 2000) -> None:
    with stack(["ALMemory"], "wall") as st:
        s = st.session
        m = s.service("ALMemory")
        m.insertData("bench/key", 1.0)
        for _ in range(100):
            m.getData("bench/key")
        lat = []
        for _ in range(n):
            t = time.perf_counter()
            m.getData("bench/key")
            lat.append(time.perf_counter() - t)
        print(f"memory: remote getData over loopback, {n} calls: {pct(lat)}")
        lat = []
        for i in range(n):
            t = time.perf_counter()
            m.insertData(f"bench/k{i % 100}", float(i))
            lat.append(time.perf_counter() - t)
        print(f"memory: remote insertData (RPC, one at a time): {1 / np.median(lat):.0f} calls/s")
        batch = 1000
        t = time.perf_counter()
        for i in range(50):
            s.z.put(st.keys.insert(), encode({f"bench/b{j}": float(i) for j in range(batch)}))
        m.getData("bench/key")  # the puts are in order before this reply
        while m.getData("bench/b999") != 49.0:
            time.sleep(0.001)
        el = time.perf_counter() - t
        print(f"memory: batched inserts (put of 1000 keys, as the DCM frame path): {50 * batch / el:.0f} keys/s")
        keys = [f"bench/k{i}" for i in range(100)]
        lat = []
        for _ in range(500):
            t = time.perf_counter()
            m.getListData(keys)
            lat.append(time.perf_counter() - t)
        print(f"memory: getListData of 100 keys: {pct(lat)}")
        from zenoqi.shared_memory import ALMemoryFastAccess
        fast = ALMemoryFastAccess(s)
        fast.connectToVariables(keys[:20])
        for _ in range(100):
            fast.getValues()
        lat = []
        for _ in range(n):
            t = time.perf_counter()
            fast.getValues()
            lat.append(time.perf_counter() - t)
        fast.close()
        print(f"memory: ALMemoryFastAccess.getValues of 20 keys (the client's mirror), {n} reads: {pct(lat)}")
        m2 = s.service("ALMemory")
        t = time.perf_counter()
        ids = [m2.post.insertData(f"bench/p{i % 500}", float(i)) for i in range(20000)]
        m2.wait(ids[-1], 60000)
        el = time.perf_counter() - t
        print(f"memory: posted insertData (NAOqi's post, pipelined), 20000 from one client: {20000 / el:.0f} inserts/s")
        bench_journal(n)


def bench_journal(n: int = 2000) -> None:
    """insertData one at a time and posted, with persistence and its journal off, on, and
    fsynced: one stack each, in one run (ratios are what to read on a shared machine)."""
    modes = {"snapshot only": {"journal": False}, "journal": {"journal": True},
             "journal + fsync": {"journal": True, "journal_fsync": True}}
    rows = []
    for label, extra in modes.items():
        db = Path(tempfile.mkdtemp()) / "mem.msgpack"
        cfg = {"ALMemory": {"persist_path": str(db), "persist_every_s": 5.0, **extra}}
        with stack(["ALMemory"], "wall", cfg) as st:
            m = st.session.service("ALMemory")
            for i in range(100):
                m.insertData(f"bench/w{i}", 0.0)
            lat = []
            for i in range(n):
                t = time.perf_counter()
                m.insertData(f"bench/k{i % 100}", float(i))
                lat.append(time.perf_counter() - t)
            t = time.perf_counter()
            ids = [m.post.insertData(f"bench/p{i % 500}", float(i)) for i in range(10000)]
            m.wait(ids[-1], 60000)
            posted = 10000 / (time.perf_counter() - t)
            rows.append((label, float(np.median(lat)), posted))
    base = rows[0]
    for label, med, posted in rows:
        print(f"memory: insertData with persistence ({label}), {n} calls: p50 {med * 1e3:.3f} ms "
              f"({med / base[1]:.2f}x), posted {posted:.0f} inserts/s ({posted / base[2]:.2f}x)")
