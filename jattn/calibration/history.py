"""``jattn calibrate``: history matching of the invented parameters against the paper's numbers,
its design points run as sweep points (docs/calibration.md).

Wave 1 is the base world and a Latin hypercube over the parameters' ranges. After each wave an
emulator per target is fitted to every run so far (``emulator.fit``), and the next wave's points
are spread over the worlds not yet ruled out (the most space-filling of a Latin hypercube's
candidates that pass, or, when none passes, the least implausible). Every design point runs at
every seed through the sweep engine (``sweep.runner``): points whose upstream config agrees share
it (babbling, the reach model and pointing are made once per seed), a point already run is
current and skipped -- so a killed calibration, run again, picks up where it stopped, and the
designs are the same because the runs are -- and ``client`` puts the points on a Dask cluster.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import numpy as np

from jattn.calibration import emulator
from jattn.calibration.spec import Calibration, Summary, overrides_text
from jattn.core.progress import Progress, no_progress

WORLD_AXIS = "world"
SHOWN_WORLDS = 5  # worlds drawn from the region not ruled out, for Fig. 8's check (worlds.yaml)
NROY_KEPT = 2000  # of the candidates not ruled out, those the artifact keeps (for the figure)


def run_calibration(calibration: Calibration, jobs: int, progress: Progress = no_progress,
                    client: Any = None, say: Callable[[str], None] = lambda _: None) -> dict[str, Any]:
    """Every wave, then the emulators on all runs: what ``write`` records."""
    from scipy.stats import qmc

    began = time.perf_counter()
    base = calibration.base_config()
    params = calibration.parameters
    default_unit = np.array([(p.default - p.low) / (p.high - p.low) for p in params])
    units, labels, waves = [default_unit], ["default"], [1]
    units += list(qmc.LatinHypercube(d=len(params), seed=1).random(calibration.waves[0]))
    labels += [f"w1-{i:03d}" for i in range(calibration.waves[0])]
    waves += [1] * calibration.waves[0]
    runs = _run(calibration, base, np.array(units), labels, jobs, progress, client)
    say(f"wave 1: {len(labels)} worlds x {len(calibration.seeds)} seeds run")
    for wave, size in enumerate(calibration.waves[1:], start=2):
        emulators = _fit(calibration, runs, np.array(units))
        candidates = qmc.LatinHypercube(d=len(params), seed=wave).random(calibration.candidates)
        worst = _worst(calibration, emulators, candidates)
        chosen = _spread(candidates[worst <= calibration.cutoff], size)
        if len(chosen) < size:  # nothing (or too little) passes: the least implausible
            chosen = np.vstack([chosen, candidates[np.argsort(worst)[:size - len(chosen)]]])
        units += list(chosen)
        labels += [f"w{wave}-{i:03d}" for i in range(size)]
        waves += [wave] * size
        runs = _run(calibration, base, np.array(units), labels, jobs, progress, client)
        say(f"wave {wave}: {size} worlds, {int(np.sum(worst <= calibration.cutoff))} of "
            f"{len(candidates)} candidates not ruled out before it")
    unit = np.array(units)
    emulators = _fit(calibration, runs, unit)
    candidates = qmc.LatinHypercube(d=len(params), seed=0).random(calibration.candidates)
    worst = _worst(calibration, emulators, candidates)
    passed = candidates[worst <= calibration.cutoff]
    return {"unit": unit, "labels": labels, "waves": np.array(waves), "runs": runs, "emulators": emulators,
            "candidates": candidates, "worst": worst, "passed": passed, "base": base,
            "wall_s": time.perf_counter() - began}


def _run(calibration: Calibration, base, unit: np.ndarray, labels: list[str], jobs: int, progress: Progress,
         client: Any) -> dict[str, np.ndarray]:
    """Every design point at every seed through the sweep engine; per run, its point, seed and
    the metrics (NaN where a point failed), and each stage's compute."""
    from jattn.core.errors import InputError
    from jattn.sweep.results import metric_values
    from jattn.sweep.runner import run_sweep
    from jattn.sweep.spec import build_sweep

    sweep = build_sweep(_sweep_spec(calibration, base, unit, labels), calibration.base, str(calibration.source),
                        str(calibration.source))
    outcomes = run_sweep(sweep, jobs, progress, client)
    failed = [o for o in outcomes if o.failed]
    if len(failed) == len(outcomes):
        raise InputError(f"{calibration.source}: every design point failed ({failed[0].point.name} in "
                         f"{failed[0].failed[0]}: {failed[0].failed[1]})")
    index = {label: i for i, label in enumerate(labels)}
    point, seed, values = [], [], []
    for outcome in outcomes:
        found = metric_values(sweep, outcome)
        point.append(index[outcome.point.values[WORLD_AXIS]])
        seed.append(outcome.point.seed)
        values.append([np.nan if found[m] is None else float(found[m]) for m in calibration.metrics])
    return {"point": np.array(point), "seed": np.array(seed), "values": np.array(values, dtype=float),
            "failed": [f"{o.point.name} in {o.failed[0]}: {o.failed[1]}" for o in failed]}


