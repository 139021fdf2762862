"""The caregivers as the learners' statistical worlds hold them (``compare-learners``, ``jattn active``).

Once Nico has surveyed the toys and, for each caregiver, found her face and calibrated its
statistical tracker on her (``episodes/visits``), nothing more is rendered: her head follows
the subject model (``world/subjects``) and Nico's view of it is drawn from her tracker model,
so that 10^5 gaze events or time steps cost seconds.

- ``People``: the caregivers -- seat, where she looks back to, her tracker model, where Nico
  found her face; the toys as Nico surveyed them and where they are. Learners receive only
  what Nico perceives: ``face_direction`` and ``toy_directions`` read her face and the toys
  where Nico found them, and ``seen_toys_m`` gives toys placed anew where Nico's stereo would
  put them.
- ``rest_poses``: her perceived head pose while she rests on given toys (the middle of a
  dwell: where every learner reads her, and where the test reads her).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from jattn.config import CaregiverConfig, SubjectConfig
from jattn.core.geometry import unit
from jattn.perception.tracker_model import TrackerModel
from jattn.world import sway


@dataclass(frozen=True)
class People:
    subjects: list[SubjectConfig]
    heads_m: np.ndarray  # (S, 3) her head's centre (her seat)
    eyes_m: np.ndarray  # (S, 3) Nico's eyes while looking at her: her head's neutral direction
    trackers: list[TrackerModel]
    toys_true_m: np.ndarray  # (K, 3) where the toys are (her targets)
    toys_perceived_m: np.ndarray  # (K, 3) where Nico's survey put them
    eyes_centre_m: np.ndarray  # Nico's eyes (looking at her): the origin of its gaze directions
    caregiver: CaregiverConfig = field(default_factory=CaregiverConfig)  # her sway at rest
    faces_m: np.ndarray | None = None  # (S, 3) where Nico found her face (None: not looked for)
    # Per axis, the rms error of Nico's stereo on the surveyed toys (m): how far from the truth
    # it would put a toy placed anew (``seen_toys_m``).
    stereo_error_sd_m: np.ndarray = field(default_factory=lambda: np.zeros(3))

    def toy_directions(self, toys_m: np.ndarray | None = None) -> np.ndarray:
        """Unit directions from Nico's eyes to toys as Nico perceives them ((..., K, 3) m; its
        survey's by default)."""
        offsets = (self.toys_perceived_m if toys_m is None else toys_m) - self.eyes_centre_m
        return offsets / np.linalg.norm(offsets, axis=-1, keepdims=True)

    def face_direction(self, subjects: int | list[int]) -> np.ndarray:
        """Unit direction from Nico's eyes to her face where Nico found it (the mean over
        ``subjects`` when several: where a learner of them all starts its gaze)."""
        return unit(np.mean(self.found_faces_m()[np.atleast_1d(subjects)], axis=0) - self.eyes_centre_m)

    def found_faces_m(self) -> np.ndarray:
        """(S, 3) where Nico found each face; never her seat in its place."""
        if self.faces_m is None:
            raise ValueError("these people have no faces_m: Nico has not found their faces")
        return self.faces_m

    def seen_toys_m(self, toys_m: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """Where Nico's stereo puts toys at ``toys_m`` (..., 3): the truth plus an error of the
        survey's size per axis (statistical stereo: rendering every layout is too slow)."""
        return toys_m + rng.normal(0.0, 1.0, toys_m.shape) * self.stereo_error_sd_m


def rest_poses(people: People, subject: int, toys_m: np.ndarray, rng: np.random.Generator,
               noise: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Her head at rest on each of ``toys_m`` (N, 3): (perceived (N, 3; NaN lost), true (N, 3)).
    The rest direction: ``head_share`` (per response, with its spread) of the way from looking
    at Nico to looking at the toy, as ``world.subjects.plan_response`` sets it, and her sway."""
    person = people.subjects[subject]
    head, neutral = people.heads_m[subject], unit(people.eyes_m[subject] - people.heads_m[subject])
    to_toys = toys_m - head
    to_toys /= np.linalg.norm(to_toys, axis=1, keepdims=True)
    share = np.clip(rng.normal(person.head_share, person.head_share_sd, len(toys_m)), 0.05, 1.0)
    angle = np.arccos(np.clip(to_toys @ neutral, -1.0, 1.0))[:, None]
    safe = np.where(angle < 1e-9, 1.0, np.sin(angle))
    truth = (np.sin((1 - share[:, None]) * angle) * neutral + np.sin(share[:, None] * angle) * to_toys) / safe
    truth = np.where(angle < 1e-9, neutral, truth)
    if sway.sway_on(people.caregiver):  # mid-dwell: her sway at a moment
        truth = sway.apply(truth, sway.stationary_rad(people.caregiver, len(truth), rng))
    return people.trackers[subject].observe(truth, noise), truth
