"""Scene renders: an observer's view, Nico's two eye images with what its vision found, a preview.

Pure pictures of the world for people; nothing here feeds learning.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from jattn.artifacts import atomic_write_bytes
from jattn.config import Config
from jattn.perception.blobs import hue_of, to_hsv
from jattn.perception.locate import locate_ball
from jattn.world.scene import Scene


def run(config: Config, figures_dir: Path) -> list[Path]:
    """Render the configured pose and write PNGs to ``figures_dir``; returns their paths."""
    settings, world = config.render, config.world
    with Scene(world) as scene:
        scene.set_gaze(settings.gaze)
        scene.set_arm(np.radians(settings.arm_deg))
        size = (settings.width_px, settings.height_px)
        observer = scene.observer_image(settings.observer_eye_m, settings.observer_target_m, *size)
        preview = scene.observer_image(settings.preview_eye_m, settings.preview_target_m, *size)
        (left, right), cameras = scene.render_eyes()
    hsv = (to_hsv(left), to_hsv(right))
    annotated = [left.copy(), right.copy()]
    for name, toy in world.toys.items():
        sighting = locate_ball(hsv, cameras, hue_of(toy.rgb), toy.radius_m)
        for image, camera in zip(annotated, cameras, strict=True):
            if sighting.seen:
                uv, _ = camera.project(sighting.position)
                centre = tuple(int(round(c)) for c in uv[0])
                cv2.drawMarker(image, centre, (0, 0, 0), cv2.MARKER_CROSS, 10, 1)
                cv2.putText(image, name, (centre[0] + 6, centre[1] - 6),
                            cv2.FONT_HERSHEY_PLAIN, 0.8, (0, 0, 0), 1, cv2.LINE_AA)
    outputs = {
        "observer.png": observer,
        "nico_preview.png": preview,
        "left_eye.png": left,
        "right_eye.png": right,
        "eyes_perceived.png": np.hstack(annotated),
    }
    paths = []
    for name, image in outputs.items():
        ok, encoded = cv2.imencode(".png", cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
        assert ok, "PNG encoding cannot fail for a uint8 RGB image"
        path = figures_dir / name
        atomic_write_bytes(path, encoded.tobytes())
        paths.append(path)
    return paths
