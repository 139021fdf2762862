"""Her gaze as samples: what Nico read of her eyes at each episode's extraction frame, beside the
truth, and how well it read them (``collect-headpose`` with ``eyes.read``; docs/eyes.md).

The gaze sample of an episode is read at the frame its head-pose sample was taken from (the
nearest tracked frame to the extraction time: ``robot_led.tracked_frame_at``), so the two inputs
of the network see the same moment.
"""

from __future__ import annotations

import numpy as np

from jattn.config import Config
from jattn.core import eyes as anatomy
from jattn.core.geometry import angle_deg
from jattn.episodes.robot_led import Episode, tracked_frame_at


def gaze_samples(episodes: list[Episode], extraction_s: np.ndarray) -> dict[str, np.ndarray]:
    """Per episode: her gaze direction and its ray's start as read (NaN: not read) and true, at
    the head-pose sample's frame; and her true head direction there."""
    names = ("gaze_pose", "gaze_origin_m", "gaze_true", "gaze_origin_true_m", "head_true_at_sample")
    rows = {name: np.full((len(episodes), 3), np.nan) for name in names}
    for row, (episode, delay) in enumerate(zip(episodes, extraction_s, strict=True)):
        frame = tracked_frame_at(episode.tracked, episode.complete_s + delay)
        if frame is None:
            continue
        rows["gaze_pose"][row], rows["gaze_origin_m"][row] = episode.gaze[frame], episode.gaze_origin_m[frame]
        rows["gaze_true"][row], rows["gaze_origin_true_m"][row] = (episode.gaze_truth[frame],
                                                                   episode.gaze_origin_truth_m[frame])
        rows["head_true_at_sample"][row] = episode.truth[frame]
    rows["gaze_valid"] = np.all(np.isfinite(rows["gaze_pose"]), axis=1)
    # The traces at 10 Hz beside the head's (NaN where not read: Nico reads her eyes only around
    # the extraction frame), for the reading's frame-to-frame jitter.
    for name, field in (("tracked_gaze", "gaze"), ("tracked_gaze_origin_m", "gaze_origin_m"),
                        ("true_gaze", "gaze_truth"), ("true_gaze_origin_m", "gaze_origin_truth_m")):
        rows[name] = np.concatenate([getattr(episode, field) for episode in episodes])
    return rows


def gaze_metrics(gaze: dict[str, np.ndarray], arrays: dict[str, np.ndarray], names: list[str],
                 config: Config) -> dict:
    """The gaze reading's error (deg, against the simulator's truth: scoring only) per caregiver,
    its read rate, the head tracker's error at the same samples, how far her eyes turned in her
    head there, and the pixel geometry's limit."""
    read, subject = gaze["gaze_valid"], arrays["subject"]
    error = np.full(len(read), np.nan)
    error[read] = angle_deg(gaze["gaze_pose"][read], gaze["gaze_true"][read])
    head_seen = arrays["sample_valid"]
    head_error = np.full(len(read), np.nan)
    head_error[head_seen] = angle_deg(arrays["head_pose"][head_seen], gaze["head_true_at_sample"][head_seen])
    eye_in_head = angle_deg(gaze["gaze_true"], gaze["head_true_at_sample"])

    def rms(values: np.ndarray) -> float:
        values = values[np.isfinite(values)]
        return float(np.sqrt(np.mean(values**2))) if len(values) else float("nan")

    def by_subject(values: np.ndarray, summary) -> dict[str, float]:
        return {name: summary(values[subject == k]) for k, name in enumerate(names)}

    fovea = config.eyes.fovea
    focal_px = fovea.height_px / 2 / np.tan(np.radians(fovea.vfov_deg) / 2)
    distance_m = float(np.median(np.linalg.norm(arrays["subject_seat_m"] - arrays["subject_nico_eyes_m"],
                                                axis=1)))
    # One foveal pixel of iris-centre movement, as an eye rotation at her distance (at straight ahead).
    per_px_deg = float(np.degrees(distance_m / focal_px / anatomy.IRIS_DEPTH_M))
    return {
        "gaze_error_deg_rms": rms(error),
        "gaze_error_deg_median": float(np.nanmedian(error)) if read.any() else float("nan"),
        "gaze_error_deg_rms_by_subject": by_subject(error, rms),
        "gaze_read_rate": float(read[head_seen].mean()) if head_seen.any() else float("nan"),
        "gaze_read_rate_by_subject": {name: float(read[head_seen & (subject == k)].mean())
                                      for k, name in enumerate(names) if np.any(head_seen & (subject == k))},
        "head_error_deg_rms_at_samples": rms(head_error),
        "eye_in_head_deg_median": float(np.nanmedian(eye_in_head)),
        "eye_in_head_deg_median_by_subject": by_subject(eye_in_head, lambda v: float(np.nanmedian(v))),
        "foveal_focal_px": float(focal_px),
        "her_distance_m": distance_m,
        "deg_per_foveal_px": per_px_deg,
        "iris_diameter_px": float(2 * anatomy.IRIS_RADIUS_M * focal_px / distance_m),
    }
