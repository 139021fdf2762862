"""The caregiver's head pose from one eye's image (the role Watson played in the paper).

``find_headset`` finds the face in a whole eye image (where the five headset
markers are); from then on, each frame, Nico renders a window of each
peripheral image around its last detection (pixel for pixel the crop of the
full image; ``robot/face.py`` follows the face and combines the two eyes). In
each window the five headset markers are found by colour, and ``cv2.solvePnP`` fits the known marker layout
(``core/headset.MARKERS_H``) to the sub-pixel centres of those seen whole
(at least four of the five). The output is Watson's: the direction the face
points, a unit 3-vector in the robot frame. A frame with fewer than four markers
seen whole, a marker doubled, or a fit that does not explain the markers to
within ``MAX_REPROJECTION_PX`` is reported as missing -- never as a pose.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from jattn.core.headset import HEADSET_CENTROID_H, MARKER_RADIUS_M, MARKERS_H
from jattn.perception.blobs import find_spots, hue_of, to_hsv
from jattn.perception.camera import PinholeCamera
from jattn.perception.locate import RENDERED_SPHERE_AREA_FACTOR, ball_centre_pixels

WINDOW_PX = 48  # at 1 m the head and headset span ~35 px of the 320x240 peripheral image
MAX_REPROJECTION_PX = 0.8
# A marker whose blob is this much smaller than a whole one is partly hidden (by another
# marker, as the head turns): its centroid would pull the fit, so it is left out.
MIN_MARKER_AREA_RATIO = 0.8
MIN_MARKERS = 4

_MODEL_H = np.array([offset for offset, _ in MARKERS_H.values()], dtype=np.float64)
MARKER_HUES = [hue_of(rgb) for _, rgb in MARKERS_H.values()]  # the headset's five colours, in MARKERS_H order


@dataclass(frozen=True)
class HeadPose:
    """One frame's estimate: the face direction (robot frame) or why there is none."""

    direction: np.ndarray | None
    reason: str | None = None
    reprojection_px: float = float("nan")
    headset_m: np.ndarray | None = None  # the fitted markers' centroid, robot frame

    @property
    def found(self) -> bool:
        return self.direction is not None


def estimate_head_pose(image_rgb: np.ndarray, camera: PinholeCamera, distance_m: float) -> HeadPose:
    """Head pose from one image (or window) and its camera model.

    Args:
        image_rgb: the image, (H, W, 3) uint8.
        camera: its camera model (robot frame extrinsics).
        distance_m: rough distance to the markers (the last fit's), for their perspective
            correction and the size a whole marker should have.
    """
    centroids, used = [], []
    rho = float(np.arcsin(MARKER_RADIUS_M / distance_m))
    focal = float(np.sqrt(camera.K[0, 0] * camera.K[1, 1]))
    whole_area_px = np.pi * (focal * np.tan(rho)) ** 2 * RENDERED_SPHERE_AREA_FACTOR
    for index, spots in enumerate(find_spots(to_hsv(image_rgb), MARKER_HUES)):
        if len(spots) > 1:
            return HeadPose(None, "marker ambiguous")
        if not spots or spots[0].area_px < MIN_MARKER_AREA_RATIO * whole_area_px:
            continue
        if spots[0].touches_border:
            return HeadPose(None, "face at the window border")
        centroids.append(spots[0].centroid_uv)
        used.append(index)
    if len(used) < MIN_MARKERS:
        return HeadPose(None, "marker missing")
    points = ball_centre_pixels(camera, np.array(centroids), rho)
    model, image_points = _MODEL_H[used], np.array(points, dtype=np.float64)
    ok, rvec, tvec = cv2.solvePnP(model, image_points, camera.K, None, flags=cv2.SOLVEPNP_SQPNP)
    if not ok:
        return HeadPose(None, "no pose fits")
    rvec, tvec = cv2.solvePnPRefineLM(model, image_points, camera.K, None, rvec, tvec)
    projected, _ = cv2.projectPoints(model, rvec, tvec, camera.K, None)
    error = float(np.sqrt(np.mean(np.sum((projected.reshape(-1, 2) - image_points) ** 2, axis=1))))
    if not error <= MAX_REPROJECTION_PX:
        return HeadPose(None, "implausible fit", error)
    rotation, _ = cv2.Rodrigues(rvec)
    forward_camera = rotation[:, 2]
    direction = camera.R.T @ forward_camera
    if direction[2] >= 0:  # a face turned away from Nico cannot show all five markers
        return HeadPose(None, "implausible fit", error)
    centroid_camera = rotation @ HEADSET_CENTROID_H + tvec.ravel()
    return HeadPose(direction / np.linalg.norm(direction), None, error,
                    camera.R.T @ (centroid_camera - camera.t))


def find_headset(image_rgb: np.ndarray) -> np.ndarray | None:
    """Where the headset is in a whole image: the mean pixel (u, v) of its markers, if at least
    ``MIN_MARKERS`` of the five colours show as exactly one blob each (nothing else in the
    world has their colours: ``core/headset.py``), else None."""
    centres = [spots[0].centroid_uv for spots in find_spots(to_hsv(image_rgb), MARKER_HUES) if len(spots) == 1]
    return np.mean(centres, axis=0) if len(centres) >= MIN_MARKERS else None
