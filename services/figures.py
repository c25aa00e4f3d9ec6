"""Small PNG charts for the benchmark report, drawn with Pillow (no plotting library needed):
one histogram panel per series, sharing the x axis."""
from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

COLOURS = [(31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189), (140, 86, 75)]


def histograms(series: dict[str, list[float]], path: str | Path, title: str, xlabel: str,
               bins: int = 20, xrange: tuple[float, float] | None = None, marks: dict[str, float] | None = None,
               width: int = 760, panel: int = 130) -> Path:
    """One panel per series; ``marks`` draws labelled vertical lines (targets) on every panel."""
    values = [v for vs in series.values() for v in vs]
    lo, hi = xrange if xrange else ((min(values), max(values)) if values else (0.0, 1.0))
    if hi <= lo:
        hi = lo + 1.0
    edges = np.linspace(lo, hi, bins + 1)
    left, right, top = 60, 20, 36
    height = top + panel * max(1, len(series)) + 44
    img = Image.new("RGB", (width, height), "white")
    d = ImageDraw.Draw(img)
    d.text((left, 10), title, fill="black")
    x = lambda v: left + (v - lo) / (hi - lo) * (width - left - right)  # noqa: E731
    for i, (name, vs) in enumerate(series.items()):
        y0, y1 = top + i * panel + 18, top + (i + 1) * panel - 6
        counts, _ = np.histogram(np.clip(vs, lo, hi), edges) if vs else (np.zeros(bins), edges)
        peak = max(1, int(counts.max()))
        d.text((left, y0 - 16), f"{name} (n={len(vs)})", fill=COLOURS[i % len(COLOURS)])
        for c, a, b in zip(counts, edges[:-1], edges[1:]):
            if c:
                h = (y1 - y0) * c / peak
                d.rectangle([x(a) + 1, y1 - h, x(b) - 1, y1], fill=COLOURS[i % len(COLOURS)])
        d.line([left, y1, width - right, y1], fill="black")
        d.text((8, y0), str(peak), fill="gray")
        for label, v in (marks or {}).items():
            if lo <= v <= hi:
                d.line([x(v), y0, x(v), y1], fill=(200, 0, 0))
                d.text((x(v) + 3, y0), label, fill=(200, 0, 0))
    yb = top + panel * max(1, len(series)) - 6
    for v in np.linspace(lo, hi, 6):
        d.line([x(v), yb, x(v), yb + 4], fill="black")
        d.text((x(v) - 12, yb + 6), f"{v:g}", fill="black")
    d.text((width // 2 - 40, yb + 22), xlabel, fill="black")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    img.save(path)
    return path
