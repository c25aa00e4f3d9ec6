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


def timeseries(panels: list[tuple[str, dict[str, tuple[list[float], list[float]]], dict[str, float]]],
               path: str | Path, title: str, xlabel: str, ylabel: str,
               width: int = 760, panel: int = 170) -> Path:
    """One panel per ``(name, {series: (xs, ys)}, {mark label: x})``: lines on a shared y range
    per panel (broken where the samples have a gap), a dashed zero line, labelled vertical
    marks (events)."""
    left, right, top = 60, 20, 36
    height = top + panel * max(1, len(panels)) + 30
    img = Image.new("RGB", (width, height), "white")
    d = ImageDraw.Draw(img)
    d.text((left, 10), title, fill="black")
    for i, (name, series, marks) in enumerate(panels):
        y0, y1 = top + i * panel + 18, top + (i + 1) * panel - 22
        xs = [x for xv, _ in series.values() for x in xv] or [0.0, 1.0]
        ys = [y for _, yv in series.values() for y in yv] + [0.0]
        xlo, xhi = min(xs), max(max(xs), min(xs) + 1e-9)
        ylo, yhi = min(ys), max(max(ys), min(ys) + 1e-9)
        px = lambda v: left + (v - xlo) / (xhi - xlo) * (width - left - right)  # noqa: E731
        py = lambda v: y1 - (v - ylo) / (yhi - ylo) * (y1 - y0)  # noqa: E731
        d.text((left, y0 - 16), name, fill="black")
        d.rectangle([left, y0, width - right, y1], outline=(180, 180, 180))
        for xv in np.linspace(left, width - right, 40)[::2]:
            d.line([xv, py(0.0), xv + 6, py(0.0)], fill=(120, 120, 120))
        for k, (label, (xv, yv)) in enumerate(series.items()):
            c = COLOURS[k % len(COLOURS)]
            if len(xv) > 1:  # a gap in the samples (series undefined there) breaks the line
                gap = 5 * float(np.median(np.diff(xv))) if len(xv) > 2 else np.inf
                run = [(px(xv[0]), py(yv[0]))]
                for a0, a, b in zip(xv, xv[1:], yv[1:]):
                    if a - a0 > gap:
                        if len(run) > 1:
                            d.line(run, fill=c, width=2)
                        run = []
                    run.append((px(a), py(b)))
                if len(run) > 1:
                    d.line(run, fill=c, width=2)
            d.text((width - right - 230, y0 + 4 + 12 * k), label, fill=c)
        for k, (label, xv) in enumerate(sorted(marks.items(), key=lambda m: m[1])):
            if xlo <= xv <= xhi:
                d.line([px(xv), y0, px(xv), y1], fill=(200, 0, 0))
                d.text((px(xv) + 3, y1 - 14 - 12 * k), label, fill=(200, 0, 0))
        d.text((4, y0), f"{yhi:.3g}", fill="gray")
        d.text((4, y1 - 10), f"{ylo:.3g}", fill="gray")
        for v in np.linspace(xlo, xhi, 6):
            d.text((px(v) - 12, y1 + 4), f"{v:.3g}", fill="black")
    d.text((width // 2 - 60, height - 16), f"{xlabel}; y: {ylabel}", fill="black")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    img.save(path)
    return path
