"""Locating a coloured ball of known radius in the robot frame from both eyes' images.

A ball is reported at a position only if each eye sees exactly one blob of
its colour and the two triangulate consistently. A blob with the area a whole
ball at that distance would have gives its (perspective-corrected) centroid;
a blob with part of the ball hidden -- typically by Nico's own forearm, when
it looks along its arm -- gives the centre of the cone that its visible rim
fits (``perception/cone.py``), provided that rim covers at least half the
circle and its size matches the ball's at the triangulated distance.
Anything else -- out of view, cut by the image border, hidden beyond that,
ambiguous -- is "not seen", with a reason, never a wrong position.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jattn.perception.blobs import Blob, find_blobs
from jattn.perception.camera import PinholeCamera
from jattn.perception.cone import fit_cone, outline_rays
from jattn.perception.stereo import triangulate

MAX_REPROJECTION_PX = 1.5  # larger means the two blobs are not the same ball
# PyBullet draws a sphere as a coarse polyhedron whose silhouette covers ~94% of the true
# circle's area (measured on the six unoccluded toys at two head poses: 0.92-0.96).
RENDERED_SPHERE_AREA_FACTOR = 0.94
# Measured/expected silhouette area; below this a part of the ball is hidden (a forearm cutting
# 8% of the disc already moves the centroid by ~1 px, ~5 mm in depth at 30 cm); above, the blob
# is more than one ball.
AREA_RATIO_RANGE = (0.92, 1.10)
MIN_RIM_COVERAGE = 0.5  # a partly hidden ball must show at least half of its outline
RIM_RADIUS_TOLERANCE = 0.08  # fitted vs expected angular radius, relative

# Reasons a ball is not seen, in the order they are tested.
REASONS = ("out_of_view", "ambiguous", "at_border", "inconsistent", "occluded")


@dataclass(frozen=True)
class Sighting:
    """Result of looking for one ball: a position (robot frame, m) or the reason it was not seen."""

    position: np.ndarray | None
    reason: str | None = None
    reprojection_px: float = float("nan")
    partial: bool = False  # located from the visible rim of a partly hidden ball

    @property
    def seen(self) -> bool:
        return self.position is not None


def expected_area_px(camera: PinholeCamera, position: np.ndarray, radius_m: float) -> float:
    """Silhouette area of a ball: pi f^2 rho^2 / cos^3(alpha), rho its angular radius, alpha off-axis."""
    cam = camera.to_camera(position)[0]
    distance = float(np.linalg.norm(cam))
    rho = np.arcsin(min(radius_m / distance, 1.0))
    cos_alpha = cam[2] / distance
    f = float(np.sqrt(camera.K[0, 0] * camera.K[1, 1]))
    return float(np.pi * f**2 * rho**2 / cos_alpha**3)


def area_ratio(area_px: float, camera: PinholeCamera, position: np.ndarray, radius_m: float) -> float:
    """A blob's area over the area a whole rendered ball at ``position`` would have (1 = whole)."""
    return area_px / (expected_area_px(camera, position, radius_m) * RENDERED_SPHERE_AREA_FACTOR)


def ball_centre_pixel(camera: PinholeCamera, centroid_uv: np.ndarray,
                      angular_radius_rad: float) -> np.ndarray:
    """Pixel where a ball's centre projects, from the centroid of its silhouette.

    A ball's silhouette is an ellipse whose major-axis ends project the rays at
    alpha +/- rho off-axis, so its centroid lies at f (tan(alpha+rho) + tan(alpha-rho)) / 2,
    further out than the centre's f tan(alpha). Inverting that (closed form,
    with k = the centroid's normalised radius):
    2 alpha = atan(k) + asin(k cos(2 rho) / sqrt(1 + k^2)).
    """
    return ball_centre_pixels(camera, np.asarray(centroid_uv, dtype=float)[None], angular_radius_rad)[0]


