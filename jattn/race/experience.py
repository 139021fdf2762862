"""What the learners' curves are measured against (the ``learners`` artifact): each learner's
experience in her gaze events or in her time, and the area under a curve over log experience.

Units (``race/learner``): one of Nico's points is one of her gaze events; a passive event is
one; the reinforcement learner's events are the gaze events its caregivers began by a
checkpoint. Time: a point lasts as the scene's clock counts it (``point_s``, measured per seed),
a passive event as long as one of her caregiver-led gaze events (``gaze_event_s``, measured per
seed on the reinforcement learner's stream), a reinforcement step one 10 Hz frame.
"""

from __future__ import annotations

import numpy as np

from jattn.core.timing import FRAME_S
from jattn.race.learner import FRAMES, POINTS
from jattn.race.registry import of_run, runs

UNITS = ("events", "time")  # her gaze events; seconds of her time


def raced() -> list[tuple[str, str]]:
    """Every (run key, setting) curve of the ``learners`` artifact, in the registry's order."""
    return [(run.key, setting) for _, run in runs() for setting in run.settings]


def experience(arrays: dict[str, np.ndarray], key: str, setting: str, unit: str) -> np.ndarray:
    """The checkpoints of the run ``key`` as (seeds, checkpoints) of her gaze events (``unit``
    "events") or of seconds of her time ("time")."""
    item = of_run(key)
    steps = np.broadcast_to(arrays[f"checkpoints_{item.artifact_key}_{setting}"].astype(float),
                            arrays[f"accuracy_{key}_{setting}"].shape)
    if item.unit == FRAMES:
        return arrays[f"{key}_events_{setting}"].astype(float) if unit == "events" else steps * FRAME_S
    if unit == "events":
        return steps
    # A point lasts as the scene's clock counts it; a passive event as one of her gaze events.
    length_s = arrays["point_s"] if item.unit == POINTS else arrays["gaze_event_s"]
    return steps * length_s[:, None]


def area_under_curve(checkpoints: np.ndarray, curves: np.ndarray) -> np.ndarray:
    """The mean accuracy over log experience between the first and last checkpoint (the
    trapezoid area over log10 of experience, divided by its width), over the last axis: fast
    learning counts, not only the end. The tuning objective."""
    x = np.log10(np.asarray(checkpoints, dtype=float))
    curves = np.asarray(curves, dtype=float)
    if len(x) < 2:
        return curves[..., 0]
    return np.trapezoid(curves, x, axis=-1) / (x[-1] - x[0])
