"""The contextual bandit (learning/bandit.py): its compiled loop is its plain loop bit for bit, it
learns to follow her gaze from the reward alone, and it reads nothing but her head pose's cell."""

import math

import numpy as np
import pytest

from jattn.config import load_config
from jattn.episodes.caregiver_frames import CaregiverFrames
from jattn.learning.bandit import WATCH, BanditInteraction, BanditParameters, LinUcbAgent
from jattn.learning.gaze_session import PlannedStream, SyntheticCaregiver
from jattn.learning.reinforcement import ReinforcementParameters
from tests.conftest import DEFAULT_CONFIG
from tests.episodes.caregivers import EYES_M, people
from tests.learning.table import HEAD_M, TOYS_M, unit


class _OneAtATime:
    """The same caregiver, shown a frame at a time: the plain loop runs."""

    def __init__(self, stream):
        self.stream = stream

    def step(self, rng):
        return self.stream.step(rng)


def _interaction(wrap, config, cast):
    parameters = BanditParameters(exploration=0.3, ridge=0.5)
    ends = np.concatenate([TOYS_M, EYES_M[None]]) - cast.heads_m[0]
    agent = LinUcbAgent(parameters, len(TOYS_M), pose_range_directions=unit(ends))
    stream = CaregiverFrames(config, cast, 0, 0.75, 1.0, np.random.default_rng(6))
    return BanditInteraction(agent, wrap(stream), np.random.default_rng(7)), stream


def test_the_compiled_loop_is_the_plain_loop_bit_for_bit():
    config = load_config(DEFAULT_CONFIG)
    cast = people(config, 1, seed=3)
    compiled, stream = _interaction(lambda stream: stream, config, cast)
    plain, plain_stream = _interaction(_OneAtATime, config, cast)
    assert isinstance(compiled.session.stream, PlannedStream)
    assert not isinstance(plain.session.stream, PlannedStream)
    for steps in (1, 3000, 4095, 2, 6000):  # across her planned blocks
        fast, reference = compiled.advance(steps), plain.advance(steps)
        for key in fast:
            assert fast[key] == reference[key] or math.isnan(fast[key]) and math.isnan(reference[key]), key
    np.testing.assert_array_equal(compiled.agent.pulls, plain.agent.pulls)
    np.testing.assert_array_equal(compiled.agent.rewards, plain.agent.rewards)
    assert compiled.session.habituation.levels == plain.session.habituation.levels
    assert (compiled.cell, compiled.arm, compiled.session.looking_at) == (plain.cell, plain.arm,
                                                                          plain.session.looking_at)
    assert stream.events == plain_stream.events and stream.events > 200
    assert np.count_nonzero(compiled.agent.pulls[:, 1:]) > 50  # the test has teeth: it looked at toys


def test_it_learns_to_follow_a_noiseless_caregiver_from_the_reward_alone():
    environment = ReinforcementParameters(p_valid=1.0)
    agent = LinUcbAgent(BanditParameters(exploration=0.2, environment=environment), len(TOYS_M),
                        pose_range_directions=unit(TOYS_M - HEAD_M))
    caregiver = SyntheticCaregiver(HEAD_M, TOYS_M, 1.0, 20)
    counters = BanditInteraction(agent, caregiver, np.random.default_rng(1)).advance(40_000)
    named = agent.name_toys(caregiver.poses)
    assert np.array_equal(named, np.arange(len(TOYS_M)))  # each of her poses names her toy
    assert counters["share_followed"] > 0.5  # far above chance (1/6) while it learns
    assert agent.name_toys(np.full((1, 3), np.nan)).tolist() == [-1]


def test_an_uninformative_caregiver_teaches_it_nothing_about_her_pose():
    agent = LinUcbAgent(BanditParameters(exploration=0.2), len(TOYS_M),
                        pose_range_directions=unit(TOYS_M - HEAD_M))
    caregiver = SyntheticCaregiver(HEAD_M, TOYS_M, 1.0, 20, fixed_head_pose=unit(TOYS_M[0] - HEAD_M))
    BanditInteraction(agent, caregiver, np.random.default_rng(2)).advance(20_000)
    named = agent.name_toys(unit(TOYS_M - HEAD_M))
    assert np.sum(named == np.arange(len(TOYS_M))) <= 2  # one cell seen: one answer there, chance elsewhere


def test_the_bound_prefers_an_unexplored_arm_and_ties_go_to_watching():
    agent = LinUcbAgent(BanditParameters(exploration=1.0, ridge=1.0), 3,
                        pose_range_directions=unit(TOYS_M - HEAD_M))
    assert agent.choose(0) == WATCH  # all arms unpulled: the lowest
    agent.update(0, WATCH, 0.2)
    assert agent.choose(0) == 1  # the first toy, never pulled, has the larger bound
    with pytest.raises(ValueError, match="ridge"):
        BanditParameters(ridge=0.0)