def ball_centre_pixels(camera: PinholeCamera, centroids_uv: np.ndarray,
                       angular_radius_rad: float) -> np.ndarray:
    """``ball_centre_pixel`` of several balls of one angular radius, centroids (n, 2) -> (n, 2)."""
    focal, principal = np.diag(camera.K)[:2], camera.K[:2, 2]
    centroids = np.asarray(centroids_uv, dtype=float)
    normalised = (centroids - principal) / focal
    k = np.hypot(normalised[:, 0], normalised[:, 1])
    on_axis = k < 1e-12  # the centroid is the centre; k would divide by zero
    k = np.where(on_axis, 1.0, k)
    two_alpha = np.arctan(k) + np.arcsin(k * np.cos(2 * angular_radius_rad) / np.sqrt(1 + k * k))
    centres = principal + normalised * (np.tan(two_alpha / 2) / k)[:, None] * focal
    return np.where(on_axis[:, None], centroids, centres)


def locate_ball(hsv_pair: tuple[np.ndarray, np.ndarray],
                cameras: tuple[PinholeCamera, PinholeCamera], hue: float,
                radius_m: float) -> Sighting:
    """Find one ball of colour ``hue`` and radius ``radius_m`` in a stereo pair (left, right)."""
    per_eye = [find_blobs(hsv, hue) for hsv in hsv_pair]
    if any(not blobs for blobs in per_eye):
        return Sighting(None, "out_of_view")
    if any(len(blobs) > 1 for blobs in per_eye):
        return Sighting(None, "ambiguous")
    left, right = per_eye[0][0], per_eye[1][0]
    if left.touches_border or right.touches_border:
        return Sighting(None, "at_border")
    points, errors = triangulate(cameras[0], cameras[1], left.centroid_uv, right.centroid_uv)
    if np.all(np.isfinite(errors)):
        # One refinement: the first estimate's distance gives each eye the ball's angular radius.
        centres = []
        for blob, camera in ((left, cameras[0]), (right, cameras[1])):
            distance = float(np.linalg.norm(points[0] - camera.centre_robot))
            rho = float(np.arcsin(min(radius_m / distance, 1.0)))
            centres.append(ball_centre_pixel(camera, blob.centroid_uv, rho))
        points, errors = triangulate(cameras[0], cameras[1], centres[0], centres[1])
        ratios = [area_ratio(blob.area_px, camera, points[0], radius_m)
                  for blob, camera in ((left, cameras[0]), (right, cameras[1]))]
        whole = all(AREA_RATIO_RANGE[0] <= ratio <= AREA_RATIO_RANGE[1] for ratio in ratios)
        if whole and errors[0] <= MAX_REPROJECTION_PX:
            return Sighting(points[0], None, float(errors[0]))
        if any(ratio > AREA_RATIO_RANGE[1] for ratio in ratios):
            return Sighting(None, "inconsistent", float(errors[0]))
    return _locate_from_rims((left, right), cameras, radius_m)


def _locate_from_rims(blobs: tuple[Blob, Blob], cameras: tuple[PinholeCamera, PinholeCamera],
                      radius_m: float) -> Sighting:
    """The partly-hidden route: triangulate the centres of the cones the visible rims fit."""
    rng = np.random.default_rng(0)  # RANSAC draws, fixed so that perception is repeatable
    pixels, cones = [], []
    for blob, camera in zip(blobs, cameras, strict=True):
        focal = float(np.sqrt(camera.K[0, 0] * camera.K[1, 1]))
        cone = fit_cone(outline_rays(camera, blob.mask, blob.origin_uv), focal, rng)
        if cone is None or cone.rim_coverage < MIN_RIM_COVERAGE:
            return Sighting(None, "occluded")
        cones.append((cone, focal))
        pixels.append((camera.K @ (cone.direction / cone.direction[2]))[:2])
    points, errors = triangulate(cameras[0], cameras[1], pixels[0], pixels[1])
    if not errors[0] <= MAX_REPROJECTION_PX:
        return Sighting(None, "inconsistent", float(errors[0]))
    for (cone, focal), camera in zip(cones, cameras, strict=True):
        expected = float(np.arcsin(min(radius_m / np.linalg.norm(points[0] - camera.centre_robot), 1)))
        # Outline pixel centres lie about half a pixel inside the true silhouette.
        fitted = cone.angular_radius_rad + 0.5 / focal
        if abs(fitted - expected) > RIM_RADIUS_TOLERANCE * expected:
            return Sighting(None, "occluded", float(errors[0]))
    return Sighting(points[0], None, float(errors[0]), partial=True)