def _sweep_spec(calibration: Calibration, base, unit: np.ndarray, labels: list[str]) -> dict[str, Any]:
    """The design as a sweep: one named axis, ``world``, whose values set each point's parameters."""
    worlds = [{"value": label, "set": calibration.settings(values_of(calibration, row), base)}
              for label, row in zip(labels, unit, strict=True)]
    return {"name": calibration.name, "set": list(calibration.fixed), "axes": {WORLD_AXIS: worlds},
            "seeds": list(calibration.seeds), "stages": list(calibration.stages),
            "metrics": list(calibration.metrics)}


def values_of(calibration: Calibration, unit: np.ndarray) -> dict[str, float]:
    """The parameters' values at a point of the unit cube, rounded as a config writes them."""
    return {p.name: round(p.scaled(float(u)), 6) for p, u in zip(calibration.parameters, unit, strict=True)}


def _fit(calibration: Calibration, runs: dict[str, np.ndarray], unit: np.ndarray) -> list[emulator.Emulator]:
    """An emulator per summary (targets, then held out), on every run."""
    return [emulator.fit(unit[runs["point"]], runs["values"][:, m]) for m in range(len(calibration.metrics))]


def _worst(calibration: Calibration, emulators: list[emulator.Emulator], unit: np.ndarray) -> np.ndarray:
    """The largest of the targets' implausibilities at each row of ``unit``."""
    return np.max([emulator.implausibility(e, unit, s.paper, s.paper_sd)
                   for e, s in zip(emulators, calibration.targets, strict=False)], axis=0)


def _spread(candidates: np.ndarray, size: int) -> np.ndarray:
    """``size`` of ``candidates`` far from each other (greedy maximin from the first)."""
    if len(candidates) <= size:
        return candidates
    chosen = [0]
    distance = np.linalg.norm(candidates - candidates[0], axis=1)
    for _ in range(size - 1):
        chosen.append(int(np.argmax(distance)))
        distance = np.minimum(distance, np.linalg.norm(candidates - candidates[chosen[-1]], axis=1))
    return candidates[chosen]


def simulated(calibration: Calibration, runs: dict[str, np.ndarray], points: int) -> np.ndarray:
    """Each design point's mean over its complete runs, per summary (NaN without any)."""
    means = np.full((points, len(calibration.metrics)), np.nan)
    for p in range(points):
        rows = runs["values"][runs["point"] == p]
        rows = rows[np.all(np.isfinite(rows), axis=1)]
        if len(rows):
            means[p] = rows.mean(axis=0)
    return means


def simulated_implausibility(summaries: tuple[Summary, ...], means: np.ndarray, run_var: np.ndarray,
                             seeds: int) -> np.ndarray:
    """Each design point's implausibility from its own runs' mean (not the emulator's), per summary:
    the mean's error is a run's variance over the seeds it averages."""
    paper = np.array([s.paper for s in summaries])
    paper_var = np.array([s.paper_sd ** 2 for s in summaries])
    return np.abs(paper - means) / np.sqrt(paper_var + run_var * (1 + 1 / seeds))


def fitted_point(calibration: Calibration, found: dict[str, Any]) -> tuple[int, np.ndarray, np.ndarray]:
    """The design point whose own runs are least implausible (the largest of its targets'
    implausibilities the smallest), every point's implausibilities and its runs' means (per
    summary: targets, then held out)."""
    means = simulated(calibration, found["runs"], len(found["labels"]))
    run_var = np.array([e.run_var for e in found["emulators"]])
    summaries = (*calibration.targets, *calibration.held_out)
    each = simulated_implausibility(summaries, means, run_var, len(calibration.seeds))
    worst = np.where(np.isnan(each[:, :len(calibration.targets)]).any(axis=1), np.inf,
                     np.nanmax(each[:, :len(calibration.targets)], axis=1))
    return int(np.argmin(worst)), each, means


def settings_text(calibration: Calibration, found: dict[str, Any], point: int) -> list[str]:
    return overrides_text(calibration.settings(values_of(calibration, found["unit"][point]), found["base"]))
