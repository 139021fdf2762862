"""Iterative reaching with the learned Jacobian, and pointing by cutting the elbow (paper III-A).

Each control tick (10 Hz, the paper's system rate) moves the active joints by

    delta = gain * J#(theta) @ (target - hand),      J# = J^T (J J^T + lambda^2 I)^-1,

where ``hand`` is the stereo-perceived hand when the eyes see it and the forward
model's prediction otherwise. ``lambda`` is zero away from singularities and
grows as the smallest singular value of J falls below ``singular_threshold``
(damped least squares, Nakamura & Hanafusa 1986; the variable damping of
Maciejewski & Klein 1988), so the plain pseudo-inverse of eq. (1) is used
wherever it is well conditioned.

Pointing (eqs. 3-4): "the arm movement will stop here since the elbow joint
reaches singularity". The test for that moment: the elbow is stretched (elbow
flexion within ``extension_tolerance_rad`` of full extension, its lower limit)
*and* the arm has stopped closing in on the target (less than ``stall_m`` of
progress over ``stall_ticks``). Then the two elbow columns are dropped for good
(J 3x6 -> J' 3x4) and iteration continues with the shoulder and wrist joints,
which swing the stretched arm onto the line from the shoulder to the target;
when that too stops making progress the point is complete. The tolerance is
not zero because reach hardly changes near full extension (d reach / d elbow ~
sin(elbow)), so a forward model learned from 120 looks puts its maximum a few
degrees short of straight. The controller never learns or is told that it is
pointing. A joint that sits on its limit and is pushed into it is left out of
that tick's solve, so the other joints take up its share.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from jattn.config import ControllerConfig
from jattn.learning.forward_model import ForwardModel
from jattn.world.nico.model import ELBOW_FLEXION, ELBOW_JOINTS, SHOULDER_JOINTS


@dataclass(frozen=True)
class ReachResult:
    """One reach: the joint trajectory (T+1, 6) at 10 Hz and what the controller saw."""

    joint_angles: np.ndarray
    hand_estimate: np.ndarray  # (T+1, 3) the hand position the controller used, m
    seen: np.ndarray  # (T+1,) whether that estimate came from the eyes
    elbow_cut_tick: int  # tick at which the elbow columns were dropped, -1 if never
    converged: bool  # reached within tolerance, or (pointing) came to rest after the cut

    @property
    def ticks(self) -> int:
        return len(self.joint_angles) - 1


def damped_pseudo_inverse(jacobian: np.ndarray, singular_threshold: float,
                          max_damping: float) -> np.ndarray:
    """J^T (J J^T + lambda^2 I)^-1, lambda^2 = (1 - (s_min/eps)^2) max_damping^2 below eps, else 0.

    Computed through the SVD (V diag(s / (s^2 + lambda^2)) U^T), which is the same matrix
    and stays defined when J has fewer columns than rows or loses rank.
    """
    u, singular, vt = np.linalg.svd(jacobian, full_matrices=False)
    smallest = singular[-1] if len(singular) == jacobian.shape[0] else 0.0
    damping_sq = 0.0
    if smallest < singular_threshold:
        damping_sq = (1 - (smallest / singular_threshold) ** 2) * max_damping**2
    denominator = singular**2 + damping_sq
    gains = np.divide(singular, denominator, out=np.zeros_like(singular), where=denominator > 1e-24)
    return vt.T @ (gains[:, None] * u.T)


def reach(model: ForwardModel, target_m: np.ndarray, start_rad: np.ndarray, lower_rad: np.ndarray,
          upper_rad: np.ndarray, move: Callable[[np.ndarray], np.ndarray | None],
          settings: ControllerConfig | None = None) -> ReachResult:
    """Reach for (or, beyond reach, point at) ``target_m`` (robot frame) from ``start_rad``.

    Args:
        model: the learned forward model with its Jacobian.
        target_m: the object's position O (3,), robot frame.
        start_rad: the arm's starting joint angles (6,).
        lower_rad, upper_rad: the joint range the controller may use (6,).
        move: puts the arm at the given joint angles and returns the hand as the eyes see
            it, or None when unseen (always None for reaching without visual feedback).
        settings: gains and stopping rules.
    """
    settings = settings or ControllerConfig()
    theta = np.clip(np.asarray(start_rad, dtype=float), lower_rad, upper_rad)
    active = np.ones(len(theta), dtype=bool)
    trajectory, estimates, seen_flags, distances = [], [], [], []
    cut_tick, converged = -1, False

    def tick_at(pose: np.ndarray) -> np.ndarray:
        """Move there, estimate the hand (eyes, else model), record the tick; returns O - EE."""
        perceived = move(pose)
        hand = perceived if perceived is not None else model.predict(pose)[0]
        trajectory.append(pose.copy())
        estimates.append(hand)
        seen_flags.append(perceived is not None)
        distances.append(float(np.linalg.norm(np.asarray(target_m) - hand)))
        return np.asarray(target_m) - hand

    for tick in range(settings.max_ticks + 1):
        error = tick_at(theta)
        if distances[-1] < settings.tolerance_m:
            converged = True
            break
        if cut_tick >= 0 and _at_rest(trajectory, cut_tick, settings):
            # The pointing arm has come to rest on the line to the target, perhaps oscillating
            # about it (paper III-A); the one smoothing step: settle at the last window's mean.
            tick_at(np.mean(trajectory[-settings.stall_ticks:], axis=0))
            converged = True
            break
        if tick == settings.max_ticks:
            break
        if cut_tick < 0 and _stalled(distances, settings) and _elbow_extended(theta, lower_rad, settings):
            active[list(ELBOW_JOINTS)] = False
            cut_tick = tick
        step = _step(model, theta, error, active, settings)
        step = _respect_limits(model, theta, error, active, step, lower_rad, upper_rad, settings)
        theta = np.clip(theta + step, lower_rad, upper_rad)
    return ReachResult(np.array(trajectory), np.array(estimates), np.array(seen_flags),
                       cut_tick, converged)


def _at_rest(trajectory: list[np.ndarray], cut_tick: int, settings: ControllerConfig) -> bool:
    """The stretched arm has stopped swinging: the mean shoulder angles of the last
    ``stall_ticks`` ticks differ by less than ``settle_rad`` from those of the ticks before.

    With the elbow fixed, the shoulder joints aim the arm; the wrists may keep making the
    small oscillations the paper describes (Fig. 2c), which window means average out.
    """
    window = settings.stall_ticks
    if len(trajectory) - 1 - cut_tick < 2 * window:
        return False
    recent = np.mean(trajectory[-window:], axis=0)[list(SHOULDER_JOINTS)]
    before = np.mean(trajectory[-2 * window:-window], axis=0)[list(SHOULDER_JOINTS)]
    return bool(np.abs(recent - before).max() < settings.settle_rad)


def _stalled(distances: list[float], settings: ControllerConfig) -> bool:
    """Less than ``stall_m`` of progress toward the target over the last ``stall_ticks``."""
    if len(distances) <= settings.stall_ticks:
        return False
    return distances[-1 - settings.stall_ticks] - distances[-1] < settings.stall_m


def _step(model: ForwardModel, theta: np.ndarray, error: np.ndarray, active: np.ndarray,
          settings: ControllerConfig) -> np.ndarray:
    jacobian = model.jacobian(theta)[:, active]
    delta = np.zeros(len(theta))
    delta[active] = settings.gain * damped_pseudo_inverse(
        jacobian, settings.singular_threshold, settings.max_damping) @ error
    largest = np.abs(delta).max()
    if largest > settings.max_step_rad:  # joint speed limit: 1.5 rad/s at 10 Hz by default
        delta *= settings.max_step_rad / largest
    return delta


def _respect_limits(model: ForwardModel, theta: np.ndarray, error: np.ndarray, active: np.ndarray,
                    step: np.ndarray, lower_rad: np.ndarray, upper_rad: np.ndarray,
                    settings: ControllerConfig) -> np.ndarray:
    """Re-solve without the joints that sit on a limit and are pushed into it.

    Clipping alone would waste the share of the motion assigned to a blocked joint;
    handing it to the free joints keeps the hand moving toward the target.
    """
    free = active.copy()
    for _ in range(len(theta)):
        blocked = free & (((theta <= lower_rad + 1e-9) & (step < 0))
                          | ((theta >= upper_rad - 1e-9) & (step > 0)))
        if not blocked.any():
            return step
        free &= ~blocked
        if not free.any():
            return np.zeros(len(theta))
        step = _step(model, theta, error, free, settings)
    return step


def _elbow_extended(theta: np.ndarray, lower_rad: np.ndarray, settings: ControllerConfig) -> bool:
    """Elbow flexion within ``extension_tolerance_rad`` of full extension (its lower limit)."""
    return bool(theta[ELBOW_FLEXION] - lower_rad[ELBOW_FLEXION] <= settings.extension_tolerance_rad)
