"""Looking at a point: neck yaw and pitch that centre it between Nico's eyes.

Nico knows its own head kinematics (the camera models follow its head joints),
so foveating a robot-frame point needs no learning: a few fixed-point
iterations of "turn by the angle at which the point is seen", from the
cyclopean point midway between the eyes. Eye yaws stay parallel (at 0) and
eye pitch is left as configured, so the stereo geometry stays the one
babbling saw.
"""

from __future__ import annotations

import numpy as np

from jattn.perception.camera import PinholeCamera
from jattn.world.nico import model as nico
from jattn.world.nico.model import Gaze
from jattn.world.scene import Scene

_LIMITS = {spec.name: spec for spec in nico.HEAD_JOINTS}


def look_at(scene: Scene, target_m: np.ndarray, base: Gaze | None = None,
            iterations: int = 6) -> Gaze:
    """Pose the neck so the point ``target_m`` (robot frame) is straight ahead; returns the gaze."""
    gaze = base or Gaze()
    for _ in range(iterations):
        scene.set_gaze(gaze)
        camera = PinholeCamera.of_view(scene.eye_view("left"))
        seen = camera.to_camera(np.asarray(target_m, dtype=float))[0]
        seen[0] -= nico.INTERPUPILLARY_M / 2  # from the cyclopean point
        yaw_error = np.degrees(np.arctan2(seen[0], seen[2]))
        pitch_error = np.degrees(np.arctan2(seen[1], np.hypot(seen[0], seen[2])))
        # Positive neck yaw turns toward -X (Nico's left); positive pitch looks down (+Y).
        gaze = gaze.turned(
            neck_yaw=_clip("neck_yaw", gaze.angle_deg("neck_yaw") - yaw_error),
            neck_pitch=_clip("neck_pitch", gaze.angle_deg("neck_pitch") + pitch_error),
        )
    scene.set_gaze(gaze)
    return gaze


def _clip(name: str, degrees: float) -> float:
    spec = _LIMITS[name]
    return float(np.clip(degrees, np.degrees(spec.lower_rad), np.degrees(spec.upper_rad)))
