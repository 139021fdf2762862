"""Nico's world as Gymnasium environments (docs/envs.md), so that any learner can be raced on it.

- ``jattn/GazeFollowing-v0`` (``GazeFollowingEnv``): the caregiver-led setting of the passive and
  reinforcement learners, a 10 Hz frame per step: where Nico looks.
- ``jattn/PointAndRead-v0`` (``PointAndReadEnv``): the active setting, a point per step: the toy
  Nico points at, and her head pose as tracked at the extraction delay.

Importing this module registers both (Gymnasium 1.x has no plugin entry points); without an
import, ``gymnasium.make("jattn.envs:jattn/GazeFollowing-v0")`` imports it first.
"""

from __future__ import annotations

import gymnasium

IDS = {"jattn/GazeFollowing-v0": "jattn.envs.gaze_following:GazeFollowingEnv",
       "jattn/PointAndRead-v0": "jattn.envs.point_and_read:PointAndReadEnv"}


def register_envs() -> None:
    """Register both environments with Gymnasium (again: harmless)."""
    for env_id, entry_point in IDS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(env_id, entry_point=entry_point)


register_envs()
