"""Speed and learning curve of the passive learner on a synthetic world (not a test).

    .venv/bin/python benchmarks/bench_passive.py [--events 3000000] [--seeds 0 1 2]

The world of tests/learning/test_passive.py: a noiseless caregiver (her head pose is the unit
vector from her head to her toy), six toys placed anew on the table every event, handed to
``gaze_events`` 10^5 events at a time. Per seed, for the default parameters (replay) and for
``replay=False`` (one step per block on its own successes): the time spent in ``gaze_events``
(events/s) and the accuracy on held-out poses toward the default layout at 10^5, 3x10^5, 10^6
and 3x10^6 events. Then the offline fit (``trained_on``) on 100 and 10^4 noiseless pairs.
Set OPENBLAS_NUM_THREADS=1 to compare with a single-threaded BLAS.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import replace

import numpy as np

from jattn.learning.passive import PassiveLearner, PassiveParameters

HEAD_M = np.array([0.02, -0.22, 1.05])  # her head across the table (robot frame, m)
TOYS_M = np.array([[-0.25, 0.21, 0.35], [0.0, 0.21, 0.35], [0.25, 0.21, 0.35],
                   [-0.125, 0.21, 0.55], [0.125, 0.21, 0.55], [0.0, 0.21, 0.75]])
CHUNK_EVENTS = 100_000
CHECKPOINTS = (100_000, 300_000, 1_000_000, 3_000_000)
HELD_OUT = 600


def _unit(vectors: np.ndarray) -> np.ndarray:
    return vectors / np.linalg.norm(vectors, axis=-1, keepdims=True)


def _her_events(world: np.random.Generator, events: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Her head poses (events, 3), the toys Nico sees (events, 6, 3), placed anew each event,
    and the direction of hers (events, 3)."""
    toys_m = np.stack([world.uniform(-0.3, 0.3, (events, 6)), np.full((events, 6), 0.21),
                       world.uniform(0.3, 0.8, (events, 6))], axis=-1)
    hers_m = toys_m[np.arange(events), world.integers(6, size=events)]
    return _unit(hers_m - HEAD_M), _unit(toys_m), _unit(hers_m)


def _curve(parameters: PassiveParameters, seed: int, events: int) -> tuple[list[tuple[int, float]], float]:
    """Accuracy at each checkpoint up to ``events``, and the seconds spent in ``gaze_events``."""
    learner = PassiveLearner(parameters, _unit(TOYS_M), _unit(HEAD_M), np.random.default_rng(seed))
    world, test = np.random.default_rng(1000 + seed), np.random.default_rng(2000 + seed)
    attended = test.integers(6, size=HELD_OUT)
    held_out = _unit(TOYS_M[attended] - HEAD_M)
    accuracy, spent_s = [], 0.0
    for done in range(0, events, CHUNK_EVENTS):
        head_poses, toys, _ = _her_events(world, min(CHUNK_EVENTS, events - done))
        began = time.perf_counter()
        learner.gaze_events(head_poses, toys)
        spent_s += time.perf_counter() - began
        if learner.events in CHECKPOINTS or learner.events == events:
            accuracy.append((learner.events, float(np.mean(learner.name_toys(held_out) == attended))))
    return accuracy, spent_s


def _offline(pairs: int, seed: int) -> tuple[float, float, int]:
    """``trained_on`` on noiseless pairs: (seconds, held-out accuracy, updates)."""
    world = np.random.default_rng(3000 + seed)
    head_poses, _, targets = _her_events(world, pairs)
    began = time.perf_counter()
    learner = PassiveLearner.trained_on(PassiveParameters(), _unit(TOYS_M), _unit(HEAD_M), head_poses,
                                        targets, np.random.default_rng(seed))
    spent_s = time.perf_counter() - began
    attended = world.integers(6, size=HELD_OUT)
    named = learner.name_toys(_unit(TOYS_M[attended] - HEAD_M))
    return spent_s, float(np.mean(named == attended)), learner.updates


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--events", type=int, default=3_000_000)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0])
    args = parser.parse_args()
    defaults = PassiveParameters()
    for label, parameters in (("replay", defaults), ("no replay", replace(defaults, replay=False))):
        for seed in args.seeds:
            accuracy, spent_s = _curve(parameters, seed, args.events)
            curve = ", ".join(f"{count:.0e}: {value:.2f}" for count, value in accuracy)
            print(f"{label}, seed {seed}: {args.events / spent_s:,.0f} events/s "
                  f"({spent_s:.1f} s for {args.events:.0e}); accuracy at {curve}")
    for pairs in (100, 10_000):
        spent_s, accuracy, updates = _offline(pairs, args.seeds[0])
        print(f"trained_on {pairs} pairs: {updates} updates, {spent_s:.2f} s, accuracy {accuracy:.2f}")


if __name__ == "__main__":
    main()
