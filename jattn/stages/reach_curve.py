"""``reach-curve``: how forward-model and reaching error fall with the babbling budget.

For each seed, Nico babbles the largest budget once; each smaller budget is its
first N samples (what it would have had, had it stopped earlier). At every
budget the forward model of ``curve.family`` is fitted afresh -- ``rbf_ard``
(train-reach's usual choice) sets its widths and ridge by the evidence, so it
needs no cross-validation; ``rbf`` re-chooses its width and ridge from the
``forward_model`` grid by CV -- then scored on the same fresh poses and
reaching targets as every other budget. (Cross-validating the evidence-tuned
net as train-reach does would cost minutes per seed at 480 samples.)
"""

from __future__ import annotations

import dataclasses

import numpy as np

from jattn.config import Config, GazeConfig
from jattn.learning import model_selection
from jattn.learning.forward_model import EvidenceRBFNet, ForwardModel, Scaling
from jattn.learning.reaching import reach
from jattn.progress import Progress, no_progress
from jattn.seeding import generator
from jattn.stages import babble, train_reach
from jattn.stages.babble import babble_ranges_rad
from jattn.stages.point import blind, reachable_targets, seeing
from jattn.world.gaze import look_at
from jattn.world.nico.model import arm_joints
from jattn.world.scene import Scene

SCHEMA = "jattn.reach_curve/1"
SECTIONS = ("run", "world", "babble", "forward_model", "point", "curve")


def run(config: Config, progress: Progress = no_progress) -> tuple[dict[str, np.ndarray], dict]:
    """Errors (seeds x budgets) of the forward model and of reaching with and without vision."""
    settings = config.curve
    budgets = np.array(sorted(set(settings.budgets)))
    lower, upper = babble_ranges_rad(config.babble, arm_joints(config.world.arm))
    scaling = Scaling.fit_range(lower, upper)
    rng = generator(config.run.seed, "reach-curve")
    fresh, fresh_truth, _ = train_reach.fresh_poses(config, config.forward_model.fresh_poses,
                                                lower, upper, rng)
    gaze = GazeConfig(eye_pitch_deg=config.point.eye_pitch_deg)
    start = np.radians(config.point.start_deg)
    results = {key: np.zeros((settings.seeds, len(budgets))) for key in (
        "fk_error_mm_median", "reach_error_mm_median", "reach_error_mm_median_open_loop")}
    steps, done = settings.seeds * (len(budgets) + 1), 0
    with Scene(config.world) as scene:
        targets = reachable_targets(scene, settings.reach_targets, lower, upper, rng)
        for seed_index in range(settings.seeds):
            babble_config = dataclasses.replace(
                config, run=dataclasses.replace(config.run, seed=config.run.seed + 1000 + seed_index),
                babble=dataclasses.replace(config.babble, samples=int(budgets[-1])))
            data, _ = babble.run(babble_config)
            done += 1
            progress(done, steps)
            for column, budget in enumerate(budgets):
                angles, hands = data["joint_angles"][:budget], data["hand_position"][:budget]
                model = _fit(angles, hands, scaling, config, rng)
                fk_mm = np.linalg.norm(model.predict(fresh) - fresh_truth, axis=1) * 1000
                results["fk_error_mm_median"][seed_index, column] = np.median(fk_mm)
                for key, move in (("reach_error_mm_median", seeing(scene)),
                                  ("reach_error_mm_median_open_loop", blind(scene))):
                    errors = []
                    for target in targets:
                        look_at(scene, target, gaze)
                        reach(model, target, start, lower, upper, move, config.point.controller)
                        errors.append(np.linalg.norm(scene.true_hand_position() - target) * 1000)
                    results[key][seed_index, column] = np.median(errors)
                done += 1
                progress(done, steps)
    metrics = {f"{key}_at_{int(b)}": float(np.median(results[key][:, i]))
               for key in results for i, b in enumerate(budgets)}
    return {"budgets": budgets, **results}, metrics


def _fit(joint_angles: np.ndarray, hand_m: np.ndarray, scaling: Scaling, config: Config,
         rng: np.random.Generator) -> ForwardModel:
    settings = config.forward_model
    if config.curve.family == "rbf_ard":
        return EvidenceRBFNet(settings.evidence_restarts).fit(joint_angles, hand_m, scaling, rng)
    best = model_selection.select(joint_angles, hand_m, scaling, settings, rng, ("rbf",))[0]
    return best.build(settings).fit(joint_angles, hand_m, scaling, rng)
