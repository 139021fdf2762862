"""``tune-learners``: the equal-budget search for the learners' parameters that no source gives.

The comparison (``compare-learners``) is a race, and a race is fair only if every runner had the
same chance to prepare. Every learner gets the same search:

- the tuned parameters of ``SPACE`` below (only parameters marked "not in the source" in its
  module; the others keep the module's values): its module's defaults first, then a scrambled
  Sobol design of at least ``tuning.candidates_per_dimension`` candidates per tuned dimension
  (rounded up to a power of two, Sobol's balance), log-scaled for rates and scales;
- each scored on the same ``tuning.seeds`` -- each seed its own caregivers drawn from the
  population, never a seed of the reported curves (``learners.seeds``; an overlap is refused) --
  on the course (people and test) ``compare-learners`` builds for a seed, in the mixed setting, at the
  comparison's own checkpoints and budgets;
- by one objective, the one the report gives beside the levels: the area under the learning
  curve over log experience (``race/experience.area_under_curve``: the mean accuracy over
  log10 of experience), averaged over the seeds.

A winner within ``EDGE`` of a range's end (in the range's own scale) is flagged: the range should
have been wider. The passive learner is tuned in Nagai's condition (toys placed anew every
event); the fixed-table run uses the same values. The winners are metrics (``best``); they enter
the comparison when copied into ``learners.active`` / ``learners.passive`` /
``learners.reinforcement`` (the default config holds this search's). The search does not read
those overrides: it starts from the modules' defaults, so it gives the same answer whatever the
config currently holds.
"""

from __future__ import annotations

import math
import os
import warnings

import numpy as np
from joblib import Parallel, delayed
from scipy.stats import qmc

from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.core.cores import Leased
from jattn.core.errors import InputError
from jattn.core.progress import Progress, no_progress
from jattn.race import course as courses
from jattn.race import registry
from jattn.race.course import Course
from jattn.race.engine import race
from jattn.race.experience import area_under_curve

EDGE = 0.05  # a winner this close to a range's end (share of the range, in its scale) is flagged
# Per learner: parameter -> (scale, low, high). Every one is "not in the source" in its module.
SPACE: dict[str, dict[str, tuple[str, float, float]]] = {
    "active": {"spread_scale": ("log", 0.25, 4.0), "goal_scale": ("log", 0.1, 10.0)},
    "passive": {"learning_rate": ("log", 0.03, 3.0), "rate_decay_updates": ("log", 3e3, 3e5),
                "capture_deg": ("linear", 4.0, 30.0), "gate_midpoint_events": ("log", 1e3, 1e5)},
    "reinforcement": {"learning_rate": ("log", 0.01, 1.0), "rate_decay_visits": ("log", 30.0, 3e4),
                      "temperature": ("log", 0.01, 1.0), "discount": ("linear", 0.3, 0.97)},
}
# The learners searched: every learner of the race's registry (a test checks each has a space).
LEARNERS = tuple(SPACE)


def design_size(learner: str, per_dimension: int) -> int:
    """Sobol points for a learner: at least ``per_dimension`` per tuned dimension, a power of two."""
    return 2 ** math.ceil(math.log2(per_dimension * len(SPACE[learner])))


def _value(scale: str, low: float, high: float, share: float) -> float:
    if scale == "log":
        value = math.exp(math.log(low) + share * (math.log(high) - math.log(low)))
    else:
        value = low + share * (high - low)
    return float(f"{value:.3g}")  # what a config would hold: the values scored


def candidates(learner: str, per_dimension: int, seed: int) -> list[dict[str, float]]:
    """{} (the module's defaults), then a scrambled Sobol design over ``SPACE[learner]``."""
    space = SPACE[learner]
    sobol = qmc.Sobol(len(space), scramble=True, seed=np.random.default_rng([seed, len(space)]))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # a power of two: balanced
        points = sobol.random(design_size(learner, per_dimension))
    return [{}] + [{name: _value(*bounds, share)
                    for (name, bounds), share in zip(space.items(), point, strict=True)} for point in points]


def on_edge(learner: str, setting: dict[str, float]) -> list[str]:
    """The tuned parameters of ``setting`` within ``EDGE`` of their range's end."""
    flagged = []
    for name, value in setting.items():
        scale, low, high = SPACE[learner][name]
        if scale == "log":
            value, low, high = math.log(value), math.log(low), math.log(high)
        share = (value - low) / (high - low)
        if share < EDGE or share > 1 - EDGE:
            flagged.append(name)
    return flagged


def curve(learner: str, config: Config, course: Course, setting: dict) -> list[float]:
    """The learner's mixed-setting accuracy at each of its checkpoints with ``setting`` over its
    defaults, in its first condition (the passive learner's: toys placed anew)."""
    item = registry.entry(learner)
    chosen = registry.parameters(item, setting, config, f"tuning candidate {setting}")
    return race(item, config, course, chosen, "mixed").accuracy


def run(config: Config, reach_model: Artifact, jobs: int | None = None, progress: Progress = no_progress
        ) -> tuple[dict[str, np.ndarray], dict]:
    settings = config.tuning
    overlap = sorted(set(settings.seeds) & set(config.learners.seeds))
    if overlap:
        raise InputError(f"tuning.seeds and learners.seeds share {overlap}: tune on seeds the "
                         "comparison does not report")
    drawn = {name: candidates(name, settings.candidates_per_dimension, settings.seeds[0]) for name in LEARNERS}
    tasks = [(name, index, seed) for seed in settings.seeds for name in LEARNERS
             for index in range(len(drawn[name]))]
    done = 0

    def tick() -> None:
        nonlocal done
        done += 1
        progress(done, len(settings.seeds) + len(tasks))

    built = {}
    for seed in settings.seeds:
        built[seed] = courses.build(config, seed, reach_model)
        tick()
    results = []  # joblib runs one job in this process
    jobs = jobs or min(2, os.cpu_count() or 1)  # the same artifact whatever the number
    for result in Parallel(n_jobs=jobs, return_as="generator")(
            delayed(Leased(curve))(name, config, built[seed], drawn[name][index])
            for name, index, seed in tasks):
        results.append(result)
        tick()
    found = dict(zip(tasks, results, strict=True))
    arrays: dict[str, np.ndarray] = {"seeds": np.array(settings.seeds)}
    metrics: dict = {"candidates_per_dimension": settings.candidates_per_dimension,
                     "seeds": list(settings.seeds),
                     "setting": "mixed", "edge": EDGE,
                     "objective": "area under the learning curve over log experience (mean accuracy over "
                                  "log10 of experience), averaged over the seeds"}
    for name in LEARNERS:
        steps = registry.checkpoints(config, registry.entry(name), "mixed")
        curves = np.array([[found[name, index, seed] for seed in settings.seeds]
                           for index in range(len(drawn[name]))])  # (candidates, seeds, checkpoints)
        scores = area_under_curve(steps, curves).mean(axis=1)
        best = int(np.argmax(scores))  # the first of equals: the defaults win a tie
        arrays[f"curves_{name}"] = curves
        arrays[f"scores_{name}"] = scores
        metrics[f"tuned_{name}"] = {key: list(bounds) for key, bounds in SPACE[name].items()}
        metrics[f"score_default_{name}"] = float(scores[0])
        metrics[f"score_best_{name}"] = float(scores[best])
        metrics[f"best_candidate_{name}"] = best
        metrics[f"best_{name}"] = drawn[name][best]
        metrics[f"best_on_edge_{name}"] = on_edge(name, drawn[name][best])
        metrics[f"candidates_{name}"] = drawn[name]
    return arrays, metrics
