"""``compare-learners``: the active, the passive and the reinforcement learner on one world per seed
(Fig. 8), in both settings, with the control that says where the gain comes from.

Per seed, one statistical world (``episodes/learner_world``, built by ``evaluation/learner_race``):
its own caregivers drawn from the population (``learners.people``), toys, tracker models and
test for all three learners, each with the parameters of ``learners.*`` (the default config holds
``tune-learners``' winners). Seeds run in parallel processes (``--jobs``); each seed's draws are
its own, so the artifact does not depend on the number of processes.

- **Active** (the paper): Nico points (``episodes/robot_led``, statistical tracking), one
  (head pose 2 s after the arm stops, recorded toy position) sample per point, the subjects in
  turn; the RBFN trained as ``train-rbfn`` trains it, at each checkpoint on the first n samples.
- **Passive** (``learning/passive``, after Nagai et al. 2003): per gaze event a caregiver (in
  turn) looks at a toy of her choosing; Nico reads her resting head pose and shifts its gaze;
  replay and a decaying rate. The toys placed anew on the table every event (Nagai's
  condition), and -- mixed only, a control -- where they are (no pairing of her pose with a toy
  is then more frequent than another, ``learning/passive`` says why).
- **Reinforcement** (``learning/reinforcement``, after Triesch et al. 2006): 10 Hz time steps
  with one caregiver at a time (``CaregiverFrames``), the next after every ``rl_session_steps``;
  a step that decays with visits.
- **Settings**: ``mixed``, one learner of all caregivers; ``same``, one per caregiver on her
  experience alone (the paper's Fig. 8 setting), checkpoints counting her experience.
- **The 2x2 control** (mixed): the RBFN and the passive learner's network, each on Nico's
  points and on the passive learner's gaze-following labels.

**Units.** Every learner's experience is counted in her gaze events (one point is one; the
reinforcement learner's events are those its caregivers began) and in her time (each learner's
measured event length: a point as the scene's clock counts it, a passive event as long as one of
her caregiver-led gaze events, a reinforcement step 0.1 s). Where a curve reaches a level, per
seed; factors per seed, never across units.
"""

from __future__ import annotations

import os
import time

import numpy as np
from joblib import Parallel, delayed

from jattn.artifacts import Artifact
from jattn.config import Config
from jattn.core.progress import Progress, no_progress
from jattn.evaluation import learner_race as race
from jattn.evaluation.experience import (
    BASELINES,
    CONTROLS,
    LEARNERS,
    SETTINGS,
    area_under_curve,
    curves_of,
    experience,
)
from jattn.evaluation.intervals import crossings, factor_summary, level_summary, t_interval

SCHEMA = "jattn.learners/2"


def one_seed(config: Config, seed: int, reach_model: dict[str, np.ndarray]) -> dict:
    """Every curve of one seed, and the seconds each learner took."""
    chosen, seconds = race.parameters(config), {}
    started = time.perf_counter()
    world = race.build_world(config, seed, reach_model)
    seconds["world"] = time.perf_counter() - started
    out: dict = {"point_s": world.point_s}
    for learner in LEARNERS:
        started = time.perf_counter()
        for _, setting in curves_of(learner):
            if learner == "active":
                curve = race.active_curve(config, world, chosen.active, setting)
            elif learner == "rl":
                curve, events = race.reinforcement_curve(config, world, chosen.reinforcement, setting)
                out[f"rl_events_{setting}"] = events
            else:
                layout = "moving" if learner == "passive" else "fixed"
                curve = race.passive_curve(config, world, chosen.passive, layout, setting)
            out[f"accuracy_{learner}_{setting}"] = curve
        seconds[learner] = time.perf_counter() - started
    started = time.perf_counter()
    for name, curve in race.control_curves(config, world, chosen, out["accuracy_active_mixed"]).items():
        out[f"control_{name}"] = curve
    seconds["control"] = time.perf_counter() - started
    out["gaze_event_s"] = race.event_s(out["rl_events_mixed"], race.checkpoints(config, "rl", "mixed"))
    return {"curves": out, "seconds": seconds}


