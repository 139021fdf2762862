"""The sections of the joint-attention stages: ``collect`` (``collect-headpose``, with Nico's toy
choice), ``rbfn`` (``train-rbfn``), ``evaluate``, ``learners`` (``compare-learners``), ``tuning``
(``tune-learners``) and ``active``."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from jattn.config.fields import bounded
from jattn.config.world import GazeConfig


@dataclass(frozen=True)
class ChoiceConfig:
    """Nico's online network, toy-choice policies and stopping rule (learning/toy_choice)."""

    spreads: tuple[float, ...] = bounded(gt=0, min_length=1, default=(0.03, 0.05, 0.08, 0.12, 0.2, 0.3))
    goals: tuple[float, ...] = bounded(ge=0, min_length=1, default=(0.0, 3.0e-4, 1.0e-3, 3.0e-3))
    folds: int = bounded(ge=2, le=20, default=5)
    max_units: int = bounded(ge=1, le=100_000, default=1000)  # newrb's default: as many as samples
    reselect_every: int = bounded(ge=1, le=10_000, default=10)  # samples between CV choices of the pair
    committee_size: int = bounded(ge=2, le=100, default=5)
    warmup_per_toy: int = bounded(ge=0, le=100, default=1)
    target: float = bounded(gt=0, le=1, default=0.9)  # the estimate at which ``estimate`` stops
    patience: int = bounded(ge=1, le=10_000, default=20)  # samples without a gain of min_gain: stop
    min_gain: float = bounded(ge=0, le=1, default=0.02)
    min_samples: int = bounded(ge=2, le=10_000, default=20)


@dataclass(frozen=True)
class CollectConfig:
    """``collect-headpose``: the active data collection of paper III-B."""

    samples_per_subject: int = bounded(ge=1, le=100_000, default=100)
    mixed_test_samples: int = bounded(ge=0, le=100_000, default=100)
    extra_subjects: int = bounded(ge=0, le=1000, default=0)
    extraction: Literal["fixed", "learned"] = "fixed"
    extraction_delay_s: float = bounded(ge=0, lt=20, default=2.0)
    start_jitter_deg: float = bounded(ge=0, le=30, default=4.0)
    look_at_toy_s: float = bounded(gt=0, default=1.0)
    before_point_s: float = bounded(ge=0, default=0.5)
    hold_s: float = bounded(ge=0, default=2.0)
    retract_s: float = bounded(gt=0, default=1.0)
    after_point_s: float = bounded(gt=0, default=7.0)
    box_filter_frames: int = bounded(ge=1, le=200, default=20)
    # The delay estimator's "still": Nico's threshold learned from watching each caregiver sit
    # still before her first point, and the reading for a jittery tracker (episodes/stillness.py,
    # learning/social_delay.py); or fixed at rest_speed_deg_s, the longest still run.
    stillness: Literal["learned", "fixed"] = "fixed"
    rest_speed_deg_s: float = bounded(gt=0, lt=100, default=8.0)
    still_watch_s: float = bounded(ge=1, le=60, default=5.0)
    rest_speed_sds: float = bounded(gt=0, le=20, default=3.0)
    face_search_gaze: GazeConfig = field(default_factory=lambda: GazeConfig(neck_pitch_deg=-10.0))
    perception: Literal["rendered", "statistical"] = "rendered"
    calibration_frames: int = bounded(ge=20, le=100_000, default=1500)
    calibration_neighbours: int = bounded(ge=1, le=100, default=5)
    # Beyond the paper (learning/toy_choice): which toy Nico points at next, and when it stops.
    toy_choice: Literal["uniform", "margin", "committee", "balanced"] = "uniform"
    stop: Literal["fixed", "estimate"] = "fixed"
    choice: ChoiceConfig = field(default_factory=lambda: ChoiceConfig())


@dataclass(frozen=True)
class RbfnConfig:
    """``train-rbfn``: the joint-attention network and its (spread, goal) selection (docs/design.md §6)."""

    spreads: tuple[float, ...] = bounded(gt=0, min_length=1,
                                         default=(0.02, 0.03, 0.05, 0.08, 0.12, 0.2, 0.3, 0.5, 0.8))
    goals: tuple[float, ...] = bounded(ge=0, min_length=1,
                                       default=(0.0, 1.0e-4, 3.0e-4, 1.0e-3, 3.0e-3, 1.0e-2))
    folds: int = bounded(ge=2, le=20, default=5)
    max_units: int = bounded(ge=1, le=100_000, default=1000)
    mixed_train_samples: int = bounded(ge=1, le=100_000, default=100)


@dataclass(frozen=True)
class EvaluateConfig:
    """``evaluate``: the paper's protocols, the peers, the Bayes bound and the closed loop."""

    same_subject_train: int = bounded(ge=2, le=100_000, default=80)
    same_subject_test: int = bounded(ge=1, le=100_000, default=20)
    repeats: int = bounded(ge=1, le=10_000, default=20)
    peer_folds: int = bounded(ge=2, le=20, default=5)
    knn_neighbours: tuple[int, ...] = bounded(ge=1, min_length=1, default=(1, 3, 5, 9))
    svc_c: tuple[float, ...] = bounded(gt=0, min_length=1, default=(1.0, 10.0, 100.0))
    svc_gamma: tuple[float, ...] = bounded(gt=0, min_length=1, default=(10.0, 100.0, 1000.0))
    logistic_c: tuple[float, ...] = bounded(gt=0, min_length=1, default=(1.0, 10.0, 100.0, 1000.0))
    bayes_draws: int = bounded(ge=10, le=1_000_000, default=400)
    bayes_test_poses: int = bounded(ge=10, le=1_000_000, default=3000)
    closed_loop_trials: int = bounded(ge=0, le=100_000, default=100)
    closed_loop_onset_s: float = bounded(ge=0.5, lt=10, default=1.0)
    closed_loop_watch_s: float = bounded(gt=0, lt=60, default=8.0)
    settle_window_frames: int = bounded(ge=2, le=50, default=5)
    settle_deg: float = bounded(gt=0, lt=20, default=1.5)
    settle_away_deg: float = bounded(gt=0, lt=45, default=5.0)


