"""The social delay (paper IV-A), estimated from the tracked head-pose signal alone.

Per episode: head angular speed from the 10 Hz poses, smoothed with the paper's
20-frame box filter (Fig. 4's blue curve). The dwell on the toy is where the
head is farthest from where it looked before the point (box-smoothed), its
resting direction the median pose there. The head "exhibits a minimum amount
of head movement" from the moment it comes within ``rest_deg`` of that resting
direction and stays there up to the dwell -- found between frames by linear
interpolation, on a ``smooth_frames`` moving average of the poses so that
tracking jitter cannot end (or start) the rest. The delay is that moment minus
the time the arm stopped. Jitter still makes a head look slightly farther from
rest than it is, so estimates lean late by a few hundredths of a second; the
threshold is set well above the tracker's error to keep that small.
Missing frames (NaN) are skipped, never filled in.
"""

from __future__ import annotations

import numpy as np

from jattn.core.geometry import angle_deg
from jattn.core.timing import FRAME_S


def head_speed_deg_s(directions: np.ndarray, frame_s: float = FRAME_S) -> np.ndarray:
    """Angular speed (T,) of a head-direction trace (T, 3); NaN next to missing frames."""
    speed = np.full(len(directions), np.nan)
    speed[1:] = angle_deg(directions[1:], directions[:-1]) / frame_s
    return speed


def box_filter(values: np.ndarray, width: int) -> np.ndarray:
    """Centred moving average over ``width`` frames, ignoring NaN (NaN where all are)."""
    valid = np.isfinite(values)
    kernel = np.ones(width)
    sums = np.convolve(np.where(valid, values, 0.0), kernel, mode="same")
    counts = np.convolve(valid.astype(float), kernel, mode="same")
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(counts > 0, sums / counts, np.nan)


def estimate_delay(times_s: np.ndarray, directions: np.ndarray, start_s: float, complete_s: float,
                   rest_deg: float, box_frames: int = 20, smooth_frames: int = 5,
                   band_deg: float = 2.0) -> float:
    """Completion -> rest of one episode's head movement (s), or NaN if it cannot be told."""
    before = (times_s >= start_s - 0.5) & (times_s <= start_s) & np.all(np.isfinite(directions), axis=1)
    if not before.any():
        return float("nan")
    neutral = _median_direction(directions[before])
    away = box_filter(angle_deg(directions, neutral), box_frames)
    after_start = times_s >= start_s
    if not np.any(np.isfinite(away[after_start])):
        return float("nan")
    dwell = int(np.nanargmax(np.where(after_start, away, np.nan)))
    nearby = slice(max(dwell - 3, 0), dwell + 4)
    window = directions[nearby]
    window = window[np.all(np.isfinite(window), axis=1)]
    if not len(window):
        return float("nan")
    resting = _median_direction(window)
    # A short moving average first, so that tracking jitter cannot end (or start) the rest.
    smoothed = np.stack([box_filter(directions[:, axis], smooth_frames) for axis in range(3)], axis=1)
    smoothed /= np.linalg.norm(smoothed, axis=1, keepdims=True)
    off = angle_deg(smoothed, resting)
    # Where the approach crosses rest_deg: a line fitted to the frames within `band_deg` of the
    # threshold between the start of the point and the dwell, so that jitter around the
    # threshold averages out instead of deciding the answer (a slow approach hovers there).
    span = np.flatnonzero((times_s >= start_s) & (np.arange(len(times_s)) <= dwell) & np.isfinite(off))
    if not len(span) or off[span[0]] < rest_deg:
        return float("nan")  # the head never left rest: no response to time
    outside = span[off[span] >= rest_deg]
    last_outside = outside[-1]
    near = span[(np.abs(off[span] - rest_deg) <= band_deg) & (span >= outside[0])]
    near = near[(near <= last_outside + 5) & (near >= last_outside - 10)]
    if len(near) >= 3 and np.ptp(times_s[near]) > 0:
        slope, intercept = np.polyfit(times_s[near], off[near], 1)
        if slope < 0:
            return float((rest_deg - intercept) / slope - complete_s)
    inside = last_outside + 1
    if inside >= len(off) or not np.isfinite(off[inside]):
        return float("nan")
    fraction = (off[last_outside] - rest_deg) / (off[last_outside] - off[inside])
    crossing = times_s[last_outside] + fraction * (times_s[inside] - times_s[last_outside])
    return float(crossing - complete_s)


def settled_pose(directions: np.ndarray, neutral: np.ndarray, rest_deg: float, window: int,
                 settle_deg: float) -> np.ndarray | None:
    """Online: the head's resting direction if it has turned away from ``neutral`` (by more
    than ``rest_deg``) and come to rest -- the mean of the last ``window`` tracked frames
    within ``settle_deg`` of the ``window`` before -- else None."""
    recent = directions[-2 * window:]
    if len(recent) < 2 * window or not np.all(np.isfinite(recent)):
        return None
    before, now = _mean_direction(recent[:window]), _mean_direction(recent[window:])
    if angle_deg(now, neutral)[0] <= rest_deg or angle_deg(now, before)[0] > settle_deg:
        return None
    return now


def _mean_direction(directions: np.ndarray) -> np.ndarray:
    mean = directions.mean(axis=0)
    return mean / np.linalg.norm(mean)


def _median_direction(directions: np.ndarray) -> np.ndarray:
    median = np.median(directions, axis=0)
    return median / np.linalg.norm(median)
