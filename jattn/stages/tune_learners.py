"""``tune-learners``: the equal-effort search for the learners' constants that no source gives.

The comparison (``compare-learners``) is a race, and a race is fair only if every runner had the
same chance to prepare. Every learner of the race's registry gets the same search
(``race/tuning``: what is searched, the rounds, the edges):

- ``tuning.rounds`` rounds of ``tuning.candidates_per_round`` candidates each (a scrambled Sobol
  design), the module's defaults before the first; each later round over ranges moved to the
  best candidate so far;
- each candidate raced in **both settings** on the same ``tuning.seeds`` -- each seed its own
  caregivers drawn from the population, never a seed of the reported curves (an overlap is
  refused) -- on the course ``compare-learners`` builds for a seed, at the comparison's own
  checkpoints and budgets (the passive learner in Nagai's condition, toys placed anew);
- scored by the report's criterion beside the levels: the area under the learning curve over
  log experience (``race/experience.area_under_curve``), the mean of the two settings', averaged
  over the seeds. The best is the winner (the defaults win a tie).

The winners go to the comparison through a config file, never by hand:
``python -m jattn.make.tuned`` (``make tune-learners``) writes ``data/learners_tuned.yaml``
from this artifact -- its digest, the world it ran on, the winners -- and the default config
extends it. The search starts from the modules' defaults whatever that file holds.

**Resumable**: each (learner, candidate, seed) curve is kept in the runs folder's
``.cache/tuning/`` under a digest of what decides it (the world, the candidate, the seed, the
race's code); after a kill, the rerun scores only what is missing, with the same artifact.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
from joblib import Parallel, delayed

import jattn
from jattn.artifacts.digests import sha256_bytes
from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.core import paths
from jattn.core.cores import Leased
from jattn.core.errors import InputError
from jattn.core.progress import Progress, no_progress
from jattn.race import course as courses
from jattn.race import registry, tuning
from jattn.race.course import SETTINGS, Course
from jattn.race.engine import race
from jattn.race.experience import area_under_curve

OBJECTIVE = ("area under the learning curve over log experience (mean accuracy over log10 of experience), "
             "the mean of the same-subject and mixed settings', averaged over the seeds")
# The packages whose code decides a candidate's curves (the cache's key includes their sources).
_RACE_CODE = ("race", "learning", "episodes", "perception", "world", "evaluation", "config", "core")


def curves(learner: str, config: Config, course: Course, setting: dict) -> dict[str, list[float]]:
    """The learner's accuracy at each of its checkpoints in each setting, ``setting`` over its
    module's defaults, in its first condition (the passive learner's: toys placed anew)."""
    item = registry.entry(learner)
    chosen = registry.parameters(item, setting, config, f"tuning candidate {setting}")
    return {name: race(item, config, course, chosen, name).accuracy for name in SETTINGS}


def code_digest() -> str:
    """A digest of the race's code: a change to it makes every cached curve stale."""
    root = Path(jattn.__file__).parent
    files = sorted(path for package in _RACE_CODE for path in (root / package).rglob("*.py"))
    return sha256_bytes(b"".join(path.relative_to(root).as_posix().encode() + b"\0" + path.read_bytes()
                                 for path in files))


class Cache:
    """The curves already scored, one JSON file per (learner, candidate, seed)."""

    def __init__(self, config: Config):
        self.folder = paths.runs() / ".cache" / "tuning"
        self.base = {"world": tuning.world_digest(config), "code": code_digest()}

    def path(self, learner: str, setting: dict, seed: int) -> Path:
        key = json.dumps({**self.base, "learner": learner, "setting": setting, "seed": seed}, sort_keys=True)
        return self.folder / f"{sha256_bytes(key.encode())[:32]}.json"

    def get(self, learner: str, setting: dict, seed: int) -> dict | None:
        try:
            return json.loads(self.path(learner, setting, seed).read_text())
        except (OSError, ValueError):
            return None  # not scored yet (or a file cut short by a kill: scored again)

    def put(self, learner: str, setting: dict, seed: int, found: dict) -> None:
        path = self.path(learner, setting, seed)
        path.parent.mkdir(parents=True, exist_ok=True)
        part = path.with_suffix(f".{os.getpid()}.part")
        part.write_text(json.dumps(found))
        part.replace(path)  # whole or not at all


