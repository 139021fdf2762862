"""The reinforcement learner's frame loop, compiled: ``Interaction.advance`` over a caregiver whose
frames are planned ahead (``gaze_session.PlannedStream``) runs here, a block of frames at a time.

The plain-Python loop of ``gaze_session.Interaction`` (``GazeFollowingAgent.state_of``, ``act``,
``learn``; ``GazeSession.step``; ``Habituation.look``) is the reference: these functions do the
same floating-point operations in the same order, so that the Q table, the visit counts and the
counters are the same bit for bit (tests/learning/test_reinforcement_kernel.py):

- ``math.exp`` and ``math.atan2`` are the C library's in both, and ``math.degrees`` the same
  product; ``math.hypot`` is not (CPython rounds it its own way, the C library's result can
  differ in the last bit), so :func:`states_at_her` flags the poses whose bin a few ulps could
  change, and the caller bins those through the reference;
- the softmax's total is Python's ``sum`` of the weights: left to right, and compensated
  (Neumaier) where Python's ``sum`` is (3.12 and later), :data:`COMPENSATED_SUM`;
- the agent's uniforms are consumed one per frame, in order; :func:`run_frames` stops when they
  run out (or the frames do), and the caller draws the next block from the agent's generator as
  ``act`` would, then resumes.
"""

from __future__ import annotations

import math

import numba
import numpy as np

# Python's sum of floats is compensated from 3.12 on: left to right, 1e100 swallows the ones.
COMPENSATED_SUM = sum([1.0, 1e100, 1.0, -1e100]) != 0.0
# A pose whose bin argument is this near a whole number (relative) is binned by the reference: the
# arguments computed here and by ``GazeFollowingAgent.state_of`` differ by a few ulps at most (hypot).
EDGE_MARGIN = 1e-9


@numba.njit(cache=True)
def states_at_her(poses: np.ndarray, yaw_low_deg: float, yaw_bin_deg: float, yaw_bins: int,
                pitch_low_deg: float, pitch_bin_deg: float, pitch_bins: int, off_grid_state: int,
                lost_state: int) -> tuple[np.ndarray, np.ndarray]:
    """``GazeFollowingAgent.state_of(pose, LOOKING_AT_HER)`` for each row of ``poses`` (N, 3), and
    where a bin lies within ``EDGE_MARGIN`` of an edge (those states to be taken from it)."""
    count = poses.shape[0]
    states = np.empty(count, dtype=np.int64)
    near_edge = np.zeros(count, dtype=np.bool_)
    for row in range(count):
        x, y, z = poses[row, 0], poses[row, 1], poses[row, 2]
        if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(z)):
            states[row] = lost_state
            continue
        yaw = (math.degrees(math.atan2(x, -z)) - yaw_low_deg) / yaw_bin_deg
        pitch = (math.degrees(math.atan2(y, math.hypot(x, z))) - pitch_low_deg) / pitch_bin_deg
        near_edge[row] = (abs(yaw - round(yaw)) < EDGE_MARGIN * max(1.0, abs(yaw))
                          or abs(pitch - round(pitch)) < EDGE_MARGIN * max(1.0, abs(pitch)))
        yaw_bin, pitch_bin = math.floor(yaw), math.floor(pitch)
        if 0 <= yaw_bin < yaw_bins and 0 <= pitch_bin < pitch_bins:
            states[row] = yaw_bin * pitch_bins + pitch_bin
        else:
            states[row] = off_grid_state
    return states, near_edge


@numba.njit(cache=True)
def _softmax_action(q_row: np.ndarray, repeat: int, temperature: float, uniform: float,
                    weights: np.ndarray, compensated: bool) -> int:
    """``GazeFollowingAgent.act`` for one state's Q values, given its uniform."""
    actions = q_row.shape[0]
    top = -math.inf
    for action in range(actions):
        if action != repeat and q_row[action] > top:
            top = q_row[action]
    total, compensation = 0.0, 0.0
    for action in range(actions):
        value = -math.inf if action == repeat else q_row[action]
        weight = math.exp((value - top) / temperature)
        weights[action] = weight
        if compensated:
            step = total + weight
            if abs(total) >= abs(weight):
                compensation += (total - step) + weight
            else:
                compensation += (weight - step) + total
            total = step
        else:
            total += weight
    if compensated and compensation != 0.0 and math.isfinite(compensation):
        total += compensation
    threshold = uniform * total
    cumulative = 0.0
    for action in range(actions):
        cumulative += weights[action]
        if threshold < cumulative:
            return action
    for action in range(actions - 1, -1, -1):  # float rounding: the last action of any weight
        if weights[action] > 0:
            return action
    return actions - 1


