"""Drawing one frame of ``jattn video``: the observer's view, Nico's two eyes with what its vision
found drawn on them, and a strip of her head speed as Fig. 4 plots it, unfolding in time.

Pure image functions (RGB uint8 arrays, OpenCV drawing); ``figures/video.py`` films the
episode and calls them. Sizes: the observer's view is ``render.width_px`` x
``render.height_px``; each eye image is the camera's size (320 x 240 by default).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from jattn.core.headset import MARKERS_H
from jattn.learning.social_delay import box_filter, head_speed_deg_s
from jattn.perception.blobs import find_blobs, hue_of, to_hsv
from jattn.perception.camera import PinholeCamera
from jattn.perception.headpose import WINDOW_PX
from jattn.robot.face import Look

STRIP_HEIGHT_PX = 170
CAPTION_HEIGHT_PX = 44  # two lines
ARROW_M = 0.15  # the fitted head direction, drawn from the headset this long
ZOOM = 2.5  # the tracker's window, magnified in the eye image's top-right corner (clear of the face)
SPEED_TOP_DEG_S = 160.0  # the strip's y range: a turning head peaks at 50-150 deg/s
FONT = cv2.FONT_HERSHEY_SIMPLEX
BLACK, WHITE, GREY = (0, 0, 0), (255, 255, 255), (150, 150, 150)
BLUE, RED, GREEN, ORANGE = (31, 119, 180), (214, 39, 40), (44, 160, 44), (255, 127, 14)
_MARKER_HUES = [hue_of(rgb) for _, rgb in MARKERS_H.values()]


@dataclass(frozen=True)
class Marker:
    """A vertical line on the speed strip: when (s), its label and colour."""

    time_s: float
    label: str
    rgb: tuple[int, int, int]


def _pixel(uv: np.ndarray) -> tuple[int, int]:
    return int(round(float(uv[0]))), int(round(float(uv[1])))


def _text(image: np.ndarray, text: str, origin: tuple[int, int], scale: float = 0.4,
          rgb: tuple[int, int, int] = BLACK, thickness: int = 1) -> None:
    cv2.putText(image, text, origin, FONT, scale, rgb, thickness, cv2.LINE_AA)


def draw_toys(image: np.ndarray, camera: PinholeCamera, toys_m: np.ndarray, names: list[str],
              chosen: int | None, chosen_label: str) -> None:
    """Where Nico's stereo vision put each toy (its survey), projected into this eye; ``chosen``
    (the toy it points at, or selected) ringed and labelled ``chosen_label``."""
    uv, depth = camera.project(np.asarray(toys_m))
    height, width = image.shape[:2]
    for k, (point, name) in enumerate(zip(uv, names, strict=True)):
        if not (depth[k] > 0 and 0 <= point[0] < width and 0 <= point[1] < height):
            continue
        centre = _pixel(point)
        cv2.drawMarker(image, centre, BLACK, cv2.MARKER_CROSS, 8, 1)
        _text(image, name, (centre[0] + 5, centre[1] - 5), 0.35)
        if k == chosen:
            cv2.circle(image, centre, 11, RED, 2, cv2.LINE_AA)
            _text(image, chosen_label, (centre[0] - 20, centre[1] + 24), 0.35, RED)


def draw_ball(image: np.ndarray, camera: PinholeCamera, position_m: np.ndarray | None, label: str,
              rgb: tuple[int, int, int]) -> None:
    """A ball Nico located by stereo this frame (``position_m``; None: not found)."""
    if position_m is None:
        return
    uv, depth = camera.project(np.asarray(position_m)[None])
    if depth[0] > 0:
        centre = _pixel(uv[0])
        cv2.circle(image, centre, 7, rgb, 1, cv2.LINE_AA)
        _text(image, label, (centre[0] + 8, centre[1] + 4), 0.35, rgb)


def draw_look(image: np.ndarray, camera: PinholeCamera, look: Look | None) -> None:
    """The face tracker's window in this eye, the headset markers found in it (the same colour
    segmentation the tracker fits) and the head direction it fitted, as an arrow."""
    if look is None:
        return
    u0, v0 = look.corner_uv
    hsv = to_hsv(image[v0:v0 + WINDOW_PX, u0:u0 + WINDOW_PX])  # before anything is drawn on it
    centres = [blob.centroid_uv + (u0, v0) for hue in _MARKER_HUES for blob in find_blobs(hsv, hue)]
    colour = GREEN if look.pose.found else RED
    cv2.rectangle(image, (u0, v0), (u0 + WINDOW_PX - 1, v0 + WINDOW_PX - 1), colour, 1)
    for centre in centres:
        cv2.circle(image, _pixel(centre), 3, WHITE, 1, cv2.LINE_AA)
    if look.pose.found:
        ends = np.array([look.pose.headset_m, look.pose.headset_m + ARROW_M * look.pose.direction])
        uv, depth = camera.project(ends)
        if np.all(depth > 0):
            cv2.arrowedLine(image, _pixel(uv[0]), _pixel(uv[1]), ORANGE, 2, cv2.LINE_AA, tipLength=0.25)
    else:
        _text(image, look.pose.reason or "lost", (u0, max(v0 - 4, 10)), 0.35, RED)
    side = int(WINDOW_PX * ZOOM)
    if side <= min(image.shape[:2]):
        zoomed = cv2.resize(image[v0:v0 + WINDOW_PX, u0:u0 + WINDOW_PX], (side, side),
                            interpolation=cv2.INTER_NEAREST)
        image[:side, -side:] = zoomed
        cv2.rectangle(image, (image.shape[1] - side, 0), (image.shape[1] - 1, side - 1), colour, 1)


def speed_strip(width_px: int, times_s: np.ndarray, tracked: np.ndarray, now: int,
                box_frames: int, markers: list[Marker]) -> np.ndarray:
    """Her tracked head speed (black) and its ``box_frames`` box filter (blue), as Fig. 4, drawn
    up to frame ``now`` of the whole episode's time axis, with ``markers`` and a cursor."""
    strip = np.full((STRIP_HEIGHT_PX, width_px, 3), 255, np.uint8)
    left, right, top, bottom = 48, width_px - 12, 14, STRIP_HEIGHT_PX - 26
    span_s = max(float(times_s[-1]), 1e-9)

    def x(t: float) -> int:
        return int(round(left + (right - left) * t / span_s))

    def y(speed: float) -> int:
        return int(round(bottom - (bottom - top) * min(speed, SPEED_TOP_DEG_S) / SPEED_TOP_DEG_S))

    cv2.rectangle(strip, (left, top), (right, bottom), GREY, 1)
    for tick in range(0, int(SPEED_TOP_DEG_S) + 1, 50):
        _text(strip, str(tick), (left - 30, y(tick) + 4), 0.35)
    for second in range(int(span_s) + 1):
        _text(strip, f"{second}", (x(second) - 3, bottom + 14), 0.35)
    _text(strip, "deg/s", (4, top + 4), 0.35)
    _text(strip, "time (s)", (right - 60, STRIP_HEIGHT_PX - 4), 0.35)
    speed = head_speed_deg_s(tracked)
    for values, rgb, thickness in ((speed, BLACK, 1), (box_filter(speed, box_frames), BLUE, 2)):
        shown = values[:now + 1]
        for k in range(1, len(shown)):
            if np.isfinite(shown[k - 1]) and np.isfinite(shown[k]):
                cv2.line(strip, (x(times_s[k - 1]), y(shown[k - 1])), (x(times_s[k]), y(shown[k])), rgb,
                         thickness, cv2.LINE_AA)
    for row, marker in enumerate(markers):
        cv2.line(strip, (x(marker.time_s), top), (x(marker.time_s), bottom), marker.rgb, 1)
        _text(strip, marker.label, (x(marker.time_s) + 3, top + 12 + 12 * row), 0.35, marker.rgb)
    cv2.line(strip, (x(times_s[now]), top), (x(times_s[now]), bottom), GREY, 1)
    _text(strip, f"head speed: tracked (black), {box_frames}-frame box filter (blue)",
          (left + 6, bottom - 6), 0.35, GREY)
    return strip


