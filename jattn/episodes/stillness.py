"""Nico's own threshold for "still": learned from watching her sit still, before her first point.

The delay estimator (``learning/social_delay``) calls the head still where its speed, on a
short moving average of the tracked poses, is under a threshold. That threshold is Nico's,
not the world's: once a caregiver is seated and engaged, Nico watches her for
``collect.still_watch_s`` while she looks back at it -- her head as still as a person's is,
swaying, seen through its tracker, jitter and all -- and takes the mean of the speed it
measures plus ``collect.rest_speed_sds`` of its sd. With ``collect.stillness: fixed`` it
watches nothing and uses ``collect.rest_speed_deg_s``.

Nothing here reads her response model: the speeds are what Nico's tracker reported
(rendered, or drawn from the statistical tracker model in that mode), and she is not yet
responding to anything, so her latencies, dwells and turns cannot enter.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from jattn.config import CaregiverConfig, CollectConfig
from jattn.core.errors import InputError
from jattn.core.geometry import unit
from jattn.core.timing import FRAME_S
from jattn.episodes.audience import Audience
from jattn.episodes.tracking import follow
from jattn.learning.social_delay import smoothed_speed_deg_s
from jattn.perception.tracker_model import TrackerModel
from jattn.robot.robot import Robot
from jattn.world import sway

MIN_SPEEDS = 10  # fewer measured speeds than this give no threshold worth the name


def watch_still(robot: Robot, audience: Audience, settings: CollectConfig, caregiver: CaregiverConfig,
                rng: np.random.Generator, statistical: tuple[TrackerModel, np.random.Generator] | None = None
                ) -> Audience:
    """``audience`` with Nico's threshold for her (``rest_speed_deg_s``, deg/s) and the speeds it
    was learned from (``settings``: the ``collect`` section; ``caregiver``: her sway). ``rng``:
    her sway while she sits still; ``statistical``: her poses drawn from this tracker model
    (with its generator) instead of tracked in rendered images.

    Raises:
        InputError: Nico lost her too often to measure how still she is.
    """
    if settings.stillness == "fixed":
        return audience  # engage set the fixed threshold
    frames = int(round(settings.still_watch_s / FRAME_S))
    neutral = unit(audience.eyes_m - audience.head_m)
    truth = np.repeat(neutral[None], frames, axis=0)
    if sway.sway_on(caregiver):
        truth = sway.apply(truth, sway.path_rad(caregiver, frames, rng))
    if statistical is None:
        tracked = follow(robot, audience.person, truth, look_at_m=audience.face_m)
        audience.person.face(neutral)
    else:
        tracker, noise = statistical
        tracked = tracker.observe(truth, noise)
        robot.scene.advance(frames)  # the same time as in the rendered mode
    speeds = smoothed_speed_deg_s(tracked)
    speeds = speeds[np.isfinite(speeds)]
    if len(speeds) < MIN_SPEEDS:
        raise InputError(f"Nico lost the caregiver seated at {np.round(audience.head_m, 3).tolist()} m in "
                         f"{frames - len(speeds)} of {frames} frames while she sat still "
                         f"(collect.still_watch_s = {settings.still_watch_s:g} s): watch longer, or set "
                         "collect.stillness: fixed")
    threshold = float(np.mean(speeds) + settings.rest_speed_sds * np.std(speeds, ddof=1))
    return dataclasses.replace(audience, rest_speed_deg_s=threshold, still_speeds_deg_s=speeds)
