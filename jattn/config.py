"""Typed configuration: YAML files -> frozen dataclasses, validated with key paths.

A config file has one section per concern (``run``, ``world``, ``babble``…).
Loading refuses unknown keys, wrong types and out-of-range values with an
``InputError`` naming the file and the dotted key. ``--set a.b=value``
overrides are applied to the raw mapping before validation, so they are
checked exactly like file values.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import yaml

from jattn.core.errors import InputError
from jattn.run_name import RUN_NAME, RUN_NAME_RULE


def _range(*, ge: float | None = None, gt: float | None = None, le: float | None = None,
           lt: float | None = None, length: int | None = None, min_length: int | None = None,
           **kwargs: Any) -> Any:
    """A dataclass field with bounds (checked on load) for numbers or each item of a list."""
    bounds = {"ge": ge, "gt": gt, "le": le, "lt": lt, "length": length, "min_length": min_length}
    return field(metadata={k: v for k, v in bounds.items() if v is not None}, **kwargs)


@dataclass(frozen=True)
class RunConfig:
    name: str = "default"
    seed: int = _range(ge=0, default=7)


@dataclass(frozen=True)
class CameraConfig:
    """Nico's peripheral eye cameras (both eyes identical)."""

    width_px: int = _range(ge=32, le=1280, default=320)
    height_px: int = _range(ge=24, le=960, default=240)
    vfov_deg: float = _range(gt=10, lt=150, default=75.0)
    near_m: float = _range(gt=0, default=0.02)
    far_m: float = _range(gt=0, default=3.0)
    # The sensor (world/sensor.py): ``noise`` scales its read and shot noise; 0 switches the
    # whole sensor model off (the renderer's pixels as they are, blur included).
    noise: float = _range(ge=0, le=100, default=0.0)
    read_noise_dn: float = _range(ge=0, le=100, default=1.0)
    shot_noise_dn2_per_dn: float = _range(ge=0, le=10, default=0.03)
    blur_px: float = _range(ge=0, le=5, default=0.7)


@dataclass(frozen=True)
class ToyConfig:
    """One toy on the table: a coloured sphere resting on the table top."""

    animal: str
    x_m: float
    z_m: float
    rgb: tuple[float, ...] = _range(ge=0, le=1, length=3)
    radius_m: float = _range(gt=0.005, lt=0.2, default=0.04)


@dataclass(frozen=True)
class TableConfig:
    """Table top parallel to the robot X-Z plane (Y = top_y_m, Y points down)."""

    top_y_m: float = _range(gt=0, default=0.25)
    near_edge_z_m: float = _range(ge=0, default=0.12)
    depth_m: float = _range(gt=0, default=0.85)
    width_m: float = _range(gt=0, default=1.0)
    rgb: tuple[float, ...] = _range(ge=0, le=1, length=3, default=(0.55, 0.5, 0.45))


@dataclass(frozen=True)
class HandMarkerConfig:
    """Each hand is a fist in a coloured mitten (a ball) that Nico's vision tracks."""

    radius_m: float = _range(gt=0.005, lt=0.05, default=0.025)
    right_rgb: tuple[float, ...] = _range(ge=0, le=1, length=3, default=(1.0, 1.0, 0.0))
    left_rgb: tuple[float, ...] = _range(ge=0, le=1, length=3, default=(0.55, 0.0, 1.0))


@dataclass(frozen=True)
class WorldConfig:
    arm: Literal["left", "right"] = "right"
    camera: CameraConfig = field(default_factory=CameraConfig)
    table: TableConfig = field(default_factory=TableConfig)
    toys: dict[str, ToyConfig] = field(default_factory=dict)
    hand_marker: HandMarkerConfig = field(default_factory=HandMarkerConfig)


@dataclass(frozen=True)
class GazeConfig:
    """A head/eye pose in degrees (Nico's 7 head joints; unnamed joints stay at 0)."""

    neck_yaw_deg: float = 0.0
    neck_pitch_deg: float = 0.0
    neck_roll_deg: float = 0.0
    head_pitch_deg: float = 0.0
    eye_pitch_deg: float = 0.0
    left_eye_yaw_deg: float = 0.0
    right_eye_yaw_deg: float = 0.0


