"""What a learner of the race is: the ``Learner`` protocol, the ``Lane`` it runs in, and the
``Entry`` that declares it in the registry (``race/registry``).

A learner is made for one lane -- a course, the caregivers it learns from, the setting -- and
is given what Nico perceives there, never the simulator's state: its own stream of her gaze
events or time steps, or Nico's points for her (``Course.points_of``). The engine
(``race/engine``) asks it to learn up to each checkpoint and then to name the toys of the test
trials' head poses; what it names is all that is scored.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from jattn.config import Config
from jattn.core.streams import RaceStreams
from jattn.race.course import SETTINGS, Course

# How a learner's checkpoints count its experience, and so how it becomes her gaze events and
# her time (``race/experience``): one of Nico's points is one of her gaze events; a passive gaze
# event is one; a reinforcement step is one 10 Hz frame, and the events are those she began.
POINTS, EVENTS, FRAMES = "points", "events", "frames"


class Learner(Protocol):
    """One learner of one lane."""

    events: float  # her gaze events it has learned from so far (counted for FRAMES learners)

    def learn(self, until: int) -> None:
        """Its experience up to ``until`` (in its checkpoints' unit), resuming where it stopped:
        a curve does not depend on where its checkpoints cut it."""

    def name_toys(self, head_poses: np.ndarray) -> np.ndarray:
        """The toy it names for each perceived head pose (N, 3) -> (N,) toy indices, -1 for none."""


@dataclass(frozen=True)
class Lane:
    """Where one learner runs: the course, the caregivers it learns from (``group``, the
    ``index``-th of its ``setting``'s groups) and the config its course was made with."""

    config: Config
    course: Course
    group: list[int]
    setting: str
    index: int

    @property
    def streams(self) -> RaceStreams:
        return self.course.streams


@dataclass(frozen=True)
class Run:
    """A learner raced in one condition: its ``key`` names its curves in the ``learners``
    artifact (``accuracy_<key>_<setting>``), ``options`` go to its factory."""

    key: str
    options: dict[str, Any] = field(default_factory=dict)
    settings: tuple[str, ...] = SETTINGS
    baseline: bool = True  # compared with the active learner in its factors (else a control)


@dataclass(frozen=True)
class Entry:
    """A learner as the registry declares it.

    ``make(lane, parameters, **options)`` builds it for a lane; ``parameters`` is the dataclass
    of its constants (``learners.<name>`` in the config overrides them; ``configure(config)``
    gives those the config sets otherwise); ``unit`` says what its checkpoints count -- the
    config's ``learners.<name>_checkpoints`` and ``<name>_same_checkpoints``, or another
    learner's of the same unit (``checkpoints_of``); ``key`` names its checkpoints in the
    ``learners`` artifact, ``runs`` the conditions it is raced in.
    """

    name: str
    parameters: type
    make: Callable[..., Learner]
    unit: str
    key: str | None = None
    runs: tuple[Run, ...] | None = None
    configure: Callable[[Config], dict[str, Any]] | None = None
    checkpoints_of: str | None = None

    def __post_init__(self) -> None:
        if self.unit not in (POINTS, EVENTS, FRAMES):
            raise ValueError(f"{self.name}: unit must be one of {POINTS}, {EVENTS}, {FRAMES}")

    @property
    def artifact_key(self) -> str:
        return self.key or self.name

    @property
    def raced(self) -> tuple[Run, ...]:
        return self.runs or (Run(self.artifact_key),)
