"""Pinhole camera models derived from the very matrices the renderer draws with.

OpenCV convention (x right, y down, z forward), extrinsics relative to the robot
frame (itself OpenCV-like, docs/design.md §3). Pixel (u, v) = (column, row), with the
centre of the top-left pixel at (0, 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jattn.world.frames import world_from_robot_matrix
from jattn.world.views import EyeView

# OpenGL eye coordinates (y up, z backward) -> OpenCV camera coordinates (y down, z forward).
_GL_TO_CV = np.diag([1.0, -1.0, -1.0, 1.0])


@dataclass(frozen=True)
class PinholeCamera:
    """Intrinsics ``K`` and extrinsics ``x_cam = R @ x_robot + t`` (metres) of one eye."""

    K: np.ndarray
    R: np.ndarray
    t: np.ndarray
    width_px: int
    height_px: int

    @classmethod
    def from_gl(cls, view_gl: np.ndarray, projection_gl: np.ndarray, width_px: int,
                height_px: int, world_from_robot: np.ndarray) -> PinholeCamera:
        """Build from 4x4 row-major OpenGL view and projection matrices.

        The view matrix maps world to GL eye coordinates; ``world_from_robot`` is
        the 4x4 robot->world transform. With x_ndc = P00 x/z - P02 and
        y_ndc = -P11 y/z - P12 in OpenCV camera coordinates, TinyRenderer samples
        column u at u = (x_ndc + 1) W/2 and row v (from the top) at
        v = (1 - y_ndc) H/2 - 1: it samples at integer screen coordinates and
        flips rows as H-1-y (measured: a ball on the optical axis lands at
        (W/2, H/2 - 1); tests/perception/test_camera.py keeps this honest).
        """
        p = np.asarray(projection_gl, dtype=float)
        K = np.array([
            [p[0, 0] * width_px / 2, 0.0, (1 - p[0, 2]) * width_px / 2],
            [0.0, p[1, 1] * height_px / 2, (1 + p[1, 2]) * height_px / 2 - 1.0],
            [0.0, 0.0, 1.0],
        ])
        cam_from_robot = _GL_TO_CV @ np.asarray(view_gl, dtype=float) @ world_from_robot
        return cls(K=K, R=cam_from_robot[:3, :3].copy(), t=cam_from_robot[:3, 3].copy(),
                   width_px=width_px, height_px=height_px)

    @classmethod
    def of_view(cls, view: EyeView) -> PinholeCamera:
        """The camera model of one of the scene's eye views (or windows)."""
        return cls.from_gl(view.view_gl, view.projection_gl, view.width_px, view.height_px,
                           world_from_robot_matrix())

    @property
    def projection(self) -> np.ndarray:
        """3x4 projection matrix K [R | t] (robot frame -> homogeneous pixels)."""
        return self.K @ np.hstack([self.R, self.t[:, None]])

    @property
    def centre_robot(self) -> np.ndarray:
        """The focal point in the robot frame (m)."""
        return -self.R.T @ self.t

    def to_camera(self, points_robot: np.ndarray) -> np.ndarray:
        """Robot-frame points (N, 3) -> camera-frame points (N, 3), metres."""
        return np.atleast_2d(points_robot) @ self.R.T + self.t

    def project(self, points_robot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Robot-frame points (N, 3) -> pixels (N, 2) and depths along the optical axis (N,)."""
        cam = self.to_camera(points_robot)
        depth = cam[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            uv = (cam[:, :2] / depth[:, None]) * np.diag(self.K)[:2] + self.K[:2, 2]
        return uv, depth

    def ray_angle_rad(self, uv: np.ndarray) -> np.ndarray:
        """Angle between the optical axis and the viewing ray through each pixel (N,)."""
        uv = np.atleast_2d(uv)
        xy = (uv - self.K[:2, 2]) / np.diag(self.K)[:2]
        return np.arctan(np.hypot(xy[:, 0], xy[:, 1]))
