"""The head-pose tracker's error as a model, for the statistical perception mode.

Fitted on rendered tracking (``episodes/calibration.py``: one caregiver, her head held at
many directions, each tracked from Nico's own images), it draws what the tracker would
report for a true head direction without rendering:

- **bias**: the rendered error is a fixed but jagged function of the pose (marker centroids
  move by whole pixels), which no low-order polynomial follows -- on the 11,700 tracked
  frames of each default caregiver (seed 0) a cubic in the direction leaves 0.7-1.1 deg of
  0.4-1.5 deg rms (measured). So the bias at a direction is the mean rendered error of the
  ``neighbours`` nearest calibration directions. On 1500-frame calibrations of the five
  default caregivers (raw error 1.3-1.7 deg rms: they range wider than episodes do) the
  jitter this leaves is 0-0.9 deg per axis (measured);
- **jitter**: drawn independently per frame and axis, as large as makes the model's error
  as large as the rendered one on held-out calibration frames (mean squared error = mean
  squared bias + 3 jitter^2). It stands for what the interpolation cannot follow -- most
  of the jaggedness -- so it is independent from frame to frame; the rendered error of a head
  held still changes from frame to frame only by what the camera's noise moves the markers'
  edges (``world/sensor.py``; with the sensor off it stays put, ~0.01 deg frame to frame);
- **losses**: frames the tracker lost in calibration, as a per-frame probability.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.spatial import cKDTree

from jattn.perception.nearest import GridIndex, neighbour_mean


@dataclass(frozen=True)
class TrackerModel:
    directions: np.ndarray  # (N, 3) true head directions of the calibration frames it saw
    errors: np.ndarray  # (N, 3) tracked - true there
    jitter: float  # sd per axis of the per-frame residual (unit-vector units ~ rad)
    loss_rate: float  # share of calibration frames lost
    neighbours: int

    @classmethod
    def fit(cls, truth: np.ndarray, tracked: np.ndarray, neighbours: int, holdout_share: float = 0.2,
            rng: np.random.Generator | None = None) -> TrackerModel:
        """From calibration frames: ``truth`` (N, 3) and what the tracker said (N, 3; NaN: lost).
        The jitter is set on a held-out ``holdout_share`` of the seen frames against a model of
        the rest; the returned model uses every seen frame."""
        seen = np.all(np.isfinite(tracked), axis=1)
        if seen.sum() < 2 * neighbours:
            raise ValueError(f"{int(seen.sum())} tracked calibration frames: too few for "
                             f"{neighbours} neighbours")
        truth, errors = truth[seen], tracked[seen] - truth[seen]
        order = (rng or np.random.default_rng(0)).permutation(len(truth))
        held = order[:max(1, int(holdout_share * len(truth)))]
        kept = order[len(held):]
        partial = cls(truth[kept], errors[kept], 0.0, 0.0, neighbours)
        squared = np.sum(errors[held]**2, axis=1) - np.sum(partial.bias(truth[held])**2, axis=1)
        unexplained = float(np.mean(squared))
        jitter = float(np.sqrt(max(unexplained, 0.0) / 3))
        return cls(truth, errors, jitter, float(1 - seen.mean()), neighbours)

    @cached_property
    def _tree(self) -> cKDTree:
        return cKDTree(self.directions)  # the reference lookup, for the queries the grid leaves to it

    @cached_property
    def _grid(self) -> GridIndex:
        return GridIndex.build(self.directions)  # built once: observe() runs per episode or event

    def bias(self, truth: np.ndarray) -> np.ndarray:
        """The interpolated error (M, 3) at true directions ``truth`` (M, 3)."""
        count = min(self.neighbours, len(self.directions))
        index, tied = self._grid.query(truth, count)
        if tied.any():
            # Near-tied neighbours (frames held at one direction): the kd-tree's choice and order,
            # which the mean's rounding follows.
            index[tied] = np.asarray(self._tree.query(truth[tied], k=count)[1]).reshape(-1, count)
        return neighbour_mean(self.errors, index)

    def observe(self, truth: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """What the tracker reports (M, 3; unit vectors, NaN rows lost) for true directions."""
        reported = truth + self.bias(truth) + rng.normal(0.0, self.jitter, truth.shape)
        reported /= np.linalg.norm(reported, axis=1, keepdims=True)
        reported[rng.random(len(truth)) < self.loss_rate] = np.nan
        return reported


@dataclass(frozen=True)
class GazeModel:
    """The gaze reading's error as a model (``eyes.read`` in the statistical mode), fitted like the
    head tracker's on rendered calibration frames (``episodes/calibration.calibrate_gaze``): a
    ``TrackerModel`` over her true gaze directions, and the ray's start (between her eyes, placed
    from the head pose fit) off by a fixed bias plus a per-frame spread."""

    directions: TrackerModel
    origin_bias_m: np.ndarray  # (3,) mean of read - true
    origin_sd_m: float  # per axis, around the bias

    @classmethod
    def fit(cls, truth: np.ndarray, read: np.ndarray, origins_true_m: np.ndarray, origins_read_m: np.ndarray,
            neighbours: int, rng: np.random.Generator | None = None) -> GazeModel:
        seen = np.all(np.isfinite(read), axis=1)
        gap = origins_read_m[seen] - origins_true_m[seen]
        bias = gap.mean(axis=0) if len(gap) else np.zeros(3)
        spread = float(np.sqrt(np.mean((gap - bias) ** 2))) if len(gap) else 0.0
        return cls(TrackerModel.fit(truth, read, neighbours, rng=rng), bias, spread)

    def observe(self, truth: np.ndarray, origins_m: np.ndarray, rng: np.random.Generator
                ) -> tuple[np.ndarray, np.ndarray]:
        """What the reading reports for true gaze directions and origins (M, 3 each; NaN rows lost)."""
        directions = self.directions.observe(truth, rng)
        origins = origins_m + self.origin_bias_m + rng.normal(0.0, self.origin_sd_m, origins_m.shape)
        origins[~np.all(np.isfinite(directions), axis=1)] = np.nan
        return directions, origins