@dataclass(frozen=True)
class BabbleRangesConfig:
    """Per-joint [low, high] babbling range in degrees, inside the joint limits."""

    shoulder_flexion_deg: tuple[float, ...] = _range(length=2, default=(0.0, 95.0))
    shoulder_abduction_deg: tuple[float, ...] = _range(length=2, default=(-45.0, 50.0))
    humeral_rotation_deg: tuple[float, ...] = _range(length=2, default=(-40.0, 60.0))
    elbow_flexion_deg: tuple[float, ...] = _range(length=2, default=(0.0, 110.0))
    wrist_flexion_deg: tuple[float, ...] = _range(length=2, default=(-60.0, 60.0))
    wrist_deviation_deg: tuple[float, ...] = _range(length=2, default=(-20.0, 25.0))


@dataclass(frozen=True)
class BabbleConfig:
    samples: int = _range(ge=1, le=100_000, default=120)
    max_attempts_per_sample: int = _range(ge=1, le=10_000, default=50)
    extended_share: float = _range(ge=0, le=1, default=0.0)
    extended_elbow_deg: float = _range(gt=0, le=90, default=15.0)
    gaze: GazeConfig = field(default_factory=GazeConfig)
    search_gazes: tuple[GazeConfig, ...] = ()
    joint_ranges: BabbleRangesConfig = field(default_factory=BabbleRangesConfig)


@dataclass(frozen=True)
class ForwardModelConfig:
    """``train-reach``: the candidate networks, chosen between by k-fold cross-validation."""

    families: tuple[Literal["rbf", "rbf_ard", "mlp"], ...] = _range(min_length=1,
                                                                   default=("rbf", "rbf_ard"))
    folds: int = _range(ge=2, le=20, default=5)
    edge_share: float = _range(gt=0, lt=1, default=0.2)
    pointing_min_extended_samples: int = _range(ge=0, le=100_000, default=10)
    pointing_max_edge_rmse_mm: float = _range(gt=0, default=25.0)
    rbf_widths: tuple[float, ...] = _range(gt=0, default=(0.8, 1.2, 1.8, 2.5, 3.5, 5.0))
    rbf_ridges: tuple[float, ...] = _range(gt=0, default=(1e-12, 1e-10, 1e-8, 1e-6, 1e-4))
    mlp_hidden: tuple[int, ...] = _range(ge=1, le=512, default=(16, 32, 64))
    mlp_l2: tuple[float, ...] = _range(ge=0, default=(1e-5, 1e-4, 1e-3))
    mlp_restarts: int = _range(ge=1, le=20, default=2)
    evidence_restarts: int = _range(ge=0, le=20, default=2)
    fresh_poses: int = _range(ge=10, le=100_000, default=300)
    jacobian_poses: int = _range(ge=1, le=10_000, default=50)


@dataclass(frozen=True)
class ControllerConfig:
    """The reaching/pointing controller (jattn/learning/reaching.py), per 10 Hz tick."""

    gain: float = _range(gt=0, le=1, default=0.5)
    max_step_rad: float = _range(gt=0, le=1, default=0.15)
    singular_threshold: float = _range(ge=0, default=0.02)
    max_damping: float = _range(ge=0, default=0.05)
    max_ticks: int = _range(ge=1, le=10_000, default=100)
    tolerance_m: float = _range(gt=0, default=0.003)
    stall_m: float = _range(ge=0, default=0.002)
    stall_ticks: int = _range(ge=1, le=1000, default=4)
    settle_rad: float = _range(gt=0, default=0.01)
    extension_tolerance_rad: float = _range(ge=0, le=1.0, default=0.21)


@dataclass(frozen=True)
class PointConfig:
    """``point``: reaching and pointing evaluation."""

    controller: ControllerConfig = field(default_factory=ControllerConfig)
    start_deg: tuple[float, ...] = _range(length=6, default=(20.0, 10.0, 0.0, 60.0, 0.0, 0.0))
    eye_pitch_deg: float = _range(ge=-30, le=30, default=10.0)
    table_gaze: GazeConfig = field(default_factory=lambda: GazeConfig(neck_pitch_deg=30.0))
    reachable_targets: int = _range(ge=1, le=10_000, default=30)
    far_targets: int = _range(ge=0, le=10_000, default=20)
    far_distance_m: tuple[float, ...] = _range(gt=0, length=2, default=(0.45, 0.9))
    ik_iterations: int = _range(ge=1, le=10_000, default=200)


@dataclass(frozen=True)
class CurveConfig:
    """``reach-curve``: forward-model and reaching error against the babbling budget."""

    budgets: tuple[int, ...] = _range(ge=2, min_length=1, default=(15, 30, 60, 120, 240, 480))
    family: Literal["rbf", "rbf_ard"] = "rbf_ard"
    seeds: int = _range(ge=1, le=100, default=3)
    reach_targets: int = _range(ge=1, le=10_000, default=10)


