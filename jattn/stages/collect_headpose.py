"""``collect-headpose``: Nico points at toys and records where the caregiver's head turns (III-B).

Nico first surveys the table for the toys (a look at the table, then each one
foveated) and finds each caregiver's face in its own images. Caregivers are visited in
parallel processes (``--jobs``), each in a scene of her own (``episodes/session``). Per episode, as in
the paper: Nico looks down at a toy and records its position (stereo vision, this
episode's), looks back at the caregiver, points with the trained model and no
visual feedback (signalling start, arm stopped, and -- after ``hold_s`` --
retract), while tracking her head at 10 Hz (``robot/face``). One sample per
point: the head pose ``extraction_delay_s`` after the arm stops (or, with
``extraction: learned``, the mean delay estimated from the own-subject episodes,
never the mixed test set), paired with the recorded toy position. What the
person really looked at is kept beside it for scoring only.

Episodes: ``samples_per_subject`` per subject (set 0) plus ``mixed_test_samples``
spread evenly over the subjects (set 1, the independent mixed test set).

``perception: statistical`` renders only a calibration per caregiver (her head held at
``calibration_frames`` directions, tracked from Nico's images: ``episodes/calibration``)
and draws every episode's tracking from the model fitted to it
(``perception/tracker_model``). Everything else -- the toys' sightings, the points, her
responses -- is the rendered mode's on the same seed, so the two modes can be compared
episode for episode.
"""

from __future__ import annotations

import os
import time

import numpy as np

from jattn.artifacts.store import Artifact
from jattn.config import CaregiverConfig, CollectConfig, Config
from jattn.core.geometry import angle_deg
from jattn.core.progress import Progress, no_progress
from jattn.core.timing import FRAME_S
from jattn.episodes.audience import Table
from jattn.episodes.gaze_samples import gaze_metrics, gaze_samples
from jattn.episodes.robot_led import Episode
from jattn.episodes.session import visit
from jattn.world import subjects as behaviour
from jattn.world import sway


def run(config: Config, reach_model: Artifact, only: list[str] | None = None, gui: bool = False,
        jobs: int | None = None, progress: Progress = no_progress) -> tuple[dict[str, np.ndarray], dict]:
    began = time.perf_counter()
    jobs = jobs or min(2, os.cpu_count() or 1)
    session = visit(config, reach_model.arrays, only, progress, gui=gui, jobs=jobs)
    people, calibration = list(session.people), session.calibration
    arrays, metrics = _summarise(session.episodes, people, config, session.table,
                                 time.perf_counter() - began)
    metrics["face_searches"] = session.face_searches
    metrics["jobs"] = jobs  # realtime_factor is per wall second with this many processes
    # Nico's threshold for "still", per caregiver (learned while she sat still, or the fixed one).
    metrics["stillness"] = config.collect.stillness
    metrics["rest_speed_deg_s_by_subject"] = {name: float(v) for name, v in
                                              zip(people, session.rest_speeds_deg_s, strict=True)}
    if config.collect.stillness == "learned":
        still = np.concatenate(session.still_speeds_deg_s)
        metrics["still_speed_deg_s_median"] = float(np.median(still))
    if session.choices:
        metrics["toy_choice"] = {"policy": config.collect.toy_choice, "stop": config.collect.stop,
                                 "subjects": session.choices}
    if calibration:
        arrays.update(_calibration_arrays(calibration))
        metrics["tracker_model_jitter_deg"] = {name: float(np.degrees(c[3].jitter))
                                               for name, c in zip(people, calibration, strict=True)}
        metrics["tracker_model_loss_rate"] = {name: c[3].loss_rate
                                              for name, c in zip(people, calibration, strict=True)}
    # What the data were drawn from, for scoring and the Bayes bound only (never for learning).
    arrays.update(behaviour.subjects_to_arrays(session.people))
    arrays.update({"subject_seat_m": np.array(session.seats_m), "subject_nico_eyes_m": np.array(session.eyes_m),
                   "toy_true_m": session.table.true_m, "toy_perceived_m": session.toys_perceived_m})
    if config.eyes.moved_seat_samples:
        arrays["subject_moved_seat_m"] = np.array(session.moved_seats_m)
        metrics["moved_seat_shift_m"] = {name: float(np.linalg.norm(moved - seat)) for name, moved, seat
                                         in zip(people, session.moved_seats_m, session.seats_m, strict=True)}
    if config.eyes.read:
        gaze = gaze_samples(session.episodes, arrays["extraction_s"])
        arrays.update(gaze)
        metrics.update(gaze_metrics(gaze, arrays, people, config))
    return arrays, metrics


