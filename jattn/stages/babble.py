"""``babble``: motor babbling (paper III-A, ``robot/babbling.py``) and how well it saw the hand."""

from __future__ import annotations

import time

import numpy as np

from jattn.config import Config
from jattn.core.progress import Progress, no_progress
from jattn.core.seeding import generator
from jattn.robot.babbling import babble
from jattn.robot.robot import Robot
from jattn.world.scene import Scene


def run(config: Config, gui: bool = False, progress: Progress = no_progress
        ) -> tuple[dict[str, np.ndarray], dict]:
    """Babble ``config.babble.samples`` times (``gui``: in PyBullet's window, in real time).

    Returns:
        arrays: ``joint_angles`` (N, 6) rad; ``hand_position`` (N, 3) m, robot frame, as
        perceived; ``true_hand_position`` (N, 3) m, scoring only; ``attempts`` (N,) poses
        drawn per kept sample; ``located_from_rim`` (N,); ``look`` (N,) the look that found it.
        metrics: counts, error statistics against the simulator, rates, speed.
    """
    settings = config.babble
    start = time.perf_counter()
    with Scene(config.world, gui=gui, camera_seed=(config.run.seed, "babble")) as scene:
        record = babble(Robot(scene, config.point), settings, generator(config.run.seed, "babble"), progress)
    elapsed = time.perf_counter() - start
    perceived_m, truth_m = np.array(record.hand_seen_m), np.array(record.hand_true_m)
    partial = np.array(record.from_rim, dtype=bool)
    error_mm = np.linalg.norm(perceived_m - truth_m, axis=1) * 1000
    looks = 1 + len(settings.search_gazes)
    metrics = {
        "samples": settings.samples,
        "hand_error_mm_median": float(np.median(error_mm)),
        "hand_error_mm_p95": float(np.percentile(error_mm, 95)),
        "hand_error_mm_max": float(error_mm.max()),
        "unseen_rate": sum(record.unseen.values()) / record.frames,
        # Poses whose hand no look found (redrawn), of the poses that did not collide.
        "lost_rate": record.lost / (record.lost + settings.samples),
        "found_by_look": np.bincount(record.found_by_look, minlength=looks).tolist(),
        "partial_rate": float(np.mean(partial)),  # kept samples located from the visible rim
        "hand_error_mm_median_partial": float(np.median(error_mm[partial])) if any(partial) else None,
        "hand_error_mm_max_partial": float(np.max(error_mm[partial])) if any(partial) else None,
        # Poses redrawn for a collision, of all poses drawn (each clear pose was found or lost).
        "collision_rate": record.collisions / (record.collisions + record.lost + settings.samples),
        "stereo_frames": record.frames,
        "unseen_by_reason": record.unseen,
        "samples_per_s": settings.samples / elapsed,
    }
    arrays = {
        "joint_angles": np.array(record.joint_angles),
        "hand_position": perceived_m,
        "true_hand_position": truth_m,
        "attempts": np.array(record.attempts, dtype=np.int64),
        "located_from_rim": partial,
        "look": np.array(record.found_by_look, dtype=np.int64),
    }
    return arrays, metrics
