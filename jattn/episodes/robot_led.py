"""The robot-led episode of paper III-B: Nico points at a toy, the caregiver looks, Nico watches.

Nico has looked at the caregiver (``audience.engage``). It looks down at the toy
(where its first survey of the table saw it), locates it by stereo vision and
records that position, error and all; looks back at her (finding her face in its
images again); points at the recorded position with the trained model and no
visual feedback -- signalling start, arm stopped and, after ``hold_s``, retract --
and tracks her head at 10 Hz meanwhile.
Which toy she looks at follows from where Nico's arm really points
(``world.subjects.attended_toy``); how her head moves, from her response model.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from jattn.config import CaregiverConfig, CollectConfig
from jattn.core.timing import FRAME_S
from jattn.episodes.audience import Audience, Table
from jattn.episodes.tracking import follow
from jattn.learning.social_delay import estimate_delay
from jattn.perception.locate import Sighting
from jattn.perception.tracker_model import TrackerModel
from jattn.robot.robot import Robot
from jattn.world import subjects as behaviour
from jattn.world.gaze_shift import episode_gaze

READ_OFFSETS = (0, 1, -1, 2, -2)  # frames around the extraction frame, nearest first


@dataclass(frozen=True)
class Episode:
    """One point and the caregiver's response, at 10 Hz (times in s from the episode start)."""

    subject: int
    split: int
    toy: int  # the toy Nico pointed at: its label
    attended: int  # the toy she looked at (scoring only)
    toy_position_m: np.ndarray  # as Nico recorded it this episode
    toy_seen: bool  # False: it did not see the toy this time, and used its survey
    times_s: np.ndarray
    tracked: np.ndarray  # (T, 3) her head direction as Nico tracked it (NaN: lost)
    truth: np.ndarray  # (T, 3) the simulator's (scoring only)
    start_s: float
    complete_s: float  # the arm stops
    retract_s: float
    delay_true_s: float
    delay_estimated_s: float
    turn_s: float  # her main head turn (scoring only)
    peak_speed_deg_s: float
    # With her eyes read (eyes.read), else None: her gaze as Nico read it and its ray's start
    # (T, 3 each; NaN where not read: only around the extraction frame), and the truth beside it.
    gaze: np.ndarray | None = None
    gaze_origin_m: np.ndarray | None = None
    gaze_truth: np.ndarray | None = None
    gaze_origin_truth_m: np.ndarray | None = None

    def pose_at(self, when_s: float) -> np.ndarray:
        """The tracked pose at the frame nearest ``when_s`` (``tracked_pose_at``)."""
        return tracked_pose_at(self.tracked, when_s)


def tracked_frame_at(tracked: np.ndarray, when_s: float) -> int | None:
    """The frame (of T, 3 at 10 Hz) nearest ``when_s`` with a tracked pose, within 0.2 s; None if none."""
    frame = int(round(when_s / FRAME_S))
    for offset in READ_OFFSETS:
        k = frame + offset
        if 0 <= k < len(tracked) and np.all(np.isfinite(tracked[k])):
            return k
    return None


def tracked_pose_at(tracked: np.ndarray, when_s: float) -> np.ndarray:
    """The tracked pose (T, 3 at 10 Hz) at the frame nearest ``when_s``: the nearest tracked frame
    within 0.2 s, NaN if none -- how Nico reads her head pose a delay after the arm stops."""
    frame = tracked_frame_at(tracked, when_s)
    return np.full(3, np.nan) if frame is None else tracked[frame]


