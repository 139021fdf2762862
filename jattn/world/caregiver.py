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
    """The caregiver's bodies, the same in each of ``clients`` (the scene's, and one where she sits
    alone: ``Scene.render_view``'s caregiver-only windows); ``face(direction)`` turns the head in all."""

    def __init__(self, p, clients: tuple[int, ...], head_centre_m: np.ndarray):
        self._p, self.clients = p, clients
        self.head_centre_m = np.asarray(head_centre_m, dtype=float)
        self._direction = np.array([0.0, 0.0, -1.0])
        # Torso below the head: robot (x, y, z) half extents -> world (z, x, y) order.
        torso_half = np.array([0.18, 0.25, 0.11])  # width, height, depth (m)
        self._torso_offset = np.array([0.0, SKULL_RADIUS_M + 0.06 + torso_half[1], 0.03])
        self._bodies = {client: self._build(client, torso_half) for client in clients}
        self.face(self._direction)

    def _build(self, client: int, torso_half: np.ndarray) -> tuple[int, int, list[tuple[np.ndarray, int]]]:
        p = self._p
        skull = p.createVisualShape(p.GEOM_SPHERE, radius=SKULL_RADIUS_M, rgbaColor=SKIN_RGBA,
                                    physicsClientId=client)
        skull_body = p.createMultiBody(0, -1, skull, robot_to_world(self.head_centre_m).tolist(),
                                       physicsClientId=client)
        torso = p.createVisualShape(p.GEOM_BOX, halfExtents=[torso_half[2], torso_half[0], torso_half[1]],
                                    rgbaColor=SHIRT_RGBA, physicsClientId=client)
        torso_body = p.createMultiBody(0, -1, torso, robot_to_world(self.head_centre_m + self._torso_offset)
                                       .tolist(), physicsClientId=client)
        markers = []
        for offset, rgb in MARKERS_H.values():
            shape = p.createVisualShape(p.GEOM_SPHERE, radius=MARKER_RADIUS_M, rgbaColor=(*rgb, 1.0),
                                        physicsClientId=client)
            body = p.createMultiBody(0, -1, shape, [0, 0, 0], physicsClientId=client)
            markers.append((np.array(offset), body))
        return skull_body, torso_body, markers

    def bodies(self, client: int) -> list[int]:
        """Her bodies in ``client``: skull, torso, the headset's markers."""
        skull, torso, markers = self._bodies[client]
        return [skull, torso, *(body for _, body in markers)]

    def seat(self, head_centre_m: np.ndarray) -> None:
        """Move the whole person so that the head centre is at ``head_centre_m``."""
        self.head_centre_m = np.asarray(head_centre_m, dtype=float)
        for client, (skull, torso, _) in self._bodies.items():
            for body, centre in ((skull, self.head_centre_m), (torso, self.head_centre_m + self._torso_offset)):
                self._p.resetBasePositionAndOrientation(body, robot_to_world(centre).tolist(), (0, 0, 0, 1),
                                                        physicsClientId=client)
        self.face(self._direction)

    def face(self, direction: np.ndarray) -> None:
        """Turn the head to face ``direction`` (robot frame; normalised here)."""
        rotation = head_rotation(direction)
        self._direction = rotation[:, 2]
        for client, (_, _, markers) in self._bodies.items():
            for offset, body in markers:
                position = robot_to_world(self.head_centre_m + rotation @ offset)
                self._p.resetBasePositionAndOrientation(body, position.tolist(), (0, 0, 0, 1),
                                                        physicsClientId=client)

    @property
    def direction(self) -> np.ndarray:
        """Where the face points now (unit vector, robot frame). Scoring only."""
        return self._direction.copy()
