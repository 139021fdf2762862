"""``reach-curve``: how forward-model and reaching error fall with the babbling budget.

For each seed, Nico babbles the largest budget once; each smaller budget is its
first N samples (what it would have had, had it stopped earlier). At every
budget the forward model of ``curve.family`` is fitted afresh -- ``rbf_ard``
(train-reach's usual choice) sets its widths and ridge by the evidence, so it
needs no cross-validation; ``rbf`` re-chooses its width and ridge from the
``forward_model`` grid by CV -- then scored on the same fresh poses and
reaching targets as every other budget. (Cross-validating the evidence-tuned
net as train-reach does would cost minutes per seed at 480 samples.) Seeds run in
parallel processes (``--jobs``).
"""

from __future__ import annotations

import dataclasses
import os

import numpy as np
from joblib import Parallel, delayed

from jattn.config import Config
from jattn.core.cores import Leased
from jattn.core.progress import Progress, no_progress
from jattn.core.seeding import generator
from jattn.core.streams import reach_curve_seed
from jattn.evaluation.arm_poses import random_poses
from jattn.learning import model_selection
from jattn.learning.forward_model import EvidenceRBFNet, ForwardModel, Scaling
from jattn.robot.babbling import Babbling, babble, babble_ranges_rad
from jattn.robot.robot import Arm, Robot
from jattn.world.nico.model import arm_joints
from jattn.world.scene import Scene

ERRORS = ("fk_error_mm_median", "reach_error_mm_median", "reach_error_mm_median_open_loop")


def run(config: Config, jobs: int | None = None,
        progress: Progress = no_progress) -> tuple[dict[str, np.ndarray], dict]:
    """Errors (seeds x budgets) of the forward model and of reaching with and without vision.
    Seeds run in ``jobs`` processes, each with generators and a scene of its own: the same
    curve whatever the number."""
    settings = config.curve
    budgets = np.array(sorted(set(settings.budgets)))
    lower, upper = babble_ranges_rad(config.babble, arm_joints(config.world.arm))
    rng = generator(config.run.seed, "reach-curve")
    with Scene(config.world) as scene:  # scored as train-reach scores: the head at the last look
        Robot(scene, config.point).babbling_looks(config.babble)
        fresh, fresh_truth = random_poses(scene, config.forward_model.fresh_poses, lower, upper, rng)
        _, targets = random_poses(scene, settings.reach_targets, lower, upper, rng)
    jobs = min(jobs or min(2, os.cpu_count() or 1), settings.seeds)
    rows = Parallel(n_jobs=jobs, return_as="generator")(
        delayed(Leased(_seed_row))(config, budgets, seed_index, (fresh, fresh_truth), targets)
        for seed_index in range(settings.seeds))
    results = {key: np.zeros((settings.seeds, len(budgets))) for key in ERRORS}
    for seed_index, row in enumerate(rows):
        for key in ERRORS:
            results[key][seed_index] = row[key]
        progress(seed_index + 1, settings.seeds)
    metrics = {f"{key}_at_{int(b)}": float(np.median(results[key][:, i]))
               for key in results for i, b in enumerate(budgets)}
    metrics["jobs"] = jobs
    return {"budgets": budgets, **results}, metrics


def _seed_row(config: Config, budgets: np.ndarray, seed_index: int, fresh: tuple[np.ndarray, np.ndarray],
              targets: np.ndarray) -> dict[str, np.ndarray]:
    """One babbling seed: its largest budget babbled once, a model fitted at every budget (of
    its first N samples) and scored on the fresh poses and the reaching targets."""
    lower, upper = babble_ranges_rad(config.babble, arm_joints(config.world.arm))
    seed = config.run.seed + 1000 + seed_index
    data = _babble(config, int(budgets[-1]), seed)
    rng, camera_seed = reach_curve_seed(config.run.seed, seed_index)
    row = {key: np.zeros(len(budgets)) for key in ERRORS}
    with Scene(config.world, camera_seed=camera_seed) as scene:
        robot = Robot(scene, config.point)
        for column, budget in enumerate(budgets):
            angles, hands = np.array(data.joint_angles[:budget]), np.array(data.hand_seen_m[:budget])
            robot.arm = Arm(_fit(angles, hands, Scaling.fit_range(lower, upper), config, rng), lower, upper)
            fk_mm = np.linalg.norm(robot.arm.model.predict(fresh[0]) - fresh[1], axis=1) * 1000
            row["fk_error_mm_median"][column] = np.median(fk_mm)
            for key, seeing in ((ERRORS[1], True), (ERRORS[2], False)):
                row[key][column] = _reach_error_mm(robot, targets, seeing)
    return row


def _babble(config: Config, samples: int, seed: int) -> Babbling:
    """What ``jattn babble --seed`` would record: ``samples`` babbled in a scene of their own (as
    every babbling starts: whether an arm pose collides depends on where the head is)."""
    with Scene(config.world, camera_seed=(seed, "babble")) as scene:
        return babble(Robot(scene, config.point), dataclasses.replace(config.babble, samples=samples),
                      generator(seed, "babble"))


def _reach_error_mm(robot: Robot, targets: np.ndarray, seeing: bool) -> float:
    """Median final distance (mm) of the hand from each target, reaching from rest."""
    errors = []
    for target in targets:
        robot.look_at(target)
        robot.reach(target, seeing)
        errors.append(np.linalg.norm(robot.scene.true_hand_position() - target) * 1000)
    return float(np.median(errors))


def _fit(joint_angles: np.ndarray, hand_m: np.ndarray, scaling: Scaling, config: Config,
         rng: np.random.Generator) -> ForwardModel:
    settings = config.forward_model
    if config.curve.family == "rbf_ard":
        return EvidenceRBFNet(settings.evidence_restarts).fit(joint_angles, hand_m, scaling, rng)
    best = model_selection.select(joint_angles, hand_m, scaling, settings, rng, ("rbf",))[0]
    return best.build(settings).fit(joint_angles, hand_m, scaling, rng)
