"""A course of the learners' race: one seed's people, Nico's points for the active learner and the
held-out test -- what every learner of that seed runs on and is scored on.

``build`` renders the survey and the people's calibrations (``episodes/visits``), points for the
active learner (in the order Nico made the points) and draws the test. Nothing after it is
rendered.

**The test** (the same trials for every learner and checkpoint): per subject,
``learners.test_trials_per_subject`` times she looks at a toy of her choosing (uniform); the
learner, given her perceived resting head pose, names a toy; correct when it is hers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jattn.artifacts.store import Artifact
from jattn.config import Config, SubjectConfig
from jattn.core.errors import InputError
from jattn.core.streams import RaceStreams
from jattn.episodes.people import People, rest_poses
from jattn.episodes.visits import calibrate_people
from jattn.world.subjects import generate_subjects

SETTINGS = ("same", "mixed")  # one learner per caregiver on her experience alone; one of them all


@dataclass(frozen=True)
class Course:
    """One seed's people, the active learner's samples (in the order Nico took them) and the test."""

    seed: int
    people: People
    point_subjects: np.ndarray  # (N,) whom Nico pointed for
    point_head_poses: np.ndarray  # (N, 3) perceived, NaN where lost
    point_targets_m: np.ndarray  # (N, 3) the pointed toy's recorded position
    point_s: float  # the mean length of one point, from the arm's start to her next point (s)
    test_subjects: np.ndarray  # (T,)
    test_toys: np.ndarray  # (T,) the toy she looked at (scoring only)
    test_poses: np.ndarray  # (T, 3) her perceived resting head pose
    # The 2x2 control's labels where she chose the toy, one beside each of Nico's points (same order).
    choice_head_poses: np.ndarray | None = None  # (N, 3) perceived, NaN where lost
    choice_targets_m: np.ndarray | None = None  # (N, 3) her toy where Nico's survey put it

    @property
    def streams(self) -> RaceStreams:
        return RaceStreams(self.seed)

    def points_of(self, subjects: list[int], count: int) -> tuple[np.ndarray, np.ndarray]:
        """The first ``count`` of Nico's samples for these caregivers, in the order it took them."""
        rows = np.flatnonzero(np.isin(self.point_subjects, subjects))[:count]
        return self.point_head_poses[rows], self.point_targets_m[rows]

    def choices_of(self, subjects: list[int], count: int) -> tuple[np.ndarray, np.ndarray]:
        """The first ``count`` labels where she chose the toy, beside ``points_of``'s."""
        if self.choice_head_poses is None or self.choice_targets_m is None:
            raise ValueError("this course has no labels of her own choosing")
        rows = np.flatnonzero(np.isin(self.point_subjects, subjects))[:count]
        return self.choice_head_poses[rows], self.choice_targets_m[rows]

    def groups(self, setting: str) -> list[list[int]]:
        """The caregivers each learner of a setting learns from: all of them, or one each."""
        subjects = list(range(len(self.people.subjects)))
        return [subjects] if setting == "mixed" else [[subject] for subject in subjects]

    def test_poses_of(self, group: list[int]) -> np.ndarray:
        """Her perceived resting head poses of the test trials of ``group``'s caregivers."""
        return self.test_poses[np.isin(self.test_subjects, group)]

    def score(self, named_by_group: list[np.ndarray], groups: list[list[int]]) -> float:
        """The share of test trials named right, each group's learner answering its caregivers'."""
        correct = 0
        for named, group in zip(named_by_group, groups, strict=True):
            rows = np.isin(self.test_subjects, group)
            correct += int(np.sum(named == self.test_toys[rows]))
        return correct / len(self.test_toys)


def people_of(config: Config, seed: int) -> list[SubjectConfig]:
    """The caregivers of a seed: drawn from the population, or the named subjects."""
    if config.learners.people == "named":
        subjects = list(config.caregiver.subjects.values())
        if not subjects:
            raise InputError("caregiver.subjects is empty: learners.people: named needs the people to learn "
                             "from (or set learners.people: population)")
        return subjects
    drawn = generate_subjects(config.caregiver, config.learners.caregivers, RaceStreams(seed).people())
    return list(drawn.values())


def build(config: Config, seed: int, reach_model: Artifact | dict[str, np.ndarray]) -> Course:
    """Render the survey and the calibrations, point for the active learner, draw the test."""
    settings, streams = config.learners, RaceStreams(seed)
    subjects = people_of(config, seed)
    arrays = reach_model.arrays if isinstance(reach_model, Artifact) else reach_model
    points = max(settings.active_checkpoints[-1], settings.active_same_checkpoints[-1] * len(subjects))
    people, samples, point_s, her_own = calibrate_people(config, subjects, streams.tracker(), arrays, points,
                                                        streams.points(), streams.camera, streams.her_choices())
    test_rng, test_noise = streams.test(), streams.test_tracker()
    whom, toys, poses = [], [], []
    for subject in range(len(subjects)):
        chosen = test_rng.integers(len(people.toys_true_m), size=settings.test_trials_per_subject)
        perceived, _ = rest_poses(people, subject, people.toys_true_m[chosen], test_rng, test_noise)
        whom.append(np.full(len(chosen), subject))
        toys.append(chosen)
        poses.append(perceived)
    whom_points, poses_points, toys_points = (np.array(column) for column in zip(*samples, strict=True))
    whom_chosen, poses_chosen, toys_chosen = (np.array(column) for column in zip(*her_own, strict=True))
    assert np.array_equal(whom_chosen, whom_points)  # one beside each point
    return Course(seed, people, whom_points, poses_points, toys_points, point_s,
                  np.concatenate(whom), np.concatenate(toys), np.concatenate(poses), poses_chosen, toys_chosen)
