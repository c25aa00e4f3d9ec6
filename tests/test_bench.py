"""The benchmark package: the shared rig starts a real stack and always takes it down; the
timing report reads the services' histograms right; the cheap benchmarks run as commands."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from zenoqi.services.bench import rig
from zenoqi.services.bench.timing import _hist_pct, _report

ROOT = Path(__file__).resolve().parents[1]


def test_the_rig_runs_a_stack_and_stops_it_even_on_an_error():
    pids = {}
    with pytest.raises(RuntimeError, match="on purpose"):
        with rig.stack(["ALMemory"], "wall", timeout=10) as st:
            mem = st.session.service("ALMemory")
            mem.insertData("bench/rig", 7)
            assert mem.getData("bench/rig") == 7
            assert st.keys.insert() == "nao/ALMemory/insert" and st.dir.joinpath("stack.yaml").exists()
            pids = st.supervisor.pids()
            raise RuntimeError("on purpose")
    assert pids["ALMemory"]
    with pytest.raises(ProcessLookupError):
        os.kill(pids["ALMemory"], 0)


def test_histogram_percentiles_and_the_timing_report(tmp_path, capsys):
    assert _hist_pct(np.array([0, 10, 0, 0]), 0.1, 0.5) == pytest.approx(0.2)  # the upper edge of the bin holding it
    assert _hist_pct(np.array([98, 0, 0, 2]), 0.1, 0.99) == pytest.approx(0.4)
    stats = lambda count, over, hist: {"Count": count, "Overruns": over, "Skipped": 2 * over,  # noqa: E731
                                       "JitterHistogram": hist, "JitterHistogramBinMs": 0.1,
                                       "ExecP50Ms": 0.5, "ExecP99Ms": 1.0}
    r0 = {"DCM": stats(0, 0, [0, 0, 0, 0])}
    r1 = {"DCM": stats(100, 1, [90, 10, 0, 0])}
    r2 = {"DCM": stats(250, 4, [120, 20, 5, 5])}
    panels = _report(["DCM"], r0, r1, r2, 1.0, 3, "realtime")
    out = capsys.readouterr().out
    idle, loaded = [line for line in out.splitlines() if line.startswith("DCM")]
    assert idle.split()[2:5] == ["100", "1", "2"] and loaded.split()[3:6] == ["150", "3", "6"]
    assert loaded.split()[10] == "0.40+ms"  # the max: the top bin's edge, + when cycles reached the last bin
    assert set(panels) == {"DCM, idle, realtime", "DCM, 3 clients, realtime"}
    assert len(panels["DCM, 3 clients, realtime"]) == 50  # the histogram counts the phase added


def test_the_cheap_benchmarks_run_as_commands():
    for what in (["scheduler", "--seconds", "0.2"], ["sim"]):
        r = subprocess.run([sys.executable, "-m", "zenoqi.services.bench", *what], cwd=ROOT, capture_output=True,
                           text=True, timeout=120)
        assert r.returncode == 0, r.stderr
        assert what[0] in r.stdout and "machine:" in r.stdout
