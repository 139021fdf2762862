"""The active learner in the race: the paper's RBFN (``learning/active``) refit at every checkpoint
on Nico's first n points for its caregivers (the subjects in turn), (spread, goal) by
cross-validation on its own samples.

It is given Nico's points: her head pose tracked ``collect.extraction_delay_s`` after the arm
stopped, and the pointed toy where Nico's stereo saw it (``Course.points_of``).
"""

from __future__ import annotations

import numpy as np

from jattn.config import RbfnConfig
from jattn.learning.active import ActiveLearner, ActiveParameters
from jattn.race.learner import Lane


def fit(settings: RbfnConfig, toys_m: np.ndarray, rng: np.random.Generator, poses: np.ndarray,
        targets_m: np.ndarray) -> ActiveLearner | None:
    """The RBFN trained on these samples, or None with fewer than two usable (then ``rng`` is not
    drawn from)."""
    if np.sum(np.all(np.isfinite(poses), axis=1)) < 2:
        return None
    return ActiveLearner(settings, toys_m, rng).fit(poses, targets_m)


def named(learner: ActiveLearner | None, head_poses: np.ndarray) -> np.ndarray:
    """Its answers for ``head_poses``; none (-1) from a learner that could not be trained."""
    return np.full(len(head_poses), -1) if learner is None else learner.name_toys(head_poses)


class ActiveRunner:
    """Refit on the first ``until`` points of its caregivers at each ``learn``."""

    def __init__(self, lane: Lane, parameters: ActiveParameters):
        self.lane, self.settings = lane, parameters.settings(lane.config.rbfn)
        self.rng = lane.streams.active(lane.setting, lane.index)
        self.events = 0
        self.fitted: ActiveLearner | None = None

    def learn(self, until: int) -> None:
        poses, targets_m = self.lane.course.points_of(self.lane.group, until)
        self.fitted = fit(self.settings, self.lane.course.people.toys_perceived_m, self.rng, poses, targets_m)
        self.events = len(poses)

    def name_toys(self, head_poses: np.ndarray) -> np.ndarray:
        return named(self.fitted, head_poses)


def make(lane: Lane, parameters: ActiveParameters) -> ActiveRunner:
    return ActiveRunner(lane, parameters)
