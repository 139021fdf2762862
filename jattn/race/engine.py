"""The race itself: a learner run on a course in one setting, scored at each of its checkpoints on
the course's held-out test.

``mixed``: one learner of all caregivers (the subjects in turn). ``same``: one learner per
caregiver on her experience alone (the paper's Fig. 8 setting); the accuracy over all of them.
Each learner draws from its own streams (``core/streams``), so no curve depends on its
checkpoints, on another learner or on another setting, and the test does not depend on any
learner's budget.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from jattn.config import Config
from jattn.core.timing import FRAME_S
from jattn.race.course import Course
from jattn.race.learner import Entry, Lane, Run
from jattn.race.registry import checkpoints


@dataclass(frozen=True)
class Curve:
    """A learner's accuracy at each checkpoint, and her gaze events it had learned from by then
    (per learner of the setting, on average)."""

    accuracy: list[float]
    events: list[float]


def race(item: Entry, config: Config, course: Course, parameters: Any, setting: str, run: Run | None = None,
         steps: tuple[int, ...] | None = None) -> Curve:
    """``item`` (in ``run``'s condition) on ``course``: made per group of ``setting``, given its
    experience up to each checkpoint (``steps``, default its config's), scored on the test."""
    run = run or item.raced[0]
    groups = course.groups(setting)
    learners = [item.make(Lane(config, course, group, setting, index), parameters, **run.options)
                for index, group in enumerate(groups)]
    accuracy, events = [], []
    for step in steps or checkpoints(config, item, setting):
        for learner in learners:
            learner.learn(step)
        accuracy.append(course.score([learner.name_toys(course.test_poses_of(group))
                                      for learner, group in zip(learners, groups, strict=True)], groups))
        events.append(sum(learner.events for learner in learners) / len(learners))
    return Curve(accuracy, events)


def event_s(events: list[float], steps: tuple[int, ...]) -> float:
    """Her mean gaze-event length (s) from a run of 10 Hz steps: its time over the events begun."""
    return steps[-1] * FRAME_S / max(events[-1], 1)