def compose(observer: np.ndarray, left: np.ndarray, right: np.ndarray, strip: np.ndarray,
            caption: tuple[str, str]) -> np.ndarray:
    """One video frame: a caption bar (two lines: what is filmed, what happens now); the
    observer's view beside the two eyes (left above right); the strip below."""
    eyes = np.vstack([left, right])
    if eyes.shape[0] != observer.shape[0]:  # the eyes' column to the observer's height
        scale = observer.shape[0] / eyes.shape[0]
        eyes = cv2.resize(eyes, (int(round(eyes.shape[1] * scale)), observer.shape[0]),
                          interpolation=cv2.INTER_AREA)
    body = np.hstack([observer, eyes])
    caption_bar = np.full((CAPTION_HEIGHT_PX, body.shape[1], 3), 255, np.uint8)
    _text(caption_bar, caption[0], (8, 18), 0.45)
    _text(caption_bar, caption[1], (8, 38), 0.45)
    strip = cv2.resize(strip, (body.shape[1], strip.shape[0])) if strip.shape[1] != body.shape[1] else strip
    frame = np.vstack([caption_bar, body, strip])
    return frame[:frame.shape[0] // 2 * 2, :frame.shape[1] // 2 * 2]  # even sizes, for the codecs


def label_panel(image: np.ndarray, text: str) -> np.ndarray:
    """A panel with its title in the top-left corner, on a white band."""
    out = image.copy()
    cv2.rectangle(out, (0, 0), (8 + 7 * len(text), 16), WHITE, -1)
    _text(out, text, (4, 12), 0.4)
    return out