@dataclass(frozen=True)
class SubjectConfig:
    """One simulated caregiver (jattn/world/subjects.py says how each number is used)."""

    style: Literal["M", "P", "L"]
    latency_mean_s: float = _range(ge=0, lt=10)
    latency_sd_s: float = _range(ge=0, lt=5)
    head_share: float = _range(gt=0, le=1)
    dwell_s: float = _range(gt=0, lt=10)
    head_share_sd: float = _range(ge=0, lt=0.5, default=0.05)
    seat_offset_m: tuple[float, ...] = _range(length=3, default=(0.0, 0.0, 0.0))


@dataclass(frozen=True)
class PopulationConfig:
    """Where generated subjects come from (``collect.extra_subjects``)."""

    latency_mean_s: dict[str, float] = field(default_factory=lambda: {"M": 1.7, "P": 1.1, "L": 1.6})
    latency_between_sd_s: float = _range(ge=0, default=0.1)
    latency_within_sd_s: float = _range(ge=0, default=0.3)
    head_share_range: tuple[float, ...] = _range(gt=0, le=1, length=2, default=(0.3, 0.9))
    dwell_range_s: dict[str, tuple[float, float]] = field(default_factory=lambda: {
        "M": (2.2, 3.5), "P": (1.5, 2.5), "L": (0.7, 1.4)})
    seat_jitter_m: tuple[float, ...] = _range(ge=0, length=3, default=(0.05, 0.04, 0.05))


@dataclass(frozen=True)
class CaregiverConfig:
    head_centre_m: tuple[float, ...] = _range(length=3, default=(0.02, -0.22, 1.05))
    ambiguity_deg: float = _range(ge=0, le=45, default=3.0)
    turn_base_s: float = _range(gt=0, lt=2, default=0.22)
    turn_s_per_deg: float = _range(ge=0, lt=0.1, default=0.007)
    turn_spread: float = _range(ge=0, lt=1, default=0.15)
    min_latency_s: float = _range(ge=0, lt=2, default=0.2)
    follow_onset_s: float = _range(ge=0, lt=5, default=0.5)
    follow_share: float = _range(gt=0, lt=1, default=0.5)
    # Postural sway of her head on top of her movements (world/sway.py); 0: a head that is
    # perfectly still between movements.
    sway_sd_deg: float = _range(ge=0, le=10, default=0.0)
    sway_time_constant_s: float = _range(gt=0, le=60, default=1.0)
    subjects: dict[str, SubjectConfig] = field(default_factory=dict)
    population: PopulationConfig = field(default_factory=PopulationConfig)


@dataclass(frozen=True)
class ChoiceConfig:
    """Nico's online network, toy-choice policies and stopping rule (learning/toy_choice)."""

    spreads: tuple[float, ...] = _range(gt=0, min_length=1, default=(0.03, 0.05, 0.08, 0.12, 0.2, 0.3))
    goals: tuple[float, ...] = _range(ge=0, min_length=1, default=(0.0, 3.0e-4, 1.0e-3, 3.0e-3))
    folds: int = _range(ge=2, le=20, default=5)
    max_units: int = _range(ge=1, le=100_000, default=1000)  # newrb's default: as many as samples
    reselect_every: int = _range(ge=1, le=10_000, default=10)  # samples between CV choices of the pair
    committee_size: int = _range(ge=2, le=100, default=5)
    warmup_per_toy: int = _range(ge=0, le=100, default=1)
    target: float = _range(gt=0, le=1, default=0.9)  # the estimate at which ``estimate`` stops
    patience: int = _range(ge=1, le=10_000, default=20)  # samples without a gain of min_gain: stop
    min_gain: float = _range(ge=0, le=1, default=0.02)
    min_samples: int = _range(ge=2, le=10_000, default=20)


