"""Collect-headpose's session: Nico's survey of the table, then every caregiver, her own set of
points and her share of the mixed test set, in the one order the ``headpose`` artifact records
them. Each caregiver sits in a scene of her own with generators of her own, so caregivers can
be visited in parallel processes (``jobs``) with the same result.

``visit`` is that loop, written once: ``collect-headpose`` keeps what it returns, and
``jattn video`` walks the same loop again to film some of its episodes -- which is why
how an episode is run is a parameter (``point``, default ``robot_led.point_for``): the
video's passes the same arguments on, asking for the episodes it films to be watched.
The order of draws from each caregiver's generators is the artifact's, so the same config,
seed and reach model give the same episodes.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np
from joblib import Parallel, delayed

from jattn.artifacts.headpose import MOVED_SEAT
from jattn.config import Config, SubjectConfig
from jattn.core.cores import Leased
from jattn.core.errors import InputError
from jattn.core.progress import Progress, no_progress
from jattn.core.shares import even_shares
from jattn.core.streams import CollectStreams
from jattn.episodes.audience import Audience, Table, engage
from jattn.episodes.calibration import calibrate, calibrate_gaze
from jattn.episodes.robot_led import Episode, point_for
from jattn.episodes.stillness import watch_still
from jattn.learning.toy_choice import collect
from jattn.perception.tracker_model import TrackerModel
from jattn.robot.robot import Arm, Robot
from jattn.world import subjects as behaviour
from jattn.world.scene import Scene

PointFor = Callable[..., Episode]  # robot_led.point_for's signature


@dataclass
class Session:
    """What a session gave: the episodes in order and what was fixed per caregiver."""

    people: dict[str, SubjectConfig]
    table: Table
    toys_perceived_m: np.ndarray
    episodes: list[Episode] = field(default_factory=list)
    seats_m: list[np.ndarray] = field(default_factory=list)
    eyes_m: list[np.ndarray] = field(default_factory=list)
    # statistical perception: (subject index, true directions, tracked, the fitted model)
    calibration: list[tuple[int, np.ndarray, np.ndarray, TrackerModel]] = field(default_factory=list)
    rest_speeds_deg_s: list[float] = field(default_factory=list)  # Nico's "still", per caregiver
    still_speeds_deg_s: list[np.ndarray] = field(default_factory=list)  # what it learned that from
    choices: dict[str, dict] = field(default_factory=dict)  # collect.toy_choice's record per caregiver
    face_searches: int = 0
    moved_seats_m: list[np.ndarray] = field(default_factory=list)  # NaN: no moved-seat set


def subjects_for(config: Config, only: list[str] | None, rng: np.random.Generator
                 ) -> dict[str, SubjectConfig]:
    """The configured subjects (or the named ones), plus ``collect.extra_subjects`` generated."""
    named = dict(config.caregiver.subjects)
    if only:
        unknown = [name for name in only if name not in named]
        if unknown:
            raise InputError(f"--subjects: unknown subject {unknown[0]!r} "
                             f"(caregiver.subjects has {', '.join(named)})")
        named = {name: named[name] for name in only}
    named.update(behaviour.generate_subjects(config.caregiver, config.collect.extra_subjects, rng))
    if not named:
        raise InputError("caregiver.subjects is empty and collect.extra_subjects is 0: no one to point for")
    return named


def visit(config: Config, reach_model_arrays: dict[str, np.ndarray], only: list[str] | None = None,
          progress: Progress = no_progress, point: PointFor = point_for, gui: bool = False,
          jobs: int = 1) -> Session:
    """Point for every caregiver (``only``: the named ones) as ``config.collect`` says.

    Nico surveys the table once; then each caregiver is visited in a scene of her own, with
    generators of her own (her points and responses, the statistical tracker's noise, the
    camera's noise), so she can be visited in any process and in any order: ``jobs``
    processes give the same session as one. ``point`` must be picklable when ``jobs > 1``
    (``jattn video``'s, which films as it goes, runs in this process: jobs 1)."""
    settings = config.collect
    people = subjects_for(config, only, CollectStreams(config.run.seed).subjects())
    mixed_each = even_shares(settings.mixed_test_samples, len(people))
    total = settings.samples_per_subject * len(people) + settings.mixed_test_samples
    table = survey(config, reach_model_arrays, gui)
    session = Session(people, table, np.array(table.perceived_m))
    visits = Parallel(n_jobs=1 if gui else jobs, return_as="generator")(
        delayed(Leased(_visit_one))(config, reach_model_arrays, table, index, subject, mixed_each[index], point,
                                    gui)
        for index, subject in enumerate(people.values()))
    for name, one in zip(people, visits, strict=True):
        session.episodes += one.episodes
        session.seats_m.append(one.seat_m)
        session.eyes_m.append(one.eyes_m)
        session.calibration += one.calibration
        session.rest_speeds_deg_s.append(one.rest_speed_deg_s)
        session.still_speeds_deg_s.append(one.still_speeds_deg_s)
        if one.choice is not None:
            session.choices[name] = one.choice
        session.face_searches += one.face_searches
        session.moved_seats_m.append(one.moved_seat_m)
        progress(len(session.episodes), total)
    return session


def survey(config: Config, reach_model_arrays: dict[str, np.ndarray], gui: bool = False) -> Table:
    """Nico's survey of the table (a look at it, then each toy foveated), in a scene of its own."""
    with Scene(config.world, gui=gui, camera_seed=CollectStreams(config.run.seed).survey_camera) as scene:
        robot = Robot(scene, config.point, Arm.from_arrays(reach_model_arrays))
        robot.pose_arm(np.zeros(6))
        perceived = robot.perceive_toys()
        true = np.array([scene.true_toy_positions()[name] for name in config.world.toys])
        return Table(perceived, true, scene.true_link_position(f"{config.world.arm}_shoulder_link"))


@dataclass
class _Visit:
    """What one caregiver's visit gave (``Session`` gathers them in order)."""

    episodes: list[Episode]
    seat_m: np.ndarray
    eyes_m: np.ndarray
    calibration: list[tuple[int, np.ndarray, np.ndarray, TrackerModel]]
    rest_speed_deg_s: float
    still_speeds_deg_s: np.ndarray
    choice: dict | None
    face_searches: int
    moved_seat_m: np.ndarray  # her head centre in the moved-seat set (NaN: none)


def _visit_one(config: Config, reach_model_arrays: dict[str, np.ndarray], table: Table, index: int,
               subject: SubjectConfig, mixed_count: int, point: PointFor, gui: bool) -> _Visit:
    """Caregiver ``index`` seated across the table: engage her, calibrate (statistical mode),
    learn how still she looks, then her own points and her share of the mixed test set."""
    settings, seed = config.collect, config.run.seed
    streams = CollectStreams(seed)
    rng = streams.subject(index)
    with Scene(config.world, gui=gui, camera_seed=streams.subject_camera(index)) as scene:
        robot = Robot(scene, config.point, Arm.from_arrays(reach_model_arrays))
        robot.pose_arm(np.zeros(6))
        person = scene.add_caregiver(np.asarray(config.caregiver.head_centre_m),
                                     fovea=config.eyes.fovea if config.eyes.read else None)
        audience = engage(robot, person, behaviour.seat(config.caregiver, subject), settings, subject, index)
        seat_m, eyes_m = audience.head_m, audience.eyes_m
        statistical, calibration = None, []
        if settings.perception == "statistical":
            # The tracker's noise from a generator of its own, so that every draw of the world
            # (toys, responses) is the rendered mode's on the same seed.
            noise = streams.tracker(index)
            tracker, truth, tracked = calibrate(robot, audience, table, settings.calibration_frames,
                                                settings.calibration_neighbours, noise)
            statistical = (tracker, noise)
            calibration.append((index, truth, tracked, tracker))
            if config.eyes.read:
                audience = _calibrate_gaze(config, robot, audience, table, streams.gaze_tracker(index))
        # Her sway while she sits still, from a generator of its own: the session's draws
        # (toys, responses) stay those of a robot with a fixed threshold.
        still_rng = streams.still(index)
        audience = watch_still(robot, audience, settings, config.caregiver, still_rng, statistical)
        choice = None
        if settings.toy_choice == "uniform" and settings.stop == "fixed":  # the paper's protocol
            episodes = [point(robot, audience, table, rng, settings, config.caregiver, statistical=statistical)
                        for _ in range(settings.samples_per_subject)]
        else:
            episodes, choice = _choose_and_point(robot, audience, table, config, rng, statistical, point)
        for _ in range(mixed_count):  # the mixed test set: toys at random, whatever the policy
            episodes.append(point(robot, audience, table, rng, settings, config.caregiver, split=1,
                                  statistical=statistical))
        moved_m = np.full(3, np.nan)
        if config.eyes.moved_seat_samples:  # last, so that every draw before is as without them
            moved_m, moved, moved_statistical = _sit_elsewhere(config, robot, audience, table, index,
                                                               statistical)
            episodes += [point(robot, moved, table, rng, settings, config.caregiver, split=MOVED_SEAT,
                               statistical=moved_statistical) for _ in range(config.eyes.moved_seat_samples)]
        return _Visit(episodes, seat_m, eyes_m, calibration, audience.rest_speed_deg_s,
                      audience.still_speeds_deg_s, choice, robot.face.searches, moved_m)


def _sit_elsewhere(config: Config, robot: Robot, audience: Audience, table: Table, index: int, statistical
                   ) -> tuple[np.ndarray, Audience, tuple[TrackerModel, np.random.Generator] | None]:
    """"Allow the users to move freely": she sits elsewhere, her head moved ``eyes.moved_seat_m``
    (a distance and a direction drawn from a stream of its own: sideways or back, never nearer),
    and Nico engages her there -- and, in the statistical mode, calibrates its tracker there.
    Her new head centre, the audience there and its statistical tracker."""
    streams = CollectStreams(config.run.seed)
    rng = streams.moved_seat(index)
    low, high = config.eyes.moved_seat_m
    distance, heading = rng.uniform(low, high), rng.uniform(0.0, np.pi)
    head_m = audience.head_m + distance * np.array([np.cos(heading), 0.0, np.sin(heading)])
    moved = engage(robot, audience.person, head_m, config.collect, audience.subject, index)
    moved = replace(moved, rest_speed_deg_s=audience.rest_speed_deg_s,
                    still_speeds_deg_s=audience.still_speeds_deg_s)
    if statistical is not None:
        noise = streams.moved_tracker(index)
        tracker, _, _ = calibrate(robot, moved, table, config.collect.calibration_frames,
                                  config.collect.calibration_neighbours, noise)
        statistical = (tracker, noise)
        if config.eyes.read:
            moved = _calibrate_gaze(config, robot, moved, table, streams.moved_gaze_tracker(index))
    return head_m, moved, statistical


def _calibrate_gaze(config: Config, robot: Robot, audience: Audience, table: Table,
                    noise: np.random.Generator) -> Audience:
    """``audience`` with the statistical mode's model of Nico's gaze reading for her, fitted on
    ``eyes.calibration_frames`` rendered frames, and its noise (``noise``, its own stream)."""
    model, _, _ = calibrate_gaze(robot, audience, table, config.eyes.calibration_frames,
                                 config.collect.calibration_neighbours, noise)
    return replace(audience, gaze_model=(model, noise))


def _choose_and_point(robot: Robot, audience: Audience, table: Table, config: Config, rng: np.random.Generator,
                      statistical, point: PointFor) -> tuple[list[Episode], dict]:
    """Her own set with ``collect.toy_choice`` and ``collect.stop``: each toy chosen from Nico's
    samples so far (its tracked pose ``extraction_delay_s`` after the arm stops, the recorded
    position, the toy it pointed at), until the stopping rule says enough."""
    settings = config.collect
    own: list[Episode] = []

    def point_at(toy: int) -> tuple[np.ndarray, np.ndarray]:
        episode = point(robot, audience, table, rng, settings, config.caregiver, statistical=statistical,
                        toy=toy)
        own.append(episode)
        return episode.pose_at(episode.complete_s + settings.extraction_delay_s), episode.toy_position_m

    chosen = collect(point_at, settings.toy_choice, settings.stop, settings.samples_per_subject,
                     settings.choice, np.array(table.perceived_m),
                     CollectStreams(config.run.seed).toy_choice(audience.index))
    think_ms = 1000 * np.array(chosen.think_s or [0.0])
    return own, {"samples": len(own), "reason": chosen.stop_reason, "estimated_accuracy": chosen.stop_estimate,
                 "think_ms_median": float(np.median(think_ms)), "think_ms_max": float(think_ms.max())}
