"""The reinforcement learner in the race (``learning/reinforcement``, after Triesch et al. 2006):
10 Hz time steps with one of its caregivers at a time (``episodes/caregiver_frames``), the next
after every ``learners.reinforcement_session_steps``; a step that decays with visits.

It is given, every frame, her head pose as Nico's tracker reports it while Nico looks at her,
and what is at its fovea (through the reward); its state grid spans the directions from where
Nico found her face to the toys of its survey and to its own eyes.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from jattn.episodes.caregiver_frames import CaregiverFrames
from jattn.episodes.people import People
from jattn.learning.gaze_session import Interaction
from jattn.learning.reinforcement import GazeFollowingAgent, ReinforcementParameters
from jattn.race.learner import Lane


def range_directions(people: People, group: list[int]) -> np.ndarray:
    """The directions her head can face as Nico perceives them: from where it found her face to
    each toy of its survey and to its own eyes -- the span of the reinforcement learner's grid."""
    ends = np.concatenate([people.toys_perceived_m, people.eyes_centre_m[None]])
    offsets = (ends[None] - people.found_faces_m()[group][:, None]).reshape(-1, 3)
    return offsets / np.linalg.norm(offsets, axis=1, keepdims=True)


class FramesRunner:
    """A 10 Hz learner of one lane and its sessions, each with the next of its caregivers in turn:
    ``interact(stream, caregiver_rng)`` starts a session for its agent (``agent``, whose
    ``name_toys`` answers); ``environment``: her frames' constants (``p_valid``). Every such
    learner of a seed meets the same caregivers frame for frame (the same session streams)."""

    def __init__(self, lane: Lane, agent, environment: ReinforcementParameters,
                 interact: Callable[[CaregiverFrames, np.random.Generator], Any]):
        self.lane, self.agent, self.environment, self.interact = lane, agent, environment, interact
        self.sessions: list[tuple[CaregiverFrames, Any]] = []  # one per session so far
        self.steps = 0

    @property
    def events(self) -> int:
        """Her gaze events begun so far, over its sessions."""
        return sum(stream.events for stream, _ in self.sessions)

    def learn(self, until: int) -> None:
        lane, settings = self.lane, self.lane.config.learners
        steps = self.steps
        while steps < until:
            session, into = divmod(steps, settings.reinforcement_session_steps)
            if into == 0:
                subject = lane.group[session % len(lane.group)]
                caregiver, tracker = lane.streams.reinforcement_session(lane.setting, lane.group[0], session)
                stream = CaregiverFrames(lane.config, lane.course.people, subject, self.environment.p_valid,
                                         settings.reinforcement_pause_s, tracker)
                self.sessions.append((stream, self.interact(stream, caregiver)))
            advance = min(until - steps, settings.reinforcement_session_steps - into)
            self.sessions[-1][1].advance(advance)
            steps += advance
        self.steps = max(self.steps, until)

    def name_toys(self, head_poses: np.ndarray) -> np.ndarray:
        return self.agent.name_toys(head_poses)


def make(lane: Lane, parameters: ReinforcementParameters) -> FramesRunner:
    people = lane.course.people
    agent = GazeFollowingAgent(parameters, people.toy_directions(),
                               lane.streams.reinforcement_agent(lane.setting, lane.group[0]),
                               pose_range_directions=range_directions(people, lane.group))
    return FramesRunner(lane, agent, parameters, lambda stream, rng: Interaction(agent, stream, rng))