@dataclass(frozen=True)
class CollectConfig:
    """``collect-headpose``: the active data collection of paper III-B."""

    samples_per_subject: int = _range(ge=1, le=100_000, default=100)
    mixed_test_samples: int = _range(ge=0, le=100_000, default=100)
    extra_subjects: int = _range(ge=0, le=1000, default=0)
    extraction: Literal["fixed", "learned"] = "fixed"
    extraction_delay_s: float = _range(ge=0, lt=20, default=2.0)
    start_jitter_deg: float = _range(ge=0, le=30, default=4.0)
    look_at_toy_s: float = _range(gt=0, default=1.0)
    before_point_s: float = _range(ge=0, default=0.5)
    hold_s: float = _range(ge=0, default=2.0)
    retract_s: float = _range(gt=0, default=1.0)
    after_point_s: float = _range(gt=0, default=7.0)
    box_filter_frames: int = _range(ge=1, le=200, default=20)
    # The delay estimator's "still": Nico's threshold learned from watching each caregiver sit
    # still before her first point, and the reading for a jittery tracker (episodes/stillness.py,
    # learning/social_delay.py); or fixed at rest_speed_deg_s, the longest still run.
    stillness: Literal["learned", "fixed"] = "fixed"
    rest_speed_deg_s: float = _range(gt=0, lt=100, default=8.0)
    still_watch_s: float = _range(ge=1, le=60, default=5.0)
    rest_speed_sds: float = _range(gt=0, le=20, default=3.0)
    face_search_gaze: GazeConfig = field(default_factory=lambda: GazeConfig(neck_pitch_deg=-10.0))
    perception: Literal["rendered", "statistical"] = "rendered"
    calibration_frames: int = _range(ge=20, le=100_000, default=1500)
    calibration_neighbours: int = _range(ge=1, le=100, default=5)
    # Beyond the paper (learning/toy_choice): which toy Nico points at next, and when it stops.
    toy_choice: Literal["uniform", "margin", "committee", "balanced"] = "uniform"
    stop: Literal["fixed", "estimate"] = "fixed"
    choice: ChoiceConfig = field(default_factory=lambda: ChoiceConfig())


@dataclass(frozen=True)
class RbfnConfig:
    """``train-rbfn``: the joint-attention network and its (spread, goal) selection (docs/design.md §6)."""

    spreads: tuple[float, ...] = _range(gt=0, default=(0.02, 0.03, 0.05, 0.08, 0.12, 0.2, 0.3, 0.5, 0.8))
    goals: tuple[float, ...] = _range(ge=0, default=(0.0, 1.0e-4, 3.0e-4, 1.0e-3, 3.0e-3, 1.0e-2))
    folds: int = _range(ge=2, le=20, default=5)
    max_units: int = _range(ge=1, le=100_000, default=1000)
    mixed_train_samples: int = _range(ge=1, le=100_000, default=100)


@dataclass(frozen=True)
class EvaluateConfig:
    """``evaluate``: the paper's protocols, the peers, the Bayes bound and the closed loop."""

    same_subject_train: int = _range(ge=2, le=100_000, default=80)
    same_subject_test: int = _range(ge=1, le=100_000, default=20)
    repeats: int = _range(ge=1, le=10_000, default=20)
    peer_folds: int = _range(ge=2, le=20, default=5)
    knn_neighbours: tuple[int, ...] = _range(ge=1, default=(1, 3, 5, 9))
    svc_c: tuple[float, ...] = _range(gt=0, default=(1.0, 10.0, 100.0))
    svc_gamma: tuple[float, ...] = _range(gt=0, default=(10.0, 100.0, 1000.0))
    logistic_c: tuple[float, ...] = _range(gt=0, default=(1.0, 10.0, 100.0, 1000.0))
    bayes_draws: int = _range(ge=10, le=1_000_000, default=400)
    bayes_test_poses: int = _range(ge=10, le=1_000_000, default=3000)
    closed_loop_trials: int = _range(ge=0, le=100_000, default=100)
    closed_loop_onset_s: float = _range(ge=0.5, lt=10, default=1.0)
    closed_loop_watch_s: float = _range(gt=0, lt=60, default=8.0)
    settle_window_frames: int = _range(ge=2, le=50, default=5)
    settle_deg: float = _range(gt=0, lt=20, default=1.5)
    settle_away_deg: float = _range(gt=0, lt=45, default=5.0)


