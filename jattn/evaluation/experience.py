"""What the learners' curves are measured against (``compare-learners``' artifact): each learner's
experience in her gaze events or in her time, and the area under a curve over log experience.

Units: one of Nico's points is one of her gaze events; a passive event is one; the reinforcement
learner's events are the gaze events its caregivers began by a checkpoint. Time: a point lasts
as the scene's clock counts it (``point_s``, measured per seed), a passive event as long as one
of her caregiver-led gaze events (``gaze_event_s``, measured per seed on the reinforcement
learner's stream), a reinforcement step one 10 Hz frame.
"""

from __future__ import annotations

import numpy as np

from jattn.core.timing import FRAME_S

SETTINGS = ("same", "mixed")
# passive: toys placed anew every event (Nagai's condition); passive_fixed: where they are (mixed).
LEARNERS = ("active", "passive", "passive_fixed", "rl")
BASELINES = ("passive", "rl")
CONTROLS = ("rbfn_pointing", "network_pointing", "rbfn_gazefollowing", "network_gazefollowing")


def curves_of(learner: str) -> list[tuple[str, str]]:
    """The (learner, setting) curves measured: the fixed-table passive control in mixed only."""
    return [(learner, setting) for setting in SETTINGS
            if not (learner == "passive_fixed" and setting == "same")]


def experience(arrays: dict[str, np.ndarray], learner: str, setting: str, unit: str) -> np.ndarray:
    """A learner's checkpoints as (seeds, checkpoints) of her gaze events (``unit`` "events") or
    of seconds of her time ("time")."""
    key = "passive" if learner == "passive_fixed" else learner
    steps = np.broadcast_to(arrays[f"checkpoints_{key}_{setting}"].astype(float),
                            arrays[f"accuracy_{learner}_{setting}"].shape)
    if learner == "rl":
        return arrays[f"rl_events_{setting}"].astype(float) if unit == "events" else steps * FRAME_S
    if unit == "events":
        return steps
    length_s = arrays["point_s"] if learner == "active" else arrays["gaze_event_s"]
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
