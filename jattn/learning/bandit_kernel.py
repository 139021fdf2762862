"""The contextual bandit's frame loop, compiled: ``BanditInteraction.advance`` over a caregiver
whose frames are planned ahead (``gaze_session.PlannedStream``) runs here, a block at a time.

The plain loop of ``learning/bandit.BanditInteraction`` (``LinUcbAgent.choose`` and ``update``,
``GazeSession.step``, ``Habituation.look``) is the reference: the same floating-point operations
in the same order, so that the pulls, rewards and counters are the same bit for bit
(tests/learning/test_bandit.py). ``math.sqrt`` is correctly rounded in both.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from jattn.learning.reinforcement_kernel import frame_reward


@numba.njit(cache=True)
def _choose(pulls: np.ndarray, rewards: np.ndarray, cell: int, exploration: float, ridge: float) -> int:
    """``LinUcbAgent.choose``."""
    best, best_score = 0, -math.inf
    for arm in range(pulls.shape[1]):
        count = ridge + pulls[cell, arm]
        score = rewards[cell, arm] / count + exploration / math.sqrt(count)
        if score > best_score:
            best, best_score = arm, score
    return best


@numba.njit(cache=True)
def run_frames(pulls: np.ndarray, rewards: np.ndarray, levels: np.ndarray, frame_cells: np.ndarray,
               frame_attended: np.ndarray, frame_interesting: np.ndarray, cell: int, arm: int, looking_at: int,
               her_attended: int, constants: tuple, counters: np.ndarray, reward_total: float) -> tuple:
    """``BanditInteraction.advance`` over the frames given. ``pulls``, ``rewards``, ``levels``
    (habituation, K toys then her face) and ``counters`` (frames at her, frames at the
    interesting toy, shifts from her face to a toy, of those to her toy) are updated in place;
    ``frame_cells``: each frame's pose cell; ``her_attended``: her toy in the frame before the
    first. ``constants``: exploration, ridge, the rewards of her face, the interesting toy and
    another toy, habituation's rise per frame and what recovery keeps. Returns (cell, arm,
    looking at, reward total)."""
    exploration, ridge, reward_face, reward_interesting, reward_other, rise, keep = constants
    for frame in range(frame_cells.shape[0]):
        at_her_before = looking_at == -1
        if at_her_before:
            target = -1 if arm == 0 else arm - 1
            if target != -1:
                counters[2] += 1
                counters[3] += target == her_attended
        else:
            target = -1
        looking_at = target
        her_attended = frame_attended[frame]
        reward = frame_reward(levels, target, frame_interesting[frame], reward_face, reward_interesting,
                              reward_other, rise, keep)
        if at_her_before:
            pulls[cell, arm] += 1
            rewards[cell, arm] += reward
        if target == -1:
            counters[0] += 1
            cell = frame_cells[frame]
            arm = _choose(pulls, rewards, cell, exploration, ridge)
        else:
            counters[1] += target == frame_interesting[frame]
        reward_total += reward
    return cell, arm, looking_at, reward_total
