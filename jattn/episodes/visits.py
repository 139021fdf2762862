"""Visiting the caregivers of a learners' world: the only rendering it does.

Nico surveys the toys once; then, per caregiver in turn, it engages her, calibrates its
statistical tracker on her (``episodes/calibration``) and learns how still she looks
(``episodes/stillness``). ``Visits`` is that, a caregiver at a time with its scene open between
them (what the Gymnasium environments step through); ``visit_people`` runs it with something to
do while each sits there, and ``calibrate_people`` points for the active learner meanwhile.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from jattn.config import Config, SubjectConfig
from jattn.core.timing import FRAME_S
from jattn.episodes.audience import Audience, Table, engage
from jattn.episodes.calibration import calibrate
from jattn.episodes.people import People
from jattn.episodes.robot_led import her_choice_after, point_for
from jattn.episodes.stillness import watch_still
from jattn.perception.tracker_model import TrackerModel
from jattn.robot.robot import Arm, Robot
from jattn.world import subjects as behaviour
from jattn.world.scene import Scene

Sample = tuple[int, np.ndarray, np.ndarray]  # (whom, her perceived head pose, the label's position)


def calibrate_people(config: Config, subjects: list[SubjectConfig], noise: np.random.Generator,
                     reach_model: dict[str, np.ndarray], points: int, rng: np.random.Generator,
                     camera_seed: tuple[int, str],
                     her_choices: tuple[np.random.Generator, np.random.Generator] | None = None
                     ) -> tuple[People, list[Sample], float, list[Sample]]:
    """Render the survey and each caregiver's tracker calibration (the only rendering), and
    point ``points`` times for them (the active learner's samples: statistical tracking, the
    subjects in turn): the people; the (subject, head pose, recorded toy position) samples in
    the order of turns; the mean length of one point episode (s), as the scene's clock counts
    it; and, with ``her_choices`` (her toys and responses, the tracker's noise: streams of their
    own, so Nico's points do not change), beside each point the 2x2 control's label where she
    chose the toy (``robot_led.her_choice_after``), in the same order."""
    each = -(-points // len(subjects))
    samples: list[tuple[int, int, np.ndarray, np.ndarray]] = []
    chosen: list[tuple[int, int, np.ndarray, np.ndarray]] = []
    lengths_s: list[float] = []

    def point(robot: Robot, audience: Audience, table: Table, tracker: TrackerModel) -> None:
        index = audience.index
        for turn in range(each):
            episode = point_for(robot, audience, table, rng, config.collect, config.caregiver,
                                statistical=(tracker, noise))
            pose = episode.pose_at(episode.complete_s + config.collect.extraction_delay_s)
            samples.append((turn * len(subjects) + index, index, pose, episode.toy_position_m))
            lengths_s.append(len(episode.times_s) * FRAME_S)
            if her_choices is not None:
                toys_rng, tracker_noise = her_choices
                _, her_pose, label_m = her_choice_after(episode, audience, table, config.collect,
                                                        config.caregiver, toys_rng, tracker, tracker_noise)
                chosen.append((turn * len(subjects) + index, index, her_pose, label_m))

    people = visit_people(config, subjects, noise, reach_model, point, camera_seed)
    point_s = float(np.mean(lengths_s)) if lengths_s else float("nan")
    return (people, _in_turn(samples, points), point_s, _in_turn(chosen, points))


def _in_turn(samples: list[tuple[int, int, np.ndarray, np.ndarray]], count: int) -> list[Sample]:
    samples.sort(key=lambda sample: sample[0])
    return [(who, pose, toy_m) for _, who, pose, toy_m in samples[:count]]


def visit_people(config: Config, subjects: list[SubjectConfig], noise: np.random.Generator,
                 reach_model: dict[str, np.ndarray],
                 visit: Callable[[Robot, Audience, Table, TrackerModel], None],
                 camera_seed: tuple[int, str]) -> People:
    """Render the survey and, per caregiver in turn, engage her, calibrate the statistical
    tracker on her (the only rendering) and learn how still she looks (``episodes/stillness``);
    then ``visit(robot, audience, table, tracker)`` while she sits there (e.g. Nico
    points for her). The people. ``camera_seed``: the noise of Nico's camera."""
    with Visits(config, subjects, noise, reach_model, camera_seed) as visits:
        for index in range(len(subjects)):
            audience, tracker = visits.engage(index)
            visit(visits.robot, audience, visits.table, tracker)
        return visits.people()


class Visits:
    """``visit_people`` a caregiver at a time, its scene open between them (what the Gymnasium
    environments step through). Made, it renders the survey; ``engage(index)`` seats the next
    caregiver (in order), engages her, calibrates her tracker (``calibrate=False``: none, for
    rendered tracking) and watches how still she is; ``people()`` once all are visited."""

    def __init__(self, config: Config, subjects: list[SubjectConfig], noise: np.random.Generator,
                 reach_model: dict[str, np.ndarray], camera_seed: tuple[int, str], calibrate: bool = True):
        self.config, self.subjects, self.noise, self.calibrate = config, subjects, noise, calibrate
        self.scene = Scene(config.world, camera_seed=camera_seed).__enter__()
        try:
            robot = Robot(self.scene, config.point, Arm.from_arrays(reach_model))
            robot.pose_arm(np.zeros(6))
            self.perceived = np.array(robot.perceive_toys())
            self.true = np.array([self.scene.true_toy_positions()[name] for name in config.world.toys])
        except BaseException:
            self.close()
            raise
        self.robot = robot
        self.table = Table(list(self.perceived), self.true,
                           self.scene.true_link_position(f"{config.world.arm}_shoulder_link"))
        self.person = self.scene.add_caregiver(np.asarray(config.caregiver.head_centre_m))
        self.heads, self.eyes, self.faces, self.trackers = [], [], [], []

    def engage(self, index: int) -> tuple[Audience, TrackerModel | None]:
        if index != len(self.heads):
            raise ValueError(f"caregivers are visited in order: {len(self.heads)} next, not {index}")
        settings, subject = self.config.collect, self.subjects[index]
        audience = engage(self.robot, self.person, behaviour.seat(self.config.caregiver, subject), settings,
                          subject, index)
        tracker = None
        if self.calibrate:
            tracker, _, _ = calibrate(self.robot, audience, self.table, settings.calibration_frames,
                                      settings.calibration_neighbours, self.noise)
        statistical = (tracker, self.noise) if tracker is not None else None
        audience = watch_still(self.robot, audience, settings, self.config.caregiver, self.noise, statistical)
        self.heads.append(audience.head_m)
        self.eyes.append(audience.eyes_m)
        self.faces.append(audience.face_m)
        self.trackers.append(tracker)
        return audience, tracker

    def people(self) -> People:
        # Toy directions from Nico's eyes as they are while it looks at a caregiver.
        stereo_sd = np.sqrt(np.mean((self.perceived - self.true) ** 2, axis=0))
        return People(self.subjects[:len(self.heads)], np.array(self.heads), np.array(self.eyes),
                      self.trackers, self.true, self.perceived, np.mean(self.eyes, axis=0),
                      self.config.caregiver, np.array(self.faces), stereo_sd)

    def close(self) -> None:
        if self.scene is not None:
            self.scene.__exit__(None, None, None)
            self.scene = None

    def __enter__(self) -> Visits:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
