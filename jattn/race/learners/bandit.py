"""The contextual bandit in the race (``learning/bandit``: LinUCB over the reinforcement learner's
pose cells): the reinforcement learner's 10 Hz sessions with the same caregivers, frame for
frame (``race/learners/reinforcement.FramesRunner``), the same reward, the same perception.

It is given, every frame, her head pose as Nico's tracker reports it while Nico looks at her,
and what is at its fovea (through the reward); its grid spans what the reinforcement learner's
does. It draws nothing of its own (the bound is deterministic).
"""

from __future__ import annotations

from jattn.learning.bandit import BanditInteraction, BanditParameters, LinUcbAgent
from jattn.race.learner import Lane
from jattn.race.learners.reinforcement import FramesRunner, range_directions


def make(lane: Lane, parameters: BanditParameters) -> FramesRunner:
    people = lane.course.people
    agent = LinUcbAgent(parameters, len(people.toys_perceived_m),
                        pose_range_directions=range_directions(people, lane.group))
    return FramesRunner(lane, agent, parameters.environment,
                        lambda stream, rng: BanditInteraction(agent, stream, rng))
