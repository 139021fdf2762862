"""The passive learner's consolidation compiled: a run of minibatch back-propagation steps on
the learning module (``learning/passive``), each exactly ``PassiveLearner._step``'s arithmetic.

In numpy a step on a 16-pair minibatch takes ~30 us of CPU, nearly all of it in calling its
functions; with the steps compiled (the draws and targets still numpy's) ~5 us (measured). The
results agree with numpy's to rounding, not to the bit: numpy's exp (SIMD) and matrix products
(BLAS, fused multiply-adds) round differently from libm's exp and a plain loop, ~1e-16
relative a step; over a seed's 1.5x10^5 steps the weights stay within 2e-13 (relative) of
numpy's and every decision is the same (measured; ``tests/learning/test_passive_kernel.py``
holds them to 1e-12 on shorter runs).
"""

from __future__ import annotations

import math

import numba
import numpy as np


@numba.njit(cache=True)
def replay_steps(hidden_weights: np.ndarray, hidden_bias: np.ndarray, output_weights: np.ndarray,
                 output_bias: np.ndarray, gaze_input: np.ndarray, head_poses: np.ndarray,
                 shifts_rad: np.ndarray, input_gain: float, learning_rate: float, rate_decay_updates: float,
                 updates: int) -> None:
    """Steps on minibatches ``head_poses`` (U, B, 3) with targets ``shifts_rad`` (U, B, 2) in turn,
    the weights updated in place; ``updates``: the learner's steps before the first (the rate's
    time). The gaze input (2,) is the same for every pair: it enters as a constant of the hidden
    layer, as in ``_step``."""
    steps, batch = head_poses.shape[0], head_poses.shape[1]
    hidden_units, outputs = hidden_weights.shape[0], output_weights.shape[0]
    poses_in = np.empty((batch, 3))
    hidden = np.empty((batch, hidden_units))
    error = np.empty((batch, outputs))
    hidden_error = np.empty((batch, hidden_units))
    constant = np.empty(hidden_units)
    for u in range(steps):
        rate = learning_rate / (1.0 + (updates + u) / rate_decay_updates) / batch
        for h in range(hidden_units):
            constant[h] = (hidden_weights[h, 3] * gaze_input[0] + hidden_weights[h, 4] * gaze_input[1]
                           + hidden_bias[h])
        for i in range(batch):
            for k in range(3):
                poses_in[i, k] = input_gain * head_poses[u, i, k]
            for h in range(hidden_units):
                total = poses_in[i, 0] * hidden_weights[h, 0]
                for k in range(1, 3):
                    total += poses_in[i, k] * hidden_weights[h, k]
                hidden[i, h] = 1.0 / (1.0 + math.exp(-(total + constant[h])))
            for o in range(outputs):
                total = hidden[i, 0] * output_weights[o, 0]
                for h in range(1, hidden_units):
                    total += hidden[i, h] * output_weights[o, h]
                error[i, o] = rate * (total + (output_bias[o] - shifts_rad[u, i, o]))
            for h in range(hidden_units):
                total = error[i, 0] * output_weights[0, h]
                for o in range(1, outputs):
                    total += error[i, o] * output_weights[o, h]
                hidden_error[i, h] = total * (hidden[i, h] - hidden[i, h] * hidden[i, h])
        for o in range(outputs):
            for h in range(hidden_units):
                total = error[0, o] * hidden[0, h]
                for i in range(1, batch):
                    total += error[i, o] * hidden[i, h]
                output_weights[o, h] -= total
            total = error[0, o]
            for i in range(1, batch):
                total += error[i, o]
            output_bias[o] -= total
        for h in range(hidden_units):
            for k in range(3):
                total = hidden_error[0, h] * poses_in[0, k]
                for i in range(1, batch):
                    total += hidden_error[i, h] * poses_in[i, k]
                hidden_weights[h, k] -= total
            total = hidden_error[0, h]
            for i in range(1, batch):
                total += hidden_error[i, h]
            hidden_weights[h, 3] -= total * gaze_input[0]
            hidden_weights[h, 4] -= total * gaze_input[1]
            hidden_bias[h] -= total