@dataclass(frozen=True)
class LearnersConfig:
    """``compare-learners``: three joint-attention learners on one world per seed (Fig. 8)."""

    seeds: tuple[int, ...] = _range(ge=0, min_length=1, default=(0, 1, 2, 3, 4))
    # population: each seed draws its own caregivers (intervals over seeds are over people);
    # named: caregiver.subjects on every seed.
    people: Literal["population", "named"] = "population"
    caregivers: int = _range(ge=1, le=50, default=5)  # drawn per seed (people: population)
    test_trials_per_subject: int = _range(ge=1, le=100_000, default=100)
    levels: tuple[float, ...] = _range(gt=0, lt=1, min_length=1, default=(0.6, 0.7, 0.8))
    # Experience at each checkpoint: mixed counts all caregivers' together, same one caregiver's.
    active_checkpoints: tuple[int, ...] = _range(ge=2, min_length=1, default=(5, 10, 20, 50, 100, 200, 500))
    active_same_checkpoints: tuple[int, ...] = _range(ge=2, min_length=1, default=(3, 5, 10, 20, 50, 100))
    passive_checkpoints: tuple[int, ...] = _range(ge=1, min_length=1,
                                                  default=(1000, 3000, 10_000, 30_000, 100_000, 300_000))
    passive_same_checkpoints: tuple[int, ...] = _range(ge=1, min_length=1,
                                                       default=(1000, 3000, 10_000, 30_000, 100_000))
    reinforcement_checkpoints: tuple[int, ...] = _range(ge=1, min_length=1,
                                                        default=(1000, 3000, 10_000, 30_000, 100_000, 300_000))
    reinforcement_same_checkpoints: tuple[int, ...] = _range(ge=1, min_length=1,
                                                             default=(1000, 3000, 10_000, 30_000, 100_000))
    rl_session_steps: int = _range(ge=1, default=3000)
    rl_pause_s: float = _range(ge=0, lt=60, default=1.0)
    reinforcement_algorithm: Literal["sarsa", "q_learning"] = "sarsa"
    # Overrides of learning/active.ActiveParameters, learning/passive.PassiveParameters and
    # learning/reinforcement.ReinforcementParameters.
    active: dict[str, float] = field(default_factory=dict)
    passive: dict[str, float] = field(default_factory=dict)
    reinforcement: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class TuningConfig:
    """``tune-learners``: the same search for every learner's unsourced parameters."""

    seeds: tuple[int, ...] = _range(ge=0, min_length=1, default=(1000, 1001))
    # A scrambled Sobol design of at least this many candidates per tuned dimension (rounded
    # up to a power of two), after the module's defaults.
    candidates_per_dimension: int = _range(ge=1, le=1000, default=8)


@dataclass(frozen=True)
class ActiveConfig:
    """``active``: the toy-choice policies against uniform on one statistical world per seed."""

    seeds: tuple[int, ...] = _range(ge=0, min_length=1, default=(0, 1, 2, 3, 4))
    policies: tuple[Literal["uniform", "margin", "committee", "balanced"], ...] = (
        "uniform", "margin", "committee", "balanced")
    budget: int = _range(ge=2, le=10_000, default=100)  # points per caregiver (the paper's 100)
    checkpoints: tuple[int, ...] = _range(ge=2, min_length=1, default=(5, 10, 20, 30, 50, 75, 100))
    test_trials_per_subject: int = _range(ge=1, le=100_000, default=100)
    # Accuracies whose crossing, per seed, compares the policies. Below uniform's plateau at
    # default size (same-subject ~96%, mixed ~81% from ~50 points on), where the curves still
    # climb: a crossing read on the plateau is decided by noise.
    levels_same: tuple[float, ...] = _range(gt=0, lt=1, min_length=1, default=(0.8, 0.9))
    levels_mixed: tuple[float, ...] = _range(gt=0, lt=1, min_length=1, default=(0.6, 0.7))


@dataclass(frozen=True)
class RenderConfig:
    """Scene renders: Nico's pose and an observer camera (robot-frame points, m)."""

    gaze: GazeConfig = field(default_factory=GazeConfig)
    arm_deg: tuple[float, ...] = _range(length=6, default=(60.0, 10.0, 0.0, 30.0, 0.0, 0.0))
    observer_eye_m: tuple[float, ...] = _range(length=3, default=(0.35, -0.45, 1.1))
    observer_target_m: tuple[float, ...] = _range(length=3, default=(0.0, 0.15, 0.3))
    fig2_eye_m: tuple[float, ...] = _range(length=3, default=(0.9, -0.3, 0.2))
    fig2_target_m: tuple[float, ...] = _range(length=3, default=(0.0, 0.15, 0.35))
    preview_eye_m: tuple[float, ...] = _range(length=3, default=(0.3, 0.0, 0.6))
    preview_target_m: tuple[float, ...] = _range(length=3, default=(0.0, 0.1, 0.05))
    video_eye_m: tuple[float, ...] = _range(length=3, default=(1.1, -0.45, 0.6))
    video_target_m: tuple[float, ...] = _range(length=3, default=(0.0, 0.0, 0.55))
    width_px: int = _range(ge=32, le=2048, default=640)
    height_px: int = _range(ge=24, le=2048, default=480)


