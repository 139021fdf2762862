"""Nico's world as Gymnasium environments (docs/envs.md): Gymnasium's own checker, the same
trajectory for the same seed, the truth kept out of the observation, and one course with the
learner race and ``jattn active``."""

import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import jattn.envs  # noqa: F401  (registers the environments)
from jattn.artifacts.kinds import REACH_MODEL
from jattn.config import load_config
from jattn.core.streams import ActiveStreams, RaceStreams
from jattn.envs.gaze_following import GazeFollowingEnv
from jattn.envs.point_and_read import PointAndReadEnv
from jattn.learning.bandit import LinUcbAgent
from jattn.learning.reinforcement import LOOKING_AT_HER, GazeFollowingAgent
from jattn.race import registry
from jattn.race.engine import race
from jattn.race.learners.reinforcement import range_directions
from tests.conftest import CI_CONFIG

# The race's course at its smallest: one caregiver drawn, few calibration frames, few points.
SMALL = ("learners.caregivers=1", "collect.calibration_frames=40", "learners.active_checkpoints=[2]",
         "learners.active_same_checkpoints=[2]", "learners.test_trials_per_subject=10")


def _gaze(run_dir, *overrides, **kwargs):
    return GazeFollowingEnv(str(CI_CONFIG), overrides=(*SMALL, *overrides), reach_model=run_dir, **kwargs)


def _trajectory(env, seed, steps, actions_seed=5):
    """(observations, rewards) of ``steps`` random actions from a seeded reset."""
    rng = np.random.default_rng(actions_seed)
    observation, _ = env.reset(seed=seed)
    seen, rewards = [observation], []
    for _ in range(steps):
        observation, reward, _, truncated, _ = env.step(int(rng.integers(env.action_space.n)))
        seen.append(observation)
        rewards.append(reward)
        if truncated:
            seen.append(env.reset()[0])
    return seen, rewards


def _same(first, second):
    assert len(first) == len(second)
    for a, b in zip(first, second, strict=True):
        assert a.keys() == b.keys()
        for key in a:
            np.testing.assert_array_equal(a[key], b[key])


def _checked(env_id, **kwargs):
    """Gymnasium's checker on the env as ``gymnasium.make`` makes it, its warnings as failures
    (one says, for instance, that the same seed and actions gave other observations)."""
    env = gymnasium.make(env_id, render_mode="rgb_array", **kwargs)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped, skip_render_check=False)
    env.reset(seed=0)
    env.step(1)
    picture = env.render()
    assert picture.dtype == np.uint8 and picture.ndim == 3 and picture.shape[2] == 3
    env.close()


@pytest.mark.parametrize("perception", ["statistical", "rendered"])
def test_gymnasium_s_checker_passes_on_gaze_following(run_dir, perception):
    _checked("jattn/GazeFollowing-v0", config=str(CI_CONFIG), overrides=SMALL, reach_model=run_dir,
             perception=perception, session_steps=30)


@pytest.mark.parametrize("perception", ["statistical", "rendered"])
def test_gymnasium_s_checker_passes_on_point_and_read(run_dir, perception):
    _checked("jattn/PointAndRead-v0", config=str(CI_CONFIG), reach_model=run_dir, perception=perception,
             budget=3, overrides=("collect.calibration_frames=40",))


def test_made_by_id_with_no_import_but_the_id(run_dir):
    env = gymnasium.make("jattn.envs:jattn/GazeFollowing-v0", config=str(CI_CONFIG), overrides=SMALL,
                         reach_model=run_dir)
    assert isinstance(env.unwrapped, GazeFollowingEnv)
    env.close()


def test_the_same_seed_gives_the_same_trajectory_bit_for_bit(run_dir):
    first, second = _gaze(run_dir, session_steps=200), _gaze(run_dir, session_steps=200)
    seen_a, rewards_a = _trajectory(first, 3, 450)
    seen_b, rewards_b = _trajectory(second, 3, 450)
    _same(seen_a, seen_b)
    assert rewards_a == rewards_b
    other, _ = _trajectory(first, 4, 450)
    assert any(not np.array_equal(a["head_pose"], b["head_pose"]) for a, b in zip(seen_a, other, strict=True))


