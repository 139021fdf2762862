"""The reinforcement learner's compiled frame loop (learning/reinforcement_kernel.py) against the
plain-Python loop it reproduces: the same Q table, visits, counters and draws, bit for bit."""

import functools
import math
import operator
import sys

import numpy as np
import pytest

from jattn.config import load_config
from jattn.episodes.caregiver_frames import CaregiverFrames
from jattn.learning import reinforcement_kernel
from jattn.learning.gaze_session import Interaction, PlannedStream
from jattn.learning.reinforcement import LOOKING_AT_HER, GazeFollowingAgent, ReinforcementParameters
from tests.conftest import DEFAULT_CONFIG
from tests.episodes.caregivers import EYES_M, people
from tests.learning.table import HEAD_M, TOYS_M, unit


class _OneAtATime:
    """The same caregiver, shown a frame at a time: ``Interaction`` runs its plain loop."""

    def __init__(self, stream):
        self.stream = stream

    def step(self, rng):
        return self.stream.step(rng)


def _interaction(algorithm, wrap, config, cast):
    parameters = ReinforcementParameters(algorithm=algorithm, learning_rate=0.05, rate_decay_visits=60.0,
                                         temperature=0.15, discount=0.5)
    ends = np.concatenate([TOYS_M, EYES_M[None]]) - cast.heads_m[0]
    agent = GazeFollowingAgent(parameters, unit(TOYS_M - EYES_M), np.random.default_rng(5),
                               pose_range_directions=unit(ends))
    stream = CaregiverFrames(config, cast, 0, 0.75, 1.0, np.random.default_rng(6))
    return Interaction(agent, wrap(stream), np.random.default_rng(7)), stream


@pytest.mark.parametrize("algorithm", ["sarsa", "q_learning"])
def test_the_compiled_loop_is_the_plain_loop_bit_for_bit(algorithm):
    config = load_config(DEFAULT_CONFIG)
    cast = people(config, 1, seed=3)
    compiled, stream = _interaction(algorithm, lambda stream: stream, config, cast)
    plain, plain_stream = _interaction(algorithm, _OneAtATime, config, cast)
    assert isinstance(compiled.session.stream, PlannedStream)
    assert not isinstance(plain.session.stream, PlannedStream)
    parts = [1, 3000, 4095, 2, 6000]  # across her planned blocks and the agent's blocks of uniforms
    counters = [(compiled.advance(steps), plain.advance(steps)) for steps in parts]
    for fast, reference in counters:
        assert fast.keys() == reference.keys()
        for key in fast:
            assert fast[key] == reference[key] or math.isnan(fast[key]) and math.isnan(reference[key]), key
    np.testing.assert_array_equal(compiled.agent.q, plain.agent.q)
    np.testing.assert_array_equal(compiled.agent.visits, plain.agent.visits)
    assert compiled.agent.steps == plain.agent.steps == sum(parts)
    assert compiled.agent.uniform_block()[1] == plain.agent.uniform_block()[1]
    assert compiled.agent.uniform_block()[0] is not None
    np.testing.assert_array_equal(compiled.agent.uniform_block()[0], plain.agent.uniform_block()[0])
    assert compiled.session.habituation.levels == plain.session.habituation.levels
    assert (compiled.state, compiled.action, compiled.session.looking_at, compiled.session.attended,
            compiled.session.interesting) == (plain.state, plain.action, plain.session.looking_at,
                                              plain.session.attended, plain.session.interesting)
    np.testing.assert_array_equal(compiled.session.pose, plain.session.pose)
    assert stream.events == plain_stream.events and stream.events > 200
    np.testing.assert_array_equal(stream.true_direction, plain_stream.true_direction)
    assert np.count_nonzero(compiled.agent.visits) > 150  # the test has teeth: much was learned


