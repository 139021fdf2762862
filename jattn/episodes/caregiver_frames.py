"""One caregiver at 10 Hz for the reinforcement learner's stream (``learning/gaze_session``), statistical:
gaze events in a row, each a response of her head model to a toy of interest, seen through her
tracker model (or rendered and tracked, a frame at a time, by the Gymnasium environment)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from jattn.config import Config
from jattn.core.timing import FRAME_S
from jattn.episodes.people import People
from jattn.world import subjects as behaviour


class CaregiverFrames:
    """One caregiver at 10 Hz (the reinforcement learner's ``CaregiverStream``): per gaze event
    a new toy becomes interesting; she looks at it with probability ``p_valid``, else at
    another, with her head model's response (latency, turn, dwell, back to Nico), then rests
    on Nico for ``pause_s``. ``attended`` is her toy while her head is on it, else -1.

    She does not respond to Nico, so her events are planned ``BLOCK_EVENTS`` at a time (the
    draws from ``rng`` in the order one at a time would make them) and the tracker drawn for
    all their frames at once (one query of its model instead of one per event)."""

    BLOCK_EVENTS = 64

    def __init__(self, config: Config, people: People, subject: int, p_valid: float, pause_s: float,
                 noise: np.random.Generator, observe: Callable[[np.ndarray], np.ndarray] | None = None,
                 block_events: int = BLOCK_EVENTS):
        """``observe``: her true head directions (n, 3) -> as Nico perceives them (NaN lost), in
        time order; by default her tracker model with ``noise``. ``block_events``: events planned
        at a time (the same draws whatever the number; 1 where observing renders)."""
        self.block_events = block_events
        self.config, self.people, self.subject = config, people, subject
        self.p_valid, self.pause_s, self.noise = p_valid, pause_s, noise
        self.observe = observe or (lambda directions: people.trackers[subject].observe(directions, noise))
        self.interesting = -1
        self.events = 0  # gaze events begun
        self.true_direction = np.full(3, np.nan)  # her head's this frame (scoring and pictures only)
        self._frames: list[tuple[np.ndarray, int, int, bool, np.ndarray]] = []  # (..., first frame, truth)

    def step(self, rng: np.random.Generator) -> tuple[np.ndarray, int, int]:
        if not self._frames:
            self._plan(rng)
        pose, attended, interesting, first, self.true_direction = self._frames.pop()
        self.events += first
        return pose, attended, interesting

    def _plan(self, rng: np.random.Generator) -> None:
        toys = range(len(self.people.toys_true_m))
        subject = self.people.subjects[self.subject]
        directions, labels = [], []
        for _ in range(self.block_events):
            fresh = [k for k in toys if k != self.interesting]
            self.interesting = fresh[int(rng.integers(len(fresh)))]
            attended = self.interesting
            if rng.random() >= self.p_valid:
                others = [k for k in toys if k != self.interesting]
                attended = others[int(rng.integers(len(others)))]
            plan = behaviour.plan_response(self.config.caregiver, subject, self.people.heads_m[self.subject],
                                           self.people.eyes_m[self.subject], self.people.toys_true_m[attended],
                                           0.0, 0.0, rng)
            times = np.arange(0.0, plan.turns[-1].end_s + self.pause_s + 1e-9, FRAME_S)
            directions.append(plan.directions_at(times))
            on_toy = (times >= plan.rest_s) & (times < plan.leave_s)
            labels += [(attended if on_toy[k] else -1, self.interesting, k == 0) for k in range(len(times))]
        truth = np.concatenate(directions)
        perceived = self.observe(truth)
        frames = [(pose, attended, interesting, first, true)
                  for pose, (attended, interesting, first), true in zip(perceived, labels, truth, strict=True)]
        self._frames = frames[::-1]  # popped from the end: in time order
