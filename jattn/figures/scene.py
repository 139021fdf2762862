"""Scene pictures: an observer's view, Nico's two eye images with what its vision found, a preview.

Pure pictures of the world for people (``render``); nothing here feeds learning.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.figures.images import write_png
from jattn.robot.robot import Robot
from jattn.world.nico.model import Gaze
from jattn.world.scene import Scene


def render(config: Config, figures_dir: Path) -> list[Path]:
    """Render the configured pose and write PNGs to ``figures_dir``; returns their paths."""
    settings, world = config.render, config.world
    with Scene(world, camera_seed=(config.run.seed, "render")) as scene:
        robot = Robot(scene, config.point)
        robot.look(Gaze.of(settings.gaze))
        robot.pose_arm(np.radians(settings.arm_deg))
        size = (settings.width_px, settings.height_px)
        observer = scene.observer_image(settings.observer_eye_m, settings.observer_target_m, *size)
        preview = scene.observer_image(settings.preview_eye_m, settings.preview_target_m, *size)
        left, right = robot.eye_images()
        cameras = robot.cameras()
        sightings = robot.see_balls({name: (toy.rgb, toy.radius_m) for name, toy in world.toys.items()},
                                    [left, right])  # in the very images shown
    annotated = [left.copy(), right.copy()]
    for name, sighting in sightings.items():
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
    return [write_png(figures_dir / name, image) for name, image in outputs.items()]


def draw(config: Config, artifacts: dict[str, Artifact], run_dir: Path) -> list[Path]:
    """The ``render`` stage's pictures (it reads no artifact)."""
    return render(config, run_dir / "figures")