def test_poses_are_binned_as_state_of_bins_them_even_at_a_bins_edge():
    agent = GazeFollowingAgent(ReinforcementParameters(), unit(TOYS_M - EYES_M), np.random.default_rng(0),
                               pose_range_directions=unit(TOYS_M - HEAD_M))
    rng = np.random.default_rng(1)
    # Directions whose yaw and pitch are the grid's edges (and some just off them), as
    # ``state_of`` reads yaw (towards +X from -Z) and pitch (down, +Y).
    yaw = np.radians(agent.yaw_range_deg[0] + agent._yaw_bin_deg * rng.integers(-1, 12, 400))
    pitch = np.radians(agent.pitch_range_deg[0] + agent._pitch_bin_deg * rng.integers(-1, 12, 400))
    yaw[::3] += rng.normal(0, 1e-15, len(yaw[::3]))
    edges = np.stack([np.sin(yaw) * np.cos(pitch), np.sin(pitch), -np.cos(yaw) * np.cos(pitch)], axis=1)
    scattered = unit(rng.normal([0, 0.3, -1], 0.4, (3000, 3)))
    poses = np.concatenate([edges, scattered, np.full((2, 3), np.nan), [[0.0, 0.0, 1.0]]])
    states = agent.states_at_her(poses)
    assert states.tolist() == [agent.state_of(pose, LOOKING_AT_HER) for pose in poses]
    assert {agent.lost_state, agent.off_grid_state} <= set(states.tolist())
    assert len(set(states.tolist())) > 50
    _, near_edge = reinforcement_kernel.states_at_her(
        poses, agent.yaw_range_deg[0], agent._yaw_bin_deg, 10, agent.pitch_range_deg[0], agent._pitch_bin_deg,
        10, agent.off_grid_state, agent.lost_state)
    # The edges' states through the reference, the others' rarely.
    assert near_edge[:len(edges)].mean() > 0.5 and near_edge[len(edges):].mean() < 0.01


def _compensated_sum(values):
    """Python's ``sum`` of floats from 3.12 on (Neumaier's compensated sum)."""
    total = compensation = 0.0
    for value in values:
        step = total + value
        compensation += (total - step) + value if abs(total) >= abs(value) else (value - step) + total
        total = step
    return total + compensation if compensation and math.isfinite(compensation) else total


def _act(q_row, repeat, temperature, uniform, total_of):
    """``GazeFollowingAgent.act`` with the total summed by ``total_of``."""
    values = q_row.tolist()
    values[repeat] = -math.inf
    weights = [math.exp((value - max(values)) / temperature) for value in values]
    threshold, cumulative = uniform * total_of(weights), 0.0
    for action, weight in enumerate(weights):
        cumulative += weight
        if threshold < cumulative:
            return action
    return max(action for action, weight in enumerate(weights) if weight > 0)


def test_the_softmax_is_acts_with_the_total_summed_as_pythons_sum_sums():
    assert (sys.version_info >= (3, 12)) == reinforcement_kernel.COMPENSATED_SUM
    agent = GazeFollowingAgent(ReinforcementParameters(temperature=0.2), unit(TOYS_M - EYES_M),
                               np.random.default_rng(0), pose_range_directions=unit(TOYS_M - HEAD_M))
    rng = np.random.default_rng(2)
    agent.q[:] = rng.normal(0, 1, agent.q.shape) * rng.choice([1e-3, 1.0, 30.0], agent.q.shape)
    # Uniforms a few ulps under 1 too: there the total's last bits decide between the last action and
    # the fallback.
    uniforms = np.concatenate([rng.random(3000), 1 - rng.integers(1, 4, 1000) * 2.0**-53])
    agent._uniforms, agent._next_uniform = uniforms, 0
    weights, sums_decided = np.empty(agent.actions), 0
    for uniform in uniforms:
        state = int(rng.integers(agent.states))
        row, repeat = agent.q[state], int(agent.repeat_actions[state])
        expected = agent.act(state)
        assert reinforcement_kernel._softmax_action(row, repeat, 0.2, uniform, weights,
                                                    reinforcement_kernel.COMPENSATED_SUM) == expected
        actions = []
        for compensated, total_of in ((False, lambda weights: functools.reduce(operator.add, weights, 0.0)),
                                      (True, _compensated_sum)):
            actions.append(_act(row, repeat, 0.2, uniform, total_of))
            fast = reinforcement_kernel._softmax_action(row, repeat, 0.2, uniform, weights, compensated)
            assert fast == actions[-1]
        sums_decided += actions[0] != actions[1]
    assert sums_decided > 0  # the test has teeth: the two sums pick differently somewhere
