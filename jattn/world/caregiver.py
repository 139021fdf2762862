"""The caregiver across the table: a seated adult whose head Nico's cameras can track.

Robot frame throughout. The head is a skull sphere that turns about its centre,
carrying five coloured marker balls on a light headset in front of the face (the
simulated counterpart of the facial features a head tracker locks onto), laid out as
``core/headset.py`` says -- the same layout the tracker fits.
"""

from __future__ import annotations

import numpy as np

from jattn.core.headset import MARKER_RADIUS_M, MARKERS_H
from jattn.world.frames import robot_to_world

SKULL_RADIUS_M = 0.09  # adult head circumference ~57 cm (rounded)
SKIN_RGBA = (0.85, 0.72, 0.62, 1.0)  # saturation ~0.27: never mistaken for a marker or toy
SHIRT_RGBA = (0.45, 0.45, 0.5, 1.0)


def head_rotation(direction: np.ndarray) -> np.ndarray:
    """Rotation (columns: H axes in the robot frame) of a head facing ``direction``, no roll."""
    forward = np.asarray(direction, dtype=float) / np.linalg.norm(direction)
    down = np.array([0.0, 1.0, 0.0]) - forward[1] * forward  # robot +Y (down), made orthogonal
    down /= np.linalg.norm(down)
    right = np.cross(down, forward)
    return np.stack([right, down, forward], axis=1)


class CaregiverBody:
    """The caregiver's bodies in one PyBullet client; ``face(direction)`` turns the head."""

    def __init__(self, p, client: int, head_centre_m: np.ndarray):
        self._p, self._client = p, client
        self.head_centre_m = np.asarray(head_centre_m, dtype=float)
        self._direction = np.array([0.0, 0.0, -1.0])
        skull = p.createVisualShape(p.GEOM_SPHERE, radius=SKULL_RADIUS_M, rgbaColor=SKIN_RGBA,
                                    physicsClientId=client)
        self._skull = p.createMultiBody(0, -1, skull, robot_to_world(self.head_centre_m).tolist(),
                                        physicsClientId=client)
        # Torso below the head: robot (x, y, z) half extents -> world (z, x, y) order.
        torso_half = np.array([0.18, 0.25, 0.11])  # width, height, depth (m)
        torso_centre = self.head_centre_m + [0.0, SKULL_RADIUS_M + 0.06 + torso_half[1], 0.03]
        torso = p.createVisualShape(p.GEOM_BOX, halfExtents=[torso_half[2], torso_half[0],
                                                             torso_half[1]],
                                    rgbaColor=SHIRT_RGBA, physicsClientId=client)
        self._torso_offset = torso_centre - self.head_centre_m
        self._torso = p.createMultiBody(0, -1, torso, robot_to_world(torso_centre).tolist(),
                                        physicsClientId=client)
        self._markers = []
        for offset, rgb in MARKERS_H.values():
            shape = p.createVisualShape(p.GEOM_SPHERE, radius=MARKER_RADIUS_M, rgbaColor=(*rgb, 1.0),
                                        physicsClientId=client)
            body = p.createMultiBody(0, -1, shape, [0, 0, 0], physicsClientId=client)
            self._markers.append((np.array(offset), body))
        self.face(self._direction)

    def seat(self, head_centre_m: np.ndarray) -> None:
        """Move the whole person so that the head centre is at ``head_centre_m``."""
        self.head_centre_m = np.asarray(head_centre_m, dtype=float)
        for body, centre in ((self._skull, self.head_centre_m),
                             (self._torso, self.head_centre_m + self._torso_offset)):
            self._p.resetBasePositionAndOrientation(body, robot_to_world(centre).tolist(), (0, 0, 0, 1),
                                                    physicsClientId=self._client)
        self.face(self._direction)

    def face(self, direction: np.ndarray) -> None:
        """Turn the head to face ``direction`` (robot frame; normalised here)."""
        rotation = head_rotation(direction)
        self._direction = rotation[:, 2]
        for offset, body in self._markers:
            position = robot_to_world(self.head_centre_m + rotation @ offset)
            self._p.resetBasePositionAndOrientation(body, position.tolist(), (0, 0, 0, 1),
                                                    physicsClientId=self._client)

    @property
    def direction(self) -> np.ndarray:
        """Where the face points now (unit vector, robot frame). Scoring only."""
        return self._direction.copy()
