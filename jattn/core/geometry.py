"""Angles between directions (robot frame), the one place each is computed."""

from __future__ import annotations

import numpy as np


def angle_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angle between unit vectors row by row (NaN where either is missing)."""
    cosine = np.clip(np.sum(np.atleast_2d(a) * np.atleast_2d(b), axis=1), -1.0, 1.0)
    return np.degrees(np.arccos(cosine))


def angles_from_ray_deg(origin_m: np.ndarray, through_m: np.ndarray, points_m: np.ndarray) -> np.ndarray:
    """Angle (deg) between the ray from ``origin_m`` through ``through_m`` and each point's
    direction from ``origin_m`` -- e.g. shoulder, hand and the toys: how far a point is off.

    One dot product per point rather than a matrix product, so that one point or many give
    bit for bit the same angles.
    """
    ray = np.asarray(through_m, dtype=float) - origin_m
    offsets = np.atleast_2d(points_m) - origin_m
    cosine = (np.array([ray @ offset for offset in offsets])
              / (np.linalg.norm(ray) * np.array([np.linalg.norm(offset) for offset in offsets])))
    return np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))


def unit(vector: np.ndarray) -> np.ndarray:
    return vector / np.linalg.norm(vector)


def slerp(a: np.ndarray, b: np.ndarray, fraction: float | np.ndarray) -> np.ndarray:
    """The direction ``fraction`` of the way from unit ``a`` to unit ``b`` along the great circle:
    (3,) for one fraction, (..., 3) for an array of them."""
    fraction = np.asarray(fraction, dtype=float)
    angle = np.arccos(min(max(a @ b, -1.0), 1.0))  # np.clip's value; of a scalar it costs microseconds
    if angle < 1e-9:
        return np.broadcast_to(a, fraction.shape + (3,)).copy()
    return ((np.sin((1 - fraction) * angle)[..., None] * a + np.sin(fraction * angle)[..., None] * b)
            / np.sin(angle))
