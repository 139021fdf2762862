"""Nico finds the caregiver's face in its own images and follows it (no help from the simulator).

``find`` searches both eyes' whole images for the headset (``perception.headpose.find_headset``)
and triangulates where it is; ``track`` then renders, per eye, only a window around the last
detection, fits the head pose in it, and moves the window to where the fit puts the headset
-- the distance for the markers' size correction is the last fit's too. When both eyes lose
the face, the next ``track`` searches the whole images again. Looking elsewhere (at a toy)
invalidates the windows: ``lose`` says so, and the next ``track`` finds her afresh.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from jattn.perception.blobs import may_show_as
from jattn.perception.camera import PinholeCamera
from jattn.perception.headpose import MARKER_HUES, WINDOW_PX, HeadPose, estimate_head_pose, find_headset
from jattn.perception.stereo import triangulate
from jattn.world.scene import Scene

EYES = ("left", "right")
MAX_STEREO_ERROR_PX = 3.0  # a left/right match worse than this is not the same headset


def _shows_a_marker(rgb: tuple[float, ...]) -> bool:
    return any(may_show_as(rgb, hue) for hue in MARKER_HUES)


@dataclass
class _Window:
    centre_uv: np.ndarray  # in the whole eye image
    distance_m: float  # to the headset


@dataclass(frozen=True)
class Look:
    """What one eye's tracker saw in the last frame (for showing it: ``jattn video``)."""

    corner_uv: tuple[int, int]  # the window's top-left pixel in the whole image
    pose: HeadPose


class FaceTracker:
    """The face tracker of Nico's eyes in ``scene``, seen through ``cameras()`` (both eyes' camera
    models as the head is turned now); ``searches`` counts whole-image searches, ``looks`` holds
    the last frame's window and fit per eye that tracked."""

    def __init__(self, scene: Scene, cameras: Callable[[], tuple[PinholeCamera, PinholeCamera]]):
        self.scene, self.cameras = scene, cameras
        self.windows: dict[str, _Window] = {}
        self.searches = 0
        self.looks: dict[str, Look] = {}

    def lose(self) -> None:
        """Nico looked away: its windows no longer show her."""
        self.windows, self.looks = {}, {}

    def find(self) -> np.ndarray | None:
        """Search both whole eye images for the headset; where it is (robot frame, m), and the
        windows to track it in, or None if both eyes do not see it."""
        self.searches += 1
        self.windows = {}
        cameras = self.cameras()
        # Rendered only where a marker's colour can show (``Scene.sought_view``): the same answer.
        found = []
        for side in EYES:
            view = self.scene.sought_view(side, _shows_a_marker)
            uv = None if view is None else find_headset(self.scene.render_view(view))
            if uv is None:
                return None
            found.append(uv + view.corner_uv)
        points, errors = triangulate(cameras[0], cameras[1], found[0], found[1])
        if not errors[0] <= MAX_STEREO_ERROR_PX:
            return None
        for side, camera, uv in zip(EYES, cameras, found, strict=True):
            self.windows[side] = _Window(uv, float(np.linalg.norm(points[0] - camera.centre_robot)))
        return points[0]

    def track(self) -> np.ndarray:
        """This frame's face direction (robot frame): the mean of the eyes that found it, one eye's
        if the other lost it, NaN if both did (then the next call searches the whole images)."""
        self.looks = {}
        if not self.windows and self.find() is None:
            return np.full(3, np.nan)
        scene, found = self.scene, []
        for side, camera in zip(EYES, self.cameras(), strict=True):
            window = self.windows.get(side)
            if window is None:
                continue
            # A window inside the image (a real camera has nothing beyond its edges).
            highest = (camera.width_px - WINDOW_PX, camera.height_px - WINDOW_PX)
            corner = tuple(int(np.clip(round(c) - WINDOW_PX // 2, 0, top))
                           for c, top in zip(window.centre_uv, highest, strict=True))
            view = scene.window_view(side, corner, (WINDOW_PX, WINDOW_PX))
            pose = estimate_head_pose(scene.render_her(view), PinholeCamera.of_view(view),
                                      window.distance_m)
            self.looks[side] = Look(corner, pose)
            if pose.found:
                found.append(pose.direction)
                uv, _ = camera.project(pose.headset_m)
                self.windows[side] = _Window(uv[0], float(np.linalg.norm(pose.headset_m - camera.centre_robot)))
        if not found:
            self.windows = {}
            return np.full(3, np.nan)
        mean = np.mean(found, axis=0)
        return mean / np.linalg.norm(mean)
