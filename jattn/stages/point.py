"""``point``: reaching for targets in reach, pointing at toys and targets beyond it (paper III-A).

Nico first foveates the target (``world.gaze.look_at``), then runs the learned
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

from jattn.artifacts import Artifact
from jattn.config import Config, GazeConfig, ToyConfig
from jattn.errors import InputError
from jattn.learning.forward_model import model_from_arrays
from jattn.learning.reaching import reach
from jattn.perception.blobs import hue_of, to_hsv
from jattn.perception.locate import Sighting, locate_ball
from jattn.progress import Progress, no_progress
from jattn.seeding import generator
from jattn.timing import FRAME_S
from jattn.world.gaze import look_at
from jattn.world.nico.model import HEAD_JOINTS
from jattn.world.scene import Scene
from jattn.world.subjects import observed_toy

SCHEMA = "jattn.pointing/1"
SECTIONS = ("run", "world", "point")
REACHABLE, TOY, FAR, GIVEN = 0, 1, 2, 3


@dataclass
class _Record:
    kind: int
    feedback: int
    target_m: np.ndarray
    toy: int  # index into config.world.toys, -1 for other targets
    result: object
    true_hand_m: np.ndarray
    model_hand_m: np.ndarray  # the forward model's hand at the final pose
    true_shoulder_m: np.ndarray
    gaze_deg: np.ndarray
    solve_s: float


def run(config: Config, reach_model: Artifact, progress: Progress = no_progress,
        extra_targets: list[tuple[float, float, float]] | None = None,
        ) -> tuple[dict[str, np.ndarray], dict]:
    """Reach and point; returns the trajectories, per-target results and metrics.

    ``extra_targets`` (robot frame, m) are attempted too and reported apart (kind 3).
    """
    settings = config.point
    model = model_from_arrays(reach_model.arrays)
    lower, upper = reach_model.arrays["joint_lower_rad"], reach_model.arrays["joint_upper_rad"]
    start = np.radians(settings.start_deg)
    rng = generator(config.run.seed, "point")
    toy_names = list(config.world.toys)
    base_gaze = GazeConfig(eye_pitch_deg=settings.eye_pitch_deg)
    records: list[_Record] = []
    peer_error_mm, peer_s = [], []
    extra_targets = extra_targets or []
    total = 2 * (settings.reachable_targets + len(toy_names) + settings.far_targets
                 + len(extra_targets))
    with Scene(config.world) as scene:
        shoulder = scene.true_link_position(f"{config.world.arm}_shoulder_link")
        scene.set_arm(np.zeros(6))  # arm hanging at rest, out of the way, while Nico looks
        toy_positions = perceive_toys(scene, config, base_gaze)

        def attempt(kind: int, target: np.ndarray, toy: int = -1) -> None:
            gaze = look_at(scene, target, base_gaze)
            for feedback, move in ((1, seeing(scene)), (0, blind(scene))):
                began = time.perf_counter()
                result = reach(model, target, start, lower, upper, move, settings.controller)
                records.append(_Record(kind, feedback, np.asarray(target, dtype=float), toy, result,
                                       scene.true_hand_position(), model.predict(result.joint_angles[-1])[0],
                                       shoulder, _gaze_deg(gaze), time.perf_counter() - began))
                progress(len(records), total)

        for target in reachable_targets(scene, settings.reachable_targets, lower, upper, rng):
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
        toy_truth = np.array([scene.true_toy_positions()[name] for name in toy_names])
    return _summarise(records, toy_truth, np.array(peer_error_mm), np.array(peer_s))


def seeing(scene: Scene):
    """The controller's ``move`` with visual feedback: pose the arm, return the hand if seen."""
    def move(theta: np.ndarray) -> np.ndarray | None:
        scene.set_arm(theta)
        return scene.see_hand().position
    return move


def blind(scene: Scene):
    """The controller's ``move`` without visual feedback: pose the arm, see nothing."""
    def move(theta: np.ndarray) -> None:
        scene.set_arm(theta)
    return move


def perceive_toys(scene: Scene, config: Config, base_gaze: GazeConfig) -> list[np.ndarray]:
    """Each toy's position by stereo vision: found from a look at the table, refined foveated.

    Raises:
        InputError: a toy that Nico cannot see (a config problem: toys off the table or hidden).
    """
    positions = []
    for name, toy in config.world.toys.items():
        scene.set_gaze(config.point.table_gaze)
        first = _look_for(scene, toy)
        if not first.seen:
            raise InputError(f"world.toys.{name}: Nico cannot see this toy ({first.reason}) when "
                             "looking at the table (point.table_gaze); move it")
        look_at(scene, first.position, base_gaze)
        second = _look_for(scene, toy)
        positions.append((second if second.seen else first).position)
    return positions


def _look_for(scene: Scene, toy: ToyConfig) -> Sighting:
    images, cameras = scene.render_eyes()
    return locate_ball((to_hsv(images[0]), to_hsv(images[1])), cameras, hue_of(toy.rgb), toy.radius_m)


def reachable_targets(scene: Scene, count: int, lower: np.ndarray, upper: np.ndarray,
                      rng: np.random.Generator) -> list[np.ndarray]:
    """Hand positions of random collision-free poses in the model's range: points Nico can reach."""
    targets = []
    while len(targets) < count:
        scene.set_arm(rng.uniform(lower, upper))
        if not scene.arm_collides():
            targets.append(scene.true_hand_position())
    return targets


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


