"""Arm poses and hand positions from the simulator's true kinematics: targets and scoring for
reaching, never data to learn from."""

from __future__ import annotations

import numpy as np

from jattn.perception.camera import PinholeCamera
from jattn.world.nico.model import ELBOW_FLEXION
from jattn.world.scene import Scene


def random_poses(scene: Scene, count: int, lower: np.ndarray, upper: np.ndarray, rng: np.random.Generator,
                 elbow_band_rad: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """``count`` random collision-free poses in [lower, upper] (with the elbow within
    ``elbow_band_rad`` of straight, if given) and their true hand positions (robot frame)."""
    band_upper = upper.copy()
    if elbow_band_rad is not None:
        band_upper[ELBOW_FLEXION] = min(upper[ELBOW_FLEXION], lower[ELBOW_FLEXION] + elbow_band_rad)
    poses, hands = [], []
    while len(poses) < count:
        pose = scene.set_arm(rng.uniform(lower, band_upper))
        if scene.arm_collides():
            continue
        poses.append(pose)
        hands.append(scene.true_hand_position())
    return np.array(poses), np.array(hands)


def in_view(points_m: np.ndarray, looks: list[tuple[PinholeCamera, PinholeCamera]]) -> np.ndarray:
    """Whether each point falls inside both eyes' images from at least one of the looks."""
    seen = np.zeros(len(points_m), dtype=bool)
    for pair in looks:
        in_both = np.ones(len(points_m), dtype=bool)
        for camera in pair:
            uv, depth = camera.project(points_m)
            inside = np.all((uv >= 0) & (uv <= [camera.width_px - 1, camera.height_px - 1]), axis=1)
            in_both &= (depth > 0) & inside
        seen |= in_both
    return seen
