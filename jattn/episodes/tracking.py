"""Nico watching her head, a 10 Hz frame at a time: the one tracking loop of every episode.

Each frame her head is turned to its direction, Nico's face tracker reports what it sees in the
rendered images (``Robot.track_head``), and the scene's clock moves on one frame -- so that the
camera's noise in a frame is the same whether or not anything is rendered in it.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from jattn.robot.robot import Robot
from jattn.world.caregiver import CaregiverBody


def follow(robot: Robot, person: CaregiverBody, directions: np.ndarray, *, look_at_m: np.ndarray | None = None,
           frames: np.ndarray | None = None, tracking: np.ndarray | None = None, eyes: np.ndarray | None = None,
           before: Callable[[int], None] | None = None,
           after: Callable[[int, np.ndarray], bool] | None = None) -> np.ndarray:
    """Her head turned to each of ``directions`` (T, 3) in turn, a frame each; what Nico's
    tracker reported per frame (T, 3), NaN where lost or not tracked.

    Args:
        look_at_m: first look at her face there (else Nico looks where it looks).
        frames: the frames to show, in order (default all of them).
        tracking: (T,) the frames Nico tracks her in (default every frame shown).
        eyes: (T, 2, 3) where her eyes look (when drawn; default ahead in her head).
        before: called with each frame before her head is turned (e.g. to pose the arm).
        after: called with each frame and the poses tracked so far (T, 3) before the frame ends;
            True stops the loop once this frame has ended.
    """
    if look_at_m is not None:
        robot.look_at(look_at_m)
    tracked = np.full((len(directions), 3), np.nan)
    for frame in range(len(directions)) if frames is None else frames:
        if before is not None:
            before(frame)
        person.face(directions[frame], None if eyes is None else eyes[frame])
        if tracking is None or tracking[frame]:
            tracked[frame] = robot.track_head()
        stop = after(frame, tracked) if after is not None else False
        robot.scene.frame()
        if stop:
            break
    return tracked