def test_her_true_target_is_in_info_and_never_in_the_observation(run_dir):
    """Her true toys changed while what Nico perceives stays: the observations do not change."""
    plain, swapped = _gaze(run_dir), _gaze(run_dir)
    _, info = plain.reset(seed=2)
    swapped.reset(seed=2)
    assert {"attended", "interesting", "true_head_direction"} <= set(info)
    stream = swapped.unwrapped.stream
    step = stream.step
    toys = swapped.unwrapped.toys

    def relabelled(rng):  # the same perceived pose, other true toys
        pose, attended, interesting = step(rng)
        return pose, (attended + 1) % toys if attended >= 0 else -1, (interesting + 1) % toys

    stream.step = relabelled
    rng = np.random.default_rng(0)
    differs = 0
    for _ in range(300):
        action = int(rng.integers(toys + 1))
        seen_a, _, _, _, info_a = plain.step(action)
        seen_b, _, _, _, info_b = swapped.step(action)
        _same([seen_a], [seen_b])
        differs += info_a["interesting"] != info_b["interesting"]
        assert set(seen_a) == {"fovea", "head_pose", "head_tracked"}
    assert differs == 300


def test_the_race_s_reinforcement_learner_through_the_env_gives_compare_learners_curve(run_dir):
    config = load_config(CI_CONFIG, overrides=list(SMALL))
    env = GazeFollowingEnv(config, reach_model=run_dir)
    seed, params = 0, registry.chosen(config)["reinforcement"]
    env.reset(seed=seed)
    course = env.course
    expected = race(registry.entry("reinforcement"), config, course, params, "mixed").accuracy
    group = list(range(len(course.people.subjects)))
    agent = GazeFollowingAgent(params, course.people.toy_directions(),
                               RaceStreams(seed).reinforcement_agent("mixed", group[0]),
                               pose_range_directions=range_directions(course.people, group))
    curve, steps = [], 0
    observation, _ = env.reset(seed=seed)
    for checkpoint in config.learners.reinforcement_checkpoints:
        while steps < checkpoint:
            if steps and steps % config.learners.reinforcement_session_steps == 0:
                observation, _ = env.reset()
            state = _state(agent, observation)
            if steps % config.learners.reinforcement_session_steps == 0:
                action = agent.act(state)
            looking_at = observation["fovea"] - 1
            target = agent.target_of(action, looking_at)
            observation, reward, _, _, _ = env.step(0 if target == LOOKING_AT_HER else target + 1)
            next_state = _state(agent, observation)
            next_action = agent.act(next_state)
            agent.learn(state, action, reward, next_state, next_action)
            action = next_action
            steps += 1
        named = agent.name_toys(course.test_poses_of(group))
        curve.append(course.score([named], [group]))
    assert curve == expected
    assert steps > config.learners.reinforcement_session_steps, "the test must cross a session"


def test_the_contextual_bandit_through_the_env_gives_compare_learners_curve(run_dir):
    """docs/envs.md's example: LinUCB driven through the env is the race's bandit, bit for bit."""
    config = load_config(CI_CONFIG, overrides=list(SMALL))
    env = GazeFollowingEnv(config, reach_model=run_dir)
    seed, params = 0, registry.chosen(config)["bandit"]
    env.reset(seed=seed)
    course = env.course
    expected = race(registry.entry("bandit"), config, course, params, "mixed").accuracy
    group = list(range(len(course.people.subjects)))
    agent = LinUcbAgent(params, len(course.people.toys_perceived_m),
                        pose_range_directions=range_directions(course.people, group))
    curve, steps = [], 0
    for checkpoint in config.learners.reinforcement_checkpoints:
        while steps < checkpoint:
            if steps % config.learners.reinforcement_session_steps == 0:
                observation, _ = env.reset(seed=seed if steps == 0 else None)
                cell = agent.grid.cell_of(_pose(observation))
                arm = agent.choose(cell)
            at_her = observation["fovea"] == 0
            observation, reward, _, _, _ = env.step(arm if at_her else 0)  # arm k+1 is toy k: the action
            if at_her:
                agent.update(cell, arm, reward)
            if observation["fovea"] == 0:
                cell = agent.grid.cell_of(_pose(observation))
                arm = agent.choose(cell)
            steps += 1
        curve.append(course.score([agent.name_toys(course.test_poses_of(group))], [group]))
    assert curve == expected
    assert np.count_nonzero(agent.pulls[:, 1:]) > 5


def _pose(observation):
    return observation["head_pose"] if observation["head_tracked"] else np.full(3, np.nan)


def _state(agent, observation):
    looking_at = observation["fovea"] - 1
    pose = observation["head_pose"] if observation["head_tracked"] else np.full(3, np.nan)
    return agent.state_of(pose if looking_at == LOOKING_AT_HER else None, looking_at)


