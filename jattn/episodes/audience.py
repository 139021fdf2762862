"""A caregiver seated across the table, engaged by Nico: what stays fixed across her episodes."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jattn.robot.robot import Robot
from jattn.world.caregiver import CaregiverBody
from jattn.world.scene import EyeView


@dataclass(frozen=True)
class Audience:
    person: CaregiverBody
    head_m: np.ndarray  # where her head is (her seat: the simulator's)
    eyes_m: np.ndarray  # Nico's eyes while it looks at her: where she looks back to
    windows: list[EyeView]  # where Nico watches her face


@dataclass(frozen=True)
class Table:
    """The toys as Nico perceived them, and -- for the person's eyes and for scoring -- where
    they are and where Nico's shoulder is (she reads the arm from it)."""

    perceived_m: list[np.ndarray]
    true_m: np.ndarray
    shoulder_m: np.ndarray


def engage(robot: Robot, person: CaregiverBody, head_m: np.ndarray) -> Audience:
    """Seat her with her head at ``head_m`` and look at her: the engagement that starts every
    episode (paper III-B), and the face windows Nico tracks her in."""
    person.seat(head_m)
    robot.look_at(head_m)
    return Audience(person, head_m, robot.eyes_centre_m(), robot.face_windows(head_m))
