"""The whole config: ``Config``, one field per section, and the checks that involve more than
one key (``check_together``, run once every section is built)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from jattn.config.attention import (
    ActiveConfig,
    CollectConfig,
    EvaluateConfig,
    LearnersConfig,
    RbfnConfig,
    TunedConfig,
    TuningConfig,
)
from jattn.config.caregiver import CaregiverConfig
from jattn.config.eyes import EyesConfig
from jattn.config.reaching import BabbleConfig, CurveConfig, ForwardModelConfig, PointConfig
from jattn.config.world import RenderConfig, RunConfig, WorldConfig
from jattn.core.errors import InputError
from jattn.core.names import RUN_NAME, RUN_NAME_RULE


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
    eyes: EyesConfig = field(default_factory=EyesConfig)
    rbfn: RbfnConfig = field(default_factory=RbfnConfig)
    evaluate: EvaluateConfig = field(default_factory=EvaluateConfig)
    learners: LearnersConfig = field(default_factory=LearnersConfig)
    tuning: TuningConfig = field(default_factory=TuningConfig)
    tuned: TunedConfig = field(default_factory=TunedConfig)
    active: ActiveConfig = field(default_factory=ActiveConfig)
    render: RenderConfig = field(default_factory=RenderConfig)

    def section(self, *names: str) -> dict[str, Any]:
        """The named sections as plain mappings (what an artifact records)."""
        return {name: dataclasses.asdict(getattr(self, name)) for name in names}


def check_together(config: Config, path: Path) -> None:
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
    eyes = config.eyes
    if eyes.read and collect.extraction != "fixed":
        problems.append("eyes.read reads her eyes around the fixed extraction frame: it needs "
                        "collect.extraction: fixed")
    if eyes.read and (collect.toy_choice != "uniform" or collect.stop != "fixed"):
        problems.append("eyes.read runs the paper's protocol: it needs collect.toy_choice: uniform and "
                        "collect.stop: fixed")
    if not eyes.moved_seat_m[0] <= eyes.moved_seat_m[1]:
        problems.append(f"eyes.moved_seat_m must be a pair [low, high] with low <= high, got "
                        f"{list(eyes.moved_seat_m)}")
    if problems:
        raise InputError(f"{path}: {problems[0]}")