def test_uniform_choice_through_point_and_read_gives_jattn_active_s_samples(run_dir):
    from jattn.episodes.visits import visit_people
    from jattn.learning.toy_choice import collect
    from jattn.stages import active

    overrides = ["active.policies=[uniform]", "active.budget=4", "active.checkpoints=[2, 4]",
                 "collect.calibration_frames=40"]
    config = load_config(CI_CONFIG, overrides=overrides)
    reach_model = REACH_MODEL.load(run_dir).arrays
    seed, expected = 0, []

    def visit(robot, audience, table, tracker):
        run, _ = active._collect(config, seed, "uniform", robot, audience, table, tracker)
        expected.append((run.network.head_poses, run.network.targets_m))

    streams = ActiveStreams(seed)
    visit_people(config, list(config.caregiver.subjects.values()), streams.calibration(), reach_model, visit,
                 streams.camera)
    env = PointAndReadEnv(config, reach_model=run_dir)
    for index, (poses, targets_m) in enumerate(expected):
        env.reset(seed=seed) if index == 0 else env.reset()

        def point(toy):
            observation, _, _, _, _ = env.step(toy)
            pose = observation["head_pose"] if observation["head_tracked"] else np.full(3, np.nan)
            return pose, observation["toy_m"]

        got = collect(point, "uniform", "estimate", config.active.budget, config.collect.choice,
                      env.visits.table.perceived_m, streams.choice("uniform", index),
                      through_budget=True)
        np.testing.assert_array_equal(got.network.head_poses, poses)
        np.testing.assert_array_equal(got.network.targets_m, targets_m)
    assert len(expected) == len(config.caregiver.subjects) >= 2
    env.close()


def test_a_vector_env_of_two_gives_two_single_envs_trajectories(run_dir):
    kwargs = {"config": str(CI_CONFIG), "overrides": SMALL, "reach_model": str(run_dir), "session_steps": 100}
    vector = gymnasium.make_vec("jattn/GazeFollowing-v0", num_envs=2, vectorization_mode="async",
                                vector_kwargs={"context": "spawn"}, **kwargs)
    rng = np.random.default_rng(1)
    actions = rng.integers(vector.single_action_space.n, size=(60, 2))
    observations, _ = vector.reset(seed=[10, 11])
    got = [observations]
    rewards = []
    for row in actions:
        observations, reward, _, _, _ = vector.step(row)
        got.append(observations)
        rewards.append(reward)
    vector.close()
    for k, seed in enumerate((10, 11)):
        single = GazeFollowingEnv(**kwargs)
        alone = [single.reset(seed=seed)[0]]
        alone_rewards = []
        for row in actions:
            observation, reward, _, _, _ = single.step(int(row[k]))
            alone.append(observation)
            alone_rewards.append(reward)
        _same([{key: value[k] for key, value in o.items()} for o in got], alone)
        assert [r[k] for r in rewards] == alone_rewards


@pytest.mark.parametrize(("kwargs", "expect"), [
    ({"toys": 9}, "toys=9: the world has"),
    ({"toys": 1}, "toys=1"),
    ({"session_steps": -3}, "session_steps=-3"),
    ({"people": "crowd"}, "people='crowd'"),
    ({"people": "population:0"}, "people='population:0'"),
    ({"perception": "imagined"}, "perception='imagined'"),
    ({"setting": "alone"}, "setting='alone'"),
    ({"render_mode": "human"}, "render_mode='human'"),
    ({"reward_face": -1e999}, "reward_face"),
    ({"pause_s": -1.0}, "pause_s=-1.0"),
    ({"reach_model": "nowhere"}, "nowhere/reach_model.npz not found"),
    ({"config": "missing.yaml"}, "missing.yaml not found"),
])
def test_bad_arguments_are_one_sentence_before_anything_renders(run_dir, kwargs, expect, monkeypatch):
    import jattn.world.scene as scene

    monkeypatch.setattr(scene.Scene, "__init__", lambda *a, **k: pytest.fail("rendered before refusing"))
    arguments = {"config": str(CI_CONFIG), "reach_model": run_dir, **kwargs}
    with pytest.raises(ValueError) as raised:
        GazeFollowingEnv(**arguments)
    message = str(raised.value)
    assert expect in message and "\n" not in message, message
    if set(kwargs) <= {"toys", "people", "perception", "render_mode", "reach_model", "config"}:
        with pytest.raises(ValueError, match=expect.replace("(", r"\(")):
            PointAndReadEnv(**arguments)
