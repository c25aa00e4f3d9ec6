"""The benchmark report's charts, drawn with matplotlib's headless Agg backend: one panel per
series sharing the x axis, units on both axes, ticks at round values, legends clear of the data.
"""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display: files only (set before pyplot is imported)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

#: the marks' colours (targets and events), after the series' own
MARK_COLOURS = ["#c0392b", "#7f8c8d", "#8e44ad", "#16a085", "#d35400"]
DPI = 100


def _save(fig, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def histograms(series: dict[str, list[float]], path: str | Path, title: str, xlabel: str,
               bins: int = 20, xrange: tuple[float, float] | None = None, marks: dict[str, float] | None = None,
               width: int = 760, panel: int = 130) -> Path:
    """One histogram panel per series (values beyond ``xrange`` counted in its end bins);
    ``marks`` draws labelled vertical lines (targets) on every panel."""
    values = [v for vs in series.values() for v in vs]
    lo, hi = xrange if xrange else ((min(values), max(values)) if values else (0.0, 1.0))
    if hi <= lo:
        hi = lo + 1.0
    edges = np.linspace(lo, hi, bins + 1)
    n = max(1, len(series))
    fig, axes = plt.subplots(n, 1, sharex=True, squeeze=False,
                             figsize=(width / DPI, (panel * n + 90) / DPI), layout="constrained")
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (ax, (name, vs)) in enumerate(zip(axes[:, 0], series.items())):
        ax.hist(
            np.clip(vs, lo, hi) if vs else [],
            bins=edges,
            color=colours[i % len(colours)],
            label=f"{name} (n={len(vs)})",
        )
        for k, (label, v) in enumerate((marks or {}).items()):
            if lo <= v <= hi:
                ax.axvline(v, color=MARK_COLOURS[k % len(MARK_COLOURS)], linestyle="--", linewidth=1.2, label=label)
        if not vs:
            ax.set_ylim(0, 1)
        ax.set_ylabel("count")
        ax.yaxis.get_major_locator().set_params(integer=True)
        ax.legend(loc="upper right", fontsize="small", framealpha=0.9)
        ax.grid(axis="y", alpha=0.3)
    axes[-1, 0].set_xlabel(xlabel)
    axes[-1, 0].set_xlim(lo, hi)
    fig.suptitle(title, fontsize="medium")
    return _save(fig, path)


def _broken(xs: list[float], ys: list[float]) -> tuple[np.ndarray, np.ndarray]:
    """The samples with a NaN in every gap longer than five typical steps (the series was
    undefined there: the line breaks rather than bridging it)."""
    x, y = np.asarray(xs, float), np.asarray(ys, float)
    if len(x) < 3:
        return x, y
    gaps = np.flatnonzero(np.diff(x) > 5 * float(np.median(np.diff(x))))
    return np.insert(x, gaps + 1, np.nan), np.insert(y, gaps + 1, np.nan)


def timeseries(panels: list[tuple[str, dict[str, tuple[list[float], list[float]]], dict[str, float]]],
               path: str | Path, title: str, xlabel: str, ylabel: str,
               width: int = 1000, panel: int = 190) -> Path:
    """One panel per ``(name, {series: (xs, ys)}, {mark label: x})``: lines (broken where the
    samples have a gap), a dashed zero line, labelled vertical marks (events)."""
    n = max(1, len(panels))
    fig, axes = plt.subplots(n, 1, squeeze=False, figsize=(width / DPI, (panel * n + 80) / DPI), layout="constrained")
    for ax, (name, series, marks) in zip(axes[:, 0], panels):
        for label, (xs, ys) in series.items():
            if xs:
                ax.plot(*_broken(xs, ys), linewidth=1.6, label=label)
        ax.axhline(0.0, color="black", linestyle=":", linewidth=1.0)
        for k, (label, xv) in enumerate(sorted(marks.items(), key=lambda m: m[1])):
            ax.axvline(xv, color=MARK_COLOURS[k % len(MARK_COLOURS)], linestyle="--", linewidth=1.2, label=label)
        ax.set_title(name, fontsize="small", loc="left")
        ax.set_ylabel(ylabel)
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
        # the legend beside the plot, never over the curves
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="x-small", framealpha=0.9)
    fig.suptitle(title, fontsize="medium")
    return _save(fig, path)