@dataclass(frozen=True)
class Config:
    run: RunConfig = field(default_factory=RunConfig)
    world: WorldConfig = field(default_factory=WorldConfig)
    babble: BabbleConfig = field(default_factory=BabbleConfig)
    forward_model: ForwardModelConfig = field(default_factory=ForwardModelConfig)
    point: PointConfig = field(default_factory=PointConfig)
    curve: CurveConfig = field(default_factory=CurveConfig)
    caregiver: CaregiverConfig = field(default_factory=CaregiverConfig)
    collect: CollectConfig = field(default_factory=CollectConfig)
    rbfn: RbfnConfig = field(default_factory=RbfnConfig)
    evaluate: EvaluateConfig = field(default_factory=EvaluateConfig)
    learners: LearnersConfig = field(default_factory=LearnersConfig)
    tuning: TuningConfig = field(default_factory=TuningConfig)
    active: ActiveConfig = field(default_factory=ActiveConfig)
    render: RenderConfig = field(default_factory=RenderConfig)

    def section(self, *names: str) -> dict[str, Any]:
        """The named sections as plain mappings (what an artifact records)."""
        return {name: dataclasses.asdict(getattr(self, name)) for name in names}


def load_config(path: Path, overrides: list[str] | None = None,
                seed: int | None = None, run: str | None = None,
                option_overrides: list[tuple[str, str]] | None = None) -> Config:
    """Read, override and validate a config file.

    A file may start from another with ``extends: other.yaml`` (relative to it);
    its own sections are merged over the other's, key by key.

    Args:
        path: the YAML file.
        overrides: ``dotted.key=value`` strings; values are parsed as YAML scalars.
        option_overrides: ``(option, override)`` pairs, applied after ``overrides``: a stage's
            option as the user typed it (``"--samples 3"``) and the override it stands for
            (``"babble.samples=3"``); a problem with its value is said of the option.
        seed: replaces ``run.seed`` when given.
        run: replaces ``run.name`` when given.

    Raises:
        InputError: unreadable file, malformed YAML, bad override, unknown key,
            wrong type or out-of-range value.
    """
    raw = _read(path, chain=())
    for item in overrides or []:
        _apply_override(raw, item, f"--set {item[:80] + '...' if len(item) > 80 else item!r}")
    for option, item in option_overrides or []:
        _apply_override(raw, item, option, check=True)
    if seed is not None:
        raw.setdefault("run", {})["seed"] = seed
    if run is not None:
        if not RUN_NAME.fullmatch(run):
            raise InputError(f"--run {run!r}: {RUN_NAME_RULE}")
        raw.setdefault("run", {})["name"] = run
    config = _build(Config, raw, "", path)
    _check_together(config, path)
    return config




def _check_together(config: Config, path: Path) -> None:
    """The checks that involve more than one key (or a whole mapping), naming each key."""
    problems = []
    if not RUN_NAME.fullmatch(config.run.name):
        problems.append(f"run.name {config.run.name!r}: {RUN_NAME_RULE}")
    if not config.world.toys:
        problems.append("world.toys is empty: Nico needs at least one toy to point at")
    camera = config.world.camera
    if not camera.near_m < camera.far_m:
        problems.append(f"world.camera.near_m ({camera.near_m:g}) must be below world.camera.far_m "
                        f"({camera.far_m:g})")
    population = config.caregiver.population
    for key in ("latency_mean_s", "dwell_range_s"):
        missing = sorted({"M", "P", "L"} - set(getattr(population, key)))
        if missing:
            problems.append(f"caregiver.population.{key} needs a value for each style M, P and L "
                            f"(missing {', '.join(missing)})")
    for style, pair in population.dwell_range_s.items():
        if len(pair) != 2 or not 0 < pair[0] <= pair[1]:
            problems.append(f"caregiver.population.dwell_range_s.{style} must be a pair [low, high] "
                            f"with 0 < low <= high, got {list(pair)}")
    collect = config.collect
    if (collect.toy_choice != "uniform" or collect.stop != "fixed") and collect.extraction != "fixed":
        problems.append("collect.toy_choice and collect.stop read each sample as it arrives: they need "
                        "collect.extraction: fixed")
    if "uniform" not in config.active.policies:
        problems.append("active.policies must include uniform (the paper's protocol, the reference)")
    if max(config.active.checkpoints) > config.active.budget:
        problems.append(f"active.checkpoints go past active.budget ({config.active.budget})")
    low, high = config.point.far_distance_m
    if not low < high:
        problems.append(f"point.far_distance_m must be an increasing pair, got [{low:g}, {high:g}]")
    if problems:
        raise InputError(f"{path}: {problems[0]}")


