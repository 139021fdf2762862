import numpy as np
import pytest
from scipy.stats import binom

from jattn.learning.gaze_session import Habituation, Interaction, SyntheticCaregiver, run
from jattn.learning.reinforcement import (
    LOOK_AT_HER,
    LOOKING_AT_HER,
    STAY,
    TOY_ACTION_OFFSET,
    GazeFollowingAgent,
    ReinforcementParameters,
)

HEAD = np.array([0.02, -0.22, 1.05])
TOYS = np.array([(-0.25, 0.21, 0.35), (0, 0.21, 0.35), (0.25, 0.21, 0.35),  # LL M RR
                 (-0.125, 0.21, 0.55), (0.125, 0.21, 0.55), (0, 0.21, 0.75)])  # L R B
BUDGET_STEPS = 10_000  # 1000 s at 10 Hz; every one of 20 seeds is >= 95% by 3000 (noiseless, p_valid 1)
TESTS = 300


def _unit(rows):
    return rows / np.linalg.norm(rows, axis=-1, keepdims=True)


AT_TOYS = _unit(TOYS - HEAD)  # her head pointing exactly at each toy


def _agent(seed, **changes):
    return GazeFollowingAgent(ReinforcementParameters(**changes), _unit(TOYS), np.random.default_rng(seed),
                              pose_range_directions=AT_TOYS)


def _trained(seed, stream, steps=BUDGET_STEPS, **changes):
    agent = _agent(1000 + seed, **changes)
    run(agent, stream, steps, np.random.default_rng(seed))
    return agent


def _fresh_test(seed):
    truth = np.random.default_rng(500 + seed).integers(len(TOYS), size=TESTS)
    return AT_TOYS[truth], truth


@pytest.mark.parametrize("algorithm", ["sarsa", "q_learning"])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_noiseless_valid_caregiver_is_followed(seed, algorithm):
    agent = _trained(seed, SyntheticCaregiver(HEAD, TOYS, p_valid=1.0, dwell_time_steps=20),
                     algorithm=algorithm)
    poses, truth = _fresh_test(seed)
    assert np.mean(agent.name_toys(poses) == truth) >= 0.95


def test_an_uninformative_caregiver_leaves_the_agent_at_chance():
    # Her head never moves while she looks at random toys (independent of the random interest).
    fixed = _unit(AT_TOYS.mean(axis=0))
    stream = SyntheticCaregiver(HEAD, TOYS, p_valid=1 / len(TOYS), dwell_time_steps=20, fixed_head_pose=fixed)
    agent = _trained(0, stream)
    low, high = binom.interval(0.99, TESTS, 1 / len(TOYS))  # hits, a 99% band around chance
    poses, truth = _fresh_test(0)
    assert low <= np.sum(agent.name_toys(poses) == truth) <= high
    # The one pose she showed, against the toys she looks at in fresh gaze events.
    assert low <= np.sum(agent.name_toys(np.tile(fixed, (TESTS, 1))) == truth) <= high