def _summarise(episodes: list[Episode], names: list[str], config: Config, table: Table,
               wall_s: float) -> tuple[dict[str, np.ndarray], dict]:
    settings = config.collect
    estimated = np.array([e.delay_estimated_s for e in episodes])
    # The learned delay: from the own-subject episodes only (split 0); the mixed test set stays
    # independent of everything the samples are made with.
    learnable = np.isfinite(estimated) & (np.array([e.split for e in episodes]) == 0)
    if settings.extraction == "learned" and learnable.any():
        extraction_s = float(np.mean(estimated[learnable]))
    else:
        extraction_s = settings.extraction_delay_s
    head_pose = np.array([e.pose_at(e.complete_s + extraction_s) for e in episodes]).reshape(-1, 3)
    lengths = np.array([len(e.times_s) for e in episodes])
    arrays = {
        "subject_names": np.array(names),
        "subject": np.array([e.subject for e in episodes]),
        "split": np.array([e.split for e in episodes]),
        "intended_toy": np.array([e.toy for e in episodes]),
        "attended_toy": np.array([e.attended for e in episodes]),
        "toy_position_m": np.array([e.toy_position_m for e in episodes]).reshape(-1, 3),
        "toy_seen": np.array([e.toy_seen for e in episodes], dtype=bool),
        "head_turn_s": np.array([e.turn_s for e in episodes]),
        "head_peak_speed_deg_s": np.array([e.peak_speed_deg_s for e in episodes]),
        "head_pose": head_pose,
        "sample_valid": np.all(np.isfinite(head_pose), axis=1),
        "extraction_s": np.full(len(episodes), extraction_s),
        "delay_estimated_s": estimated,
        "delay_true_s": np.array([e.delay_true_s for e in episodes]),
        "start_s": np.array([e.start_s for e in episodes]),
        "complete_s": np.array([e.complete_s for e in episodes]),
        "retract_s": np.array([e.retract_s for e in episodes]),
        "frame_start": np.concatenate([[0], np.cumsum(lengths)]),
        "times_s": np.concatenate([e.times_s for e in episodes]),
        "tracked_head_pose": np.concatenate([e.tracked for e in episodes]),
        "true_head_pose": np.concatenate([e.truth for e in episodes]),
        "toy_names": np.array(list(config.world.toys)),
    }
    return arrays, _metrics(arrays, episodes, names, settings, config.caregiver, table, wall_s)


