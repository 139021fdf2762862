"""The tuning search's design (``tune-learners``): what each learner's search covers, the candidates
of each round, and which winners sit at an end of the ground searched.

Every learner gets the same search: the same number of candidates per round and the same
rounds, on the same seeds and objective (``stages/tune_learners``).

- **The space** (``SPACE``): per learner, every constant its module marks "not in the source"
  that sets how fast or how well it learns -- the passive learner's schedule (updates per
  block, replay memory and batch, rate and its decay), network and gate; the reinforcement
  learner's step schedule, exploration (temperature, optimism) and state grid; the bandit's
  exploration, prior and grid; the active learner's (spread, goal) grids. Constants that
  describe *her* or the world (the caregiver's ``p_valid`` and dwell, the rewards and
  habituation both 10 Hz learners are given) are not a learner's knob and are not searched.
- **Round 1**: the module's defaults, then a scrambled Sobol design over the space (log scale
  for rates, scales and counts).
- **Round r + 1**: a Sobol design over each dimension's range moved to the best candidate so
  far: where it lies within ``EDGE`` of an end that is not a ``Bound``'s limit, the
  range keeps its width and is centred on it (so it reaches past that end); elsewhere it is
  halved around it (a finer look). The limits clip every range: physical ones (a step of at
  most 1, a discount below 1) and the passive learner's stated compute caps.
- **On the edge**: a winner within ``EDGE`` of the ground all rounds covered, at an end that
  is not physical, is flagged: that range was still too narrow.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
from scipy.stats import qmc

from jattn.artifacts.digests import config_digest
from jattn.config import Config

EDGE = 0.05  # a winner this close to an end (share of the range, in its scale) is flagged


@dataclass(frozen=True)
class Bound:
    """One tuned constant's first range, in its scale, and the limits no range crosses (None: none
    on that side): physical, or a stated compute cap; ``why`` says which."""

    scale: str  # "log" or "linear"
    low: float
    high: float
    integer: bool = False
    floor: float | None = None  # physical: never below
    ceiling: float | None = None  # physical: never above
    why: str = ""  # what the physical limits are

    def to_share(self, value: float, low: float, high: float) -> float:
        """Where ``value`` lies in [low, high], as a share in this scale."""
        if self.scale == "log":
            value, low, high = math.log(value), math.log(low), math.log(high)
        return (value - low) / (high - low) if high > low else 0.5

    def at(self, low: float, high: float, share: float) -> float | int:
        """The value ``share`` of the way from ``low`` to ``high``, as a config would hold it."""
        if self.scale == "log":
            value = math.exp(math.log(low) + share * (math.log(high) - math.log(low)))
        else:
            value = low + share * (high - low)
        return int(round(value)) if self.integer else float(f"{value:.3g}")

    def clip(self, low: float, high: float) -> tuple[float, float]:
        if self.floor is not None:
            low = max(low, self.floor)
        if self.ceiling is not None:
            high = min(high, self.ceiling)
        return low, high


_UNIT_STEP = "a step of the whole error is the most an average can take"
# Not physical: the compute a candidate may spend. The passive learner's consolidation costs
# updates x batch x hidden units per block; at these caps together a candidate's race (both
# settings, 3.3x10^6 events) takes minutes, not the seconds of the other learners'. Measured: a
# search without caps scored 4 passive candidate-seeds in 3.5 min on two cores in its second
# round, about 100 in 20 min in its first (both beside other work on the machine).
_COMPUTE = "a compute cap, not physics: the passive learner's updates x batch x units per block"
# Per learner: constant -> its first range. Every one is "not in the source" in its module.
SPACE: dict[str, dict[str, Bound]] = {
    "active": {"spread_scale": Bound("log", 0.1, 10.0), "goal_scale": Bound("log", 0.03, 30.0)},
    "passive": {
        "updates_per_block": Bound("log", 5, 400, integer=True, floor=1, ceiling=400,
                                   why="at least one update; " + _COMPUTE),
        "replay_capacity": Bound("log", 100, 30_000, integer=True, floor=16, why="a batch's worth"),
        "replay_batch": Bound("log", 4, 128, integer=True, floor=1, ceiling=128,
                              why="at least one success; " + _COMPUTE),
        "learning_rate": Bound("log", 0.03, 3.0),
        "rate_decay_updates": Bound("log", 1e3, 1e7),
        "hidden_units": Bound("log", 4, 64, integer=True, floor=1, ceiling=64,
                              why="at least one unit; " + _COMPUTE),
        "initial_weight_scale": Bound("log", 0.05, 2.0),
        "input_gain": Bound("log", 0.5, 16.0),
        "capture_deg": Bound("linear", 3.0, 45.0, floor=0.5, ceiling=90.0,
                             why="a capture wider than 90 deg takes toys behind the gaze"),
        "gate_midpoint_events": Bound("log", 1e2, 1e6),
        "gate_width_events": Bound("log", 1e2, 1e5),
    },
    "reinforcement": {
        "learning_rate": Bound("log", 0.003, 1.0, ceiling=1.0, why=_UNIT_STEP),
        "rate_decay_visits": Bound("log", 3.0, 1e5),
        "temperature": Bound("log", 0.003, 1.0),
        "discount": Bound("linear", 0.0, 0.99, floor=0.0, ceiling=0.99,
                          why="discount in [0, 1): 0 is no look ahead, 1 sums rewards for ever"),
        "initial_q": Bound("linear", 0.0, 1.0, floor=0.0,
                           why="below 0 is pessimism: it explores less than none"),
        "yaw_bins": Bound("log", 3, 30, integer=True, floor=1, why="at least one bin"),
        "pitch_bins": Bound("log", 3, 30, integer=True, floor=1, why="at least one bin"),
        "pose_margin_deg": Bound("linear", 0.0, 15.0, floor=0.0, why="a margin is not negative"),
    },
    "bandit": {
        "exploration": Bound("log", 0.003, 3.0),
        "ridge": Bound("log", 0.01, 100.0),
        "yaw_bins": Bound("log", 3, 30, integer=True, floor=1, why="at least one bin"),
        "pitch_bins": Bound("log", 3, 30, integer=True, floor=1, why="at least one bin"),
        "pose_margin_deg": Bound("linear", 0.0, 15.0, floor=0.0, why="a margin is not negative"),
    },
}
LEARNERS = tuple(SPACE)

Ranges = dict[str, tuple[float, float]]


def first_ranges(learner: str) -> Ranges:
    return {name: (bound.low, bound.high) for name, bound in SPACE[learner].items()}


def design(learner: str, ranges: Ranges, count: int, seed: int, round_index: int) -> list[dict[str, float]]:
    """``count`` candidates of a scrambled Sobol design over ``ranges`` (a power of two keeps it
    balanced), from a generator of (seed, round, the number of dimensions)."""
    space = SPACE[learner]
    sobol = qmc.Sobol(len(space), scramble=True, seed=np.random.default_rng([seed, round_index, len(space)]))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # a count that is not a power of two is less balanced, not wrong
        points = sobol.random(count)
    return [{name: space[name].at(*ranges[name], share) for name, share in zip(space, point, strict=True)}
            for point in points]


def next_ranges(learner: str, ranges: Ranges, best: dict[str, float]) -> Ranges:
    """Each range moved to ``best`` (the best candidate so far; a constant it does not set keeps
    its module's default, taken as the middle): kept wide and centred on it where it lies at a
    non-physical end, halved around it elsewhere; clipped to the physical limits."""
    moved = {}
    for name, bound in SPACE[learner].items():
        low, high = ranges[name]
        value = best.get(name)
        if value is None:
            moved[name] = (low, high)
            continue
        share = bound.to_share(value, low, high)
        at_edge = share < EDGE and not _physical(bound.floor, low) or share > 1 - EDGE and not _physical(
            bound.ceiling, high)
        half = 0.5 if at_edge else 0.25  # of the range's width, in its scale
        if bound.scale == "log":
            width = math.log(high) - math.log(low)
            new = (math.exp(math.log(value) - half * width), math.exp(math.log(value) + half * width))
        else:
            width = high - low
            new = (value - half * width, value + half * width)
        if bound.integer:
            new = (max(new[0], 1.0), max(new[1], new[0] + 1.0))
        moved[name] = bound.clip(*new)
    return moved


def _physical(limit: float | None, end: float) -> bool:
    return limit is not None and math.isclose(end, limit, rel_tol=1e-9, abs_tol=1e-12)


def covered(learner: str, rounds: list[Ranges]) -> Ranges:
    """The ground all rounds covered: per constant, the lowest low and the highest high."""
    return {name: (min(r[name][0] for r in rounds), max(r[name][1] for r in rounds)) for name in SPACE[learner]}


def on_edge(learner: str, setting: dict[str, float], ground: Ranges) -> dict[str, str]:
    """The constants of ``setting`` within ``EDGE`` of an end of ``ground``: "flagged" where that
    end is not physical (the range was too narrow), else the physical limit's reason."""
    found = {}
    for name, value in setting.items():
        bound = SPACE[learner][name]
        low, high = ground[name]
        share = bound.to_share(value, low, high)
        if share < EDGE:
            found[name] = bound.why if _physical(bound.floor, low) else "flagged"
        elif share > 1 - EDGE:
            found[name] = bound.why if _physical(bound.ceiling, high) else "flagged"
    return found


# The learners' keys that do not change what a tuning candidate scores: which seeds and levels
# the comparison reports.
_REPORTED = ("seeds", "levels")
WORLD_SECTIONS = ("world", "point", "caregiver", "collect", "rbfn", "babble")


def world_digest(config: Config) -> str:
    """What a tuning ran on, as one digest: the sections that make Nico, her people and their
    tracking, and the race's budgets, sessions and the overrides that are not searched knobs
    (``learners`` without the reported seeds and levels, and without the constants ``SPACE``
    searches). ``compare-learners`` says whether its own matches the tuning's."""
    learners = {}
    for key, value in config.section("learners")["learners"].items():
        if key in SPACE:
            value = {name: setting for name, setting in value.items() if name not in SPACE[key]}
        if key not in _REPORTED:
            learners[key] = value
    return config_digest({**config.section(*WORLD_SECTIONS), "learners": learners})
