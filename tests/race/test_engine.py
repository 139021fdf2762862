"""The learners' race on a synthetic course: what the learners receive, streams that do not depend
on checkpoints or budgets, and a learner added to the registry racing like the others."""

import dataclasses

import numpy as np
import pytest

from jattn.config import SubjectConfig, load_config
from jattn.episodes.people import People
from jattn.learning import passive, reinforcement
from jattn.race import course as courses
from jattn.race import registry
from jattn.race.control import control_curves
from jattn.race.course import Course
from jattn.race.engine import race
from jattn.race.learners import passive as passive_runner
from jattn.race.learners import reinforcement as reinforcement_runner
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
    monkeypatch.setattr(passive_runner, "rest_poses", _fake_rest_poses)
    monkeypatch.setattr(courses, "rest_poses", _fake_rest_poses)
    monkeypatch.setattr(reinforcement_runner, "CaregiverFrames", _FakeFrames)


def _config(**learners):
    config = load_config(CI_CONFIG)
    return dataclasses.replace(config, learners=dataclasses.replace(config.learners, **learners))


def _course(seat_shift_m=0.0, face_shift_m=0.0, seed=3) -> Course:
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
    hers = rng.integers(len(TOYS_M), size=40)  # the control's labels: toys she chose
    return Course(seed, people, who, _fake_rest_poses(None, 0, TOYS_M[toys], rng, None)[0],
                      TOYS_M[toys] + 0.005, 10.6, np.arange(20) % 2, test_toys,
                      _fake_rest_poses(None, 0, TOYS_M[test_toys], rng, None)[0],
                      _fake_rest_poses(None, 0, TOYS_M[hers], rng, None)[0], TOYS_M[hers] + 0.005)


def _everything(config, course):
    chosen = registry.chosen(config)
    out = {}
    for item, run in registry.runs():
        for setting in run.settings:
            out[f"{run.key}_{setting}"] = race(item, config, course, chosen[item.name], setting, run)
    out["control"] = control_curves(config, course, chosen, out["active_mixed"].accuracy)
    return out


def test_moving_her_true_seat_while_nico_perceives_the_same_leaves_every_learner_unchanged(fake_perception):
    config = _config(passive_checkpoints=(200, 600), reinforcement_checkpoints=(300, 1500),
                     reinforcement_same_checkpoints=(300, 800))
    here = _everything(config, _course())
    assert here == _everything(config, _course(seat_shift_m=np.array([0.08, 0.03, -0.05])))
    # The test has teeth: moving where Nico found her face changes what the learners receive.
    assert here != _everything(config, _course(face_shift_m=np.array([0.08, 0.03, -0.05])))


# What the simulator knows of her and the table, and Nico does not: her seat, where her head
# rests facing Nico, the toys where they are, her sway. Only the world's side reads them.
TRUTH = ("heads_m", "eyes_m", "toys_true_m", "caregiver")
_WORLD_SIDE = [0]  # > 0 while the world draws what Nico perceives


@dataclasses.dataclass(frozen=True)
class _Guarded(People):
    """People whose truth raises when read from anywhere but the world's side."""

    def __getattribute__(self, name):
        if name in TRUTH and not _WORLD_SIDE[0]:
            raise AssertionError(f"a learner read people.{name}: the simulator's truth")
        return super().__getattribute__(name)


def _world_side(function):
    def drawn(*args, **kwargs):
        _WORLD_SIDE[0] += 1
        try:
            return function(*args, **kwargs)
        finally:
            _WORLD_SIDE[0] -= 1
    return drawn


class _WorldFrames(_FakeFrames):
    """Her frames, drawn on the world's side; ``relabel`` permutes the toy her head is on (the
    truth the counters read), which changes nothing Nico perceives."""

    relabel = None

    def __init__(self, *args):
        _world_side(super().__init__)(*args)

    def step(self, rng):
        pose, attended, interesting = _world_side(super().step)(rng)
        return pose, attended if self.relabel is None else int(self.relabel[attended]), interesting


def test_no_learner_reads_the_truth_and_relabelling_it_changes_no_curve(fake_perception, monkeypatch):
    config = _config(passive_checkpoints=(200, 600), reinforcement_checkpoints=(300, 1500),
                     reinforcement_same_checkpoints=(300, 800))
    monkeypatch.setattr(reinforcement_runner, "CaregiverFrames", _WorldFrames)
    here = _everything(config, _course())
    course = _course()
    fields = {field.name: getattr(course.people, field.name) for field in dataclasses.fields(People)}
    guarded = dataclasses.replace(course, people=_Guarded(**fields))
    monkeypatch.setattr(passive_runner, "event_block", _world_side(passive_runner.event_block))
    assert _everything(config, guarded) == here  # every learner, both settings, the control
    monkeypatch.setattr(_WorldFrames, "relabel", np.array([3, 0, 5, 1, 4, 2]))
    assert _everything(config, guarded) == here
    with pytest.raises(AssertionError, match="toys_true_m"):  # the guard has teeth
        _ = guarded.people.toys_true_m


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
        monkeypatch.setattr(reinforcement_runner, "GazeFollowingAgent", recording)
        config = _config(reinforcement_checkpoints=steps, reinforcement_session_steps=700)
        item = registry.entry("reinforcement")
        curve = race(item, config, _course(), registry.chosen(config)[item.name], "mixed")
        tables.append((recording.made[0].q.copy(), curve.accuracy[-1], curve.events[-1]))
    assert np.array_equal(tables[0][0], tables[1][0]) and tables[0][1:] == tables[1][1:]