class _Spy(GazeFollowingAgent):
    """Records what the agent is given."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.seen, self.learned = [], []

    def state_of(self, head_pose, looking_at):
        self.seen.append((head_pose, looking_at))
        return super().state_of(head_pose, looking_at)

    def learn(self, state, action, reward, next_state, next_action):
        self.learned.append((state, action, reward, next_state, next_action))
        super().learn(state, action, reward, next_state, next_action)


class _Relabelled:
    """The same caregiver with the toy she looks at reported wrongly: only the truth changes."""

    def __init__(self, stream):
        self.stream = stream

    def step(self, rng):
        pose, attended, interesting = self.stream.step(rng)
        return pose, (attended + 3) % len(TOYS), interesting


def test_the_agent_gets_only_its_state_and_reward():
    def spy():
        return _Spy(ReinforcementParameters(), _unit(TOYS), np.random.default_rng(3),
                    pose_range_directions=AT_TOYS)

    agent, relabelled = spy(), spy()
    run(agent, SyntheticCaregiver(HEAD, TOYS, 0.75, 20), 3000, np.random.default_rng(4))
    run(relabelled, _Relabelled(SyntheticCaregiver(HEAD, TOYS, 0.75, 20)), 3000, np.random.default_rng(4))
    np.testing.assert_array_equal(agent.q, relabelled.q)  # the toy she looks at never reaches it
    # Her head pose only while it looks at her (an exact pose of hers), else nothing; what it
    # looks at is its own doing. No toy index of hers, no interest.
    for pose, looking_at in agent.seen:
        if looking_at == LOOKING_AT_HER:
            assert any(np.array_equal(pose, at) for at in AT_TOYS)
        else:
            assert pose is None and 0 <= looking_at < len(TOYS)
    for state, action, reward, next_state, next_action in agent.learned:
        assert all(isinstance(value, int) for value in (state, action, next_state, next_action))
        assert isinstance(reward, float)


class _Scripted(GazeFollowingAgent):
    """Acts from a script and records its rewards (the environment's side under test)."""

    def __init__(self, script):
        super().__init__(ReinforcementParameters(), _unit(TOYS), np.random.default_rng(0),
                         pose_range_directions=AT_TOYS)
        self.script, self.rewards = list(script), []

    def act(self, state):
        return self.script.pop(0) if self.script else STAY

    def learn(self, state, action, reward, next_state, next_action):
        self.rewards.append(reward)


class _ToyTwoIsInteresting:
    def step(self, rng):
        return AT_TOYS[2], 2, 2


def test_habituation_lowers_the_reward_of_a_look_and_recovers_without_it():
    # Look at the interesting toy 30 frames, at her 50, at the toy again.
    toy = TOY_ACTION_OFFSET + 2
    agent = _Scripted([toy] + [STAY] * 29 + [LOOK_AT_HER] + [STAY] * 49 + [toy])
    run(agent, _ToyTwoIsInteresting(), 81, np.random.default_rng(0))
    on_toy, on_her, back = np.array(agent.rewards[:30]), np.array(agent.rewards[30:80]), agent.rewards[80]
    assert on_toy[0] == ReinforcementParameters().reward_interesting_toy  # fresh: the full reward
    assert np.all(np.diff(on_toy) < 0) and np.all(np.diff(on_her) < 0)
    assert on_toy[-1] < back < on_toy[0]  # recovered in part while it looked at her


def test_habituation_rises_and_recovers_exponentially():
    habituation = Habituation(2, rise_time_steps=10, recovery_time_steps=100)
    fresh = [habituation.look(0) for _ in range(50)]
    np.testing.assert_allclose(fresh, 0.9 ** np.arange(50))  # 1 - h after n frames of looking
    level = habituation.levels[0]
    for _ in range(100):
        habituation.look(1)
    assert habituation.levels[0] == pytest.approx(level * 0.99 ** 100)
    habituation.look(-1)  # looking at nothing: all recover
    assert habituation.levels[1] < 1 - 0.9 ** 100


def test_the_same_seed_gives_the_same_q_table():
    stream = SyntheticCaregiver(HEAD, TOYS, 0.75, 20)
    first = _trained(7, stream, steps=2000)
    second = _trained(7, SyntheticCaregiver(HEAD, TOYS, 0.75, 20), steps=2000)
    np.testing.assert_array_equal(first.q, second.q)
    assert first.steps == 2000
    assert not np.array_equal(first.q, _trained(8, SyntheticCaregiver(HEAD, TOYS, 0.75, 20), steps=2000).q)


def test_a_lost_pose_names_no_toy_and_states_are_what_the_module_says():
    agent = _trained(0, SyntheticCaregiver(HEAD, TOYS, 1.0, 20), steps=3000)
    assert agent.name_toy(np.full(3, np.nan)) == -1
    poses = np.vstack([AT_TOYS, np.full((1, 3), np.nan)])
    np.testing.assert_array_equal(agent.name_toys(poses), [agent.name_toy(pose) for pose in poses])
    assert agent.state_of(np.full(3, np.nan), LOOKING_AT_HER) == agent.lost_state
    assert agent.state_of(None, LOOKING_AT_HER) == agent.lost_state
    assert agent.state_of(np.array([0.0, 0.0, 1.0]), LOOKING_AT_HER) == agent.off_grid_state  # away from Nico
    assert agent.state_of(AT_TOYS[0], 4) == agent.state_of(None, 4)  # on a toy she is not seen
    states = [agent.state_of(pose, LOOKING_AT_HER) for pose in AT_TOYS]
    assert len(set(states)) == len(TOYS)  # each toy's pose in its own bin
    np.testing.assert_array_equal(agent.pose_states(AT_TOYS), states)


def test_sarsa_and_q_learning_differ_where_the_next_action_is_not_the_best():
    # From the same table, one update where the next action taken (stay, Q 0) is not the best
    # allowed one (look at toy 0, Q 1): SARSA bootstraps from the action taken, Q-learning from
    # the best.
    updated = {}
    for algorithm in ("sarsa", "q_learning"):
        agent = _agent(0, algorithm=algorithm, learning_rate=0.5, discount=0.8)
        state, next_state = agent.state_of(AT_TOYS[0], LOOKING_AT_HER), agent.state_of(None, 1)
        agent.q[next_state, TOY_ACTION_OFFSET] = 1.0
        agent.learn(state, LOOK_AT_HER, 0.0, next_state, STAY)
        updated[algorithm] = agent.q[state, LOOK_AT_HER]
    assert updated["sarsa"] == 0.0
    assert updated["q_learning"] == pytest.approx(0.5 * 0.8 * 1.0)


def test_the_step_decays_with_the_visits_of_its_pair():
    agent = _agent(0, learning_rate=0.5, rate_decay_visits=2.0, discount=0.0)
    state = agent.state_of(AT_TOYS[0], LOOKING_AT_HER)
    steps = []
    for _ in range(3):
        before = agent.q[state, STAY]
        agent.learn(state, STAY, 1.0, state, STAY)
        steps.append((agent.q[state, STAY] - before) / (1.0 - before))  # the step taken toward 1
    np.testing.assert_allclose(steps, [0.5, 0.5 / 1.5, 0.5 / 2.0])
    assert agent.visits[state, STAY] == 3 and agent.visits.sum() == 3
    with pytest.raises(ValueError, match="rate_decay_visits"):
        ReinforcementParameters(rate_decay_visits=0)


def test_an_interaction_split_in_parts_is_the_interaction_in_one_go():
    tables = []
    for parts in ([700], [100, 250, 350]):
        agent = _agent(3)
        interaction = Interaction(agent, SyntheticCaregiver(HEAD, TOYS, p_valid=0.8, dwell_time_steps=20),
                                  np.random.default_rng(3))
        for steps in parts:
            interaction.advance(steps)
        tables.append(agent.q)
    assert np.array_equal(tables[0], tables[1])
