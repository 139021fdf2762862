"""``compare-learners``: every learner of the race's registry (``race/registry``: the active, the
passive, the reinforcement and the bandit learner) on one course per seed (Fig. 8), in both
settings, with the control that says where the gain comes from.

Per seed, one course (``race/course``): its own caregivers drawn from the population
(``learners.people``), toys, tracker models and test for all the learners, each with its
module's constants overridden by the tuning's winners (``tuned.*``, ``data/learners_tuned.yaml``)
and those by ``learners.*``. Seeds run in parallel processes (``--jobs``); each seed's draws are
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
  with one caregiver at a time (``CaregiverFrames``), the next after every
  ``reinforcement_session_steps``; a step that decays with visits.
- **Bandit** (``learning/bandit``, LinUCB): the reinforcement learner's sessions, frame for
  frame, and its pose cells and reward, without credit over time.
- **Settings**: ``mixed``, one learner of all caregivers; ``same``, one per caregiver on her
  experience alone (the paper's Fig. 8 setting), checkpoints counting her experience.
- **The 2x2 control** (mixed): the RBFN and the passive learner's network, each on Nico's
  points and on labels that differ from them only in who chose the toy (``race/control``).

**Units.** Every learner's experience is counted in her gaze events (one point is one; the 10 Hz
learners' events are those its caregivers began) and in her time (each learner's measured event
length: a point as the scene's clock counts it, a passive event as long as one of her
caregiver-led gaze events, a 10 Hz step 0.1 s); and in the paper's (a baseline's own samples or
steps over Nico's points plus its babbling). Where a curve reaches a level, per seed, is censored
data: Kaplan-Meier medians over seeds and their ratios (``evaluation/censored``), never across
units.
"""

from __future__ import annotations

import os
import time

import numpy as np
from joblib import Parallel, delayed

from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.core.cores import Leased
from jattn.core.progress import Progress, no_progress
from jattn.evaluation.censored import MIN_SEEDS, crossings_of, factor_summary, level_summary
from jattn.evaluation.intervals import share_interval
from jattn.race import course as courses
from jattn.race import registry
from jattn.race.control import CONTROLS, control_curves
from jattn.race.course import SETTINGS
from jattn.race.engine import event_s, race
from jattn.race.experience import UNITS, area_under_curve, experience
from jattn.race.learner import FRAMES
from jattn.race.tuning import world_digest


def one_seed(config: Config, seed: int, reach_model: dict[str, np.ndarray]) -> dict:
    """Every curve of one seed, and the seconds each learner took."""
    started = time.perf_counter()
    course = courses.build(config, seed, reach_model)
    built_s = time.perf_counter() - started
    curves, seconds = race_course(config, course)
    return {"curves": curves, "seconds": {"course": built_s, **seconds}}


def race_course(config: Config, course: courses.Course) -> tuple[dict, dict[str, float]]:
    """Every learner of the registry on ``course``, in each of its conditions and settings, and the
    2x2 control: the seed's curves, and the seconds each took."""
    chosen, seconds = registry.chosen(config), {}
    out: dict = {"point_s": course.point_s}
    for item, run in registry.runs():
        started = time.perf_counter()
        for setting in run.settings:
            curve = race(item, config, course, chosen[item.name], setting, run)
            out[f"accuracy_{run.key}_{setting}"] = curve.accuracy
            if item.unit == FRAMES:  # its events are those her stream began, not its steps
                out[f"{run.key}_events_{setting}"] = curve.events
        seconds[run.key] = time.perf_counter() - started
    started = time.perf_counter()
    for name, curve in control_curves(config, course, chosen, out["accuracy_active_mixed"]).items():
        out[f"control_{name}"] = curve
    seconds["control"] = time.perf_counter() - started
    # Her mean gaze-event length, from the 10 Hz learner's stream: a passive event lasts as long.
    frames = next(item for item in registry.LEARNERS if item.unit == FRAMES)
    out["gaze_event_s"] = event_s(out[f"{frames.artifact_key}_events_mixed"],
                                  registry.checkpoints(config, frames, "mixed"))
    return out, seconds


