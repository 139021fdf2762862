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

OWN, MIXED_TEST = 0, 1  # ``split``: a subject's own set, or the independent mixed test set


@dataclass(frozen=True)
class Samples:
    """The learner's data (head_pose, target_m, label) and scoring truth, row for row."""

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
    def from_arrays(cls, arrays: dict[str, np.ndarray]) -> Samples:
        return cls(arrays["head_pose"], arrays["toy_position_m"], arrays["intended_toy"],
                   arrays["attended_toy"], arrays["subject"], arrays["split"], arrays["sample_valid"],
                   tuple(str(name) for name in arrays["subject_names"]), arrays["toy_perceived_m"])

    def own_rows(self, subject: int) -> np.ndarray:
        return np.flatnonzero(self.valid & (self.split == OWN) & (self.subject == subject))

    def mixed_test_rows(self) -> np.ndarray:
        return np.flatnonzero(self.valid & (self.split == MIXED_TEST))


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
