"""The frames of ``jattn video``: each shot of the observer and Nico's eyes composed with her head
speed up to it (Fig. 4's strip: the arm's start and stop, the sample, the estimated still
point) and a caption saying what is happening."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from jattn.config import Config
from jattn.core.timing import FRAME_S
from jattn.episodes.robot_led import Episode
from jattn.figures import video_frames as draw


@dataclass
class Shot:
    """One frame's pictures before composing: the observer's view and the annotated eyes."""

    observer: np.ndarray
    left: np.ndarray
    right: np.ndarray


def _phase(now_s: float, episode: Episode, extraction_s: float, config: Config) -> str:
    """What happens ``now_s`` into a robot-led episode, for the caption."""
    settings = config.collect
    if now_s < settings.look_at_toy_s:
        return "Nico looks at the toy and records where it is"
    if now_s < episode.start_s:
        return "Nico looks back at her"
    if now_s < episode.complete_s:
        return "Nico points (no visual feedback)"
    if abs(now_s - (episode.complete_s + extraction_s)) < FRAME_S / 2:
        return "the sample: her head pose now"
    if now_s < episode.retract_s:
        return "the arm holds"
    if now_s < episode.retract_s + settings.retract_s:
        return "the arm retracts"
    return "Nico watches her"


def episode_frames(shots: list[Shot], episode: Episode, extraction_s: float, caption: str,
                   config: Config) -> list[np.ndarray]:
    """A robot-led episode's frames: its ``shots`` with the arm's start and stop, the sample taken
    ``extraction_s`` after the stop and the estimated still point marked on the strip."""
    markers = [draw.Marker(episode.start_s, "arm starts", draw.GREEN),
               draw.Marker(episode.complete_s, "arm stops", draw.RED),
               draw.Marker(episode.complete_s + extraction_s, f"sample (+{extraction_s:.1f} s)", draw.BLACK)]
    if np.isfinite(episode.delay_estimated_s):
        markers.append(draw.Marker(episode.complete_s + episode.delay_estimated_s,
                                   f"still (delay {episode.delay_estimated_s:.2f} s)", draw.BLUE))
    return compose(shots, episode.times_s, episode.tracked, markers, caption,
                   lambda now: _phase(now, episode, extraction_s, config), config)


def compose(shots: list[Shot], times_s: np.ndarray, tracked: np.ndarray, markers: list[draw.Marker],
            caption: str, phase: Callable[[float], str], config: Config) -> list[np.ndarray]:
    """The film's frames: each shot with the speed strip up to it and the caption."""
    frames = []
    for k, shot in enumerate(shots):
        strip = draw.speed_strip(shot.observer.shape[1] + shot.left.shape[1], times_s, tracked, k,
                                 config.collect.box_filter_frames, markers)
        now = float(times_s[k])
        frames.append(draw.compose(shot.observer, shot.left, shot.right, strip,
                                   (caption, f"t = {now:4.1f} s: {phase(now)}")))
    return frames