def her_choice_after(episode: Episode, audience: Audience, table: Table, settings: CollectConfig,
                     caregiver: CaregiverConfig, rng: np.random.Generator, tracker: TrackerModel,
                     noise: np.random.Generator) -> tuple[int, np.ndarray, np.ndarray]:
    """The 2x2 control's gaze-following label beside Nico's point ``episode``: the same episode's
    timeline, caregiver, tracker and extraction (her head pose ``settings.extraction_delay_s``
    after the arm stops), but she looks at a toy *she* chose (uniform, from ``rng``), and the
    label is where Nico's survey put it. Who chose the toy is all that differs (tests). Returns
    (her toy, the pose Nico reads, the label's position); statistical tracking, from ``noise``."""
    toy = int(rng.integers(len(table.perceived_m)))
    truth = behaviour.episode(caregiver, audience.subject, audience.head_m, audience.eyes_m, table.true_m[toy],
                              toy, episode.start_s, episode.complete_s, episode.times_s[-1], rng)
    tracked = np.full_like(truth.directions, np.nan)
    watching = truth.times_s >= settings.look_at_toy_s
    tracked[watching] = tracker.observe(truth.directions[watching], noise)
    pose = tracked_pose_at(tracked, episode.complete_s + settings.extraction_delay_s)
    return toy, pose, table.perceived_m[toy]


class Watcher(Protocol):
    """Someone watching an episode as it happens (``jattn video``): told of the toy's sighting
    while Nico looks at it, then of every 10 Hz frame with the scene posed for it."""

    def sighted(self, robot: Robot, toy: int, sighting: Sighting) -> None: ...

    def frame(self, robot: Robot, frame: int, watching: bool, tracked: np.ndarray) -> None: ...


