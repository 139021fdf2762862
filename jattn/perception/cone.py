"""A ball's direction from the visible part of its outline, robust to partial occlusion.

Seen from a camera, a ball of angular radius rho fills a circular cone of
viewing rays around the direction c to its centre: every outline ray r has
r . c = cos(rho). Writing w = c / cos(rho) makes that linear (r . w = 1), so
three outline rays fix the cone and least squares refines it -- with no
perspective bias, wherever the ball is in the image. Where an arm hides part
of the ball, the occluding edge's rays do not fit one cone; RANSAC keeps the
arc that does.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from jattn.perception.camera import PinholeCamera

INLIER_PX = 0.8  # outline pixels within this of the cone's rim belong to the ball
RANSAC_TRIALS = 60


@dataclass(frozen=True)
class Cone:
    """Centre direction (unit, camera frame), angular radius (rad), share of the rim seen."""

    direction: np.ndarray
    angular_radius_rad: float
    rim_coverage: float


def outline_rays(camera: PinholeCamera, mask: np.ndarray, origin_uv: tuple[int, int]) -> np.ndarray:
    """Unit viewing rays (N, 3), camera frame, through the outline pixels of a binary mask
    whose top-left pixel is ``origin_uv`` in the image."""
    contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    if not contours:
        return np.zeros((0, 3))
    points = np.vstack([contour.reshape(-1, 2) for contour in contours]).astype(float) + origin_uv
    normalised = (points - camera.K[:2, 2]) / np.diag(camera.K)[:2]
    rays = np.hstack([normalised, np.ones((len(points), 1))])
    return rays / np.linalg.norm(rays, axis=1, keepdims=True)


def fit_cone(rays: np.ndarray, focal_px: float, rng: np.random.Generator) -> Cone | None:
    """RANSAC + least-squares cone through outline rays; None if no cone explains them."""
    if len(rays) < 8:
        return None
    tolerance = INLIER_PX / focal_px
    best_inliers = None
    for _ in range(RANSAC_TRIALS):
        sample = rays[rng.choice(len(rays), 3, replace=False)]
        try:
            w = np.linalg.solve(sample, np.ones(3))
        except np.linalg.LinAlgError:
            continue
        inliers = _residual(rays, w) < tolerance
        if best_inliers is None or inliers.sum() > best_inliers.sum():
            best_inliers = inliers
    if best_inliers is None or best_inliers.sum() < 8:
        return None
    w, *_ = np.linalg.lstsq(rays[best_inliers], np.ones(best_inliers.sum()), rcond=None)
    inliers = _residual(rays, w) < tolerance
    w, *_ = np.linalg.lstsq(rays[inliers], np.ones(inliers.sum()), rcond=None)
    norm = float(np.linalg.norm(w))
    if norm <= 1.0 or w[2] <= 0:  # cos(rho) must be < 1, the ball in front of the camera
        return None
    direction, rho = w / norm, float(np.arccos(1.0 / norm))
    return Cone(direction, rho, _coverage(rays[inliers], direction))


def _residual(rays: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Angular distance (rad) of each ray from the rim of the cone r . w = 1."""
    norm = np.linalg.norm(w)
    if norm <= 1.0:
        return np.full(len(rays), np.inf)
    angle = np.arccos(np.clip(rays @ (w / norm), -1.0, 1.0))
    return np.abs(angle - np.arccos(1.0 / norm))


def _coverage(rim_rays: np.ndarray, direction: np.ndarray) -> float:
    """Fraction of the rim's 360 degrees that the inlier rays cover (in 10-degree bins)."""
    helper = np.array([1.0, 0, 0]) if abs(direction[0]) < 0.9 else np.array([0, 1.0, 0])
    u = np.cross(direction, helper)
    u /= np.linalg.norm(u)
    v = np.cross(direction, u)
    azimuth = np.degrees(np.arctan2(rim_rays @ v, rim_rays @ u)) % 360
    return len(np.unique((azimuth // 10).astype(int))) / 36
