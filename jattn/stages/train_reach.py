"""``train-reach``: the arm's forward model from babbling (paper III-A), chosen by cross-validation.

Learning sees the babbled joint angles and the *perceived* hand positions only.
The simulator enters afterwards, for scoring: fresh random poses (never seen in
training) are put to the true kinematics and compared with the model.
"""

from __future__ import annotations

import time

import numpy as np

from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.core.errors import InputError
from jattn.core.progress import Progress, no_progress
from jattn.core.seeding import generator
from jattn.evaluation.arm_poses import in_view, random_poses
from jattn.learning import model_selection
from jattn.learning.forward_model import ForwardModel, Scaling, finite_difference_jacobian
from jattn.robot.babbling import babble_ranges_rad
from jattn.robot.robot import Robot
from jattn.world.nico.model import ELBOW_FLEXION, arm_joints
from jattn.world.scene import Scene


def run(config: Config, babble: Artifact,
        progress: Progress = no_progress) -> tuple[dict[str, np.ndarray], dict]:
    """Select, fit and score the forward model.

    Returns:
        arrays: ``model_*`` (the network, see ``forward_model.model_from_arrays``),
        ``joint_lower_rad``/``joint_upper_rad`` (the babbled range: the model's domain),
        ``cv_table`` (candidates x [family, param 1, param 2, rmse, median, p95 mm]),
        ``fresh_joint_angles``/``fresh_error_mm`` (the scoring poses and errors).
        metrics: the chosen family, CV figures, fresh-pose errors, Jacobian check.
    """
    settings = config.forward_model
    joint_angles, hand_m = babble.arrays["joint_angles"], babble.arrays["hand_position"]
    if len(joint_angles) < 2:
        raise InputError(f"babble.npz has {len(joint_angles)} sample; cross-validation needs at least 2 "
                         "(the paper babbled 120): rerun `jattn babble --samples N`")
    lower, upper = babble_ranges_rad(config.babble, arm_joints(config.world.arm))
    scaling = Scaling.fit_range(lower, upper)
    rng = generator(config.run.seed, "train-reach")
    start = time.perf_counter()
    candidates = model_selection.select(joint_angles, hand_m, scaling, settings, rng,
                                        settings.families)
    best = candidates[0]
    model = best.build(settings).fit(joint_angles, hand_m, scaling, rng)
    train_s = time.perf_counter() - start
    progress(1, 3)

    readiness = _pointing_readiness(config, best, joint_angles, hand_m, scaling, rng)
    scored, scored_arrays = _score_on_simulator(config, model, lower, upper, rng)
    progress(2, 3)
    jacobian_error = _jacobian_rel_error(model, rng.uniform(lower, upper, size=(settings.jacobian_poses,
                                                                              len(lower))))
    progress(3, 3)

    best_of = {family: next(c for c in candidates if c.family == family) for family in settings.families}
    metrics = {
        "model_family": best.family,
        "model_params": _params(best, model),
        "cv_rmse_mm": best.cv_rmse_mm,
        **{f"cv_rmse_mm_{family}": c.cv_rmse_mm for family, c in best_of.items()},
        **{f"cv_median_mm_{family}": c.cv_median_mm for family, c in best_of.items()},
        **scored,
        **readiness,
        "jacobian_rel_error": jacobian_error,
        "train_samples": len(joint_angles),
        "train_s": train_s,
    }
    arrays = {f"model_{key}": value for key, value in model.to_arrays().items()}
    arrays.update({"joint_lower_rad": lower, "joint_upper_rad": upper,
                   "cv_table": model_selection.table(candidates), **scored_arrays})
    return arrays, metrics


def _jacobian_rel_error(model: ForwardModel, poses: np.ndarray) -> float:
    """The analytic Jacobian against the model's own finite differences: the largest relative
    difference over ``poses``."""
    relative = []
    for pose in poses:
        numeric = finite_difference_jacobian(model, pose)
        relative.append(np.linalg.norm(model.jacobian(pose) - numeric) / np.linalg.norm(numeric))
    return float(np.max(relative))


def _params(best: model_selection.Candidate, model: ForwardModel) -> dict:
    if best.family == "mlp":
        return {"hidden": int(best.first), "l2": best.second}
    widths = model.width.round(3).tolist()  # one, or one per joint (set by the evidence)
    return {"width": widths, "ridge": float(model.ridge)}


def _pointing_readiness(config: Config, best: model_selection.Candidate, joint_angles: np.ndarray,
                        hand_m: np.ndarray, scaling: Scaling, rng: np.random.Generator) -> dict:
    """What Nico itself can tell about pointing from this babbling set: how many babbled poses
    have the elbow near straight (its joint limit), the chosen model's held-out error there,
    and the verdict."""
    settings = config.forward_model
    straight_rad = arm_joints(config.world.arm)[ELBOW_FLEXION].lower_rad
    stretch_rad = joint_angles[:, ELBOW_FLEXION] - straight_rad
    extended = int(np.sum(stretch_rad <= np.radians(config.babble.extended_elbow_deg)))
    edge = model_selection.edge_rmse_mm(best, joint_angles, hand_m, scaling, settings, rng)
    issues = model_selection.pointing_support(extended, edge, settings)
    return {"extended_samples": extended, "edge_rmse_mm": edge,
            "pointing_support": "poor" if issues else "ok",
            "warnings": [f"babble.npz is too poor to point from: {issue}; babble more "
                         "(`jattn babble --samples N`) or over a wider babble.joint_ranges"
                         for issue in issues]}


def _score_on_simulator(config: Config, model: ForwardModel, lower: np.ndarray, upper: np.ndarray,
                        rng: np.random.Generator) -> tuple[dict, dict[str, np.ndarray]]:
    """The model against the true kinematics: ``forward_model.fresh_poses`` random poses, and as
    many with the elbow near straight (as pointing ends). Scoring only."""
    count = config.forward_model.fresh_poses
    with Scene(config.world) as scene:
        looks = Robot(scene, config.point).babbling_looks(config.babble)
        fresh, truth = random_poses(scene, count, lower, upper, rng)
        stretched, stretched_truth = random_poses(scene, count, lower, upper, rng,
                                                  np.radians(config.babble.extended_elbow_deg))
    seen = in_view(truth, looks)  # where a babbling look could have seen the hand
    error_mm = np.linalg.norm(model.predict(fresh) - truth, axis=1) * 1000
    stretched_mm = np.linalg.norm(model.predict(stretched) - stretched_truth, axis=1) * 1000
    metrics = {
        "fk_error_mm_median": float(np.median(error_mm)),
        "fk_error_mm_p95": float(np.percentile(error_mm, 95)),
        "fk_error_mm_median_in_view": float(np.median(error_mm[seen])),
        "fk_error_mm_median_out_of_view": float(np.median(error_mm[~seen])) if (~seen).any() else None,
        "fresh_in_view_rate": float(seen.mean()),
        "fk_error_mm_median_extended": float(np.median(stretched_mm)),
        "fk_error_mm_p95_extended": float(np.percentile(stretched_mm, 95)),
    }
    return metrics, {"fresh_joint_angles": fresh, "fresh_error_mm": error_mm, "fresh_in_view": seen}
