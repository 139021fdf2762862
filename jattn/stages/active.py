"""``active``: Nico chooses which toy to point at, and when it has learned enough (beyond the paper).

Per seed, its caregivers visited once (``episodes/visits``: the scene rendered for the survey
and a tracker calibration per caregiver; its streams ``core/streams.ActiveStreams``). For each
caregiver and each policy of ``active.policies`` (``learning/toy_choice``), Nico points
``active.budget`` times, choosing each toy from its own samples so far. Each policy starts from
the same draws of her responses, so the policies differ only by the toys they choose. Along the way the
stopping rule ``estimate`` records where it would have stopped and what Nico then believed its
accuracy to be. The points go on to the budget, for the learning curves.

Scoring (never seen by a policy), on held-out caregiver-led trials
(``active.test_trials_per_subject`` per caregiver, her toy uniform, her resting pose as
Nico tracks it):

- *same-subject* at n: the paper's RBFN (``rbfn`` section, its CV) trained on her first n
  samples, tested on her trials; averaged over the caregivers.
- *mixed* at n: one network on every caregiver's first n samples, tested on all trials.
- *at the stop*: the same-subject network on her samples up to the stop.

The policies are compared where each seed's curve (same-subject: its mean over the
caregivers) first reaches fixed accuracies below uniform's plateau (``active.levels_same``,
``levels_mixed``): in points per caregiver and in minutes of her time (a point lasts its
episode), and as the factor uniform's points / the policy's, per seed, with 95% intervals
over the seeds.
"""

from __future__ import annotations

import os
import time

import numpy as np
from joblib import Parallel, delayed

from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.core.cores import Leased
from jattn.core.errors import InputError
from jattn.core.progress import Progress, no_progress
from jattn.core.streams import ActiveStreams
from jattn.core.timing import FRAME_S
from jattn.episodes.audience import Audience, Table
from jattn.episodes.people import rest_poses
from jattn.episodes.robot_led import point_for
from jattn.episodes.visits import visit_people
from jattn.evaluation.intervals import crossings, factor_summary, level_summary
from jattn.learning.active import ActiveLearner
from jattn.learning.toy_choice import Collection, collect
from jattn.perception.tracker_model import TrackerModel
from jattn.robot.robot import Robot

REASONS = ("target", "no gain", "budget")  # stop_reason_* codes


def run(config: Config, reach_model: Artifact, jobs: int | None = None, progress: Progress = no_progress
        ) -> tuple[dict[str, np.ndarray], dict]:
    settings = config.active
    if not config.caregiver.subjects:
        raise InputError("caregiver.subjects is empty: active needs the people to point for")
    began = time.perf_counter()
    results = []  # joblib runs one job in this process
    jobs = jobs or min(2, os.cpu_count() or 1)  # the same artifact whatever the number
    for result in Parallel(n_jobs=min(jobs, len(settings.seeds)), return_as="generator")(
            delayed(Leased(one_seed))(config, seed, reach_model.arrays) for seed in settings.seeds):
        results.append(result)
        progress(len(results), len(settings.seeds))
    arrays: dict[str, np.ndarray] = {"seeds": np.array(settings.seeds),
                                     "checkpoints": np.array(settings.checkpoints)}
    for key in results[0]:
        arrays[key] = np.array([result[key] for result in results])  # seeds first
    metrics = _metrics(arrays, settings)
    metrics["wall_s"] = round(time.perf_counter() - began, 1)
    return arrays, metrics


