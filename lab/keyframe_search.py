r"""Search for keyframes on the simulator: the cross-entropy method, as used to find
StandUpFromBelly and RollOntoBelly (docs/POSTURES.md).

The method keeps a Gaussian over the parameters :math:`x` (bounded to :math:`[lo, hi]`): each
generation draws a population, scores it, and refits mean and spread to the best ``elite``:

.. math:: \mu \leftarrow \mathrm{mean}(x_{elite}), \qquad
          \sigma \leftarrow \max(\mathrm{std}(x_{elite}), \sigma_{min})

:func:`cross_entropy` is that loop, pure (numpy in, numpy out). The shell below plays each
candidate open-loop on :class:`zenoqi.robot_sim.sim.NaoSim` from a start posture. What to search is a
*spec* file (Python) defining

- ``START``: the start posture; ``TEMPLATE``: a keyframe list as in ``transitions.yaml``;
- ``PARAMS``: ``(keyframe index, joint or "t", lo, hi)`` for each searched value;
- ``score(sim) -> float``: higher is better, on the simulator after the move;
- optionally ``MU`` (initial mean), ``SD_FRAC`` (initial spread, fraction of the range),
  ``AFTER`` [s], ``POP``, ``ELITE``, ``ITERS``, ``JITTER``/``JIT_FROM``/``SEEDS`` (score the mean
  over copies whose durations and angles are jittered by up to ``JITTER``, for robustness).

``python -m zenoqi.lab.keyframe_search SPEC.py`` prints each generation and then the best
keyframes as YAML. A run of 400 candidates takes a few minutes on two cores.
"""
from __future__ import annotations

import argparse
import copy
import runpy
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np


def cross_entropy(score: Callable[[np.ndarray], float], mean: np.ndarray, sd: np.ndarray,
                  lo: np.ndarray, hi: np.ndarray, population: int = 40, elite: int = 8,
                  iterations: int = 10, rng: np.random.Generator | None = None,
                  map_fn: Callable[[Callable, Iterable], Iterable] = map,
                  on_iteration: Callable[[int, float, float], None] | None = None) -> tuple[np.ndarray, float]:
    """Maximise ``score`` over the box ``[lo, hi]``; returns the best point seen and its score."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    mean, sd = np.clip(np.asarray(mean, float), lo, hi), np.asarray(sd, float)
    if not (lo.shape == hi.shape == mean.shape == sd.shape) or np.any(hi < lo):
        raise ValueError("cross_entropy: mean, sd, lo and hi need one shape, with lo <= hi")
    if not 0 < elite <= population:
        raise ValueError(f"cross_entropy: need 0 < elite <= population, got {elite} and {population}")
    rng = rng or np.random.default_rng(0)
    floor = (hi - lo) * 0.03
    best_x, best = mean.copy(), -np.inf
    for it in range(iterations):
        X = np.clip(mean + sd * rng.standard_normal((population, mean.size)), lo, hi)
        X[0] = mean  # the current mean is always tried
        f = np.array(list(map_fn(score, list(X))), float)
        order = np.argsort(-f)
        if f[order[0]] > best:
            best, best_x = float(f[order[0]]), X[order[0]].copy()
        top = X[order[:elite]]
        mean, sd = top.mean(axis=0), np.maximum(top.std(axis=0), floor)
        if on_iteration is not None:
            on_iteration(it, float(f[order[0]]), float(np.median(f)))
    return best_x, best


class Spec:
    """A search spec file, and how to turn a parameter vector into keyframes and a score."""

    def __init__(self, path: str) -> None:
        self.path = path
        ns = runpy.run_path(path)
        missing = [k for k in ("START", "TEMPLATE", "PARAMS", "score") if k not in ns]
        if missing:
            raise ValueError(f"{path}: the spec needs {', '.join(missing)}")
        self.ns = ns
        self.params = list(ns["PARAMS"])
        for i, (k, j, a, b) in enumerate(self.params):
            if not 0 <= k < len(ns["TEMPLATE"]) or b < a:
                raise ValueError(f"{path}: PARAMS[{i}] = {(k, j, a, b)}: keyframe index out of range or lo > hi")
        self.lo = np.array([p[2] for p in self.params], float)
        self.hi = np.array([p[3] for p in self.params], float)

    def keyframes(self, x: np.ndarray, jitter_seed: int | None = None) -> list[dict[str, Any]]:
        kfs = copy.deepcopy(self.ns["TEMPLATE"])
        for (k, j, _, _), v in zip(self.params, x):
            if j == "t":
                kfs[k]["t"] = float(v)
            else:
                kfs[k].setdefault("joints", {})[j] = float(v)
        if jitter_seed is not None:
            rng, scale = np.random.default_rng(jitter_seed), float(self.ns.get("JITTER", 0.0))
            for kf in kfs[int(self.ns.get("JIT_FROM", 0)):]:
                kf["t"] *= 1 + scale * rng.uniform(-1, 1)
                for j in kf.get("joints", {}):
                    kf["joints"][j] += scale * rng.uniform(-1, 1)
        return kfs

    def play(self, kfs: list[dict[str, Any]]):
        from zenoqi.robot_sim.sim import NaoSim
        from zenoqi.services.motion.postures.graph import Transition, _keyframe

        from .transitions import run_open_loop
        t = Transition("search", self.ns["START"], "?", tuple(_keyframe("search", i, k) for i, k in enumerate(kfs)))
        sim = NaoSim()
        sim.set_posture(self.ns["START"])
        run_open_loop(sim, t, after=float(self.ns.get("AFTER", 1.0)))
        return sim

    def __call__(self, x: np.ndarray) -> float:
        seeds = self.ns.get("SEEDS") or [None]
        return float(np.mean([self.ns["score"](self.play(self.keyframes(x, s))) for s in seeds]))


def _score_in_worker(x: np.ndarray) -> float:
    if _WORKER_SPEC is None:
        raise RuntimeError("keyframe search: the worker was not given its spec")
    return _WORKER_SPEC(x)


_WORKER_SPEC: Spec | None = None


def _init_worker(path: str) -> None:
    global _WORKER_SPEC
    _WORKER_SPEC = Spec(path)


def main() -> None:
    import multiprocessing

    import yaml
    ap = argparse.ArgumentParser(description="cross-entropy search for keyframes on the simulated NAO")
    ap.add_argument("spec", help="a spec file (see this module's docstring)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args()
    spec = Spec(a.spec)
    ns = spec.ns
    mean = np.array(ns.get("MU", (spec.lo + spec.hi) / 2), float)
    sd = (spec.hi - spec.lo) * float(ns.get("SD_FRAC", 1 / 3))
    with multiprocessing.Pool(a.workers, initializer=_init_worker, initargs=(a.spec,)) as pool:
        best_x, best = cross_entropy(
            _score_in_worker, mean, sd, spec.lo, spec.hi, int(ns.get("POP", 40)), int(ns.get("ELITE", 8)),
            int(ns.get("ITERS", 10)), np.random.default_rng(a.seed), map_fn=pool.map,
            on_iteration=lambda i, b, m: print(f"generation {i}: best {b:.3f}, median {m:.3f}", flush=True))
    print(f"best score {best:.3f}")
    print(yaml.safe_dump(spec.keyframes(best_x), default_flow_style=None, width=200, sort_keys=False))


if __name__ == "__main__":
    main()
