"""The world the three joint-attention learners share (``jattn compare-learners``), statistical.

One scene is rendered once per seed: Nico surveys the toys and, for each caregiver, finds her
face and calibrates the statistical tracker on her (``episodes/calibration``). After that
nothing is rendered: her head follows the subject model (``world/subjects``) and Nico's view
of it is drawn from her tracker model, so that 10^5 gaze events or time steps cost seconds.

- ``People``: the caregivers as the learners' world holds them -- seat, where she looks back
  to, her tracker model, where Nico found her face; the toys as Nico surveyed them and where
  they are. Learners receive only what Nico perceives: ``face_direction`` and
  ``toy_directions`` read her face and the toys where Nico found them, and ``seen_toys_m``
  gives toys placed anew where Nico's stereo would put them.
- ``rest_poses``: her perceived head pose while she rests on given toys (the middle of a
  dwell: where every learner reads her, and where the test reads her).
- ``CaregiverFrames``: one caregiver at 10 Hz for the reinforcement learner -- gaze events in
  a row, each a response of her head model to a toy of interest, looked at with probability
  ``p_valid`` (else another toy), then back to Nico.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from jattn.config import CaregiverConfig, Config, SubjectConfig
from jattn.core.geometry import unit
from jattn.core.timing import FRAME_S
from jattn.episodes.audience import Audience, Table, engage
from jattn.episodes.calibration import calibrate
from jattn.episodes.robot_led import point_for
from jattn.episodes.stillness import watch_still
from jattn.perception.tracker_model import TrackerModel
from jattn.robot.robot import Arm, Robot
from jattn.world import subjects as behaviour
from jattn.world import sway
from jattn.world.scene import Scene


@dataclass(frozen=True)
class People:
    subjects: list[SubjectConfig]
    heads_m: np.ndarray  # (S, 3) her head's centre (her seat)
    eyes_m: np.ndarray  # (S, 3) Nico's eyes while looking at her: her head's neutral direction
    trackers: list[TrackerModel]
    toys_true_m: np.ndarray  # (K, 3) where the toys are (her targets)
    toys_perceived_m: np.ndarray  # (K, 3) where Nico's survey put them
    eyes_centre_m: np.ndarray  # Nico's eyes (looking at her): the origin of its gaze directions
    caregiver: CaregiverConfig = field(default_factory=CaregiverConfig)  # her sway at rest
    faces_m: np.ndarray | None = None  # (S, 3) where Nico found her face (None: not looked for)
    # Per axis, the rms error of Nico's stereo on the surveyed toys (m): how far from the truth
    # it would put a toy placed anew (``seen_toys_m``).
    stereo_error_sd_m: np.ndarray = field(default_factory=lambda: np.zeros(3))

    def toy_directions(self, toys_m: np.ndarray | None = None) -> np.ndarray:
        """Unit directions from Nico's eyes to toys as Nico perceives them ((..., K, 3) m; its
        survey's by default)."""
        offsets = (self.toys_perceived_m if toys_m is None else toys_m) - self.eyes_centre_m
        return offsets / np.linalg.norm(offsets, axis=-1, keepdims=True)

    def face_direction(self, subjects: int | list[int]) -> np.ndarray:
        """Unit direction from Nico's eyes to her face where Nico found it (the mean over
        ``subjects`` when several: where a learner of them all starts its gaze)."""
        return unit(np.mean(self.found_faces_m()[np.atleast_1d(subjects)], axis=0) - self.eyes_centre_m)

    def found_faces_m(self) -> np.ndarray:
        """(S, 3) where Nico found each face; never her seat in its place."""
        if self.faces_m is None:
            raise ValueError("these people have no faces_m: Nico has not found their faces")
        return self.faces_m

    def seen_toys_m(self, toys_m: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """Where Nico's stereo puts toys at ``toys_m`` (..., 3): the truth plus an error of the
        survey's size per axis (statistical stereo: rendering every layout is too slow)."""
        return toys_m + rng.normal(0.0, 1.0, toys_m.shape) * self.stereo_error_sd_m


def calibrate_people(config: Config, subjects: list[SubjectConfig], noise: np.random.Generator,
                     reach_model: dict[str, np.ndarray], points: int, rng: np.random.Generator,
                     camera_seed: tuple[int, str]
                     ) -> tuple[People, list[tuple[int, np.ndarray, np.ndarray]], float]:
    """Render the survey and each caregiver's tracker calibration (the only rendering), and
    point ``points`` times for them (the active learner's samples: statistical tracking, the
    subjects in turn): the people; the (subject, head pose, recorded toy position) samples in
    the order of turns; and the mean length of one point episode (s), as the scene's clock
    counts it."""
    each = -(-points // len(subjects))
    samples: list[tuple[int, int, np.ndarray, np.ndarray]] = []
    lengths_s: list[float] = []

    def point(robot: Robot, audience: Audience, table: Table, index: int, tracker: TrackerModel) -> None:
        for turn in range(each):
            episode = point_for(robot, audience, table, subjects[index], config, rng, index, 0,
                                (tracker, noise))
            pose = episode.pose_at(episode.complete_s + config.collect.extraction_delay_s)
            samples.append((turn * len(subjects) + index, index, pose, episode.toy_position_m))
            lengths_s.append(len(episode.times_s) * FRAME_S)

    people = visit_people(config, subjects, noise, reach_model, point, camera_seed)
    samples.sort(key=lambda sample: sample[0])
    point_s = float(np.mean(lengths_s)) if lengths_s else float("nan")
    return people, [(who, pose, toy_m) for _, who, pose, toy_m in samples[:points]], point_s


def visit_people(config: Config, subjects: list[SubjectConfig], noise: np.random.Generator,
                 reach_model: dict[str, np.ndarray],
                 visit: Callable[[Robot, Audience, Table, int, TrackerModel], None],
                 camera_seed: tuple[int, str]) -> People:
    """Render the survey and, per caregiver in turn, engage her, calibrate the statistical
    tracker on her (the only rendering) and learn how still she looks (``episodes/stillness``);
    then ``visit(robot, audience, table, index, tracker)`` while she sits there (e.g. Nico
    points for her). The people. ``camera_seed``: the noise of Nico's camera."""
    with Visits(config, subjects, noise, reach_model, camera_seed) as visits:
        for index in range(len(subjects)):
            audience, tracker = visits.engage(index)
            visit(visits.robot, audience, visits.table, index, tracker)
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
            robot = Robot(self.scene, config, Arm.from_arrays(reach_model))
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
        settings = self.config.collect
        audience = engage(self.robot, self.person, behaviour.seat(self.config.caregiver, self.subjects[index]))
        tracker = None
        if self.calibrate:
            tracker, _, _ = calibrate(self.robot, audience, self.table, settings.calibration_frames,
                                      settings.calibration_neighbours, self.noise)
        statistical = (tracker, self.noise) if tracker is not None else None
        audience = watch_still(self.robot, audience, self.noise, statistical)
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


def rest_poses(people: People, subject: int, toys_m: np.ndarray, rng: np.random.Generator,
               noise: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Her head at rest on each of ``toys_m`` (N, 3): (perceived (N, 3; NaN lost), true (N, 3)).
    The rest direction: ``head_share`` (per response, with its spread) of the way from looking
    at Nico to looking at the toy, as ``world.subjects.plan_response`` sets it, and her sway."""
    person = people.subjects[subject]
    head, neutral = people.heads_m[subject], unit(people.eyes_m[subject] - people.heads_m[subject])
    to_toys = toys_m - head
    to_toys /= np.linalg.norm(to_toys, axis=1, keepdims=True)
    share = np.clip(rng.normal(person.head_share, person.head_share_sd, len(toys_m)), 0.05, 1.0)
    angle = np.arccos(np.clip(to_toys @ neutral, -1.0, 1.0))[:, None]
    safe = np.where(angle < 1e-9, 1.0, np.sin(angle))
    truth = (np.sin((1 - share[:, None]) * angle) * neutral + np.sin(share[:, None] * angle) * to_toys) / safe
    truth = np.where(angle < 1e-9, neutral, truth)
    if sway.sway_on(people.caregiver):  # mid-dwell: her sway at a moment
        truth = sway.apply(truth, sway.stationary_rad(people.caregiver, len(truth), rng))
    return people.trackers[subject].observe(truth, noise), truth


class CaregiverFrames:
    """One caregiver at 10 Hz (the reinforcement learner's ``CaregiverStream``): per gaze event
    a new toy becomes interesting; she looks at it with probability ``p_valid``, else at
    another, with her head model's response (latency, turn, dwell, back to Nico), then rests
    on Nico for ``pause_s``. ``attended`` is her toy while her head is on it, else -1.

    She does not respond to Nico, so her events are planned ``BLOCK_EVENTS`` at a time (the
    draws from ``rng`` in the order one at a time would make them) and the tracker drawn for
    all their frames at once (one query of its model instead of one per event)."""

    BLOCK_EVENTS = 64

    def __init__(self, config: Config, people: People, subject: int, p_valid: float, pause_s: float,
                 noise: np.random.Generator, observe: Callable[[np.ndarray], np.ndarray] | None = None,
                 block_events: int = BLOCK_EVENTS):
        """``observe``: her true head directions (n, 3) -> as Nico perceives them (NaN lost), in
        time order; by default her tracker model with ``noise``. ``block_events``: events planned
        at a time (the same draws whatever the number; 1 where observing renders)."""
        self.block_events = block_events
        self.config, self.people, self.subject = config, people, subject
        self.p_valid, self.pause_s, self.noise = p_valid, pause_s, noise
        self.observe = observe or (lambda directions: people.trackers[subject].observe(directions, noise))
        self.interesting = -1
        self.events = 0  # gaze events begun
        self.true_direction = np.full(3, np.nan)  # her head's this frame (scoring and pictures only)
        self._frames: list[tuple[np.ndarray, int, int, bool, np.ndarray]] = []  # (..., first frame, truth)

    def step(self, rng: np.random.Generator) -> tuple[np.ndarray, int, int]:
        if not self._frames:
            self._plan(rng)
        pose, attended, interesting, first, self.true_direction = self._frames.pop()
        self.events += first
        return pose, attended, interesting

    def _plan(self, rng: np.random.Generator) -> None:
        toys = range(len(self.people.toys_true_m))
        subject = self.people.subjects[self.subject]
        directions, labels = [], []
        for _ in range(self.block_events):
            fresh = [k for k in toys if k != self.interesting]
            self.interesting = fresh[int(rng.integers(len(fresh)))]
            attended = self.interesting
            if rng.random() >= self.p_valid:
                others = [k for k in toys if k != self.interesting]
                attended = others[int(rng.integers(len(others)))]
            plan = behaviour.plan_response(self.config.caregiver, subject, self.people.heads_m[self.subject],
                                           self.people.eyes_m[self.subject], self.people.toys_true_m[attended],
                                           0.0, 0.0, rng)
            times = np.arange(0.0, plan.turns[-1].end_s + self.pause_s + 1e-9, FRAME_S)
            directions.append(plan.directions_at(times))
            on_toy = (times >= plan.rest_s) & (times < plan.leave_s)
            labels += [(attended if on_toy[k] else -1, self.interesting, k == 0) for k in range(len(times))]
        truth = np.concatenate(directions)
        perceived = self.observe(truth)
        frames = [(pose, attended, interesting, first, true)
                  for pose, (attended, interesting, first), true in zip(perceived, labels, truth, strict=True)]
        self._frames = frames[::-1]  # popped from the end: in time order
