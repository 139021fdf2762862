"""Choosing the forward model by held-out evidence: k-fold cross-validation on babbling data.

Every candidate (each RBF width x ridge, each MLP size x L2) is scored on the
same folds against the *perceived* held-out hand positions -- the only truth
Nico has. The family and setting with the lowest cross-validated RMS error
wins and is refitted on all samples.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jattn.config import ForwardModelConfig
from jattn.learning.forward_model import ForwardModel, MLPNet, RBFNet, Scaling

FAMILY_CODES = {"rbf": 0, "mlp": 1}


@dataclass(frozen=True)
class Candidate:
    family: str
    first: float  # RBF width (scaled input units) or MLP hidden units
    second: float  # RBF ridge or MLP L2 weight
    cv_rmse_mm: float
    cv_median_mm: float
    cv_p95_mm: float

    def build(self, restarts: int) -> ForwardModel:
        if self.family == "rbf":
            return RBFNet(self.first, self.second)
        return MLPNet(int(self.first), self.second, restarts=restarts)


def select(joint_angles: np.ndarray, hand_m: np.ndarray, scaling: Scaling,
           settings: ForwardModelConfig, rng: np.random.Generator,
           families: tuple[str, ...] = ("rbf", "mlp")) -> list[Candidate]:
    """Cross-validate every candidate of ``families``; returns them best (lowest CV RMS) first."""
    folds_count = min(settings.folds, len(joint_angles))
    if folds_count < 2:
        raise ValueError(f"{len(joint_angles)} samples cannot be cross-validated")
    folds = np.array_split(rng.permutation(len(joint_angles)), folds_count)
    grid = []
    if "rbf" in families:
        grid += [("rbf", w, r) for w in settings.rbf_widths for r in settings.rbf_ridges]
    if "mlp" in families:
        grid += [("mlp", float(h), l2) for h in settings.mlp_hidden for l2 in settings.mlp_l2]
    seed = int(rng.integers(2**31))
    scored = []
    for family, first, second in grid:
        candidate = Candidate(family, first, second, np.nan, np.nan, np.nan)
        errors = []
        for index, test in enumerate(folds):
            train = np.concatenate([fold for j, fold in enumerate(folds) if j != index])
            model = candidate.build(settings.mlp_restarts).fit(
                joint_angles[train], hand_m[train], scaling, np.random.default_rng(seed))
            errors.append(np.linalg.norm(model.predict(joint_angles[test]) - hand_m[test], axis=1))
        error_mm = np.concatenate(errors) * 1000
        scored.append(Candidate(family, first, second, float(np.sqrt(np.mean(error_mm**2))),
                                float(np.median(error_mm)), float(np.percentile(error_mm, 95))))
    return sorted(scored, key=lambda c: c.cv_rmse_mm)


def table(candidates: list[Candidate]) -> np.ndarray:
    """Candidates as an (n, 6) array: family code, first, second, rmse, median, p95 (mm)."""
    return np.array([[FAMILY_CODES[c.family], c.first, c.second, c.cv_rmse_mm, c.cv_median_mm,
                      c.cv_p95_mm] for c in candidates])
