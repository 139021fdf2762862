"""The learners' race on a synthetic world: what the learners receive, and streams that do not
depend on checkpoints or budgets."""

import dataclasses

import numpy as np
import pytest

from jattn.config import SubjectConfig, load_config
from jattn.episodes.learner_world import People
from jattn.evaluation import learner_race as race
from jattn.evaluation.experience import SETTINGS
from jattn.learning import passive, reinforcement
from tests.conftest import CI_CONFIG

TOYS_M = np.array([(-0.25, 0.21, 0.35), (0, 0.21, 0.35), (0.25, 0.21, 0.35),
                   (-0.125, 0.21, 0.55), (0.125, 0.21, 0.55), (0, 0.21, 0.75)])
# Where the fake perception's head poses point from: a fixed point, not her seat, so that
# moving her seat leaves what Nico perceives unchanged.
FROM_M = np.array([0.0, -0.2, 1.0])


def _unit(rows):
    return rows / np.linalg.norm(rows, axis=-1, keepdims=True)


def _fake_rest_poses(people, subject, toys_m, rng, noise):
    perceived = _unit(toys_m - FROM_M + rng.normal(0, 0.005, toys_m.shape))
    return perceived, perceived


class _FakeFrames:
    """Her frames as Nico perceives them, from the fixed point: 20 frames per gaze event."""

    def __init__(self, config, people, subject, p_valid, pause_s, noise):
        self.toys_m, self.noise, self.events, self._left = people.toys_true_m, noise, 0, 0
        self.interesting = self.attended = -1

    def step(self, rng):
        if self._left == 0:
            self.events, self._left = self.events + 1, 20
            self.interesting = self.attended = int(rng.integers(len(self.toys_m)))
        self._left -= 1
        pose = _unit(self.toys_m[self.attended] - FROM_M + self.noise.normal(0, 0.005, 3))
        return pose, self.attended, self.interesting


@pytest.fixture
def fake_perception(monkeypatch):
    monkeypatch.setattr(race, "rest_poses", _fake_rest_poses)
    monkeypatch.setattr(race, "CaregiverFrames", _FakeFrames)


def _config(**learners):
    config = load_config(CI_CONFIG)
    return dataclasses.replace(config, learners=dataclasses.replace(config.learners, **learners))


def _world(seat_shift_m=0.0, face_shift_m=0.0, seed=3) -> race.World:
    rng = np.random.default_rng(seed)
    heads = np.array([[-0.05, -0.2, 1.0], [0.05, -0.2, 1.0]]) + seat_shift_m
    faces = np.array([[-0.05, -0.2, 1.0], [0.05, -0.2, 1.0]]) + face_shift_m
    subject = SubjectConfig("M", 1.0, 0.2, 0.8, 1.5)
    people = People([subject, subject], heads, heads + [0, 0.3, -1.0], [], TOYS_M,
                    TOYS_M + 0.005, np.array([0.0, 0.0, 0.05]), faces_m=faces,
                    stereo_error_sd_m=np.full(3, 0.004))
    toys = rng.integers(len(TOYS_M), size=40)
    who = np.arange(40) % 2
    test_toys = rng.integers(len(TOYS_M), size=20)
    return race.World(seed, people, who, _fake_rest_poses(None, 0, TOYS_M[toys], rng, None)[0],
                      TOYS_M[toys] + 0.005, 10.6, np.arange(20) % 2, test_toys,
                      _fake_rest_poses(None, 0, TOYS_M[test_toys], rng, None)[0])


def _everything(config, world):
    chosen = race.parameters(config)
    out = {}
    for setting in SETTINGS:
        out[f"active_{setting}"] = race.active_curve(config, world, chosen.active, setting)
        out[f"passive_{setting}"] = race.passive_curve(config, world, chosen.passive, "moving", setting)
        out[f"rl_{setting}"] = race.reinforcement_curve(config, world, chosen.reinforcement, setting)
    out["passive_fixed"] = race.passive_curve(config, world, chosen.passive, "fixed", "mixed")
    out["control"] = race.control_curves(config, world, chosen)
    return out


def test_moving_her_true_seat_while_nico_perceives_the_same_leaves_every_learner_unchanged(fake_perception):
    config = _config(passive_checkpoints=(200, 600), reinforcement_checkpoints=(300, 1500),
                     reinforcement_same_checkpoints=(300, 800))
    here = _everything(config, _world())
    assert here == _everything(config, _world(seat_shift_m=np.array([0.08, 0.03, -0.05])))
    # The test has teeth: moving where Nico found her face changes what the learners receive.
    assert here != _everything(config, _world(face_shift_m=np.array([0.08, 0.03, -0.05])))


class _Recording:
    """Wraps a learner class to keep every instance made."""

    def __init__(self, cls):
        self.cls, self.made = cls, []

    def __call__(self, *args, **kwargs):
        self.made.append(self.cls(*args, **kwargs))
        return self.made[-1]


def test_the_reinforcement_stream_does_not_depend_on_the_checkpoints(fake_perception, monkeypatch):
    tables = []
    for steps in ((2500,), (300, 1000, 2500)):
        recording = _Recording(reinforcement.GazeFollowingAgent)
        monkeypatch.setattr(race, "GazeFollowingAgent", recording)
        config = _config(reinforcement_checkpoints=steps, rl_session_steps=700)
        accuracy, events = race.reinforcement_curve(config, _world(), race.parameters(config).reinforcement,
                                                    "mixed")
        tables.append((recording.made[0].q.copy(), accuracy[-1], events[-1]))
    assert np.array_equal(tables[0][0], tables[1][0]) and tables[0][1:] == tables[1][1:]


def test_the_passive_stream_does_not_depend_on_the_checkpoints(fake_perception, monkeypatch):
    weights = []
    for steps in ((1200,), (100, 700, 1200)):
        recording = _Recording(passive.PassiveLearner)
        monkeypatch.setattr(race, "PassiveLearner", recording)
        config = _config(passive_checkpoints=steps)
        race.passive_curve(config, _world(), race.parameters(config).passive, "moving", "mixed")
        weights.append(recording.made[0].weights())
    for name, value in weights[0].items():
        assert np.array_equal(value, weights[1][name]), name


def test_the_test_is_drawn_apart_from_the_active_learners_points(fake_perception, monkeypatch):
    # Nico's points come from the generator build_world gives for them (as many draws as
    # points): a larger active budget must leave the test trials as they were.
    people = _world().people

    def calibrate(config, subjects, noise, reach_model, points, rng, camera_seed):
        poses = _unit(rng.normal(size=(points, 3)))
        return people, [(k % 2, poses[k], TOYS_M[k % len(TOYS_M)]) for k in range(points)], 10.6

    monkeypatch.setattr(race, "calibrate_people", calibrate)
    monkeypatch.setattr(race, "people_of", lambda config, seed: people.subjects)
    small, large = (race.build_world(_config(active_checkpoints=(budget,), active_same_checkpoints=(2,)), 5, {})
                    for budget in (4, 12))
    assert len(small.point_head_poses) == 4 and len(large.point_head_poses) == 12
    np.testing.assert_array_equal(small.point_head_poses, large.point_head_poses[:4])
    np.testing.assert_array_equal(small.test_toys, large.test_toys)
    np.testing.assert_array_equal(small.test_poses, large.test_poses)