def _read(path: Path, chain: tuple[Path, ...]) -> dict[str, Any]:
    """One config file as a mapping, with its ``extends: FILE`` base merged underneath."""
    if path.is_dir():
        if chain:
            raise InputError(f"{chain[-1]}: extends {path}, a folder; name a config file")
        raise InputError(f"--config {path} is a folder; pass a config file, e.g. configs/default.yaml")
    if not path.is_file():
        where = f" (extended by {chain[-1]})" if chain else ""
        raise InputError(f"config file {path} not found{where}; pass --config FILE with an existing file")
    if path.resolve() in chain:
        raise InputError(f"{path}: extends itself through {' -> '.join(map(str, chain))}")
    try:
        raw = yaml.safe_load(path.read_text(encoding="utf-8-sig"))
    except OSError as exc:
        raise InputError(f"{path}: cannot read it ({exc.strerror or exc})") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise InputError(f"{path}: malformed YAML{where}; fix the file") from exc
    except UnicodeDecodeError as exc:
        raise InputError(f"{path}: not a UTF-8 text file; pass a YAML config") from exc
    except ValueError as exc:  # YAML, but no value (a date out of range, an int of 4300+ digits)
        raise InputError(f"{path}: a value cannot be read ({str(exc).split(';')[0]}); fix the file") from None
    if raw is None:
        raise InputError(f"{path} is empty: a config needs sections; start from `extends: default.yaml` "
                         "(a path relative to the file)")
    if not isinstance(raw, dict):
        raise InputError(f"{path}: the top level must be a mapping of sections")
    base = raw.pop("extends", None)
    if base is None:
        return raw
    if not isinstance(base, str):
        raise InputError(f"{path}: extends must be a file name, got {_kind(base)}")
    return _merge(_read(path.parent / base, (*chain, path.resolve())), raw)


def _merge(base: dict[str, Any], top: dict[str, Any]) -> dict[str, Any]:
    """``top`` over ``base``, section by section (mappings merge, everything else replaces)."""
    merged = dict(base)
    for key, value in top.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = _merge(merged[key], value)
        else:
            merged[key] = value
    return merged


def _apply_override(raw: dict[str, Any], item: str, label: str, check: bool = False) -> None:
    """Apply ``dotted.key=value`` to ``raw``; errors start with ``label`` (what the user typed).

    A key through a value that is not a section, or a section given a value that is not a
    mapping, is refused at once (a later override into it would otherwise be blamed).
    ``check``: also check the value against its key now (an option's value, said of the option).
    """
    key, sep, text = item.partition("=")
    if not sep or not key.strip():
        raise InputError(f"{label}: expected dotted.key=value")
    try:
        value = yaml.safe_load(text) if text.strip() else None
    except yaml.YAMLError as exc:
        raise InputError(f"{label}: the value is not valid YAML") from exc
    except ValueError as exc:  # YAML, but no value (a date out of range, an int of 4300+ digits)
        raise InputError(f"{label}: the value cannot be read ({str(exc).split(';')[0]})") from None
    parts = key.strip().split(".")
    schema = _schema_at(parts, label)
    if schema is not None:
        hint, bounds = schema
        if (dataclasses.is_dataclass(hint) or typing.get_origin(hint) is dict) and not isinstance(value, dict):
            example = (f"{key.strip()}.{dataclasses.fields(hint)[0].name}" if dataclasses.is_dataclass(hint)
                       else f"{key.strip()}.NAME")
            raise InputError(f"{label}: {key.strip()} is a section; set one of its keys, e.g. {example}=...")
        if check:
            _coerce(hint, value, key.strip(), label, bounds)
    node = raw
    for depth, part in enumerate(parts[:-1]):
        child = node.setdefault(part, {})
        if not isinstance(child, dict):
            raise InputError(f"{label}: {'.'.join(parts[:depth + 1])} is not a section")
        node = child
    node[parts[-1]] = value


def _schema_at(parts: list[str], label: str) -> tuple[Any, Any] | None:
    """The type and bounds of the key ``parts`` in ``Config``; None where a part is unknown (the
    build names it, with the known keys). A part below a plain value is refused at once."""
    hint, bounds = Config, {}
    for depth, part in enumerate(parts):
        if typing.get_origin(hint) in (typing.Union, types.UnionType):
            hint = next(a for a in typing.get_args(hint) if a is not type(None))
        if dataclasses.is_dataclass(hint):
            fields = {f.name: f for f in dataclasses.fields(hint)}
            if part not in fields:
                return None
            hint, bounds = typing.get_type_hints(hint)[part], fields[part].metadata
        elif typing.get_origin(hint) is dict:
            hint, bounds = typing.get_args(hint)[1], {}
        else:
            raise InputError(f"{label}: {'.'.join(parts[:depth])} is not a section")
    return hint, bounds


