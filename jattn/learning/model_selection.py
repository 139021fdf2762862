"""Choosing the forward model by held-out evidence: k-fold cross-validation on babbling data.

Every candidate (each RBF width x ridge, the evidence-tuned RBF net with a width
per joint, each MLP size x L2) is scored on the same folds against the
*perceived* held-out hand positions -- the only truth Nico has. The family and
setting with the lowest cross-validated RMS error wins and is refitted on all
samples. (The evidence-tuned net sets its own widths on each training fold, so
its CV error is that of the whole procedure.)

Pointing ends with the elbow straight, at the edge of the babbled range, where
interior folds say little. ``edge_rmse_mm`` is Nico's own estimate of the
chosen model's error there (trained without the babbled poses with the
straightest elbows, tested on them), and ``pointing_support`` turns it and the
babbling set's coverage into a verdict that ``train-reach`` reports.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jattn.config import ForwardModelConfig
from jattn.learning.forward_model import EvidenceRBFNet, ForwardModel, MLPNet, RBFNet, Scaling
from jattn.world.nico.model import ELBOW_FLEXION

FAMILY_CODES = {"rbf": 0, "mlp": 1, "rbf_ard": 2}


@dataclass(frozen=True)
class Candidate:
    family: str
    first: float  # RBF width (scaled input units) or MLP hidden units (NaN: set by the evidence)
    second: float  # RBF ridge or MLP L2 weight (NaN: set by the evidence)
    cv_rmse_mm: float
    cv_median_mm: float
    cv_p95_mm: float

    def build(self, settings: ForwardModelConfig) -> ForwardModel:
        if self.family == "rbf":
            return RBFNet(self.first, self.second)
        if self.family == "rbf_ard":
            return EvidenceRBFNet(restarts=settings.evidence_restarts)
        return MLPNet(int(self.first), self.second, restarts=settings.mlp_restarts)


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
    if "rbf_ard" in families:
        grid += [("rbf_ard", np.nan, np.nan)]
    if "mlp" in families:
        grid += [("mlp", float(h), l2) for h in settings.mlp_hidden for l2 in settings.mlp_l2]
    seed = int(rng.integers(2**31))
    scored = []
    for family, first, second in grid:
        candidate = Candidate(family, first, second, np.nan, np.nan, np.nan)
        errors = []
        for index, test in enumerate(folds):
            train = np.concatenate([fold for j, fold in enumerate(folds) if j != index])
            model = candidate.build(settings).fit(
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


def edge_split(joint_angles: np.ndarray, share: float) -> tuple[np.ndarray, np.ndarray]:
    """(train, test) indices: test is the ``share`` of samples with the straightest elbow."""
    order = np.argsort(joint_angles[:, ELBOW_FLEXION], kind="stable")
    count = int(np.clip(round(share * len(order)), 1, len(order) - 1))
    return np.sort(order[count:]), np.sort(order[:count])


def edge_rmse_mm(candidate: Candidate, joint_angles: np.ndarray, hand_m: np.ndarray, scaling: Scaling,
                 settings: ForwardModelConfig, rng: np.random.Generator) -> float:
    """RMS error (mm) on the straightest-elbow ``edge_share`` of the samples, trained on the rest."""
    train, test = edge_split(joint_angles, settings.edge_share)
    model = candidate.build(settings).fit(joint_angles[train], hand_m[train], scaling, rng)
    error_mm = np.linalg.norm(model.predict(joint_angles[test]) - hand_m[test], axis=1) * 1000
    return float(np.sqrt(np.mean(error_mm**2)))


def pointing_support(extended_samples: int, edge_rmse: float, settings: ForwardModelConfig) -> list[str]:
    """Why this babbling set cannot be trusted to point from (empty when it can)."""
    issues = []
    if extended_samples < settings.pointing_min_extended_samples:
        issues.append(f"only {extended_samples} of its poses have the elbow near straight, where "
                      f"pointing ends (forward_model.pointing_min_extended_samples: "
                      f"{settings.pointing_min_extended_samples})")
    if not edge_rmse <= settings.pointing_max_edge_rmse_mm:
        issues.append(f"the model's error on its held-out stretched-arm poses is {edge_rmse:.0f} mm "
                      f"(forward_model.pointing_max_edge_rmse_mm: {settings.pointing_max_edge_rmse_mm:g})")
    return issues
