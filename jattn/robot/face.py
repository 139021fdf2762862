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

from jattn.core.eyes import cyclopean_m
from jattn.perception.blobs import may_show_as
from jattn.perception.camera import PinholeCamera
from jattn.perception.eye_gaze import GazeReading, Offsets, head_centre_m, read_gaze
from jattn.perception.headpose import MARKER_HUES, WINDOW_PX, HeadPose, estimate_head_pose, find_headset
from jattn.perception.stereo import triangulate
from jattn.world.caregiver import head_rotation
from jattn.world.scene import Scene

EYES = ("left", "right")
MAX_STEREO_ERROR_PX = 3.0  # a left/right match worse than this is not the same headset
# A foveal window holding both her eyes (~40 px apart at 1 m through a 20 deg, 240-row camera).
FOVEA_WINDOW_PX = (96, 40)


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
        self.eye_offsets: Offsets = {}  # her eyes as read at eye contact, less where they pointed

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

    def read_gaze(self, looked_at_m: np.ndarray | None = None) -> GazeReading:
        """Her gaze this frame, from the foveal camera beside each eye that tracked her head: a
        window around where that eye's head pose puts her eyes (``perception/eye_gaze.py``), less
        the ``eye_offsets`` of her eye contact. ``looked_at_m``: where she looks (Nico's eyes, at
        eye contact), for ``perception.eye_gaze.eye_contact_offsets``."""
        images = {}
        for side, look in self.looks.items():
            if not look.pose.found:
                continue
            width, height = self.scene.fovea_size_px
            full = PinholeCamera.of_view(self.scene.fovea_view(side, (0, 0), (width, height)))
            centre = head_centre_m(look.pose.direction, look.pose.headset_m)
            (uv,), _ = full.project(cyclopean_m(centre, head_rotation(look.pose.direction))[None])
            w, h = FOVEA_WINDOW_PX
            corner = (int(np.clip(round(uv[0]) - w // 2, 0, width - w)),
                      int(np.clip(round(uv[1]) - h // 2, 0, height - h)))
            view = self.scene.fovea_view(side, corner, FOVEA_WINDOW_PX)
            images[side] = (self.scene.render_fovea(view), PinholeCamera.of_view(view))
        if not images:
            return GazeReading(None, reason="head not tracked")
        poses = [look.pose for look in self.looks.values() if look.pose.found]
        direction = np.mean([pose.direction for pose in poses], axis=0)
        headset = np.mean([pose.headset_m for pose in poses], axis=0)
        return read_gaze(images, direction / np.linalg.norm(direction), headset, self.eye_offsets, looked_at_m)