def run(config: Config, reach_model: Artifact, jobs: int | None = None, progress: Progress = no_progress
        ) -> tuple[dict[str, np.ndarray], dict]:
    settings = config.tuning
    overlap = sorted(set(settings.seeds) & set(config.learners.seeds))
    if overlap:
        raise InputError(f"tuning.seeds and learners.seeds share {overlap}: tune on seeds the "
                         "comparison does not report")
    cache, seeds = Cache(config), list(settings.seeds)
    jobs = jobs or min(2, os.cpu_count() or 1)  # the same artifact whatever the number
    per_learner = 1 + settings.rounds * settings.candidates_per_round
    total = len(seeds) + len(tuning.LEARNERS) * per_learner * len(seeds)
    done, built = 0, {}

    def tick(count: int = 1) -> None:
        nonlocal done
        done += count
        progress(done, total)

    def course(seed: int) -> Course:
        if seed not in built:
            built[seed] = courses.build(config, seed, reach_model)
            tick()
        return built[seed]

    tried: dict[str, list[dict]] = {name: [] for name in tuning.LEARNERS}
    found: dict[str, list[list[dict]]] = {name: [] for name in tuning.LEARNERS}  # per candidate, per seed
    ranges = {name: [tuning.first_ranges(name)] for name in tuning.LEARNERS}
    rounds_of: dict[str, list[int]] = {name: [] for name in tuning.LEARNERS}
    for round_index in range(settings.rounds):
        drawn = {name: ([{}] if round_index == 0 else []) + tuning.design(
            name, ranges[name][-1], settings.candidates_per_round, seeds[0], round_index)
            for name in tuning.LEARNERS}
        tasks = [(name, candidate, seed) for name in tuning.LEARNERS for candidate in drawn[name]
                 for seed in seeds]
        scored = {index: cache.get(*task) for index, task in enumerate(tasks)}  # read once
        missing = [index for index, result in scored.items() if result is None]
        tick(len(tasks) - len(missing))
        if missing:
            for seed in sorted({tasks[index][2] for index in missing}):
                course(seed)
            for index, result in zip(missing, Parallel(n_jobs=jobs, return_as="generator")(
                    delayed(Leased(curves))(tasks[index][0], config, built[tasks[index][2]], tasks[index][1])
                    for index in missing), strict=True):
                cache.put(*tasks[index], result)
                scored[index] = result
                tick()
        in_order = iter(scored[index] for index in range(len(tasks)))  # tasks' own nesting
        for name in tuning.LEARNERS:
            for candidate in drawn[name]:
                tried[name].append(candidate)
                found[name].append([next(in_order) for _ in seeds])
                rounds_of[name].append(round_index)
            if round_index + 1 < settings.rounds:
                best = tried[name][int(np.argmax(_scores(config, name, found[name])))]
                ranges[name].append(tuning.next_ranges(name, ranges[name][-1], best))
    return _results(config, seeds, tried, found, ranges, rounds_of)


def _scores(config: Config, name: str, found: list[list[dict]]) -> np.ndarray:
    """Each candidate's objective: the mean over settings and seeds of its area under the curve."""
    item = registry.entry(name)
    areas = [area_under_curve(registry.checkpoints(config, item, setting),
                              np.array([[curve[setting] for curve in per_seed] for per_seed in found]))
             for setting in SETTINGS]  # each (candidates, seeds)
    return np.mean(areas, axis=0).mean(axis=1)


def _results(config: Config, seeds: list[int], tried: dict, found: dict, ranges: dict, rounds_of: dict
             ) -> tuple[dict[str, np.ndarray], dict]:
    settings = config.tuning
    arrays: dict[str, np.ndarray] = {"seeds": np.array(seeds)}
    metrics: dict = {"seeds": seeds, "rounds": settings.rounds,
                     "candidates_per_round": settings.candidates_per_round,
                     "settings": list(SETTINGS), "edge": tuning.EDGE, "objective": OBJECTIVE,
                     "world_digest": tuning.world_digest(config)}
    for name in tuning.LEARNERS:
        scores = _scores(config, name, found[name])
        best = int(np.argmax(scores))  # the first of equals: the defaults win a tie
        for setting in SETTINGS:  # (candidates, seeds, checkpoints)
            arrays[f"curves_{name}_{setting}"] = np.array([[curve[setting] for curve in per_seed]
                                                           for per_seed in found[name]])
        arrays[f"scores_{name}"] = scores
        arrays[f"rounds_{name}"] = np.array(rounds_of[name])
        ground = tuning.covered(name, ranges[name])
        metrics[f"tuned_{name}"] = {key: {"scale": bound.scale, "first": [bound.low, bound.high],
                                          "searched": list(ground[key]), "physical": bound.why or None}
                                    for key, bound in tuning.SPACE[name].items()}
        metrics[f"ranges_{name}"] = [{key: list(span) for key, span in r.items()} for r in ranges[name]]
        metrics[f"trials_{name}"] = len(tried[name])
        metrics[f"score_default_{name}"] = float(scores[0])
        metrics[f"score_best_{name}"] = float(scores[best])
        metrics[f"best_candidate_{name}"] = best
        metrics[f"best_{name}"] = tried[name][best]
        metrics[f"best_on_edge_{name}"] = tuning.on_edge(name, tried[name][best], ground)
        metrics[f"candidates_{name}"] = tried[name]
    return arrays, metrics