def point_for(robot: Robot, audience: Audience, table: Table, rng: np.random.Generator, settings: CollectConfig,
              caregiver: CaregiverConfig, *, split: int = 0,
              statistical: tuple[TrackerModel, np.random.Generator] | None = None,
              toy: int | None = None, watcher: Watcher | None = None, track: bool = True) -> Episode:
    """Point at ``toy`` (default: one drawn at random from ``rng``, the paper's protocol) for the
    caregiver of ``audience`` and watch her respond, as ``settings`` (the ``collect`` section)
    says; how she responds is her subject model's with ``caregiver``'s constants. ``split``: the
    sample's set (0 her own, 1 the mixed test set). ``statistical``: her head poses drawn from
    this tracker model, with its own generator (so that everything else -- the toy's sighting,
    the point, her response -- is the rendered mode's), not tracked.

    ``watcher`` is shown the episode (also the frames before Nico watches her, posed for it).
    ``track=False`` skips the rendered tracking (its poses are NaN) and leaves the scene as its
    last frame would: the next episode is the same as after a tracked one -- nothing drawn from
    ``rng`` depends on what Nico saw -- which lets ``jattn video`` walk quickly to the one it films."""
    if toy is None:
        toy = int(rng.integers(len(table.perceived_m)))
    rest = np.clip(robot.rest_rad + np.radians(rng.normal(0, settings.start_jitter_deg, 6)),
                   robot.arm.lower_rad, robot.arm.upper_rad)
    robot.pose_arm(rest)
    sighting = robot.locate_toy(toy, table.perceived_m[toy])
    if watcher is not None:
        watcher.sighted(robot, toy, sighting)
    toy_m = sighting.position if sighting.seen else table.perceived_m[toy]  # else: as surveyed
    robot.look_at(audience.face_m)
    # Planned here, shown below: the frames replay it beside her response.
    arm = robot.reach(toy_m, seeing=False, start_rad=rest, paced=False)
    attended = behaviour.attended_toy(table.shoulder_m, robot.scene.true_hand_position(), table.true_m,
                                      caregiver.ambiguity_deg, rng)
    start_s = settings.look_at_toy_s + settings.before_point_s
    complete_s = start_s + arm.ticks * FRAME_S
    retract_s = complete_s + settings.hold_s
    truth = behaviour.episode(caregiver, audience.subject, audience.head_m, audience.eyes_m,
                              table.true_m[attended], attended, start_s, complete_s,
                              complete_s + settings.after_point_s, rng)
    tracked = np.full_like(truth.directions, np.nan)
    watching = truth.times_s >= settings.look_at_toy_s  # before: Nico looks at the toy, not at her
    her_gaze = read = None
    if audience.person.has_eyes:
        her_gaze = episode_gaze(truth.plan, audience.subject.style, start_s, truth.times_s, truth.directions,
                                audience.head_m, audience.eyes_m, table.true_m[attended])
        read = np.full((len(truth.times_s), 2, 3), np.nan)  # gaze, its origin
        extraction = int(round((complete_s + settings.extraction_delay_s) / FRAME_S))
        reading = np.zeros(len(truth.times_s), dtype=bool)
        reading[[extraction + k for k in READ_OFFSETS if 0 <= extraction + k < len(reading)]] = True
    # The scene's clock runs through every frame of the episode, whatever is rendered in it, so
    # that the camera's noise in a frame is the same with or without a watcher (or rendering).
    scene = robot.scene
    if statistical is None:
        if watcher is not None:
            frames = np.arange(len(truth.times_s))  # a watcher sees her before Nico does, too
        elif track:
            frames = np.flatnonzero(watching)
        else:
            frames = np.array([], dtype=int)  # nothing to track, no one to show it to
        scene.advance(int(frames[0]) if len(frames) else len(truth.times_s))

        def pose(frame: int) -> None:
            robot.pose_arm(arm_pose(arm.joint_angles, rest, truth.times_s[frame], start_s, retract_s, settings))

        def show(frame: int, tracked_now: np.ndarray) -> bool:
            if read is not None and reading[frame] and watching[frame] and track \
                    and np.all(np.isfinite(tracked_now[frame])):
                gaze = robot.face.read_gaze()
                if gaze.found:
                    read[frame] = gaze.direction, gaze.origin_m
            if watcher is not None:
                watcher.frame(robot, frame, bool(watching[frame]), tracked_now[frame])
            return False

        tracked = follow(robot, audience.person, truth.directions, frames=frames, tracking=watching & track,
                         eyes=None if her_gaze is None else her_gaze.eyes, before=pose, after=show)
        if not track:  # the scene as the last frame leaves it
            robot.pose_arm(arm_pose(arm.joint_angles, rest, truth.times_s[-1], start_s, retract_s, settings))
            audience.person.face(truth.directions[-1])
    else:
        tracker, noise = statistical
        tracked[watching] = tracker.observe(truth.directions[watching], noise)
        scene.advance(len(truth.times_s))
        if read is not None and audience.gaze_model is not None:
            model, gaze_noise = audience.gaze_model
            frames = reading & watching & np.all(np.isfinite(tracked), axis=1)
            read[frames, 0], read[frames, 1] = model.observe(her_gaze.directions[frames],
                                                             her_gaze.origins_m[frames], gaze_noise)
    estimated = estimate_delay(truth.times_s, tracked, start_s, complete_s, audience.rest_speed_deg_s,
                               settings.box_filter_frames, jittery=settings.stillness == "learned")
    gaze = (None,) * 4 if her_gaze is None else (read[:, 0], read[:, 1], her_gaze.directions,
                                                  her_gaze.origins_m)
    return Episode(audience.index, split, toy, attended, toy_m, sighting.seen, truth.times_s,
                   tracked, truth.directions, start_s, complete_s, retract_s, truth.delay_s, estimated,
                   truth.turn_s, truth.peak_speed_deg_s, *gaze)


def arm_pose(trajectory: np.ndarray, rest: np.ndarray, now: float, start_s: float, retract_s: float,
             settings: CollectConfig) -> np.ndarray:
    """Where the arm is at ``now``: resting, along the point's 10 Hz trajectory, held, retracting."""
    if now < start_s:
        return rest
    if now < retract_s:
        return trajectory[min(int(round((now - start_s) / FRAME_S)), len(trajectory) - 1)]
    fraction = min((now - retract_s) / settings.retract_s, 1.0)
    return trajectory[-1] + fraction * (rest - trajectory[-1])
