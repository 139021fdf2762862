"""``point``: reaching for targets in reach, pointing at toys and targets beyond it (paper III-A).

Nico first foveates the target (``Robot.look_at``), then runs the learned
controller at 10 Hz with the arm moving in PyBullet along the trajectory. With
visual feedback the hand estimate is the stereo-perceived hand whenever both
eyes see it; without, it is the forward model's prediction throughout (the
paper's "pointing without visual feedback"). Toy positions are perceived by
stereo vision. Scoring uses the simulator: the true hand for reaching error;
the true shoulder and hand for the pointing ray.

Target sets (``kind`` in the artifact): 0 reachable, 1 toy, 2 far, 3 given on
the command line. Each target is attempted with and without visual feedback
(``feedback`` 1 / 0).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from jattn.artifacts.pointing import FAR, GIVEN, REACHABLE, TOY, given_targets
from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.core.errors import InputError
from jattn.core.geometry import angles_from_ray_deg
from jattn.core.progress import Progress, no_progress
from jattn.core.seeding import generator
from jattn.core.timing import FRAME_S
from jattn.evaluation.arm_poses import random_poses
from jattn.learning.reaching import ReachResult
from jattn.robot.robot import Arm, Robot
from jattn.world.scene import Scene
from jattn.world.subjects import observed_toy


@dataclass
class _Record:
    kind: int
    feedback: int
    target_m: np.ndarray
    toy: int  # index into config.world.toys, -1 for other targets
    result: ReachResult
    true_hand_m: np.ndarray
    model_hand_m: np.ndarray  # the forward model's hand at the final pose
    true_shoulder_m: np.ndarray
    gaze_deg: np.ndarray
    solve_s: float


def run(config: Config, reach_model: Artifact, progress: Progress = no_progress,
        extra_targets: list[tuple[float, float, float]] | None = None, gui: bool = False,
        ) -> tuple[dict[str, np.ndarray], dict]:
    """Reach and point (``gui``: in PyBullet's window, in real time); returns the trajectories,
    per-target results and metrics.

    ``extra_targets`` (robot frame, m) are attempted too and reported apart (kind 3).
    """
    settings, arm = config.point, Arm.from_arrays(reach_model.arrays)
    rng = generator(config.run.seed, "point")
    extra_targets = extra_targets or []
    total = 2 * (settings.reachable_targets + len(config.world.toys) + settings.far_targets
                 + len(extra_targets))
    records: list[_Record] = []
    peer_error_mm, peer_s = [], []
    with Scene(config.world, gui=gui, camera_seed=(config.run.seed, "point")) as scene:
        robot = Robot(scene, config.point, arm)
        shoulder = scene.true_link_position(f"{config.world.arm}_shoulder_link")
        robot.pose_arm(np.zeros(6))  # arm hanging at rest, out of the way, while Nico looks
        toy_positions = robot.perceive_toys()

        def attempt(kind: int, target: np.ndarray, toy: int = -1) -> None:
            records.extend(_attempt(robot, shoulder, kind, np.asarray(target, dtype=float), toy))
            progress(len(records), total)

        _, reachable = random_poses(scene, settings.reachable_targets, arm.lower_rad, arm.upper_rad, rng)
        for target in reachable:
            attempt(REACHABLE, target)
            began = time.perf_counter()
            scene.set_arm(scene.ik_peer(target, settings.ik_iterations))
            peer_s.append(time.perf_counter() - began)
            peer_error_mm.append(float(np.linalg.norm(scene.true_hand_position() - target) * 1000))
        for index, position in enumerate(toy_positions):
            attempt(TOY, position, index)
        for target in far_targets(shoulder, settings.far_targets, settings.far_distance_m,
                                  config.world.table.top_y_m, rng):
            attempt(FAR, target)
        for target in extra_targets:
            attempt(GIVEN, np.array(target))
        toy_truth = np.array([scene.true_toy_positions()[name] for name in config.world.toys])
    return _summarise(records, toy_truth, np.array(peer_error_mm), np.array(peer_s))


def _attempt(robot: Robot, shoulder_m: np.ndarray, kind: int, target_m: np.ndarray,
             toy: int) -> list[_Record]:
    """Foveate the target, then reach (or point) for it with visual feedback and without."""
    gaze = robot.look_at(target_m)
    records = []
    for feedback in (1, 0):
        began = time.perf_counter()
        result = robot.reach(target_m, seeing=bool(feedback))
        records.append(_Record(kind, feedback, target_m, toy, result, robot.scene.true_hand_position(),
                               robot.arm.model.predict(result.joint_angles[-1])[0], shoulder_m,
                               np.array(gaze.degrees), time.perf_counter() - began))
    return records


def far_targets(shoulder_m: np.ndarray, count: int, distance_m: tuple[float, float],
                table_top_y_m: float, rng: np.random.Generator) -> list[np.ndarray]:
    """Points beyond reach in front of Nico: +-45 deg of azimuth, 0-35 deg below the shoulder,
    ``distance_m`` from it, and not below the table top (robot Y is down).

    A point under the table could only be pointed at through it: the arm would have to be
    where babbling never was (such poses collide) and no observer would read it.
    """
    targets: list[np.ndarray] = []
    for _ in range(1000 * count):
        if len(targets) == count:
            break
        azimuth = rng.uniform(-np.pi / 4, np.pi / 4)
        depression = rng.uniform(0.0, np.radians(35))
        direction = np.array([np.sin(azimuth) * np.cos(depression), np.sin(depression),
                              np.cos(azimuth) * np.cos(depression)])
        target = shoulder_m + direction * rng.uniform(*distance_m)
        if target[1] <= table_top_y_m:
            targets.append(target)
    if len(targets) < count:
        raise InputError("point.far_targets: no point 0-35 deg below the shoulder lies above the "
                         "table (world.table.top_y_m); lower the table or set point.far_targets: 0")
    return targets


def describe_given(arrays: dict[str, np.ndarray]) -> list[str]:
    """A line per attempt at a target given on the command line."""
    return [f"target {arrays['target_m'][index].round(3).tolist()}: "
            f"{'visual feedback' if arrays['feedback'][index] else 'model only'}, "
            f"hand {arrays['final_error_mm'][index]:.1f} mm from it, "
            f"pointing {arrays['pointing_error_deg'][index]:.1f} deg off, "
            f"elbow cut {'yes' if arrays['elbow_cut_tick'][index] >= 0 else 'no'}"
            for index in given_targets(arrays)]


def _summarise(records: list[_Record], toy_truth: np.ndarray, peer_error_mm: np.ndarray,
               peer_s: np.ndarray) -> tuple[dict[str, np.ndarray], dict]:
    arrays = _arrays(records, toy_truth, peer_error_mm)
    return arrays, _metrics(arrays, records, peer_error_mm, peer_s)


def _arrays(records: list[_Record], toy_truth: np.ndarray, peer_error_mm: np.ndarray) -> dict[str, np.ndarray]:
    """Every attempt's target, outcome and 10 Hz trajectory (concatenated, ``trajectory_start``)."""
    lengths = np.array([len(r.result.joint_angles) for r in records])
    return {
        "kind": np.array([r.kind for r in records]),
        "feedback": np.array([r.feedback for r in records]),
        "toy": np.array([r.toy for r in records]),
        "picked_toy": np.array([observed_toy(r.true_shoulder_m, r.true_hand_m, toy_truth) for r in records]),
        "target_m": np.array([r.target_m for r in records]),
        "true_hand_m": np.array([r.true_hand_m for r in records]),
        "true_shoulder_m": np.array([r.true_shoulder_m for r in records]),
        "final_error_mm": np.array([np.linalg.norm(r.true_hand_m - r.target_m) * 1000 for r in records]),
        "pointing_error_deg": np.array([angles_from_ray_deg(r.true_shoulder_m, r.true_hand_m, r.target_m)[0]
                                        for r in records]),
        "end_model_error_mm": np.array([np.linalg.norm(r.model_hand_m - r.true_hand_m) * 1000
                                        for r in records]),
        "elbow_cut_tick": np.array([r.result.elbow_cut_tick for r in records]),
        "converged": np.array([r.result.converged for r in records]),
        "gaze_deg": np.array([r.gaze_deg for r in records]),
        "trajectory_start": np.concatenate([[0], np.cumsum(lengths)]),
        "trajectory_joint_angles": np.concatenate([r.result.joint_angles for r in records]),
        "trajectory_hand_estimate": np.concatenate([r.result.hand_estimate for r in records]),
        "trajectory_seen": np.concatenate([r.result.seen for r in records]),
        "toy_true_m": toy_truth,
        "peer_ik_error_mm": peer_error_mm,
    }


def _metrics(arrays: dict[str, np.ndarray], records: list[_Record], peer_error_mm: np.ndarray,
             peer_s: np.ndarray) -> dict:
    kind, feedback, angle_deg = arrays["kind"], arrays["feedback"], arrays["pointing_error_deg"]
    final_mm, end_mm, cut = arrays["final_error_mm"], arrays["end_model_error_mm"], arrays["elbow_cut_tick"]
    ticks = np.array([r.result.ticks for r in records])
    solve_s = np.array([r.solve_s for r in records])
    reach_closed, reach_open = (kind == REACHABLE) & (feedback == 1), (kind == REACHABLE) & (feedback == 0)
    pointing = (kind == TOY) | (kind == FAR)
    toys_closed, toys_open = (kind == TOY) & (feedback == 1), (kind == TOY) & (feedback == 0)
    read_right = arrays["picked_toy"] == arrays["toy"]
    return {
        "reach_targets": int(reach_closed.sum()),
        "reach_error_mm_median": float(np.median(final_mm[reach_closed])),
        "reach_error_mm_p95": float(np.percentile(final_mm[reach_closed], 95)),
        "reach_error_mm_median_open_loop": float(np.median(final_mm[reach_open])),
        "reach_error_mm_p95_open_loop": float(np.percentile(final_mm[reach_open], 95)),
        "reach_hand_seen_rate": float(np.mean(np.concatenate(
            [r.result.seen for r in records if r.kind == REACHABLE and r.feedback == 1]))),
        "pointing_error_deg_median": float(np.median(angle_deg[pointing & (feedback == 1)])),
        "pointing_error_deg_max": float(np.max(angle_deg[pointing & (feedback == 1)])),
        "pointing_error_deg_median_open_loop": float(np.median(angle_deg[pointing & (feedback == 0)])),
        "pointing_error_deg_max_open_loop": float(np.max(angle_deg[pointing & (feedback == 0)])),
        "toy_pointing_error_deg_max": float(np.max(angle_deg[toys_closed])),
        # The forward model's error where pointing ends (true vs predicted hand), both modes:
        # the edge of the babbled range, where the model extrapolates.
        "point_end_model_error_mm_median": float(np.median(end_mm[pointing])),
        "point_end_model_error_mm_max": float(np.max(end_mm[pointing])),
        "pointing_toy_accuracy": float(np.mean(read_right[toys_closed])),
        "pointing_toy_accuracy_open_loop": float(np.mean(read_right[toys_open])),
        "elbow_cut_rate_far": float(np.mean(cut[pointing] >= 0)),
        "elbow_cut_rate_reachable": float(np.mean(cut[kind == REACHABLE] >= 0)),
        "iterations_median": float(np.median(ticks[feedback == 1])),
        "iterations_median_open_loop": float(np.median(ticks[feedback == 0])),
        "reach_s_median": float(np.median(solve_s[reach_closed])),
        "reach_s_median_open_loop": float(np.median(solve_s[reach_open])),
        "point_s_median": float(np.median(solve_s[pointing & (feedback == 1)])),
        "movement_s_median": float(np.median(ticks[feedback == 1]) * FRAME_S),
        "peer_ik_error_mm_median": float(np.median(peer_error_mm)),
        "peer_ik_error_mm_p95": float(np.percentile(peer_error_mm, 95)),
        "peer_ik_s_median": float(np.median(peer_s)),
    }
