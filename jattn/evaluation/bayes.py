"""A subject-aware, noise-free Bayes reference, and the tracker-error model beside it.

What makes a head pose ambiguous is the caregiver model of ``world/subjects.py`` --
the drawn head share, latency and dwell, how long Nico's arm took, which toy the
person read from the arm, her sway -- and the tracker. The reference is the Bayes accuracy
of the subject's *true* poses plus the tracker's frame-to-frame jitter (measured on the
run's tracking: the camera's noise moving the markers' edges; ~0.01-0.05 deg in a
world without it, where the same pose renders the same image), by a rule that knows the
subject's model. It is a reference, not a strict upper bound on the tracked poses: the
tracker's distortion
depends on where she sits as well as on the pose, so in the mixed protocol it can
carry information about who is looking that the true pose does not; and the Monte
Carlo estimate below errs low. What a learner with few samples faces is closer to
the ``"error"`` model: the realistic ceiling.

It is estimated by Monte Carlo. ``draws`` noise-free poses per toy, each from a
response drawn with the (arm timing, attended toy) of one of the subject's recorded
episodes with that label, give a kernel density

    p(x | c) = mean_m N(x; mu_cm, h^2 I)

whose bandwidth h (never below the jitter) is chosen from ``BANDWIDTHS_RAD`` by
accuracy on fresh validation poses; the rule argmax_c p(x | c) (labels are uniform)
is then scored on as many fresh test poses. Any such plug-in rule is at best the
optimal one, so the estimate errs low, by less as ``draws`` grows. For the mixed
protocol the density is the subjects' average; for cross-subject, subject a's rule
is scored on subject b's poses: the limit of a learner with unlimited data of a and
none of b.

The ``"error"`` model instead treats the tracker's whole error at the extraction frames
(rms angle / sqrt 2 per axis) as random: what a learner faces that has too few
samples to learn the tracker's distortion. That is a model, not a bound: a learner
can beat it where the distortion is partly learnable.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import logsumexp

from jattn.artifacts.headpose import MOVED_SEAT, extraction_frame, network_input, ray_point, toy_plane_y
from jattn.config import CaregiverConfig
from jattn.core.timing import FRAME_S
from jattn.world import subjects as behaviour
from jattn.world import sway
from jattn.world.gaze_shift import episode_gaze

BANDWIDTHS_RAD = (0.002, 0.005, 0.01, 0.02)  # 0.1-1.1 deg
BANDWIDTHS_M = (0.002, 0.005, 0.01, 0.02, 0.05)  # the ray input's: where her gaze meets the table
STILL_RAY_M = 0.001  # a gaze whose table point moves less than this between frames is fixating

NOISES = ("jitter", "error")


@dataclass(frozen=True)
class Bayes:
    """The Bayes-optimal accuracies under one tracking-noise model."""

    same_subject: np.ndarray  # (subjects,)
    mixed: float
    cross_subject: np.ndarray  # (subjects, subjects) [trained on, tested on]; NaN diagonal


@dataclass(frozen=True)
class _Draws:
    """One subject's noise-free poses: behind the density, for validation and for the test."""

    means: list[np.ndarray]  # per toy (draws, 3)
    validation: tuple[np.ndarray, np.ndarray]  # labels, poses
    test: tuple[np.ndarray, np.ndarray]
    noise_rad: dict[str, float]  # per noise model, per axis (m for the ray input)


def bayes_accuracy(arrays: dict[str, np.ndarray], caregiver: CaregiverConfig, draws: int,
                   test_poses: int, rng: np.random.Generator, kind: str = "head") -> dict[str, Bayes]:
    """The Bayes-optimal accuracies with tracking noise ``"jitter"`` (the bound) and
    ``"error"`` (the model), from one set of simulated responses, for the network input ``kind``
    (``artifacts.headpose.INPUTS``: with her eyes read, her gaze or its table point drawn from
    the same responses, with the gaze reading's noise)."""
    toys = len(arrays["toy_true_m"])
    subjects = []
    for k in range(len(arrays["subject_names"])):
        responses = _Responses(arrays, caregiver, k, kind)
        at_her_seat = arrays["split"] != MOVED_SEAT
        rows = np.flatnonzero(arrays["sample_valid"] & (arrays["subject"] == k) & at_her_seat)
        subjects.append(_Draws(
            [responses.draw(np.full(draws, toy), rng) for toy in range(toys)],
            _labelled(responses, toys, test_poses, rng), _labelled(responses, toys, test_poses, rng),
            {"jitter": _jitter(arrays, rows, sway.still_step_deg(caregiver), kind),
             "error": _error(arrays, rows, kind)}))
    bandwidths = BANDWIDTHS_M if kind == "ray" else BANDWIDTHS_RAD
    return {noise: _score(subjects, noise, rng, bandwidths, unit=kind != "ray") for noise in NOISES}


def _labelled(responses, toys: int, count: int, rng) -> tuple[np.ndarray, np.ndarray]:
    labels = rng.integers(toys, size=count)
    return labels, responses.draw(labels, rng)


