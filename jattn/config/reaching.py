"""The sections of the reaching stages: ``babble``, ``forward_model`` (``train-reach``), ``point``
(and its controller) and ``curve`` (``reach-curve``)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from jattn.config.fields import bounded
from jattn.config.world import GazeConfig


@dataclass(frozen=True)
class BabbleRangesConfig:
    """Per-joint [low, high] babbling range in degrees, inside the joint limits."""

    shoulder_flexion_deg: tuple[float, ...] = bounded(length=2, default=(0.0, 95.0))
    shoulder_abduction_deg: tuple[float, ...] = bounded(length=2, default=(-45.0, 50.0))
    humeral_rotation_deg: tuple[float, ...] = bounded(length=2, default=(-40.0, 60.0))
    elbow_flexion_deg: tuple[float, ...] = bounded(length=2, default=(0.0, 110.0))
    wrist_flexion_deg: tuple[float, ...] = bounded(length=2, default=(-60.0, 60.0))
    wrist_deviation_deg: tuple[float, ...] = bounded(length=2, default=(-20.0, 25.0))


@dataclass(frozen=True)
class BabbleConfig:
    samples: int = bounded(ge=1, le=100_000, default=120)
    max_attempts_per_sample: int = bounded(ge=1, le=10_000, default=50)
    extended_share: float = bounded(ge=0, le=1, default=0.0)
    extended_elbow_deg: float = bounded(gt=0, le=90, default=15.0)
    gaze: GazeConfig = field(default_factory=GazeConfig)
    search_gazes: tuple[GazeConfig, ...] = ()
    joint_ranges: BabbleRangesConfig = field(default_factory=BabbleRangesConfig)


@dataclass(frozen=True)
class ForwardModelConfig:
    """``train-reach``: the candidate networks, chosen between by k-fold cross-validation."""

    families: tuple[Literal["rbf", "rbf_ard", "mlp"], ...] = bounded(min_length=1,
                                                                     default=("rbf", "rbf_ard"))
    folds: int = bounded(ge=2, le=20, default=5)
    edge_share: float = bounded(gt=0, lt=1, default=0.2)
    pointing_min_extended_samples: int = bounded(ge=0, le=100_000, default=10)
    pointing_max_edge_rmse_mm: float = bounded(gt=0, default=25.0)
    rbf_widths: tuple[float, ...] = bounded(gt=0, min_length=1, default=(0.8, 1.2, 1.8, 2.5, 3.5, 5.0))
    rbf_ridges: tuple[float, ...] = bounded(gt=0, min_length=1, default=(1e-12, 1e-10, 1e-8, 1e-6, 1e-4))
    mlp_hidden: tuple[int, ...] = bounded(ge=1, min_length=1, le=512, default=(16, 32, 64))
    mlp_l2: tuple[float, ...] = bounded(ge=0, min_length=1, default=(1e-5, 1e-4, 1e-3))
    mlp_restarts: int = bounded(ge=1, le=20, default=2)
    evidence_restarts: int = bounded(ge=0, le=20, default=2)
    fresh_poses: int = bounded(ge=10, le=100_000, default=300)
    jacobian_poses: int = bounded(ge=1, le=10_000, default=50)


@dataclass(frozen=True)
class ControllerConfig:
    """The reaching/pointing controller (jattn/learning/reaching.py), per 10 Hz tick."""

    gain: float = bounded(gt=0, le=1, default=0.5)
    max_step_rad: float = bounded(gt=0, le=1, default=0.15)
    singular_threshold: float = bounded(ge=0, default=0.02)
    max_damping: float = bounded(ge=0, default=0.05)
    max_ticks: int = bounded(ge=1, le=10_000, default=100)
    tolerance_m: float = bounded(gt=0, default=0.003)
    stall_m: float = bounded(ge=0, default=0.002)
    stall_ticks: int = bounded(ge=1, le=1000, default=4)
    settle_rad: float = bounded(gt=0, default=0.01)
    extension_tolerance_rad: float = bounded(ge=0, le=1.0, default=0.21)


@dataclass(frozen=True)
class PointConfig:
    """``point``: reaching and pointing evaluation."""

    controller: ControllerConfig = field(default_factory=ControllerConfig)
    start_deg: tuple[float, ...] = bounded(length=6, default=(20.0, 10.0, 0.0, 60.0, 0.0, 0.0))
    eye_pitch_deg: float = bounded(ge=-30, le=30, default=10.0)
    table_gaze: GazeConfig = field(default_factory=lambda: GazeConfig(neck_pitch_deg=30.0))
    reachable_targets: int = bounded(ge=1, le=10_000, default=30)
    far_targets: int = bounded(ge=0, le=10_000, default=20)
    far_distance_m: tuple[float, ...] = bounded(gt=0, length=2, default=(0.45, 0.9))
    ik_iterations: int = bounded(ge=1, le=10_000, default=200)


@dataclass(frozen=True)
class CurveConfig:
    """``reach-curve``: forward-model and reaching error against the babbling budget."""

    budgets: tuple[int, ...] = bounded(ge=2, min_length=1, default=(15, 30, 60, 120, 240, 480))
    family: Literal["rbf", "rbf_ard"] = "rbf_ard"
    seeds: int = bounded(ge=1, le=100, default=3)
    reach_targets: int = bounded(ge=1, le=10_000, default=10)

