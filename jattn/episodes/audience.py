"""A caregiver seated across the table, engaged by Nico: what stays fixed across her episodes."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from jattn.config import CollectConfig, SubjectConfig
from jattn.core.errors import InputError
from jattn.perception.eye_gaze import eye_contact_offsets
from jattn.perception.tracker_model import GazeModel
from jattn.robot.robot import Robot
from jattn.world.caregiver import CaregiverBody
from jattn.world.gaze_shift import eye_contact
from jattn.world.nico.model import Gaze


@dataclass(frozen=True)
class Audience:
    person: CaregiverBody
    head_m: np.ndarray  # where her head is (her seat): the world's, for her behaviour and scoring
    eyes_m: np.ndarray  # Nico's eyes while it looks at her: where she looks back to
    face_m: np.ndarray  # where Nico found her face in its images: where it looks back to
    subject: SubjectConfig | None = None  # how she responds (None: she is turned by hand)
    index: int = 0  # her place among the caregivers of a session (her samples' ``subject``)
    # Nico's threshold for "her head is still" (deg/s) and the speeds it learned it from
    # (``episodes/stillness``); NaN until it has watched her (collect.stillness: learned).
    rest_speed_deg_s: float = float("nan")
    still_speeds_deg_s: np.ndarray = field(default_factory=lambda: np.zeros(0))
    # The statistical mode with her eyes read: the gaze reading's model and its own noise.
    gaze_model: tuple[GazeModel, np.random.Generator] | None = None


@dataclass(frozen=True)
class Table:
    """The toys as Nico first surveyed them, and -- for the person's eyes and for scoring --
    where they are and where Nico's shoulder is (she reads the arm from it)."""

    perceived_m: list[np.ndarray]
    true_m: np.ndarray
    shoulder_m: np.ndarray


def engage(robot: Robot, person: CaregiverBody, head_m: np.ndarray, collect: CollectConfig,
           subject: SubjectConfig | None = None, index: int = 0) -> Audience:
    """Seat her (``subject``, the ``index``-th caregiver) with her head at ``head_m``, looking at
    Nico; Nico finds her face in its own images (searching from ``collect.face_search_gaze``) and
    looks at it: the engagement that starts every episode (paper III-B).

    Raises:
        InputError: Nico cannot find her face (a config problem: seat or search gaze).
    """
    person.seat(head_m)
    # She looks at Nico's eyes as they are when it searches for her, not as the scene's last
    # visit (or a fresh scene) left its head: her facing, and so the face Nico finds and
    # fixates for all her episodes, is the same whatever came before.
    robot.look(Gaze.of(collect.face_search_gaze))
    person.face(robot.eyes_centre_m() - head_m)
    face = robot.find_face(collect.face_search_gaze)
    if face is None:
        raise InputError("Nico cannot find the caregiver's face from collect.face_search_gaze "
                         f"(her head at {np.round(head_m, 3).tolist()} m, caregiver.head_centre_m "
                         "plus the subject's seat_offset_m); seat her in front of Nico")
    fixed = collect.rest_speed_deg_s if collect.stillness == "fixed" else float("nan")  # else: learned
    audience = Audience(person, head_m, robot.eyes_centre_m(), face, subject, index, fixed)
    if person.has_eyes:
        meet_her_eyes(robot, audience)
    return audience


EYE_CONTACT_FRAMES = 10  # 1 s of mutual gaze


def meet_her_eyes(robot: Robot, audience: Audience, frames: int = EYE_CONTACT_FRAMES) -> None:
    """Eye contact: as Nico engages her she looks it in the eye, so it knows where her eyes point
    and learns what its eye model gets wrong about them (``perception.eye_gaze.eye_contact_offsets``:
    the gaze reader's one-point calibration, which any model-based gaze tracker needs). Off the
    scene's clock: the camera noise of everything after is the same with her eyes read or not."""
    robot.look_at(audience.face_m)
    to_nico = audience.eyes_m - audience.head_m
    to_nico = to_nico / np.linalg.norm(to_nico)
    readings = []
    with robot.scene.aside():
        robot.face.eye_offsets = {}
        for _ in range(frames):
            audience.person.face(to_nico, eye_contact(audience.head_m, to_nico, audience.eyes_m).eyes[0])
            if np.all(np.isfinite(robot.track_head())):
                readings.append(robot.face.read_gaze(looked_at_m=robot.eyes_centre_m()))
            robot.scene.frame()
    robot.face.eye_offsets = eye_contact_offsets([r for r in readings if r.found])