def run(config: Config, reach_model: Artifact, jobs: int | None = None, progress: Progress = no_progress
        ) -> tuple[dict[str, np.ndarray], dict]:
    settings = config.learners
    jobs = min(jobs or min(2, os.cpu_count() or 1), len(settings.seeds))
    began = time.perf_counter()
    results = []  # joblib runs one job in this process
    for result in Parallel(n_jobs=jobs, return_as="generator")(
            delayed(Leased(one_seed))(config, seed, reach_model.arrays) for seed in settings.seeds):
        results.append(result)
        progress(len(results), len(settings.seeds))
    arrays: dict[str, np.ndarray] = {"seeds": np.array(settings.seeds)}
    for item in registry.LEARNERS:
        for setting in SETTINGS:
            arrays[f"checkpoints_{item.artifact_key}_{setting}"] = np.array(registry.checkpoints(config, item,
                                                                                                 setting))
    for key in results[0]["curves"]:
        arrays[key] = np.array([result["curves"][key] for result in results])  # seeds first
    metrics = _metrics(arrays, config)
    # Speed (varies run to run, like collect-headpose's realtime_factor).
    metrics["wall_s"] = round(time.perf_counter() - began, 1)
    metrics["jobs"] = jobs
    metrics["cpu_s"] = {name: round(sum(result["seconds"][name] for result in results), 1)
                        for name in results[0]["seconds"]}
    return arrays, metrics


def _interval(values: np.ndarray) -> dict:
    """An accuracy's mean over seeds and its 95% interval (on the logit scale, so that it stays in
    [0, 1]: ``share_interval``); no interval below ``MIN_SEEDS`` seeds."""
    mean, low, high = share_interval(values)
    if len(values) < MIN_SEEDS:
        return {"mean": float(mean), "low": None, "high": None, "seeds": len(values)}
    return {"mean": float(mean), "low": float(low), "high": float(high), "seeds": len(values)}


def _metrics(arrays: dict[str, np.ndarray], config: Config) -> dict:
    levels, babbling = config.learners.levels, config.babble.samples
    metrics: dict = {"seeds": len(arrays["seeds"]), "chance": 1 / len(config.world.toys),
                     "levels": list(levels),
                     "babbling_samples": babbling,
                     "point_s_mean": float(arrays["point_s"].mean()),
                     "gaze_event_s_mean": float(arrays["gaze_event_s"].mean()),
                     "tuning": {"digest": config.tuned.tuning or None,
                                "world_matches": config.tuned.world == world_digest(config)}}
    found: dict = {}  # (run key, setting, level, unit) -> (per-seed crossings, budgets)
    for item, run in registry.runs():
        for setting in run.settings:
            name, curves = f"{run.key}_{setting}", arrays[f"accuracy_{run.key}_{setting}"]
            steps = arrays[f"checkpoints_{item.artifact_key}_{setting}"]
            metrics[f"final_accuracy_{name}"] = _interval(curves[:, -1])
            metrics[f"auc_{name}"] = float(area_under_curve(steps, curves).mean())
            metrics[f"budget_{name}"] = int(steps[-1])
            for level in levels:
                for unit in (*UNITS, "own"):
                    axis = steps if unit == "own" else experience(arrays, run.key, setting, unit)
                    found[run.key, setting, level, unit] = crossings_of(axis, curves, level)
                for unit in UNITS:
                    metrics[f"{unit}_to_{round(100 * level)}_{name}"] = level_summary(
                        *found[run.key, setting, level, unit])
    reference = registry.entry(registry.REFERENCE).artifact_key
    baselines = [run.key for item, run in registry.runs() if run.baseline and item.name != registry.REFERENCE]
    for setting in ("same", "mixed"):
        for level in levels:
            for baseline in baselines:
                for unit in UNITS:
                    metrics[f"factor_{unit}_{round(100 * level)}_{baseline}_{setting}"] = factor_summary(
                        *found[baseline, setting, level, unit], *found[reference, setting, level, unit])
                # The paper's units (sec. V, Table I): the baseline's own samples or time steps over the
                # active learner's points *and* its babbling (the paper's 220).
                points, budgets = found[reference, setting, level, "own"]
                metrics[f"factor_paper_{round(100 * level)}_{baseline}_{setting}"] = factor_summary(
                    *found[baseline, setting, level, "own"], points + babbling, budgets + babbling)
    for name in CONTROLS:
        curves = arrays[f"control_{name}"]
        metrics[f"control_final_accuracy_{name}"] = _interval(curves[:, -1])
        for level in levels:
            metrics[f"control_samples_to_{round(100 * level)}_{name}"] = level_summary(
                *crossings_of(arrays[f"checkpoints_{reference}_mixed"], curves, level))
    return metrics