def pointing_angle_deg(shoulder_m: np.ndarray, hand_m: np.ndarray, target_m: np.ndarray) -> float:
    """Angle between the shoulder->hand ray and the shoulder->target direction."""
    ray, wanted = hand_m - shoulder_m, target_m - shoulder_m
    cosine = ray @ wanted / (np.linalg.norm(ray) * np.linalg.norm(wanted))
    return float(np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0))))


def given_targets(arrays: dict[str, np.ndarray]) -> np.ndarray:
    """Indices of the records for targets given on the command line."""
    return np.flatnonzero(arrays["kind"] == GIVEN)


def _gaze_deg(gaze: GazeConfig) -> np.ndarray:
    return np.array([getattr(gaze, f"{spec.name}_deg") for spec in HEAD_JOINTS])


def _summarise(records: list[_Record], toy_truth: np.ndarray, peer_error_mm: np.ndarray,
               peer_s: np.ndarray) -> tuple[dict[str, np.ndarray], dict]:
    kind = np.array([r.kind for r in records])
    feedback = np.array([r.feedback for r in records])
    final_error_mm = np.array([np.linalg.norm(r.true_hand_m - r.target_m) * 1000 for r in records])
    angle_deg = np.array([pointing_angle_deg(r.true_shoulder_m, r.true_hand_m, r.target_m)
                          for r in records])
    picked = np.array([observed_toy(r.true_shoulder_m, r.true_hand_m, toy_truth) for r in records])
    toy = np.array([r.toy for r in records])
    end_model_error_mm = np.array([np.linalg.norm(r.model_hand_m - r.true_hand_m) * 1000 for r in records])
    ticks = np.array([r.result.ticks for r in records])
    solve_s = np.array([r.solve_s for r in records])

    def select(k: int, f: int) -> np.ndarray:
        return (kind == k) & (feedback == f)

    pointing = (kind == TOY) | (kind == FAR)
    toys_closed, toys_open = select(TOY, 1), select(TOY, 0)
    metrics = {
        "reach_targets": int(select(REACHABLE, 1).sum()),
        "reach_error_mm_median": float(np.median(final_error_mm[select(REACHABLE, 1)])),
        "reach_error_mm_p95": float(np.percentile(final_error_mm[select(REACHABLE, 1)], 95)),
        "reach_error_mm_median_open_loop": float(np.median(final_error_mm[select(REACHABLE, 0)])),
        "reach_error_mm_p95_open_loop": float(np.percentile(final_error_mm[select(REACHABLE, 0)], 95)),
        "reach_hand_seen_rate": float(np.mean(np.concatenate(
            [r.result.seen for r in records if r.kind == REACHABLE and r.feedback == 1]))),
        "pointing_error_deg_median": float(np.median(angle_deg[pointing & (feedback == 1)])),
        "pointing_error_deg_max": float(np.max(angle_deg[pointing & (feedback == 1)])),
        "pointing_error_deg_median_open_loop": float(np.median(angle_deg[pointing & (feedback == 0)])),
        "pointing_error_deg_max_open_loop": float(np.max(angle_deg[pointing & (feedback == 0)])),
        "toy_pointing_error_deg_max": float(np.max(angle_deg[toys_closed])),
        # The forward model's error where pointing ends (true vs predicted hand), both modes:
        # the edge of the babbled range, where the model extrapolates.
        "point_end_model_error_mm_median": float(np.median(end_model_error_mm[pointing])),
        "point_end_model_error_mm_max": float(np.max(end_model_error_mm[pointing])),
        "pointing_toy_accuracy": float(np.mean(picked[toys_closed] == toy[toys_closed])),
        "pointing_toy_accuracy_open_loop": float(np.mean(picked[toys_open] == toy[toys_open])),
        "elbow_cut_rate_far": float(np.mean([r.result.elbow_cut_tick >= 0 for r in records
                                             if r.kind in (TOY, FAR)])),
        "elbow_cut_rate_reachable": float(np.mean([r.result.elbow_cut_tick >= 0 for r in records
                                                   if r.kind == REACHABLE])),
        "iterations_median": float(np.median(ticks[feedback == 1])),
        "iterations_median_open_loop": float(np.median(ticks[feedback == 0])),
        "reach_s_median": float(np.median(solve_s[select(REACHABLE, 1)])),
        "reach_s_median_open_loop": float(np.median(solve_s[select(REACHABLE, 0)])),
        "point_s_median": float(np.median(solve_s[pointing & (feedback == 1)])),
        "movement_s_median": float(np.median(ticks[feedback == 1]) * FRAME_S),
        "peer_ik_error_mm_median": float(np.median(peer_error_mm)),
        "peer_ik_error_mm_p95": float(np.percentile(peer_error_mm, 95)),
        "peer_ik_s_median": float(np.median(peer_s)),
    }
    lengths = np.array([len(r.result.joint_angles) for r in records])
    arrays = {
        "kind": kind, "feedback": feedback, "toy": toy, "picked_toy": picked,
        "target_m": np.array([r.target_m for r in records]),
        "true_hand_m": np.array([r.true_hand_m for r in records]),
        "true_shoulder_m": np.array([r.true_shoulder_m for r in records]),
        "final_error_mm": final_error_mm, "pointing_error_deg": angle_deg,
        "end_model_error_mm": end_model_error_mm,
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
    return arrays, metrics