def run(config: Config, reach_model: Artifact, jobs: int | None = None, progress: Progress = no_progress
        ) -> tuple[dict[str, np.ndarray], dict]:
    settings = config.learners
    jobs = min(jobs or min(2, os.cpu_count() or 1), len(settings.seeds))
    began = time.perf_counter()
    results = []  # joblib runs one job in this process
    for result in Parallel(n_jobs=jobs, return_as="generator")(
            delayed(one_seed)(config, seed, reach_model.arrays) for seed in settings.seeds):
        results.append(result)
        progress(len(results), len(settings.seeds))
    arrays: dict[str, np.ndarray] = {"seeds": np.array(settings.seeds)}
    for learner in ("active", "passive", "rl"):
        for setting in SETTINGS:
            arrays[f"checkpoints_{learner}_{setting}"] = np.array(race.checkpoints(config, learner, setting))
    for key in results[0]["curves"]:
        arrays[key] = np.array([result["curves"][key] for result in results])  # seeds first
    metrics = _metrics(arrays, settings.levels, len(config.world.toys), config.babble.samples)
    # Speed (varies run to run, like collect-headpose's realtime_factor).
    metrics["wall_s"] = round(time.perf_counter() - began, 1)
    metrics["jobs"] = jobs
    metrics["cpu_s"] = {name: round(sum(result["seconds"][name] for result in results), 1)
                        for name in results[0]["seconds"]}
    return arrays, metrics


def _interval(values: np.ndarray) -> dict:
    mean, low, high = t_interval(values)
    return {"mean": float(mean), "low": float(low), "high": float(high)}


def _metrics(arrays: dict[str, np.ndarray], levels: tuple[float, ...], toys: int,
             babbling_samples: int) -> dict:
    metrics: dict = {"seeds": len(arrays["seeds"]), "chance": 1 / toys, "levels": list(levels),
                     "babbling_samples": babbling_samples,
                     "point_s_mean": float(arrays["point_s"].mean()),
                     "gaze_event_s_mean": float(arrays["gaze_event_s"].mean())}
    for learner in LEARNERS:
        for _, setting in curves_of(learner):
            name, curves = f"{learner}_{setting}", arrays[f"accuracy_{learner}_{setting}"]
            key = "passive" if learner == "passive_fixed" else learner
            steps = arrays[f"checkpoints_{key}_{setting}"]
            metrics[f"final_accuracy_{name}"] = _interval(curves[:, -1])
            metrics[f"auc_{name}"] = float(area_under_curve(steps, curves).mean())
            metrics[f"budget_{name}"] = int(arrays[f"checkpoints_{key}_{setting}"][-1])
            for level in levels:
                for unit in ("events", "time"):
                    metrics[f"{unit}_to_{round(100 * level)}_{name}"] = level_summary(
                        experience(arrays, learner, setting, unit), curves, level)
    for setting in ("same", "mixed"):
        for level in levels:
            for unit in ("events", "time"):
                active = crossings(experience(arrays, "active", setting, unit),
                                   arrays[f"accuracy_active_{setting}"], level)
                for baseline in BASELINES:
                    axis = experience(arrays, baseline, setting, unit)
                    found = crossings(axis, arrays[f"accuracy_{baseline}_{setting}"], level)
                    metrics[f"factor_{unit}_{round(100 * level)}_{baseline}_{setting}"] = factor_summary(
                        found, active, axis[:, -1])
    for name in CONTROLS:
        curves = arrays[f"control_{name}"]
        metrics[f"control_final_accuracy_{name}"] = _interval(curves[:, -1])
        for level in levels:
            metrics[f"control_samples_to_{round(100 * level)}_{name}"] = level_summary(
                arrays["checkpoints_active_mixed"], curves, level)
    return metrics
