"""The caregiver-led episode: she looks at a toy of her own choosing, Nico watches her head.

She decides ``evaluate.closed_loop_onset_s`` into the episode and turns with the same
head model as her responses to Nico's points (``world/subjects.plan_response``), with
no arm to follow. Nico tracks her at 10 Hz from the rendered images until her head
settles (``social_delay.settled_pose``) or ``closed_loop_watch_s`` runs out -- and, with her
eyes drawn, reads her gaze in that frame. The closed loop uses it today; learners that watch
instead of point will too.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jattn.config import CaregiverConfig, EvaluateConfig
from jattn.core.timing import FRAME_S
from jattn.episodes.audience import Audience
from jattn.episodes.robot_led import Watcher
from jattn.episodes.tracking import follow
from jattn.learning.social_delay import settled_pose
from jattn.robot.robot import Robot
from jattn.world import subjects as behaviour
from jattn.world.gaze_shift import episode_gaze


@dataclass(frozen=True)
class Watch:
    """What Nico read: her settled pose (None: it never settled), how long after her decision
    (s, NaN if never), and -- for scoring -- her true head direction then."""

    pose: np.ndarray | None
    settle_s: float
    true_pose: np.ndarray
    # With her eyes drawn: her gaze as Nico read it at that frame, and its ray's start (None: not read).
    gaze: np.ndarray | None = None
    gaze_origin_m: np.ndarray | None = None


def watch_her(robot: Robot, audience: Audience, toy_m: np.ndarray, settings: EvaluateConfig,
              caregiver: CaregiverConfig, rng: np.random.Generator, watcher: Watcher | None = None) -> Watch:
    """She (``audience``) turns to the toy at ``toy_m``; Nico tracks her until her head settles, as
    ``settings`` (the ``evaluate`` section) says; her response is her subject model's with
    ``caregiver``'s constants. ``watcher`` is shown every frame (``jattn video``)."""
    onset = settings.closed_loop_onset_s
    # She decides at `onset`; with no arm to follow, her response starts from there.
    plan = behaviour.plan_response(caregiver, audience.subject, audience.head_m, audience.eyes_m, toy_m,
                                   onset, onset, rng)
    times = np.arange(0.0, onset + settings.closed_loop_watch_s + 1e-9, FRAME_S)
    truth = plan.directions_at(times)
    her_gaze = None
    if audience.person.has_eyes:
        her_gaze = episode_gaze(plan, audience.subject.style, onset, times, truth, audience.head_m,
                                audience.eyes_m, toy_m)
    read: Watch | None = None  # what Nico read, once it has
    neutral: np.ndarray | None = None  # her pose before she turned, as Nico tracked it

    def settled(frame: int, tracked: np.ndarray) -> bool:
        """Each frame: shown to the watcher; from her decision on, whether her head has settled."""
        nonlocal read, neutral
        if watcher is not None:
            watcher.frame(robot, frame, True, tracked[frame])
        if times[frame] < onset:
            return False
        if neutral is None:
            before = tracked[:frame][np.all(np.isfinite(tracked[:frame]), axis=1)]
            if not len(before):
                read = Watch(None, np.nan, truth[-1])
                return True
            neutral = before.mean(axis=0) / np.linalg.norm(before.mean(axis=0))
        pose = settled_pose(tracked[:frame + 1], neutral, settings.settle_away_deg,
                            settings.settle_window_frames, settings.settle_deg)
        if pose is not None:
            gaze = robot.face.read_gaze() if her_gaze is not None else None
            found = gaze is not None and gaze.found
            read = Watch(pose, float(times[frame] - onset), truth[frame], gaze.direction if found else None,
                         gaze.origin_m if found else None)
        return pose is not None

    follow(robot, audience.person, truth, eyes=None if her_gaze is None else her_gaze.eyes, after=settled)
    return read if read is not None else Watch(None, np.nan, truth[-1])
