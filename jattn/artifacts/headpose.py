"""Reading a ``headpose`` artifact: the learner's samples, and where each episode's sample was taken.

A sample is what Nico recorded for one point: the caregiver's head pose and the
perceived position of the toy Nico pointed at, whose index is the label every
accuracy is scored against (the paper's "recognition rate"). Which toy the person
really looked at (``truth``) is kept beside it for scoring only. Only valid samples
(a head pose was tracked at extraction) take part.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jattn.core.errors import InputError
from jattn.core.shares import even_shares

# ``split``: a subject's own set, the independent mixed test set, or her points from another seat
# (``eyes.moved_seat_samples``).
OWN, MIXED_TEST, MOVED_SEAT = 0, 1, 2


# What the joint-attention network reads (``eyes.read`` records the gaze the last two need):
# her head pose (the paper's), her gaze (head and eyes), or where her gaze ray meets the toys'
# plane -- her face's place and her gaze together, which does not depend on where she sits.
INPUTS = ("head", "head+eyes", "ray")


def input_slug(kind: str) -> str:
    """An input's name where a name may not hold "+": ``head_eyes``."""
    return kind.replace("+", "_")


def input_suffix(kind: str) -> str:
    """The suffix of an input's arrays and metrics (none for the head's arrays, the paper's)."""
    return "" if kind == "head" else "__" + input_slug(kind)


def network_input(arrays: dict[str, np.ndarray], kind: str) -> np.ndarray:
    """(N, 3) what the network reads of each sample (``INPUTS``; NaN where Nico could not read it).
    ``ray``: the point (m, robot frame) where her gaze ray, from between her eyes as Nico placed
    them, meets the horizontal plane of the toys as Nico perceived them."""
    if kind == "head":
        return arrays["head_pose"]
    if "gaze_pose" not in arrays:
        raise InputError(f"headpose.npz has no gaze samples for the {kind!r} input: collect it with "
                         "eyes.read: true")
    if kind == "head+eyes":
        return arrays["gaze_pose"]
    if kind != "ray":
        raise ValueError(f"unknown network input {kind!r}")
    return ray_point(arrays["gaze_origin_m"], arrays["gaze_pose"], toy_plane_y(arrays["toy_perceived_m"]))


def toy_plane_y(toys_perceived_m: np.ndarray) -> float:
    """The height (robot Y) of the toys' plane as Nico perceived them."""
    return float(np.mean(np.asarray(toys_perceived_m)[:, 1]))


def ray_point(origin_m: np.ndarray, direction: np.ndarray, plane_y: float) -> np.ndarray:
    """(N, 3) where rays from ``origin_m`` along ``direction`` (N, 3 each) meet the plane Y =
    ``plane_y``; NaN for a ray that does not come down to it."""
    origin_m, direction = np.atleast_2d(origin_m), np.atleast_2d(direction)
    with np.errstate(divide="ignore", invalid="ignore"):
        along = (plane_y - origin_m[:, 1]) / direction[:, 1]
    point = origin_m + along[:, None] * direction
    point[~(along > 0)] = np.nan
    return point


@dataclass(frozen=True)
class Samples:
    """The learner's data (head_pose, target_m, label) and scoring truth, row for row.
    ``head_pose`` is what the network reads: her head pose unless ``from_arrays`` was given
    another of ``INPUTS``."""

    head_pose: np.ndarray  # (N, 3) unit, robot frame; NaN where not tracked
    target_m: np.ndarray  # (N, 3) perceived position of the toy Nico pointed at
    label: np.ndarray  # (N,) that toy's index
    truth: np.ndarray  # (N,) the toy the person looked at (scoring only)
    subject: np.ndarray  # (N,)
    split: np.ndarray  # (N,) OWN or MIXED_TEST
    valid: np.ndarray  # (N,)
    subject_names: tuple[str, ...]
    toys_m: np.ndarray  # (6, 3) perceived toy positions: the candidates a prediction snaps to

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray], kind: str = "head", common: bool = False) -> Samples:
        """The samples with network input ``kind``; ``common``: only the rows every one of
        ``INPUTS`` can read (the same samples for each, when they are compared)."""
        inputs = network_input(arrays, kind)
        valid = arrays["sample_valid"] & np.all(np.isfinite(inputs), axis=1)
        if common:
            for other in INPUTS:
                valid &= np.all(np.isfinite(network_input(arrays, other)), axis=1)
        return cls(inputs, arrays["toy_position_m"], arrays["intended_toy"],
                   arrays["attended_toy"], arrays["subject"], arrays["split"], valid,
                   tuple(str(name) for name in arrays["subject_names"]), arrays["toy_perceived_m"])

    def own_rows(self, subject: int) -> np.ndarray:
        return np.flatnonzero(self.valid & (self.split == OWN) & (self.subject == subject))

    def mixed_test_rows(self) -> np.ndarray:
        return np.flatnonzero(self.valid & (self.split == MIXED_TEST))

    def moved_seat_rows(self, subject: int) -> np.ndarray:
        return np.flatnonzero(self.valid & (self.split == MOVED_SEAT) & (self.subject == subject))


def extraction_frame(arrays: dict[str, np.ndarray], row: int) -> int:
    """Index (into the artifact's 10 Hz traces) of episode ``row``'s extraction frame."""
    start, stop = arrays["frame_start"][row], arrays["frame_start"][row + 1]
    when = arrays["complete_s"][row] + arrays["extraction_s"][row]
    return int(start + np.argmin(np.abs(arrays["times_s"][start:stop] - when)))


def check_mixed_training(samples: Samples, total: int) -> None:
    """Refuse, naming the subject, own sets too small for ``mixed_training_rows(total)``."""
    for k, (name, share) in enumerate(zip(samples.subject_names, even_shares(total, len(samples.subject_names)),
                                          strict=True)):
        have = len(samples.own_rows(k))
        if have < share:
            raise InputError(f"headpose.npz: subject {name!r} has {have} valid samples, fewer than its "
                             f"{share} of rbfn.mixed_train_samples = {total}; collect more "
                             "(collect.samples_per_subject) or lower it")


def mixed_training_rows(samples: Samples, total: int, rng: np.random.Generator) -> np.ndarray:
    """``total`` rows drawn evenly (as far as it divides) from every subject's own set."""
    counts = even_shares(total, len(samples.subject_names))
    rows = [rng.choice(samples.own_rows(k), size=count, replace=False) for k, count in enumerate(counts)]
    return np.sort(np.concatenate(rows))