def test_the_passive_stream_does_not_depend_on_the_checkpoints(fake_perception, monkeypatch):
    weights = []
    for steps in ((1200,), (100, 700, 1200)):
        recording = _Recording(passive.PassiveLearner)
        monkeypatch.setattr(passive_runner, "PassiveLearner", recording)
        config = _config(passive_checkpoints=steps)
        race(registry.entry("passive"), config, _course(), registry.chosen(config)["passive"], "mixed")
        weights.append(recording.made[0].weights())
    for name, value in weights[0].items():
        assert np.array_equal(value, weights[1][name]), name


def test_the_test_is_drawn_apart_from_the_active_learners_points(fake_perception, monkeypatch):
    # Nico's points come from the stream the course gives them (as many draws as points): a
    # larger active budget must leave the test trials as they were.
    people = _course().people

    def calibrate(config, subjects, noise, reach_model, points, rng, camera_seed, her_choices):
        poses = _unit(rng.normal(size=(points, 3)))
        samples = [(k % 2, poses[k], TOYS_M[k % len(TOYS_M)]) for k in range(points)]
        return people, samples, 10.6, samples

    monkeypatch.setattr(courses, "calibrate_people", calibrate)
    monkeypatch.setattr(courses, "people_of", lambda config, seed: people.subjects)
    small, large = (courses.build(_config(active_checkpoints=(budget,), active_same_checkpoints=(2,)), 5, {})
                    for budget in (4, 12))
    assert len(small.point_head_poses) == 4 and len(large.point_head_poses) == 12
    np.testing.assert_array_equal(small.point_head_poses, large.point_head_poses[:4])
    np.testing.assert_array_equal(small.test_toys, large.test_toys)
    np.testing.assert_array_equal(small.test_poses, large.test_poses)


@dataclasses.dataclass(frozen=True)
class _NoParameters:
    """The trivial learner has no constants."""


class _FirstToy:
    """A trivial learner: names the first toy for every head pose it can read, and counts what it
    was given."""

    def __init__(self, lane, parameters):
        self.lane, self.given, self.events = lane, [], 0

    def learn(self, until):
        self.given.append(until)
        self.events = until

    def name_toys(self, head_poses):
        return np.where(np.all(np.isfinite(head_poses), axis=1), 0, -1)


def test_a_learner_added_to_the_registry_races_and_enters_the_artifact(fake_perception, monkeypatch):
    """One entry added to the registry: the race makes it per lane, gives it its checkpoints in
    order, scores what it names on the course's test, and compare-learners' curves and metrics
    name it by its key."""
    from jattn.race.learner import EVENTS, Entry
    from jattn.stages import compare_learners

    made = []

    def make(lane, parameters):
        made.append(_FirstToy(lane, parameters))
        return made[-1]

    added = Entry("first_toy", _NoParameters, make, EVENTS, checkpoints_of="passive")
    monkeypatch.setattr(registry, "LEARNERS", (*registry.LEARNERS, added))
    config = _config(passive_checkpoints=(200, 600), passive_same_checkpoints=(100, 300),
                     reinforcement_checkpoints=(300, 900), reinforcement_same_checkpoints=(300, 600))
    course = _course()
    curves, seconds = compare_learners.race_course(config, course)
    share = float(np.mean(course.test_toys == 0))  # its every answer is toy 0: right where hers is
    assert curves["accuracy_first_toy_mixed"] == [share, share]
    assert curves["accuracy_first_toy_same"] == [share, share]
    assert [learner.given for learner in made] == [[100, 300], [100, 300], [200, 600]]  # same x2, then mixed
    assert [learner.lane.group for learner in made] == [[0], [1], [0, 1]]
    assert "first_toy" in seconds
    steps = {f"checkpoints_{item.artifact_key}_{setting}": np.array(registry.checkpoints(config, item, setting))
             for item in registry.LEARNERS for setting in ("same", "mixed")}
    arrays = {"seeds": np.array([3]), **{key: np.array([value]) for key, value in curves.items()}, **steps}
    metrics = compare_learners._metrics(arrays, dataclasses.replace(config, learners=dataclasses.replace(
        config.learners, levels=(0.5,))))
    assert metrics["final_accuracy_first_toy_mixed"]["mean"] == share
    assert "factor_events_50_first_toy_same" in metrics  # a baseline beside passive and rl
