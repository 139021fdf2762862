"""The one conversion between PyBullet's world frame and the paper's robot frame.

Robot frame (paper IV-B, docs/design.md §3): origin at the left camera's focal point
with Nico's head and eyes at home, X toward the right camera, Y down, Z forward
toward the caregiver -- OpenCV's camera convention. PyBullet's world is Z up and
Nico faces world +X with its left toward world +Y, so

    robot X = -world Y,   robot Y = -world Z,   robot Z = +world X.
"""

from __future__ import annotations

import numpy as np

from jattn.world.nico.model import left_eye_home_world

# Rows are the robot axes expressed in world coordinates.
ROBOT_R_WORLD = np.array([[0.0, -1.0, 0.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0]])
ROBOT_ORIGIN_WORLD = np.array(left_eye_home_world())


def world_to_robot(points_world: np.ndarray) -> np.ndarray:
    """Points (..., 3) in world metres -> robot frame metres."""
    return (np.asarray(points_world, dtype=float) - ROBOT_ORIGIN_WORLD) @ ROBOT_R_WORLD.T


def robot_to_world(points_robot: np.ndarray) -> np.ndarray:
    """Points (..., 3) in robot frame metres -> world metres."""
    return np.asarray(points_robot, dtype=float) @ ROBOT_R_WORLD + ROBOT_ORIGIN_WORLD


def world_from_robot_matrix() -> np.ndarray:
    """4x4 homogeneous transform taking robot-frame points to world points."""
    transform = np.eye(4)
    transform[:3, :3] = ROBOT_R_WORLD.T
    transform[:3, 3] = ROBOT_ORIGIN_WORLD
    return transform