@numba.njit(cache=True)
def frame_reward(levels: np.ndarray, target: int, interesting: int, reward_face: float,
                 reward_interesting: float, reward_other: float, rise: float, keep: float) -> float:
    """``GazeSession.step``'s reward for what Nico sees at ``target`` (-1 her face, else a toy) in a
    frame whose interesting toy is ``interesting``, and ``Habituation.look`` on ``levels`` (K toys
    then her face): the environment both 10 Hz learners' compiled loops share."""
    face = levels.shape[0] - 1
    stimulus = face if target == -1 else target
    full = reward_face if target == -1 else reward_interesting if target == interesting else reward_other
    fresh = 1.0 - levels[stimulus]
    for index in range(levels.shape[0]):
        level = levels[index]
        levels[index] = level + (1.0 - level) * rise if index == stimulus else level * keep
    return full * fresh


@numba.njit(cache=True)
def run_frames(q: np.ndarray, visits: np.ndarray, repeat: np.ndarray, levels: np.ndarray,
               frame_states: np.ndarray, frame_attended: np.ndarray, frame_interesting: np.ndarray,
               uniforms: np.ndarray, next_uniform: int, state: int, action: int, looking_at: int,
               her_attended: int, constants: tuple, q_learning: bool, first_toy_state: int,
               counters: np.ndarray, reward_total: float, compensated: bool) -> tuple:
    """``Interaction.advance`` over the frames given, until they or the uniforms run out.

    ``q``, ``visits`` (the agent's), ``levels`` (habituation, K toys then her face) and
    ``counters`` (frames looking at her, frames at the interesting toy, shifts from her face to
    a toy, of those to her toy) are updated in place. ``frame_states``: each frame's state
    while Nico looks at her (:func:`states_at_her`); ``her_attended``: her toy in the frame
    before the first. ``constants``: learning rate, rate decay (visits), discount,
    temperature, the rewards of her face, the interesting toy and another toy, habituation's
    rise per frame and what recovery keeps of it. Returns (frames run, state, action, looking
    at, next uniform, reward total)."""
    (learning_rate, rate_decay_visits, discount, temperature, reward_face, reward_interesting,
     reward_other, rise, keep) = constants
    actions = q.shape[1]
    weights = np.empty(actions)
    frames = min(frame_states.shape[0], uniforms.shape[0] - next_uniform)
    for frame in range(frames):
        target = looking_at if action == 0 else -1 if action == 1 else action - 2  # stay, her, a toy
        if looking_at == -1 and target != -1:
            counters[2] += 1
            counters[3] += target == her_attended
        looking_at = target
        her_attended = frame_attended[frame]
        reward = frame_reward(levels, target, frame_interesting[frame], reward_face, reward_interesting,
                              reward_other, rise, keep)
        if target == -1:
            counters[0] += 1
            next_state = frame_states[frame]
        else:
            counters[1] += target == frame_interesting[frame]
            next_state = first_toy_state + target
        next_action = _softmax_action(q[next_state], repeat[next_state], temperature, uniforms[next_uniform],
                                      weights, compensated)
        next_uniform += 1
        if q_learning:
            following = -math.inf
            for option in range(actions):
                if option != repeat[next_state] and q[next_state, option] > following:
                    following = q[next_state, option]
        else:
            following = q[next_state, next_action]
        error = reward + discount * following - q[state, action]
        seen = visits[state, action]
        rate = learning_rate / (1.0 + seen / rate_decay_visits)
        q[state, action] += rate * error
        visits[state, action] = seen + 1
        reward_total += reward
        state, action = next_state, next_action
    return frames, state, action, looking_at, next_uniform, reward_total
