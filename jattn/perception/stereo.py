"""Stereo triangulation of matched pixels into the robot frame (OpenCV's linear DLT)."""

from __future__ import annotations

import cv2
import numpy as np

from jattn.perception.camera import PinholeCamera


def triangulate(left: PinholeCamera, right: PinholeCamera, uv_left: np.ndarray,
                uv_right: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Triangulate matched pixels.

    Args:
        left, right: the two eyes' camera models (robot frame).
        uv_left, uv_right: (N, 2) pixel coordinates of the same points.

    Returns:
        points (N, 3) in the robot frame (m) and, per point, the larger of the
        two reprojection errors (px); a point behind either camera or at infinity
        (parallel rays) gets an infinite error, and its coordinates mean nothing.
    """
    uv_left = np.atleast_2d(np.asarray(uv_left, dtype=float))
    uv_right = np.atleast_2d(np.asarray(uv_right, dtype=float))
    homogeneous = cv2.triangulatePoints(left.projection, right.projection, uv_left.T, uv_right.T)
    with np.errstate(divide="ignore", invalid="ignore"):
        points = (homogeneous[:3] / homogeneous[3]).T
    finite = np.all(np.isfinite(points), axis=1)
    points[~finite] = np.nan
    errors = np.full(len(points), np.inf)
    errors[finite] = 0.0
    for camera, uv in ((left, uv_left), (right, uv_right)):
        projected, depth = camera.project(points[finite])
        err = np.linalg.norm(projected - uv[finite], axis=1)
        errors[finite] = np.maximum(errors[finite], np.where(depth > 0, err, np.inf))
    return points, errors