def _score(subjects: list[_Draws], noise: str, rng: np.random.Generator,
           bandwidths: tuple[float, ...] = BANDWIDTHS_RAD, unit: bool = True) -> Bayes:
    models = []
    for draws in subjects:
        sigma = draws.noise_rad[noise]
        labels, poses = _add_noise(draws.validation, sigma, rng, unit)
        density = _Density(poses, draws.means)
        widths = [max(h, sigma) for h in bandwidths]  # never narrower than the noise
        # Widths the noise floor made equal are scored once (argmax keeps the first of a tie).
        accuracy = {h: np.mean(np.argmax(density.log_likelihood(h), axis=1) == labels) for h in set(widths)}
        models.append((draws.means, widths[int(np.argmax([accuracy[h] for h in widths]))]))
    count = len(subjects)
    same, cross, mixed_hits, mixed_count = np.zeros(count), np.full((count, count), np.nan), 0, 0
    for k, draws in enumerate(subjects):
        labels, poses = _add_noise(draws.test, draws.noise_rad[noise], rng, unit)
        per_model = [_Density(poses, means).log_likelihood(h) for means, h in models]
        for a, log_likelihood in enumerate(per_model):
            hits = np.mean(np.argmax(log_likelihood, axis=1) == labels)
            if a == k:
                same[k] = hits
            else:
                cross[a, k] = hits
        # The mixed test set has equal shares of the subjects: poses of subject k, scored
        # against the density that does not know who is looking.
        mixed_hits += int(np.sum(np.argmax(_mixture(per_model), axis=1) == labels))
        mixed_count += len(labels)
    return Bayes(same, mixed_hits / mixed_count, cross)


def _add_noise(labelled: tuple[np.ndarray, np.ndarray], sigma_rad: float,
               rng: np.random.Generator, unit: bool = True) -> tuple[np.ndarray, np.ndarray]:
    labels, means = labelled
    noisy = means + rng.normal(0.0, sigma_rad, size=means.shape)
    return labels, noisy / np.linalg.norm(noisy, axis=1, keepdims=True) if unit else noisy


