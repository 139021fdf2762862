"""The passive learner in the race (``learning/passive``, after Nagai et al. 2003): per gaze event
one of its caregivers (in turn) looks at a toy of her choosing; Nico reads her resting head pose
and shifts its gaze; it learns from what lands at its fovea.

It is given what Nico perceives of each event: her resting head pose as its tracker reports it,
her face where Nico found it, and the toys -- where they are (``layout="fixed"``: where Nico
surveyed them) or placed anew on the table every event (``"moving"``, Nagai's condition: where
Nico's stereo would put them, with the survey's error).

**Streams.** Her events come in blocks of ``EVENT_BLOCK``, each whole and from its own generator
(``RaceStreams.passive_block``): a checkpoint inside a block takes part of it and the draws stay
the same, so no curve depends on its checkpoints.
"""

from __future__ import annotations

import numpy as np

from jattn.episodes.people import rest_poses
from jattn.learning.passive import PassiveLearner, PassiveParameters
from jattn.race.course import Course
from jattn.race.learner import Lane

# The table's margin around the toys where the moving condition places them anew (m).
MOVING_MARGIN_M = 0.1
# Passive gaze events are drawn in blocks of this many, each block whole and from its own
# generator (a checkpoint inside a block takes part of it: the draws stay the same).
EVENT_BLOCK = 10_000
LAYOUTS = ("moving", "fixed")


def event_block(course: Course, group: list[int], layout: str, setting: str, block: int
                ) -> tuple[np.ndarray, np.ndarray | None, np.ndarray | None]:
    """Her gaze events of one block (``EVENT_BLOCK`` from ``block * EVENT_BLOCK``), the caregivers
    of ``group`` in turn: what Nico perceives -- (her resting head pose (n, 3), the toys where
    Nico's stereo puts them (n, K, 3) or None when they stay where surveyed) -- and, for the
    2x2 control's labels, the same toys' perceived positions (None likewise)."""
    people = course.people
    rng = course.streams.passive_block(layout, setting, group[0], block)
    toys, count = len(people.toys_true_m), EVENT_BLOCK
    if layout == "moving":
        low = people.toys_true_m.min(axis=0) - MOVING_MARGIN_M
        high = people.toys_true_m.max(axis=0) + MOVING_MARGIN_M
        toys_m = np.stack([rng.uniform(low[0], high[0], (count, toys)),
                           np.broadcast_to(people.toys_true_m[:, 1], (count, toys)),
                           rng.uniform(low[2], high[2], (count, toys))], axis=-1)
    else:
        toys_m = np.broadcast_to(people.toys_true_m, (count, toys, 3))
    hers = rng.integers(toys, size=count)
    who = np.asarray(group)[(block * EVENT_BLOCK + np.arange(count)) % len(group)]
    poses = np.empty((count, 3))
    for subject in group:
        rows = np.flatnonzero(who == subject)
        poses[rows], _ = rest_poses(people, subject, toys_m[rows, hers[rows]], rng, rng)
    if layout != "moving":
        return poses, None, None
    seen_m = people.seen_toys_m(toys_m, rng)
    return poses, people.toy_directions(seen_m), seen_m


class PassiveRunner:
    """The passive learner of one lane, fed her events block by block."""

    def __init__(self, lane: Lane, parameters: PassiveParameters, layout: str = "moving"):
        if layout not in LAYOUTS:
            raise ValueError(f"layout must be one of {', '.join(LAYOUTS)}, not {layout!r}")
        people = lane.course.people
        self.lane, self.layout = lane, layout
        self.learner = PassiveLearner(parameters, people.toy_directions(), people.face_direction(lane.group),
                                      lane.streams.passive_learner(layout, lane.setting, lane.group[0]))
        self.events = 0
        self._block: tuple[int, tuple] | None = None  # the latest block's events: a checkpoint cuts into it

    def learn(self, until: int) -> None:
        self.feed(until)

    def feed(self, until: int, labels: list | None = None) -> None:
        """Her events up to ``until``, block by block (the draws of a block do not depend on
        where a checkpoint cuts it). ``labels``: collects (pose, fixated toy's perceived
        position) of its successes, for the 2x2 control."""
        lane, done = self.lane, self.events
        while done < until:
            block, offset = divmod(done, EVENT_BLOCK)
            stop = min(until - block * EVENT_BLOCK, EVENT_BLOCK)
            if self._block is None or self._block[0] != block:
                self._block = block, event_block(lane.course, lane.group, self.layout, lane.setting, block)
            poses, seen, seen_m = self._block[1]
            poses, seen = poses[offset:stop], None if seen is None else seen[offset:stop]
            fixated = self.learner.gaze_events(poses, seen)
            if labels is not None:
                hit = np.flatnonzero(fixated >= 0)
                where_m = (lane.course.people.toys_perceived_m[fixated[hit]] if seen_m is None
                           else seen_m[offset:stop][hit, fixated[hit]])
                labels.append((poses[hit], where_m))
            done = block * EVENT_BLOCK + stop
        self.events = max(self.events, done)

    def name_toys(self, head_poses: np.ndarray) -> np.ndarray:
        return self.learner.name_toys(head_poses)


def make(lane: Lane, parameters: PassiveParameters, layout: str = "moving") -> PassiveRunner:
    return PassiveRunner(lane, parameters, layout)
