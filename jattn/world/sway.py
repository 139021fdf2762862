"""Postural sway: a seated person's head is never quite still.

On top of her movements, her head turns by a small stationary random process per rotation
axis that changes where the face points (yaw and pitch; roll leaves the direction as it
is): an Ornstein-Uhlenbeck process of stationary sd ``sway_sd_deg`` and time constant
``sway_time_constant_s`` -- a random walk over short spans that is pulled back over longer
ones, the picture postural sway gives (``caregiver`` in the config has the sources). It is
sampled exactly on the 10 Hz clock: x[k+1] = a x[k] + sqrt(1 - a^2) sd e[k], a = exp(-dt/tau),
x[0] drawn from the stationary distribution.

A response's sway is one path from a seed of its own (``HeadPlan.sway_seed``), so that its
directions are the same whichever of its times are asked for; a single rest pose (a
learner reading her mid-dwell) draws from the stationary distribution directly.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.signal import lfilter

from jattn.config import CaregiverConfig
from jattn.core.timing import FRAME_S

AXES = 2  # yaw, pitch
# A true head that moves less than this between frames (plus what its sway moves it) is not
# turning: a turn moves it 5-15 deg per frame. What a tracker's jitter is measured on.
STILL_STEP_DEG = 0.05
SWAY_STEP_SDS = 4.0


def sway_on(settings: CaregiverConfig) -> bool:
    return settings.sway_sd_deg > 0


@dataclass(frozen=True)
class Sway:
    """One response's sway: a path on the 10 Hz clock from time 0, drawn from ``seed``."""

    settings: CaregiverConfig
    seed: int

    @classmethod
    def draw(cls, settings: CaregiverConfig, rng: np.random.Generator) -> Sway | None:
        """A new path's seed from ``rng`` -- nothing drawn, and None, when sway is off."""
        return cls(settings, int(rng.integers(2**63))) if sway_on(settings) else None

    def at_rad(self, times_s: np.ndarray) -> np.ndarray:
        """(T, 2) yaw and pitch offsets (rad) at ``times_s`` (>= 0; between frames, interpolated)."""
        frames = np.asarray(times_s, dtype=float) / FRAME_S
        steps = path_rad(self.settings, int(np.ceil(frames.max(initial=0.0))) + 1,
                         np.random.default_rng(self.seed))
        grid = np.arange(len(steps))
        return np.stack([np.interp(frames, grid, steps[:, axis]) for axis in range(AXES)], axis=1)


def at_rad_each(sways: Sequence[Sway], times_s: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """(sum(counts), 2): ``sways[e].at_rad`` at the next ``counts[e]`` (>= 1) of ``times_s`` for each
    sway in turn (sways of one ``settings``) -- the same offsets bit for bit, their paths filtered
    and interpolated for all sways at once: ``np.interp``'s arithmetic on a path's grid of whole
    frames (on a grid point its value, else the slope to the next point times the way past it, plus
    its value)."""
    settings = sways[0].settings
    if any(sway.settings != settings for sway in sways):
        raise ValueError("at_rad_each reads the sways of one caregiver settings")
    frames = np.asarray(times_s, dtype=float) / FRAME_S
    ends = np.cumsum(counts)
    lengths = np.array([int(np.ceil(frames[end - count:end].max(initial=0.0))) + 1
                        for count, end in zip(counts, ends, strict=True)])
    paths = paths_rad(settings, lengths, [np.random.default_rng(sway.seed) for sway in sways])
    column = np.repeat(np.arange(len(sways)), counts)
    below = np.minimum(np.floor(frames), lengths[column] - 1)  # its path's last point at most
    row = below.astype(np.int64)
    on_point = frames == below
    after = np.where(on_point, row, row + 1)
    between = (paths[after, column] - paths[row, column]) * (frames - below)[:, None] + paths[row, column]
    return np.where(on_point[:, None], paths[row, column], between)


def still_step_deg(settings: CaregiverConfig) -> float:
    """The largest step between 10 Hz frames (deg) of a head that is not turning: 0.05 deg, plus 4
    sd of her sway's step (the OU step of each axis, sd * sqrt(2 (1 - a)), times sqrt 2)."""
    if not sway_on(settings):
        return STILL_STEP_DEG
    a = np.exp(-FRAME_S / settings.sway_time_constant_s)
    return float(STILL_STEP_DEG + SWAY_STEP_SDS * settings.sway_sd_deg * np.sqrt(2 * (1 - a)) * np.sqrt(2))


def path_rad(settings: CaregiverConfig, frames: int, rng: np.random.Generator) -> np.ndarray:
    """(frames, 2) yaw and pitch offsets (rad) on the 10 Hz clock, stationary from the first."""
    sd = np.radians(settings.sway_sd_deg)
    a = float(np.exp(-FRAME_S / settings.sway_time_constant_s))
    shocks = rng.standard_normal((max(frames, 1), AXES)) * sd
    shocks[1:] *= np.sqrt(1 - a * a)  # the first row: the stationary start
    return lfilter([1.0], [1.0, -a], shocks, axis=0)[:frames]


def paths_rad(settings: CaregiverConfig, lengths: Sequence[int],
              rngs: Sequence[np.random.Generator]) -> np.ndarray:
    """(max(lengths), len(lengths), 2): ``path_rad(settings, lengths[e], rngs[e])`` in column e (each
    of >= 1 frames; past its end, the filter run on over zeros), bit for bit, filtered at once."""
    sd = np.radians(settings.sway_sd_deg)
    a = float(np.exp(-FRAME_S / settings.sway_time_constant_s))
    shocks = np.zeros((max(lengths), len(lengths), AXES))
    for column, (length, rng) in enumerate(zip(lengths, rngs, strict=True)):
        shocks[:length, column] = rng.standard_normal((length, AXES))
    shocks *= sd
    shocks[1:] *= np.sqrt(1 - a * a)  # the first row: the stationary start
    return lfilter([1.0], [1.0, -a], shocks, axis=0)


def stationary_rad(settings: CaregiverConfig, count: int, rng: np.random.Generator) -> np.ndarray:
    """(count, 2) independent draws of the sway at a moment (rad)."""
    return rng.standard_normal((count, AXES)) * np.radians(settings.sway_sd_deg)


def apply(directions: np.ndarray, offsets_rad: np.ndarray) -> np.ndarray:
    """Head directions (N, 3) turned by (N, 2) yaw and pitch offsets about her own axes (the
    head's down and right: ``caregiver.head_rotation``'s, with no roll)."""
    directions = np.atleast_2d(directions)
    down = np.array([0.0, 1.0, 0.0]) - directions[:, 1:2] * directions
    down /= np.linalg.norm(down, axis=1, keepdims=True)
    right = np.cross(down, directions)
    turned = directions + np.tan(offsets_rad[:, :1]) * right + np.tan(offsets_rad[:, 1:]) * down
    return turned / np.linalg.norm(turned, axis=1, keepdims=True)
