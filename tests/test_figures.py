"""The benchmark charts (services/bench/figures.py): matplotlib, headless, files of the size asked."""
import numpy as np
from PIL import Image

from zenoqi.services.bench.figures import _broken, histograms, timeseries


def test_a_histogram_panel_per_series_with_its_marks(tmp_path):
    rng = np.random.default_rng(0)
    p = histograms({"virtual": list(rng.normal(280, 60, 19)), "tilt": list(rng.normal(130, 40, 19)), "none": []},
                   tmp_path / "lead.png", "Lead time", "lead time [ms]", bins=24, xrange=(0, 1200),
                   marks={"200 ms target": 200})
    img = np.asarray(Image.open(p).convert("RGB"))
    assert img.shape[:2] == (130 * 3 + 90, 760)
    assert (img < 250).any(axis=2).mean() > 0.02  # drawn, not blank


def test_a_timeseries_breaks_its_lines_at_gaps_and_marks_events(tmp_path):
    x, y = _broken([0.0, 0.1, 0.2, 0.3, 2.0, 2.1], [1, 2, 3, 4, 5, 6])
    assert np.isnan(x[4]) and np.isnan(y[4]) and len(x) == 7  # the gap 0.3 -> 2.0 is not bridged
    t = list(np.linspace(0, 2, 200))
    p = timeseries([("push", {"first polygon": (t, [np.sin(v) for v in t])}, {"detects": 0.8, "impact": 1.2}),
                    ("walk", {"virtual polygon": (t, [1.0] * 200)}, {})],
                   tmp_path / "ts.png", "CoM margin", "time [s]", "distance inside [cm]")
    assert Image.open(p).size == (1000, 190 * 2 + 80)
