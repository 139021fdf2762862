"""The caregiver across the table: a seated adult whose head Nico's cameras can track.

Robot frame throughout. The head is a skull sphere that turns about its centre,
carrying five coloured marker balls on a light headset in front of the face (the
simulated counterpart of the facial features a head tracker locks onto), laid out as
``core/headset.py`` says -- the same layout the tracker fits. With ``eyes``, her eyes are drawn
too (``core/eyes.py``: eyeball, iris and pupil each), turned where ``face`` is told they look.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from jattn.core import eyes as anatomy
from jattn.core.headset import MARKER_RADIUS_M, MARKERS_H
from jattn.world.frames import robot_to_world, world_from_robot_matrix

SKULL_RADIUS_M = anatomy.SKULL_RADIUS_M  # adult head circumference ~57 cm (rounded)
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
    alone: ``Scene.render_view``'s caregiver-only windows); ``face(direction)`` turns the head in all.
    With ``eyes`` her eyes are drawn, looking ahead in her head unless ``face`` says where."""

    def __init__(self, p, clients: tuple[int, ...], head_centre_m: np.ndarray, eyes: bool = False):
        self._p, self.clients, self.has_eyes = p, clients, eyes
        self.head_centre_m = np.asarray(head_centre_m, dtype=float)
        self._direction = np.array([0.0, 0.0, -1.0])
        # Torso below the head: robot (x, y, z) half extents -> world (z, x, y) order.
        torso_half = np.array([0.18, 0.25, 0.11])  # width, height, depth (m)
        self._torso_offset = np.array([0.0, SKULL_RADIUS_M + 0.06 + torso_half[1], 0.03])
        self._bodies = {client: self._build(client, torso_half) for client in clients}
        self._eye_bodies = {client: self._build_eyes(client) if eyes else [] for client in clients}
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

    def _build_eyes(self, client: int) -> list[tuple[int, int, int]]:
        """Per eye (her right, her left): eyeball, iris and pupil bodies."""
        p, built = self._p, []
        for _ in range(2):
            parts = []
            for radius, rgba in ((anatomy.EYEBALL_RADIUS_M, anatomy.SCLERA_RGBA),
                                 (anatomy.IRIS_RADIUS_M, anatomy.IRIS_RGBA),
                                 (anatomy.PUPIL_RADIUS_M, anatomy.PUPIL_RGBA)):
                shape = p.createVisualShape(p.GEOM_SPHERE, radius=radius, rgbaColor=rgba,
                                            physicsClientId=client)
                parts.append(p.createMultiBody(0, -1, shape, [0, 0, 0], physicsClientId=client))
            built.append(tuple(parts))
        return built

    def bodies(self, client: int) -> list[int]:
        """Her bodies in ``client``: skull, torso, the headset's markers, her eyes' parts."""
        skull, torso, markers = self._bodies[client]
        return [skull, torso, *(body for _, body in markers),
                *(body for parts in self._eye_bodies[client] for body in parts)]

    def seat(self, head_centre_m: np.ndarray) -> None:
        """Move the whole person so that the head centre is at ``head_centre_m``."""
        self.head_centre_m = np.asarray(head_centre_m, dtype=float)
        for client, (skull, torso, _) in self._bodies.items():
            for body, centre in ((skull, self.head_centre_m), (torso, self.head_centre_m + self._torso_offset)):
                self._p.resetBasePositionAndOrientation(body, robot_to_world(centre).tolist(), (0, 0, 0, 1),
                                                        physicsClientId=client)
        self.face(self._direction)

    def face(self, direction: np.ndarray, eyes: np.ndarray | None = None) -> None:
        """Turn the head to face ``direction`` (robot frame; normalised here), and her eyes (when
        drawn) to ``eyes`` (2, 3: her right, her left; unit, robot frame), else ahead in her head."""
        rotation = head_rotation(direction)
        self._direction = rotation[:, 2]
        for client, (_, _, markers) in self._bodies.items():
            for offset, body in markers:
                position = robot_to_world(self.head_centre_m + rotation @ offset)
                self._p.resetBasePositionAndOrientation(body, position.tolist(), (0, 0, 0, 1),
                                                        physicsClientId=client)
        if not self.has_eyes:
            return
        # Her skull turns with her head, so that the eyes' openings in its (faceted) surface do too.
        turned = Rotation.from_matrix(world_from_robot_matrix()[:3, :3] @ rotation).as_quat().tolist()
        for client, (skull, _, _) in self._bodies.items():
            self._p.resetBasePositionAndOrientation(skull, robot_to_world(self.head_centre_m).tolist(), turned,
                                                    physicsClientId=client)
        looks = np.tile(self._direction, (2, 1)) if eyes is None else np.asarray(eyes, dtype=float)
        centres = anatomy.eye_centres_m(self.head_centre_m, rotation)
        for client, parts in self._eye_bodies.items():
            for centre, look, (ball, iris, pupil) in zip(centres, looks, parts, strict=True):
                for body, depth in ((ball, 0.0), (iris, anatomy.IRIS_DEPTH_M), (pupil, anatomy.PUPIL_DEPTH_M)):
                    position = robot_to_world(centre + depth * look).tolist()
                    self._p.resetBasePositionAndOrientation(body, position, (0, 0, 0, 1),
                                                            physicsClientId=client)

    @property
    def direction(self) -> np.ndarray:
        """Where the face points now (unit vector, robot frame). Scoring only."""
        return self._direction.copy()
