"""Her gaze from a foveal image: the iris found against the eye's opening, with her head's pose.

A model-based reading (the eye model of ``core/eyes.py``, as the head tracker knows its
headset). Per eye, in a window of a foveal camera's image around where the head pose puts it:

1. **the opening**: the connected region of eye pixels (the near-white sclera, the dark iris
   and pupil) nearest where the head pose puts the opening's centre; its centroid. The opening
   is fixed in her head, so the sclera and the iris together fill it however the eye turns;
2. **the iris**: the centroid of the opening's pixels weighted by their darkness (sub-pixel:
   an iris spans ~8 px);
3. **the eye's direction**: the opening's centroid, against where the head pose projects its
   centre, corrects the eyeball's centre for the head pose's error in position (both move
   together); the ray through the iris centroid meets the sphere the iris centre moves on
   (``IRIS_DEPTH_M`` around the eyeball's centre), and the eye looks from that centre through
   that point.

Her gaze is the mean direction of the eyes read (their vergence cancels), from between her
eyes. An eye whose opening is much smaller or larger than the model's (hidden by a headset
marker, or by her nose's side as she turns), or whose iris shows less than half of itself
(turned under the lid), is not read: no guess.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from jattn.core import eyes as anatomy
from jattn.core.headset import HEADSET_CENTROID_H
from jattn.perception.camera import PinholeCamera
from jattn.world.caregiver import head_rotation

SCLERA_MAX_SATURATION = 40  # 0-255: her skin is ~69, the sclera ~5
SCLERA_MIN_VALUE = 110  # the sclera's shaded side is ~130
DARK_MAX_VALUE = 110  # the iris's inside is ~35-60, the pupil ~17 (its edge, blurred, up to ~85)
OPENING_AREA_RANGE = (0.55, 1.45)  # of the model's projected area
MIN_IRIS_SHARE = 0.5  # of the iris's projected area
IRIS_VALUE = 60.0  # 0-255: the iris's value under the scene's light, about
# The model's rendering: each pixel sampled at SUPERSAMPLE^2 points (its pixels' coverage, as the
# sensor's blur averages them); Gauss-Newton from straight ahead.
SUPERSAMPLE = 3
GAUSS_NEWTON_STEPS = 5
JACOBIAN_STEP_RAD = 0.02
MAX_EYE_RAD = np.radians(50.0)  # the oculomotor range, about (Guitton & Volle 1987)


Offsets = dict[tuple[str, int], np.ndarray]  # (window, eye) -> (yaw, pitch) rad


@dataclass(frozen=True)
class GazeReading:
    """One frame's reading of her gaze: direction (unit, robot frame) from ``origin_m``, or why
    there is none; ``angles``: each eye's fitted yaw and pitch in her head (rad) by (window, eye),
    before any eye-contact offsets; ``expected``: where each would point at ``looked_at_m``."""

    direction: np.ndarray | None
    origin_m: np.ndarray | None = None
    angles: Offsets = field(default_factory=dict)
    expected: Offsets = field(default_factory=dict)
    reason: str | None = None

    @property
    def found(self) -> bool:
        return self.direction is not None


def head_centre_m(head_direction: np.ndarray, headset_m: np.ndarray) -> np.ndarray:
    """Her head's centre from a head pose fit: the headset's fitted centroid, less its offset."""
    return np.asarray(headset_m) - head_rotation(head_direction) @ HEADSET_CENTROID_H


def read_gaze(images: dict[str, tuple[np.ndarray, PinholeCamera]], head_direction: np.ndarray,
              headset_m: np.ndarray, offsets: Offsets | None = None,
              looked_at_m: np.ndarray | None = None) -> GazeReading:
    """Her gaze from foveal windows (``images``: each window and its camera model, by the name of
    the camera it is from) and the head
    pose Nico tracked this frame (face direction and the headset's fitted centroid).

    ``offsets``: each eye's fitted angles while she looked Nico in the eye, less where it knew
    they pointed (``eye_contact_offsets``): what the model gets wrong about her eyes' openings,
    taken off. ``looked_at_m``: a point she looks at (Nico's eyes, at eye contact), whose
    expected angles the reading then carries."""
    rotation = head_rotation(head_direction)
    centre = head_centre_m(head_direction, headset_m)
    eye_centres = anatomy.eye_centres_m(centre, rotation)
    angles, expected, directions = {}, {}, []
    for window, (image, camera) in images.items():
        for eye, eye_centre in enumerate(eye_centres):
            fitted = _one_eye(image, camera, eye_centre, centre, rotation)
            if fitted is None:
                continue
            angles[window, eye] = fitted
            if looked_at_m is not None:
                expected[window, eye] = _angles_of(rotation.T @ (looked_at_m - eye_centre))
            corrected = fitted - (offsets or {}).get((window, eye), np.zeros(2))
            directions.append(rotation @ _in_head(corrected))
    if not directions:
        return GazeReading(None, reason="no eye read")
    mean = np.mean(directions, axis=0)
    return GazeReading(mean / np.linalg.norm(mean), anatomy.cyclopean_m(centre, rotation), angles, expected)


def eye_contact_offsets(readings: list[GazeReading]) -> Offsets:
    """Per (window, eye), the mean of fitted less expected angles over readings taken while she
    looked at Nico's eyes (``read_gaze(..., looked_at_m=...)``)."""
    gaps: dict[tuple[int, int], list[np.ndarray]] = {}
    for reading in readings:
        for key, fitted in reading.angles.items():
            gaps.setdefault(key, []).append(fitted - reading.expected[key])
    return {key: np.mean(values, axis=0) for key, values in gaps.items()}


def _angles_of(direction_h: np.ndarray) -> np.ndarray:
    """(yaw, pitch) of a direction in her head frame (``_in_head``'s inverse)."""
    direction_h = direction_h / np.linalg.norm(direction_h)
    return np.array([np.arctan2(direction_h[0], direction_h[2]), np.arcsin(np.clip(direction_h[1], -1, 1))])


def _one_eye(image: np.ndarray, camera: PinholeCamera, eye_centre: np.ndarray, head_centre: np.ndarray,
             rotation: np.ndarray) -> np.ndarray | None:
    """One eye's (yaw, pitch) in her head (rad) from a foveal window, None when it cannot be read."""
    outward = (eye_centre - head_centre) / anatomy.EYE_CENTRE_DISTANCE_M
    opening = head_centre + outward * anatomy.OPENING_DISTANCE_M  # its circle's centre
    (uv,), (depth,) = camera.project(opening[None])
    focal = float(np.sqrt(camera.K[0, 0] * camera.K[1, 1]))
    radius_px = anatomy.OPENING_RADIUS_M * focal / depth
    axis = (opening - eye_centre) / np.linalg.norm(opening - eye_centre)
    to_camera = camera.centre_robot - opening
    expected_area = np.pi * radius_px**2 * abs(float(axis @ to_camera)) / np.linalg.norm(to_camera)
    reach = int(np.ceil(1.6 * radius_px)) + 2
    u0, v0 = int(round(uv[0])) - reach, int(round(uv[1])) - reach
    height, width = image.shape[:2]
    if u0 < 0 or v0 < 0 or u0 + 2 * reach >= width or v0 + 2 * reach >= height:
        return None  # the eye is not wholly in the window
    patch = cv2.cvtColor(image[v0:v0 + 2 * reach + 1, u0:u0 + 2 * reach + 1], cv2.COLOR_RGB2HSV)
    saturation, value = patch[..., 1].astype(float), patch[..., 2].astype(float)
    sclera = (saturation <= SCLERA_MAX_SATURATION) & (value >= SCLERA_MIN_VALUE)
    dark = value <= DARK_MAX_VALUE
    count, labels, stats, centroids = cv2.connectedComponentsWithStats((sclera | dark).astype(np.uint8), 8)
    if count < 2:
        return None
    best = 1 + int(np.argmin(np.linalg.norm(centroids[1:] - (uv - (u0, v0)), axis=1)))
    area = float(stats[best, cv2.CC_STAT_AREA])
    if not OPENING_AREA_RANGE[0] * expected_area <= area <= OPENING_AREA_RANGE[1] * expected_area:
        return None  # hidden in part (a marker, her turned face) or not her eye
    region = labels == best
    # Darkness: 0 at the shaded sclera's value, 1 at the iris's (a pixel on the iris's edge, half
    # and half under the blur, weighs about half). The light comes from above, so the sclera's
    # lower half is darker than its upper: a level taken from its brightest part would weigh it.
    darkness = np.clip((SCLERA_MIN_VALUE - value) / (SCLERA_MIN_VALUE - IRIS_VALUE), 0.0, 1.0)
    weight = np.where(region, darkness, 0.0)
    if weight.sum() < MIN_IRIS_SHARE * np.pi * (anatomy.IRIS_RADIUS_M * focal / depth) ** 2:
        return None  # the iris turned under her skin
    rows, columns = np.indices(weight.shape)
    iris_uv = np.array([(weight * columns).sum(), (weight * rows).sum()]) / weight.sum()
    measured = iris_uv - centroids[best]
    return _fit_eye(camera, eye_centre, head_centre, rotation, (u0, v0), weight.shape, measured)


def _fit_eye(camera: PinholeCamera, eye_centre: np.ndarray, head_centre: np.ndarray, rotation: np.ndarray,
             corner: tuple[int, int], shape: tuple[int, int], measured_px: np.ndarray) -> np.ndarray:
    """The eye's (yaw, pitch) in her head whose rendering by the eye model puts the iris's centroid
    where it was measured against the opening's (Gauss-Newton on the eye's yaw and pitch in her
    head, from straight ahead)."""
    rays, pixels = _patch_rays(camera, corner, shape)
    angles = np.zeros(2)
    for _ in range(GAUSS_NEWTON_STEPS):
        here = _offset_px(camera.centre_robot, rays, pixels, eye_centre, head_centre, rotation, angles)
        if here is None:
            break
        jacobian = np.zeros((2, 2))
        for k in range(2):
            step = np.zeros(2)
            step[k] = JACOBIAN_STEP_RAD
            moved = _offset_px(camera.centre_robot, rays, pixels, eye_centre, head_centre, rotation,
                               angles + step)
            if moved is None:
                return None
            jacobian[:, k] = (moved - here) / JACOBIAN_STEP_RAD
        try:
            change = np.linalg.solve(jacobian, measured_px - here)
        except np.linalg.LinAlgError:
            return None
        angles = np.clip(angles + change, -MAX_EYE_RAD, MAX_EYE_RAD)
        if np.max(np.abs(change)) < 1e-4:
            break
    return angles


def _in_head(angles: np.ndarray) -> np.ndarray:
    yaw, pitch = angles
    return np.array([np.sin(yaw) * np.cos(pitch), np.sin(pitch), np.cos(yaw) * np.cos(pitch)])


def _patch_rays(camera: PinholeCamera, corner: tuple[int, int], shape: tuple[int, int]
                ) -> tuple[np.ndarray, np.ndarray]:
    """Unit rays (N, 3; robot frame) through ``SUPERSAMPLE``^2 points of each pixel of a patch, and
    the patch pixel (N, 2: column, row) each belongs to."""
    offsets = (np.arange(SUPERSAMPLE) + 0.5) / SUPERSAMPLE - 0.5
    v, u, dv, du = np.meshgrid(np.arange(shape[0]) + corner[1], np.arange(shape[1]) + corner[0], offsets,
                               offsets, indexing="ij")
    pixels = np.stack([(u + du).ravel(), (v + dv).ravel(), np.ones(u.size)])
    rays = (camera.R.T @ np.linalg.solve(camera.K, pixels)).T
    patch_pixels = np.stack([(u - corner[0]).ravel(), (v - corner[1]).ravel()], axis=1).astype(float)
    return rays / np.linalg.norm(rays, axis=1, keepdims=True), patch_pixels


def _offset_px(origin: np.ndarray, rays: np.ndarray, pixels: np.ndarray, eye_centre: np.ndarray,
               head_centre: np.ndarray, rotation: np.ndarray, angles: np.ndarray) -> np.ndarray | None:
    """The model's iris centroid less its opening's centroid (px) for an eye turned by ``angles``:
    the eye's spheres ray-cast over the patch (the nearest of skull, eyeball, iris, pupil)."""
    look = rotation @ _in_head(angles)
    spheres = ((head_centre, anatomy.SKULL_RADIUS_M), (eye_centre, anatomy.EYEBALL_RADIUS_M),
               (eye_centre + anatomy.IRIS_DEPTH_M * look, anatomy.IRIS_RADIUS_M),
               (eye_centre + anatomy.PUPIL_DEPTH_M * look, anatomy.PUPIL_RADIUS_M))
    hits = np.stack([_hit(origin, rays, centre, radius) for centre, radius in spheres], axis=1)
    nearest = np.argmin(hits, axis=1)
    seen = np.isfinite(hits.min(axis=1))
    opening, iris = seen & (nearest >= 1), seen & (nearest >= 2)
    if not iris.any():
        return None
    return pixels[iris].mean(axis=0) - pixels[opening].mean(axis=0)


def _hit(origin: np.ndarray, rays: np.ndarray, centre: np.ndarray, radius: float) -> np.ndarray:
    """Distance along each ray to its first crossing of a sphere (inf: a miss)."""
    along = rays @ (centre - origin)
    gap = along**2 - (np.sum((centre - origin) ** 2) - radius**2)
    with np.errstate(invalid="ignore"):
        return np.where(gap >= 0, along - np.sqrt(np.maximum(gap, 0.0)), np.inf)


def _ray(camera: PinholeCamera, uv: np.ndarray) -> np.ndarray:
    ray = camera.R.T @ np.linalg.solve(camera.K, np.array([uv[0], uv[1], 1.0]))
    return ray / np.linalg.norm(ray)


def _back_project(camera: PinholeCamera, uv: np.ndarray, depth: float) -> np.ndarray:
    """The robot-frame point at pixel ``uv`` and camera depth ``depth``."""
    return camera.R.T @ (depth * np.linalg.solve(camera.K, np.array([uv[0], uv[1], 1.0])) - camera.t)