def _build(cls: type, data: Any, where: str, path: Path) -> Any:
    """Recursively build dataclass ``cls`` from ``data``, checking keys, types and ranges."""
    label = where or "the top level"
    if not isinstance(data, dict):
        raise InputError(f"{path}: {label} must be a mapping, got {_kind(data)}")
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - set(fields))
    if unknown:
        raise InputError(
            f"{path}: unknown key {_join(where, str(unknown[0]))} (known: {', '.join(sorted(fields))})"
        )
    values = {}
    for name, spec in fields.items():
        key = _join(where, name)
        if name not in data:
            if spec.default is dataclasses.MISSING and spec.default_factory is dataclasses.MISSING:
                raise InputError(f"{path}: missing key {key}")
            continue
        values[name] = _coerce(hints[name], data[name], key, path, spec.metadata)
    return cls(**values)


def _coerce(hint: Any, value: Any, key: str, path: Path, bounds: Any) -> Any:
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if dataclasses.is_dataclass(hint):
        return _build(hint, value, key, path)
    if origin is Literal:
        if value not in args:
            choices = ", ".join(map(str, args))
            raise InputError(f"{path}: {key} must be one of {choices}, got {value!r}")
        return value
    if origin is dict:
        if not isinstance(value, dict):
            raise InputError(f"{path}: {key} must be a mapping, got {_kind(value)}")
        return {str(k): _coerce(args[1], v, _join(key, str(k)), path, {}) for k, v in value.items()}
    if origin is tuple:
        if not isinstance(value, list):
            raise InputError(f"{path}: {key} must be a list, got {_kind(value)}")
        if "length" in bounds and len(value) != bounds["length"]:
            raise InputError(f"{path}: {key} must have {bounds['length']} items, got {len(value)}")
        if len(value) < bounds.get("min_length", 0):
            raise InputError(f"{path}: {key} must have at least {bounds['min_length']} item(s)")
        return tuple(_coerce(args[0], item, f"{key}[{i}]", path, bounds) for i, item in enumerate(value))
    if origin in (typing.Union, types.UnionType):
        return _scalar(next(a for a in args if a is not type(None)), value, key, path, bounds)
    return _scalar(hint, value, key, path, bounds)


def _scalar(hint: type, value: Any, key: str, path: Path, bounds: Any) -> Any:
    if hint is bool:
        ok = isinstance(value, bool)
    elif hint is int:
        ok = isinstance(value, int) and not isinstance(value, bool)
    elif hint is float:
        ok = isinstance(value, (int, float)) and not isinstance(value, bool)
        try:
            value = float(value) if ok else value
        except OverflowError:  # an integer beyond any float
            raise InputError(f"{path}: {key} must be a finite number, got {_shown(value)}") from None
    elif hint is str:
        ok = isinstance(value, str)
    else:  # pragma: no cover - a schema bug, not user input
        raise TypeError(f"unsupported config type {hint} for {key}")
    if not ok:
        raise InputError(f"{path}: {key} must be {hint.__name__}, got {_kind(value)} {value!r}")
    if hint is float and not math.isfinite(value):
        raise InputError(f"{path}: {key} must be a finite number, got {'NaN' if value != value else value}")
    if hint in (int, float):
        # Every int key must also fit numpy's int64, whatever its own bounds.
        limits = {"ge": INT64[0], "le": INT64[1], **bounds} if hint is int else bounds
        for name, test, word in (("ge", value.__ge__, ">="), ("gt", value.__gt__, ">"),
                                 ("le", value.__le__, "<="), ("lt", value.__lt__, "<")):
            if name in limits and not test(limits[name]):
                raise InputError(f"{path}: {key} must be {word} {limits[name]}, got {_shown(value)}")
    return value


INT64 = (-2**63, 2**63 - 1)


def _shown(value: float) -> str:
    """A number for a message: an integer too long to print as its count of digits."""
    if isinstance(value, int) and abs(value) >= 10**30:
        return f"an integer of {int(math.log10(abs(value))) + 1} digits"
    return str(value)


def _join(where: str, name: str) -> str:
    return f"{where}.{name}" if where else name


def _kind(value: Any) -> str:
    return {dict: "a mapping", list: "a list", type(None): "nothing"}.get(type(value), type(value).__name__)
