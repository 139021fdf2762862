"""One caregiver at 10 Hz for the reinforcement learner's stream (``learning/gaze_session``), statistical:
gaze events in a row, each a response of her head model to a toy of interest, seen through her
tracker model (or rendered and tracked, a frame at a time, by the Gymnasium environment)."""

from __future__ import annotations

import math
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
    all their frames at once (one query of its model instead of one per event). The frames planned
    are arrays, which ``ahead`` shows and ``skip`` steps past without a ``step`` per frame
    (``learning.gaze_session.PlannedStream``: the learner's compiled loop reads them)."""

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
        # The frames planned, in time order, from ``_next`` on not yet stepped through: perceived
        # pose (n, 3), her toy (-1 off it), the interesting toy, an event's first frame, true direction (n, 3).
        self._poses = np.empty((0, 3))
        self._attended = self._interesting = np.empty(0, dtype=np.int64)
        self._first = np.empty(0, dtype=bool)
        self._truth = np.empty((0, 3))
        self._next = 0

    def step(self, rng: np.random.Generator) -> tuple[np.ndarray, int, int]:
        if self._next == len(self._first):
            self._plan(rng)
        frame = self._next
        self.skip(1)
        return self._poses[frame], int(self._attended[frame]), int(self._interesting[frame])

    def ahead(self, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The frames ``step`` returns next (``learning.gaze_session.PlannedStream``): poses (n, 3),
        attended (n,), interesting (n,); a block planned first when none are left."""
        if self._next == len(self._first):
            self._plan(rng)
        frame = self._next
        return self._poses[frame:], self._attended[frame:], self._interesting[frame:]

    def skip(self, frames: int) -> None:
        """Past the next ``frames`` planned frames, as that many ``step`` calls would go."""
        stop = self._next + frames
        if not 0 < frames <= len(self._first) - self._next:
            raise ValueError(f"{frames} frames to skip, {len(self._first) - self._next} planned")
        self.events += int(np.count_nonzero(self._first[self._next:stop]))
        self.true_direction = self._truth[stop - 1]
        self._next = stop

    def _plan(self, rng: np.random.Generator) -> None:
        people = self.people
        toys = range(len(people.toys_true_m))
        subject = people.subjects[self.subject]
        plans, attended_toys, interesting_toys = [], [], []
        for _ in range(self.block_events):
            fresh = [k for k in toys if k != self.interesting]
            self.interesting = fresh[int(rng.integers(len(fresh)))]
            attended = self.interesting
            if rng.random() >= self.p_valid:
                others = [k for k in toys if k != self.interesting]
                attended = others[int(rng.integers(len(others)))]
            plans.append(behaviour.plan_response(self.config.caregiver, subject, people.heads_m[self.subject],
                                                 people.eyes_m[self.subject], people.toys_true_m[attended],
                                                 0.0, 0.0, rng))
            attended_toys.append(attended)
            interesting_toys.append(self.interesting)
        # Each event's frames: np.arange(0.0, her return's end + pause_s + 1e-9, FRAME_S), its length
        # and values (k * FRAME_S) as np.arange makes them.
        counts = np.array([math.ceil((plan.turns[-1].end_s + self.pause_s + 1e-9) / FRAME_S) for plan in plans])
        event = np.repeat(np.arange(len(plans)), counts)
        into = np.arange(len(event)) - np.repeat(np.cumsum(counts) - counts, counts)
        times = into * FRAME_S
        truth = behaviour.directions_of(plans, times, counts)
        on_toy = ((times >= np.array([plan.rest_s for plan in plans])[event])
                  & (times < np.array([plan.leave_s for plan in plans])[event]))
        self._poses = self.observe(truth)
        self._attended = np.where(on_toy, np.array(attended_toys)[event], -1)
        self._interesting = np.array(interesting_toys)[event]
        self._first = into == 0
        self._truth = truth
        self._next = 0
