"""The paper's evaluation protocols (IV-B) as splits of one ``headpose`` artifact's samples
(``artifacts/headpose.Samples``).

- same-subject: ``train`` / ``test`` samples drawn without overlap from one
  subject's own set (paper: 80 / 20);
- cross-subject: a network trained on one subject's training samples, tested on
  every own-set sample of each other subject;
- mixed: ``mixed_train`` samples drawn evenly from the five own sets, tested on the
  independent mixed test set collected separately (``split`` 1; paper: 100 / 100).
"""

from __future__ import annotations

import numpy as np

from jattn.artifacts.headpose import Samples, check_mixed_training
from jattn.core.errors import InputError


def check_sizes(samples: Samples, train: int, test: int, mixed_train: int) -> None:
    """Refuse, naming the subject, data too small for the protocols (before any work)."""
    for k, name in enumerate(samples.subject_names):
        have = len(samples.own_rows(k))
        if have < train + test:
            raise InputError(
                f"headpose.npz: subject {name!r} has {have} valid samples, fewer than "
                f"evaluate.same_subject_train + same_subject_test = {train + test}; collect more "
                f"(collect.samples_per_subject) or lower those")
    check_mixed_training(samples, mixed_train)
    if not len(samples.mixed_test_rows()):
        raise InputError("headpose.npz has no valid mixed test samples (collect.mixed_test_samples)")


def same_subject_split(samples: Samples, subject: int, train: int, test: int,
                       rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Disjoint training and test rows from one subject's own set."""
    rows = rng.permutation(samples.own_rows(subject))
    return np.sort(rows[:train]), np.sort(rows[train:train + test])
