"""The ``caregiver`` section: her head and turns, the named subjects and the population
generated subjects are drawn from."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from jattn.config.fields import bounded


@dataclass(frozen=True)
class SubjectConfig:
    """One simulated caregiver (jattn/world/subjects.py says how each number is used)."""

    style: Literal["M", "P", "L"]
    latency_mean_s: float = bounded(ge=0, lt=10)
    latency_sd_s: float = bounded(ge=0, lt=5)
    head_share: float = bounded(gt=0, le=1)
    dwell_s: float = bounded(gt=0, lt=10)
    head_share_sd: float = bounded(ge=0, lt=0.5, default=0.05)
    seat_offset_m: tuple[float, ...] = bounded(length=3, default=(0.0, 0.0, 0.0))


@dataclass(frozen=True)
class PopulationConfig:
    """Where generated subjects come from (``collect.extra_subjects``)."""

    latency_mean_s: dict[str, float] = field(default_factory=lambda: {"M": 1.7, "P": 1.1, "L": 1.6})
    latency_between_sd_s: float = bounded(ge=0, default=0.1)
    latency_within_sd_s: float = bounded(ge=0, default=0.3)
    head_share_range: tuple[float, ...] = bounded(gt=0, le=1, length=2, default=(0.3, 0.9))
    dwell_range_s: dict[str, tuple[float, float]] = field(default_factory=lambda: {
        "M": (2.2, 3.5), "P": (1.5, 2.5), "L": (0.7, 1.4)})
    seat_jitter_m: tuple[float, ...] = bounded(ge=0, length=3, default=(0.05, 0.04, 0.05))


@dataclass(frozen=True)
class CaregiverConfig:
    head_centre_m: tuple[float, ...] = bounded(length=3, default=(0.02, -0.22, 1.05))
    ambiguity_deg: float = bounded(ge=0, le=45, default=3.0)
    turn_base_s: float = bounded(gt=0, lt=2, default=0.22)
    turn_s_per_deg: float = bounded(ge=0, lt=0.1, default=0.007)
    turn_spread: float = bounded(ge=0, lt=1, default=0.15)
    min_latency_s: float = bounded(ge=0, lt=2, default=0.2)
    follow_onset_s: float = bounded(ge=0, lt=5, default=0.5)
    follow_share: float = bounded(gt=0, lt=1, default=0.5)
    # Postural sway of her head on top of her movements (world/sway.py); 0: a head that is
    # perfectly still between movements.
    sway_sd_deg: float = bounded(ge=0, le=10, default=0.0)
    sway_time_constant_s: float = bounded(gt=0, le=60, default=1.0)
    subjects: dict[str, SubjectConfig] = field(default_factory=dict)
    population: PopulationConfig = field(default_factory=PopulationConfig)

