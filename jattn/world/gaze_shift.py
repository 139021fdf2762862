"""Where her eyes look while her head answers Nico's point: the eye part of each gaze shift.

Her head covers ``head_share`` of each gaze shift (``world/subjects.py``); her eyes do the rest,
in the way of head-free gaze shifts (Guitton & Volle 1987, J. Neurophysiol. 58; Freedman &
Sparks 1997, J. Neurophysiol. 77):

- **saccades**: with each of her head's turns, her gaze jumps the same share of the way from
  Nico's eyes to the toy (or back), starting as the head starts, in a saccade whose duration
  follows the saccadic main sequence, ``saccade_base_s + saccade_s_per_deg * amplitude``
  (21 ms + 2.2 ms/deg: Carpenter 1988, Movements of the Eyes; ~100 ms for a 35 deg shift),
  on a minimum-jerk profile;
- **the vestibulo-ocular reflex**: once her gaze is on its target it stays there while her head
  goes on turning -- and through her head's sway -- the eyes counter-rotating in the head
  (gain 1: the reflex of active head movements is close to it, Collewijn & Smeets 2000,
  J. Neurophysiol. 84). So the eyes' part of the shift is what the head has not yet turned;
- **L follows the arm with her eyes only** (Fig. 4c): her gaze pursues the arm, reaching the
  toy as the arm stops, before her head turns (with no arm to follow -- she looks at a toy of
  her own choosing -- her eyes saccade with her head's turn, as everyone's do).

Gaze rays start between her eyes (``core/eyes.CYCLOPEAN_H``); each eye turns to the point her
gaze is fixed on (their vergence), at the distance of what she looks at. Fixational eye
movements (~0.1-0.3 deg) are left out.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jattn.core.eyes import cyclopean_m, eye_centres_m
from jattn.core.geometry import slerp
from jattn.world.caregiver import head_rotation
from jattn.world.subjects import min_jerk

SACCADE_BASE_S = 0.021  # Carpenter 1988
SACCADE_S_PER_DEG = 0.0022


@dataclass(frozen=True)
class Gaze:
    """Her gaze through one episode (robot frame, scoring only)."""

    directions: np.ndarray  # (T, 3) unit: her gaze ray's direction
    origins_m: np.ndarray  # (T, 3) where it starts (between her eyes)
    eyes: np.ndarray  # (T, 2, 3) unit: each eye's direction (her right, her left)


def gaze_share(turns, style: str, start_s: float, complete_s: float, amplitude_deg: float,
               times_s: np.ndarray) -> np.ndarray:
    """(T,) how far her gaze is from Nico's eyes (0) to the toy (1) at ``times_s``, given her
    head's ``turns`` (``subjects.HeadPlan.turns``: towards the toy, then the last one back)."""
    times_s = np.asarray(times_s, dtype=float)
    share = np.zeros_like(times_s)
    reached = 0.0
    if style == "L" and complete_s > start_s:  # pursuit of the arm: on the toy as the arm stops
        share = min_jerk((times_s - start_s) / (complete_s - start_s))
        reached = 1.0
    for turn in turns[:-1]:
        goal = max(reached, turn.to_share)
        duration = SACCADE_BASE_S + SACCADE_S_PER_DEG * (goal - reached) * amplitude_deg
        progress = min_jerk((times_s - turn.onset_s) / duration)
        share = np.where(times_s >= turn.onset_s, reached + (goal - reached) * progress, share)
        reached = goal
    back = turns[-1]
    duration = SACCADE_BASE_S + SACCADE_S_PER_DEG * reached * amplitude_deg
    progress = min_jerk((times_s - back.onset_s) / duration)
    return np.where(times_s >= back.onset_s, reached * (1 - progress), share)


def gaze_of(head_m: np.ndarray, head_directions: np.ndarray, share: np.ndarray, nico_eyes_m: np.ndarray,
            toy_m: np.ndarray) -> Gaze:
    """Her gaze and eyes with her head at ``head_m`` turned to ``head_directions`` (T, 3), her gaze
    ``share`` (T,) of the way from Nico's eyes to the toy at ``toy_m``."""
    count = len(head_directions)
    origins, eyes = np.zeros((count, 3)), np.zeros((count, 2, 3))
    directions = np.zeros((count, 3))
    for k in range(count):
        rotation = head_rotation(head_directions[k])
        origin = cyclopean_m(head_m, rotation)
        to_nico, to_toy = nico_eyes_m - origin, toy_m - origin
        # The fixation point: along the great circle between the two, at a distance between theirs.
        fixation = _fixation(to_nico, to_toy, float(share[k]))
        origins[k], directions[k] = origin, fixation / np.linalg.norm(fixation)
        centres = eye_centres_m(head_m, rotation)
        eyes[k] = [(origin + fixation - c) / np.linalg.norm(origin + fixation - c) for c in centres]
    return Gaze(directions, origins, eyes)


def _fixation(to_nico: np.ndarray, to_toy: np.ndarray, share: float) -> np.ndarray:
    near, far = np.linalg.norm(to_nico), np.linalg.norm(to_toy)
    return slerp(to_nico / near, to_toy / far, share) * ((1 - share) * near + share * far)



def episode_gaze(plan, style: str, start_s: float, times_s: np.ndarray, head_directions: np.ndarray,
                 head_m: np.ndarray, nico_eyes_m: np.ndarray, toy_m: np.ndarray) -> Gaze:
    """Her gaze through an episode whose head movement is ``plan`` (``subjects.HeadPlan``; the arm
    started at ``start_s``), her head turned to ``head_directions`` at ``times_s``."""
    to_nico, to_toy = nico_eyes_m - head_m, toy_m - head_m
    cosine = to_nico @ to_toy / (np.linalg.norm(to_nico) * np.linalg.norm(to_toy))
    amplitude_deg = float(np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0))))
    share = gaze_share(plan.turns, style, start_s, plan.complete_s, amplitude_deg, times_s)
    return gaze_of(head_m, head_directions, share, nico_eyes_m, toy_m)


def eye_contact(head_m: np.ndarray, head_direction: np.ndarray, nico_eyes_m: np.ndarray) -> Gaze:
    """Her gaze (one frame) looking Nico in the eye with her head turned to ``head_direction``."""
    return gaze_of(head_m, head_direction[None], np.zeros(1), nico_eyes_m, nico_eyes_m)