class _Responses:
    """Noise-free extracted head poses of one subject, drawn from the subject model."""

    def __init__(self, arrays: dict[str, np.ndarray], caregiver: CaregiverConfig, k: int, kind: str = "head"):
        self.caregiver, self.kind = caregiver, kind
        self.plane_y = toy_plane_y(arrays["toy_perceived_m"])
        self.subject = behaviour.subject_from_arrays(arrays, k)
        self.seat, self.eyes = arrays["subject_seat_m"][k], arrays["subject_nico_eyes_m"][k]
        self.toys_true = arrays["toy_true_m"]
        self.extraction_s = float(arrays["extraction_s"][0])
        self.start_s, self.complete_s = arrays["start_s"], arrays["complete_s"]
        self.attended = arrays["attended_toy"]
        mine = (arrays["subject"] == k) & (arrays["split"] != MOVED_SEAT)  # at her seat
        # Per label, this subject's episodes with it (any of theirs if none): their arm timing
        # and the toy the person read from the arm.
        self.rows = []
        for label in range(len(self.toys_true)):
            rows = np.flatnonzero(arrays["sample_valid"] & mine & (arrays["intended_toy"] == label))
            self.rows.append((rows, True) if len(rows) else (np.flatnonzero(mine), False))

    def draw(self, labels: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        poses = np.zeros((len(labels), 3))
        for i, label in enumerate(labels):
            rows, recorded = self.rows[label]
            row = int(rng.choice(rows))
            attended = int(self.attended[row]) if recorded else int(label)
            start, complete = float(self.start_s[row]), float(self.complete_s[row])
            plan = behaviour.plan_response(self.caregiver, self.subject, self.seat, self.eyes,
                                           self.toys_true[attended], start, complete, rng)
            when = np.array([round((complete + self.extraction_s) / FRAME_S) * FRAME_S])  # on the 10 Hz clock
            poses[i] = plan.directions_at(when)[0]
            if self.kind != "head":
                gaze = episode_gaze(plan, self.subject.style, start, when, poses[i][None], self.seat, self.eyes,
                                    self.toys_true[attended])
                poses[i] = (gaze.directions[0] if self.kind == "head+eyes"
                            else ray_point(gaze.origins_m, gaze.directions, self.plane_y)[0])
        return poses


def _traces(arrays, kind: str) -> tuple[np.ndarray, np.ndarray]:
    """The input ``kind`` at every 10 Hz frame: as Nico read it and true (NaN where not read)."""
    if kind == "head":
        return arrays["tracked_head_pose"], arrays["true_head_pose"]
    if kind == "head+eyes":
        return arrays["tracked_gaze"], arrays["true_gaze"]
    plane = toy_plane_y(arrays["toy_perceived_m"])
    return (ray_point(arrays["tracked_gaze_origin_m"], arrays["tracked_gaze"], plane),
            ray_point(arrays["true_gaze_origin_m"], arrays["true_gaze"], plane))


def _jitter(arrays, rows: np.ndarray, still_step_deg: float, kind: str) -> float:
    """``_jitter_rad`` for the input ``kind``: how its reading's error changes between frames while
    what it reads holds still (her gaze fixating, for the gaze inputs)."""
    if kind == "head":
        return _jitter_rad(arrays, rows, still_step_deg)
    tracked, truth = _traces(arrays, kind)
    starts, changes = arrays["frame_start"], []
    for row in rows:
        frames = np.arange(starts[row] + 1, starts[row + 1])
        moved = np.linalg.norm(truth[frames] - truth[frames - 1], axis=1)
        still = moved < (STILL_RAY_M if kind == "ray" else np.radians(still_step_deg))
        steady = frames[still & np.all(np.isfinite(tracked[frames]) & np.isfinite(tracked[frames - 1]), axis=1)]
        changes.append((tracked[steady] - truth[steady]) - (tracked[steady - 1] - truth[steady - 1]))
    change = np.concatenate(changes) if changes else np.zeros((0, 3))
    return float(np.sqrt(np.mean(np.sum(change**2, axis=1)) / 4)) if len(change) else 1e-3


def _error(arrays, rows: np.ndarray, kind: str) -> float:
    """``_error_rad`` for the input ``kind``: its reading's whole error at the samples, per axis."""
    if kind == "head":
        return _error_rad(arrays, rows)
    read = network_input(arrays, kind)[rows]
    true = (arrays["gaze_true"][rows] if kind == "head+eyes"
            else ray_point(arrays["gaze_origin_true_m"][rows], arrays["gaze_true"][rows],
                           toy_plane_y(arrays["toy_perceived_m"])))
    gap = np.sum((read - true) ** 2, axis=1)
    gap = gap[np.isfinite(gap)]
    return float(np.sqrt(np.mean(gap) / 2)) if len(gap) else 1e-3


def _jitter_rad(arrays, rows: np.ndarray, still_step_deg: float) -> float:
    """The tracker's random error per axis: how its error changes from one frame to the next
    while the true head is not turning (moving less than ``still_step_deg`` between frames),
    over ``rows``' episodes."""
    starts = arrays["frame_start"]
    tracked, truth = arrays["tracked_head_pose"], arrays["true_head_pose"]
    changes = []
    for row in rows:
        frames = np.arange(starts[row] + 1, starts[row + 1])
        still = np.einsum("ij,ij->i", truth[frames], truth[frames - 1]) > np.cos(np.radians(still_step_deg))
        steady = frames[still & np.all(np.isfinite(tracked[frames]) & np.isfinite(tracked[frames - 1]),
                                       axis=1)]
        changes.append((tracked[steady] - truth[steady]) - (tracked[steady - 1] - truth[steady - 1]))
    change = np.concatenate(changes) if changes else np.zeros((0, 3))
    # |e_t - e_t-1|^2 has 2 free axes, each of variance 2 sigma^2.
    return float(np.sqrt(np.mean(np.sum(change**2, axis=1)) / 4)) if len(change) else 1e-3


def _error_rad(arrays, rows: np.ndarray) -> float:
    """The tracker's whole error per axis at the extraction frames of ``rows`` (rms angle / sqrt 2)."""
    tracked, truth = arrays["tracked_head_pose"], arrays["true_head_pose"]
    frames = [extraction_frame(arrays, row) for row in rows]
    frames = [frame for frame in frames if np.all(np.isfinite(tracked[frame]))]
    if not frames:
        return 1e-3
    angles = np.arccos(np.clip(np.einsum("ij,ij->i", tracked[frames], truth[frames]), -1.0, 1.0))
    return float(np.sqrt(np.mean(angles**2) / 2))


class _Density:
    """The kernel densities of one subject's draws (per-toy means) at a set of poses, for any
    bandwidth: the squared distances are computed once, so that each bandwidth costs one
    exponential of them."""

    def __init__(self, poses: np.ndarray, means_by_toy: list[np.ndarray]):
        means = np.stack(means_by_toy)  # (toys, draws, 3)
        # Axis by axis, the sum is the one ((x - mu)**2).sum(axis=-1) gives, without its
        # (poses, toys, draws, 3) temporary.
        squared = sum((poses[:, None, None, axis] - means[None, :, :, axis]) ** 2 for axis in range(3))
        self.nearest = squared.min(axis=2)  # (poses, toys)
        # Shifted by the nearest mean's distance, the largest term of each sum is exp(0) = 1:
        # no underflow to log(0) however narrow the kernel (logsumexp's shift).
        squared -= self.nearest[:, :, None]
        self.excess = squared  # (poses, toys, draws), >= 0
        self.draws = means.shape[1]

    def log_likelihood(self, bandwidth_rad: float) -> np.ndarray:
        """log p(x | c) (poses, toys) with kernel width ``bandwidth_rad``."""
        variance = bandwidth_rad**2
        total = np.exp(self.excess / (-2 * variance)).sum(axis=2)
        return (np.log(total) - self.nearest / (2 * variance) - np.log(self.draws)
                - np.log(2 * np.pi * variance))


def _mixture(per_model: list[np.ndarray]) -> np.ndarray:
    """log p(x | c) of the models' (subjects') densities averaged in probability."""
    return logsumexp(np.stack(per_model), axis=0) - np.log(len(per_model))