def _metrics(arrays: dict[str, np.ndarray], episodes: list[Episode], names: list[str],
             settings: CollectConfig, caregiver: CaregiverConfig, table: Table, wall_s: float) -> dict:
    estimated, true_delay, subject = arrays["delay_estimated_s"], arrays["delay_true_s"], arrays["subject"]
    usable, valid = np.isfinite(estimated), arrays["sample_valid"]
    tracked, truth = arrays["tracked_head_pose"], arrays["true_head_pose"]
    seen = np.all(np.isfinite(tracked), axis=1)
    errors = angle_deg(tracked[seen], truth[seen])
    simulated_s = float(sum(e.times_s[-1] + FRAME_S for e in episodes))
    recorded, true = arrays["toy_position_m"], table.true_m[arrays["intended_toy"]]
    toy_error_mm = np.linalg.norm(recorded - true, axis=1) * 1000
    return {
        "samples": int(valid.sum()),
        "episodes": len(episodes),
        "subjects": len(names),
        "headpose_error_deg_rms": float(np.sqrt(np.mean(errors**2))),
        "headpose_error_deg_median": float(np.median(errors)),
        "headpose_jitter_deg_rms": jitter_deg_rms(tracked, truth, arrays["frame_start"],
                                                  sway.still_step_deg(caregiver)),
        "missing_frame_rate": float(1 - seen[_tracking_frames(episodes, settings)].mean()),
        "head_peak_speed_deg_s_median": float(np.median(arrays["head_peak_speed_deg_s"])),
        "head_turn_s_median": float(np.median(arrays["head_turn_s"])),
        "delay_mean_s": float(np.mean(estimated[usable])),
        "delay_sd_s": float(np.std(estimated[usable], ddof=1)),
        "delay_mean_true_s": float(np.mean(true_delay)),
        "delay_sd_true_s": float(np.std(true_delay, ddof=1)),
        "delay_unestimated_rate": float(1 - usable.mean()),
        "delay_error_s_median": float(np.median(np.abs(estimated[usable] - true_delay[usable]))),
        "delay_mean_s_by_subject": {name: float(np.nanmean(estimated[subject == k]))
                                    for k, name in enumerate(names)},
        "extraction_s": float(arrays["extraction_s"][0]) if len(episodes) else None,
        "toy_position_error_mm_median": float(np.median(toy_error_mm)),
        "toy_position_error_mm_p95": float(np.percentile(toy_error_mm, 95)),
        "toy_unseen_rate": float(1 - arrays["toy_seen"].mean()),
        "label_noise_rate": float(np.mean(arrays["intended_toy"][valid] != arrays["attended_toy"][valid])),
        "realtime_factor": simulated_s / wall_s,
        "perception_mode": settings.perception,  # rendered images, or the tracker model drawn from
    }


def jitter_deg_rms(tracked: np.ndarray, truth: np.ndarray, frame_start: np.ndarray,
                   still_step_deg: float) -> float:
    """The tracker's frame-to-frame jitter while her head is not turning (moving less than
    ``still_step_deg`` between frames: still, or swaying): the rms change of its error (tracked
    - true, deg) between successive tracked frames of an episode, over sqrt 2 -- the rms size
    of each frame's own error if frames erred independently. Her own movement is in both and
    cancels; a bias that holds from frame to frame does not count."""
    if len(tracked) < 2:
        return float("nan")
    error = tracked - truth
    steps = error[1:] - error[:-1]
    same_episode = np.ones(len(steps), dtype=bool)
    same_episode[frame_start[1:-1] - 1] = False  # no step across an episode's start
    still = angle_deg(truth[1:], truth[:-1]) < still_step_deg
    usable = same_episode & still & np.all(np.isfinite(steps), axis=1)
    if not usable.any():
        return float("nan")
    return float(np.degrees(np.sqrt(np.mean(np.sum(steps[usable] ** 2, axis=1)) / 2)))


def _calibration_arrays(calibration: list) -> dict[str, np.ndarray]:
    """The statistical mode's rendered calibration frames, per subject (so the tracker models
    can be checked and refitted from the artifact)."""
    return {"calibration_subject": np.concatenate([np.full(len(truth), k) for k, truth, _, _ in calibration]),
            "calibration_true_head_pose": np.concatenate([truth for _, truth, _, _ in calibration]),
            "calibration_tracked_head_pose": np.concatenate([tracked for _, _, tracked, _ in calibration])}


def _tracking_frames(episodes: list[Episode], settings: CollectConfig) -> np.ndarray:
    """Frames in which Nico was looking at the caregiver (tracking was attempted)."""
    return np.concatenate([e.times_s >= settings.look_at_toy_s for e in episodes])