def one_seed(config: Config, seed: int, reach_model: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Every policy on one seed's caregivers: per policy, (subjects, ...) arrays."""
    settings = config.active
    subjects = list(config.caregiver.subjects.values())
    collected: dict[str, list[Collection]] = {policy: [] for policy in settings.policies}
    point_s: dict[str, list[list[float]]] = {policy: [] for policy in settings.policies}

    def visit(robot: Robot, audience: Audience, table: Table, tracker: TrackerModel) -> None:
        for policy in settings.policies:
            run, lengths = _collect(config, seed, policy, robot, audience, table, tracker)
            collected[policy].append(run)
            point_s[policy].append(lengths)

    streams = ActiveStreams(seed)
    people = visit_people(config, subjects, streams.calibration(), reach_model, visit, streams.camera)
    test_rng, test_noise = streams.test(), streams.test_tracker()
    tests = []
    for index in range(len(subjects)):
        toys = test_rng.integers(len(people.toys_true_m), size=settings.test_trials_per_subject)
        tests.append((toys, rest_poses(people, index, people.toys_true_m[toys], test_rng, test_noise)[0]))
    out: dict[str, np.ndarray] = {}
    everyone = list(range(len(subjects)))
    for policy, runs in collected.items():
        scorer = _Scorer(config, people.toys_perceived_m, tests, streams.scoring(policy))
        poses = np.array([run.network.head_poses for run in runs])  # (S, budget, 3)
        targets = np.array([run.network.targets_m for run in runs])
        out[f"same_{policy}"] = np.array([[scorer(poses[s, :n], targets[s, :n], [s])
                                           for n in settings.checkpoints] for s in everyone])
        out[f"mixed_{policy}"] = np.array([scorer(poses[:, :n].reshape(-1, 3), targets[:, :n].reshape(-1, 3),
                                                  everyone) for n in settings.checkpoints])
        out[f"stop_true_{policy}"] = np.array([scorer(poses[s, :run.stop_samples],
                                                      targets[s, :run.stop_samples], [s])
                                               for s, run in enumerate(runs)])
        out[f"stop_samples_{policy}"] = np.array([run.stop_samples for run in runs])
        out[f"stop_reason_{policy}"] = np.array([REASONS.index(run.stop_reason) for run in runs])
        out[f"stop_estimate_{policy}"] = np.array([np.nan if run.stop_estimate is None else run.stop_estimate
                                                  for run in runs])
        out[f"labels_{policy}"] = np.array([run.network.labels for run in runs])
        out[f"think_ms_{policy}"] = np.array([1000 * np.array(run.think_s) for run in runs])
        out[f"point_s_{policy}"] = np.array(point_s[policy])  # (S, budget)
    out["toy_true_m"] = people.toys_true_m
    return out


def _collect(config: Config, seed: int, policy: str, robot: Robot, audience: Audience, table: Table,
             tracker: TrackerModel) -> tuple[Collection, list[float]]:
    """Her ``active.budget`` points by ``policy``, the stop recorded on the way, and how long each
    point lasted (s of her time). The episodes' draws (sightings, responses) and the tracker's
    noise start alike for every policy."""
    index, streams = audience.index, ActiveStreams(seed)
    episodes, noise = streams.episodes(index), streams.tracker(index)
    point_s: list[float] = []

    def point(toy: int) -> tuple[np.ndarray, np.ndarray]:
        episode = point_for(robot, audience, table, episodes, config.collect, config.caregiver,
                            statistical=(tracker, noise), toy=toy)
        # The whole episode, as collect-headpose counts it: the next point begins after her response.
        point_s.append(float(episode.times_s[-1] + FRAME_S))
        return episode.pose_at(episode.complete_s + config.collect.extraction_delay_s), episode.toy_position_m

    return collect(point, policy, "estimate", config.active.budget, config.collect.choice, table.perceived_m,
                   streams.choice(policy, index), through_budget=True), point_s


class _Scorer:
    """The paper's RBFN trained on given samples, scored on the held-out trials of given caregivers."""

    def __init__(self, config: Config, toys_m: np.ndarray, tests: list, rng: np.random.Generator):
        self.settings, self.toys_m, self.tests, self.rng = config.rbfn, toys_m, tests, rng

    def __call__(self, head: np.ndarray, target: np.ndarray, tested: list[int]) -> float:
        test_toys = np.concatenate([self.tests[s][0] for s in tested])
        test_poses = np.concatenate([self.tests[s][1] for s in tested])
        try:
            named = ActiveLearner(self.settings, self.toys_m, self.rng).fit(head, target).name_toys(test_poses)
        except ValueError:  # too few tracked samples to train on: it names nothing
            named = np.full(len(test_toys), -1)
        return float(np.mean(named == test_toys))


def level_key(level: float) -> str:
    """A level's part of a metric's name: 0.8 -> "80"."""
    return f"{100 * level:g}"


def _metrics(arrays: dict[str, np.ndarray], settings) -> dict:
    checkpoints = arrays["checkpoints"]
    # Per seed: same-subject averaged over the caregivers first, as the figure draws it.
    curves = {"same": {p: arrays[f"same_{p}"].mean(axis=1) for p in settings.policies},
              "mixed": {p: arrays[f"mixed_{p}"] for p in settings.policies}}
    levels = {"same": settings.levels_same, "mixed": settings.levels_mixed}
    at = list(checkpoints).index(settings.budget) if settings.budget in checkpoints else len(checkpoints) - 1
    point_s = {p: float(arrays[f"point_s_{p}"].mean()) for p in settings.policies}
    metrics: dict = {"seeds": len(arrays["seeds"]), "budget": settings.budget,
                     "levels_same": list(settings.levels_same), "levels_mixed": list(settings.levels_mixed),
                     "point_s_mean": float(np.mean([arrays[f"point_s_{p}"] for p in settings.policies])),
                     "warnings": []}
    for setting in ("same", "mixed"):
        uniform_at_budget = float(curves[setting]["uniform"][:, at].mean())
        metrics[f"uniform_{setting}_at_budget"] = uniform_at_budget
        for level in levels[setting]:
            if level >= uniform_at_budget:
                metrics["warnings"].append(f"active.levels_{setting} {level} is not below uniform's "
                                           f"{uniform_at_budget:.3f} at the budget: its crossings are read on "
                                           "the plateau, or not within the budget")
            uniform = crossings(checkpoints, curves[setting]["uniform"], level)
            for p in settings.policies:
                name = f"{level_key(level)}_{setting}_{p}"
                metrics[f"points_to_{name}"] = level_summary(checkpoints, curves[setting][p], level)
                # Minutes with each caregiver: her points at the policy's mean point length.
                metrics[f"minutes_to_{name}"] = level_summary(checkpoints * point_s[p] / 60,
                                                              curves[setting][p], level)
                metrics[f"factor_{name}"] = factor_summary(
                    uniform, crossings(checkpoints, curves[setting][p], level), float(checkpoints[-1]))
    for p in settings.policies:
        metrics[f"point_s_mean_{p}"] = point_s[p]
        metrics[f"same_at_budget_{p}"] = float(curves["same"][p][:, at].mean())
        metrics[f"mixed_at_budget_{p}"] = float(curves["mixed"][p][:, at].mean())
        metrics[f"stop_samples_median_{p}"] = float(np.median(arrays[f"stop_samples_{p}"]))
        metrics[f"stop_estimated_accuracy_median_{p}"] = float(np.nanmedian(arrays[f"stop_estimate_{p}"]))
        metrics[f"stop_true_accuracy_median_{p}"] = float(np.median(arrays[f"stop_true_{p}"]))
        metrics[f"stop_estimate_error_median_{p}"] = float(np.nanmedian(
            arrays[f"stop_estimate_{p}"] - arrays[f"stop_true_{p}"]))
        reasons = arrays[f"stop_reason_{p}"].ravel()
        metrics[f"stop_reasons_{p}"] = {name: int(np.sum(reasons == k)) for k, name in enumerate(REASONS)}
        think = arrays[f"think_ms_{p}"].ravel()
        metrics[f"think_ms_median_{p}"] = float(np.median(think))
        metrics[f"think_ms_max_{p}"] = float(think.max())
    return metrics