@dataclass(frozen=True)
class LearnersConfig:
    """``compare-learners``: three joint-attention learners on one world per seed (Fig. 8)."""

    seeds: tuple[int, ...] = bounded(ge=0, min_length=1, default=(0, 1, 2, 3, 4))
    # population: each seed draws its own caregivers (intervals over seeds are over people);
    # named: caregiver.subjects on every seed.
    people: Literal["population", "named"] = "population"
    caregivers: int = bounded(ge=1, le=50, default=5)  # drawn per seed (people: population)
    test_trials_per_subject: int = bounded(ge=1, le=100_000, default=100)
    levels: tuple[float, ...] = bounded(gt=0, lt=1, min_length=1, default=(0.6, 0.7, 0.8))
    # Experience at each checkpoint: mixed counts all caregivers' together, same one caregiver's.
    active_checkpoints: tuple[int, ...] = bounded(ge=2, min_length=1, default=(5, 10, 20, 50, 100, 200, 500))
    active_same_checkpoints: tuple[int, ...] = bounded(ge=2, min_length=1, default=(3, 5, 10, 20, 50, 100))
    passive_checkpoints: tuple[int, ...] = bounded(ge=1, min_length=1,
                                                   default=(1000, 3000, 10_000, 30_000, 100_000, 300_000))
    passive_same_checkpoints: tuple[int, ...] = bounded(ge=1, min_length=1,
                                                        default=(1000, 3000, 10_000, 30_000, 100_000))
    reinforcement_checkpoints: tuple[int, ...] = bounded(ge=1, min_length=1,
                                                         default=(1000, 3000, 10_000, 30_000, 100_000, 300_000))
    reinforcement_same_checkpoints: tuple[int, ...] = bounded(ge=1, min_length=1,
                                                              default=(1000, 3000, 10_000, 30_000, 100_000))
    reinforcement_session_steps: int = bounded(ge=1, default=3000)
    reinforcement_pause_s: float = bounded(ge=0, lt=60, default=1.0)
    reinforcement_algorithm: Literal["sarsa", "q_learning"] = "sarsa"
    # Overrides of learning/active.ActiveParameters, learning/passive.PassiveParameters,
    # learning/reinforcement.ReinforcementParameters and learning/bandit.BanditParameters.
    active: dict[str, float] = field(default_factory=dict)
    passive: dict[str, float] = field(default_factory=dict)
    reinforcement: dict[str, float] = field(default_factory=dict)
    bandit: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class TuningConfig:
    """``tune-learners``: the same search for every learner's unsourced parameters."""

    seeds: tuple[int, ...] = bounded(ge=0, min_length=1, default=(1000, 1001, 1002, 1003))
    # Every learner: this many candidates per round (a scrambled Sobol design; a power of two keeps
    # it balanced), the module's defaults before the first round; each round after the first
    # searches ranges moved to the best so far (race/tuning).
    candidates_per_round: int = bounded(ge=1, le=4096, default=16)
    rounds: int = bounded(ge=1, le=10, default=2)


@dataclass(frozen=True)
class TunedConfig:
    """The winners of a ``tune-learners`` run, as ``python -m jattn.make.tuned`` writes them
    (``data/learners_tuned.yaml``): ``learners.<name>`` overrides them key by key."""

    tuning: str = ""  # the tuning artifact's npz digest ("" if none)
    world: str = ""  # race/tuning.world_digest of the config it ran on
    active: dict[str, float] = field(default_factory=dict)
    passive: dict[str, float] = field(default_factory=dict)
    reinforcement: dict[str, float] = field(default_factory=dict)
    bandit: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class ActiveConfig:
    """``active``: the toy-choice policies against uniform on one statistical world per seed."""

    seeds: tuple[int, ...] = bounded(ge=0, min_length=1, default=(0, 1, 2, 3, 4))
    policies: tuple[Literal["uniform", "margin", "committee", "balanced"], ...] = bounded(
        min_length=1, default=("uniform", "margin", "committee", "balanced"))
    budget: int = bounded(ge=2, le=10_000, default=100)  # points per caregiver (the paper's 100)
    checkpoints: tuple[int, ...] = bounded(ge=2, min_length=1, default=(5, 10, 20, 30, 50, 75, 100))
    test_trials_per_subject: int = bounded(ge=1, le=100_000, default=100)
    # Accuracies whose crossing, per seed, compares the policies. Below uniform's plateau at
    # default size (same-subject ~96%, mixed ~81% from ~50 points on), where the curves still
    # climb: a crossing read on the plateau is decided by noise.
    levels_same: tuple[float, ...] = bounded(gt=0, lt=1, min_length=1, default=(0.8, 0.9))
    levels_mixed: tuple[float, ...] = bounded(gt=0, lt=1, min_length=1, default=(0.6, 0.7))

