"""Speed of the joint-attention learning and of one closed-loop trial (not a test).

    .venv/bin/python benchmarks/bench_attention.py [--config configs/default.yaml] [--run default]

Needs runs/<run>/headpose.npz, rbfn.npz and reach_model.npz (``make all`` up to
train-rbfn). Times, on the run's own samples: one newrb growth on 80 samples (to
interpolation), the (spread, goal) selection on 80 and on the mixed 100 (5-fold CV over
the config's grid, then the refit), a prediction, and closed-loop trials (rendered head
tracking until the caregiver settles, then foveate and point).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from jattn.artifacts.headpose import Samples, mixed_training_rows
from jattn.artifacts.kinds import HEADPOSE, RBFN, REACH_MODEL
from jattn.config import load_config
from jattn.core.seeding import generator
from jattn.evaluation import closed_loop
from jattn.evaluation.protocols import same_subject_split
from jattn.learning.attention import networks_from_arrays, train_on
from jattn.learning.rbfn import RBFNetworkRegressor


def _best_of(repeats: int, work) -> float:
    times = []
    for _ in range(repeats):
        began = time.perf_counter()
        work()
        times.append(time.perf_counter() - began)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", type=Path, default=Path("configs/default.yaml"))
    parser.add_argument("--run", default="default")
    parser.add_argument("--trials", type=int, default=10)
    args = parser.parse_args()
    config = load_config(args.config)
    run_dir = Path("runs") / args.run
    headpose = HEADPOSE.load(run_dir).arrays
    samples = Samples.from_arrays(headpose)
    rng = generator(0, "bench-attention")
    train, _ = same_subject_split(samples, 0, config.evaluate.same_subject_train,
                                  config.evaluate.same_subject_test, rng)
    mixed = mixed_training_rows(samples, config.rbfn.mixed_train_samples, rng)
    X, y = samples.head_pose[train], samples.target_m[train]
    grow = _best_of(5, lambda: RBFNetworkRegressor(spread=0.1, goal=0.0).fit(X, y))
    select = _best_of(3, lambda: train_on(samples, train, config.rbfn, rng))
    select_mixed = _best_of(3, lambda: train_on(samples, mixed, config.rbfn, rng))
    network = RBFNetworkRegressor(spread=0.1, goal=0.0).fit(X, y)
    predict = _best_of(20, lambda: network.predict(samples.head_pose[:1]))
    networks = networks_from_arrays(RBFN.load(run_dir).arrays)
    model = REACH_MODEL.load(run_dir).arrays
    began = time.perf_counter()
    trials = closed_loop.run(config, headpose, networks, model, args.trials, rng)
    loop_s = (time.perf_counter() - began) / len(trials)
    grid = len(config.rbfn.spreads) * len(config.rbfn.goals)
    print(f"newrb growth, {len(train)} samples to interpolation: {grow * 1000:.1f} ms")
    print(f"(spread, goal) selection, {grid} pairs x {config.rbfn.folds} folds: "
          f"{select:.2f} s on {len(train)}, {select_mixed:.2f} s on {len(mixed)}")
    print(f"one prediction: {predict * 1e6:.0f} us")
    print(f"closed-loop trial (incl. the scene set-up, {len(trials)} trials): {loop_s * 1000:.0f} ms")


if __name__ == "__main__":
    main()
