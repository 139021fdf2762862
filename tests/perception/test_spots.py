"""The head tracker's marker search (one labelling of the five colours) against the plain search, a
labelling and a moment sum per colour, kept here; and its centre correction against the
per-marker one."""

import cv2
import numpy as np
import pytest

from jattn.core.headset import MARKERS_H
from jattn.perception.blobs import MIN_AREA_PX, colour_mask, find_spots, to_hsv
from jattn.perception.headpose import MARKER_HUES, WINDOW_PX
from jattn.perception.locate import ball_centre_pixels
from jattn.robot.gaze import look_at
from jattn.world.nico.model import Gaze
from jattn.world.scene import Scene
from tests.eyes import camera_of

HEAD = np.array([0.02, -0.22, 1.05])
_RGB = [np.array(rgb) * 255 for _, rgb in MARKERS_H.values()]


def _plain_blobs(hsv: np.ndarray, hue: float) -> list[tuple[float, float, float, bool]]:
    """(area, u, v, touches border) of each region of one colour, sorted: a labelling of its mask
    and each region's moments in its own bounding box."""
    mask = colour_mask(hsv, hue)
    count, labels, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
    height, width = mask.shape
    found = []
    for label in range(1, count):
        x, y, w, h, area = stats[label]
        if area < MIN_AREA_PX:
            continue
        moments = cv2.moments((labels[y:y + h, x:x + w] == label).astype(np.uint8) * 255, binaryImage=True)
        border = x == 0 or y == 0 or x + w == width or y + h == height
        found.append((float(area), x + moments["m10"] / moments["m00"], y + moments["m01"] / moments["m00"],
                      bool(border)))
    return sorted(found)


def _assert_same_blobs(image_rgb: np.ndarray) -> None:
    hsv = to_hsv(image_rgb)
    spots = find_spots(hsv, MARKER_HUES)
    for hue, per_colour in zip(MARKER_HUES, spots, strict=True):
        areas = [spot.area_px for spot in per_colour]
        assert areas == sorted(areas, reverse=True)  # largest first
        ours = sorted((spot.area_px, *spot.centroid_uv, spot.touches_border) for spot in per_colour)
        assert ours == _plain_blobs(hsv, hue)  # the same floats, not just close ones


def _synthetic(rng: np.random.Generator, height: int, width: int) -> np.ndarray:
    """Discs of the markers' colours anywhere (cut by the border, touching or covering each other,
    two of one colour), specks below the smallest blob, and grey clutter."""
    image = np.full((height, width, 3), 90, dtype=np.uint8)
    for _ in range(int(rng.integers(0, 12))):
        centre = (int(rng.integers(-3, width + 3)), int(rng.integers(-3, height + 3)))
        colour = _RGB[int(rng.integers(len(_RGB)))] * rng.uniform(0.6, 1.0)
        cv2.circle(image, centre, int(rng.integers(1, 7)), colour.tolist(), -1)
    specks = rng.integers(0, [height, width], size=(int(rng.integers(0, 6)), 2))
    image[specks[:, 0], specks[:, 1]] = _RGB[int(rng.integers(len(_RGB)))]
    return image


def test_synthetic_windows_give_the_same_blobs():
    rng = np.random.default_rng(0)
    for _ in range(300):
        _assert_same_blobs(_synthetic(rng, WINDOW_PX, WINDOW_PX))
    _assert_same_blobs(_synthetic(rng, 240, 320))  # find_headset's whole image
    _assert_same_blobs(np.zeros((WINDOW_PX, WINDOW_PX, 3), dtype=np.uint8))  # nothing at all


@pytest.fixture(scope="module")
def scene(ci_config):
    with Scene(ci_config.world, camera_seed=(0, "test")) as opened:
        opened.person = opened.add_caregiver(HEAD)
        look_at(opened, HEAD, Gaze().turned(eye_pitch=10))
        yield opened


def test_rendered_windows_give_the_same_blobs(scene):
    rng = np.random.default_rng(1)
    toward_nico = -HEAD / np.linalg.norm(HEAD)
    for _ in range(40):
        # Faces toward Nico and far past it (markers hiding each other), windows off centre
        # (markers cut by the border).
        direction = toward_nico + rng.uniform([-0.9, -0.2, 0.0], [0.9, 0.7, 0.6])
        scene.person.face(direction / np.linalg.norm(direction))
        side = ("left", "right")[int(rng.integers(2))]
        uv, _ = camera_of(scene.eye_view(side)).project(HEAD)
        corner = tuple(int(round(c)) - WINDOW_PX // 2 + int(rng.integers(-8, 9)) for c in uv[0])
        _assert_same_blobs(scene.render_view(scene.window_view(side, corner, (WINDOW_PX, WINDOW_PX))))
    scene.person.face(toward_nico)


def _plain_centre(camera, centroid_uv, rho):
    focal, principal = np.diag(camera.K)[:2], camera.K[:2, 2]
    normalised = (np.asarray(centroid_uv, dtype=float) - principal) / focal
    k = float(np.hypot(*normalised))
    if k < 1e-12:
        return np.asarray(centroid_uv, dtype=float)
    two_alpha = np.arctan(k) + np.arcsin(k * np.cos(2 * rho) / np.sqrt(1 + k * k))
    return principal + normalised * (np.tan(two_alpha / 2) / k) * focal


def test_the_centre_correction_of_several_markers_is_each_ones(scene):
    camera = camera_of(scene.eye_view("left"))
    rng = np.random.default_rng(2)
    centroids = np.vstack([rng.uniform([0, 0], [camera.width_px, camera.height_px], size=(50, 2)),
                           camera.K[:2, 2]])  # and one on the optical axis
    rho = float(np.arcsin(0.018 / 1.05))
    expected = np.array([_plain_centre(camera, uv, rho) for uv in centroids])
    np.testing.assert_allclose(ball_centre_pixels(camera, centroids, rho), expected, rtol=0, atol=1e-12)
