"""How collect-headpose and evaluate grow with the number of episodes (not a test).

    .venv/bin/python benchmarks/bench_scaling.py [--config configs/default.yaml] [--sizes 0.25,0.5,1,2]

Babbles, learns the arm and points once (runs/scaling-arm/), then per size s runs
collect-headpose (s times the config's episodes: ``collect.samples_per_subject`` and
``collect.mixed_test_samples``), train-rbfn and evaluate (the protocols' split sizes, the
mixed training set and the closed-loop trials scaled alike) into runs/scaling-<s>/, and prints
the wall time and peak memory of collect-headpose and evaluate per size, with the time per
episode and per trial: a cost that grows linearly in the work keeps these flat. Every stage
runs with its default ``--jobs``.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

from jattn.config import load_config


def run(command: list[str]) -> tuple[float, float]:
    """Wall seconds and peak memory (MB, the largest of the process and its workers) of one command."""
    began = time.perf_counter()
    child = subprocess.Popen([sys.executable, "-m", "jattn", *command, "--quiet"])
    _, status, usage = os.wait4(child.pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"error: `jattn {' '.join(command)}` failed")
    return time.perf_counter() - began, usage.ru_maxrss / 1024


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="configs/default.yaml")
    parser.add_argument("--sizes", default="0.25,0.5,1,2")
    args = parser.parse_args()
    config = load_config(Path(args.config))
    collect, evaluate = config.collect, config.evaluate
    arm = ["--config", args.config, "--run", "scaling-arm"]
    shutil.rmtree("runs/scaling-arm", ignore_errors=True)
    for stage in ("babble", "train-reach", "point"):
        run([stage, *arm])
    print("| size | episodes | collect-headpose | per episode | closed-loop trials | evaluate | per trial | "
          "peak memory (collect / evaluate) |")
    print("|---|---|---|---|---|---|---|---|")
    subjects = len(config.caregiver.subjects)
    for size in (float(text) for text in args.sizes.split(",")):
        name = f"scaling-{size:g}"
        folder = Path("runs") / name
        shutil.rmtree(folder, ignore_errors=True)
        folder.mkdir(parents=True)
        for artifact in ("babble", "reach_model", "pointing"):
            for suffix in (".npz", ".yaml"):
                shutil.copy(Path("runs/scaling-arm") / f"{artifact}{suffix}", folder)
        own = max(5, round(collect.samples_per_subject * size))
        train = max(4, round(own * evaluate.same_subject_train / collect.samples_per_subject))
        mixed = max(subjects, round(collect.mixed_test_samples * size))
        trials = max(1, round(evaluate.closed_loop_trials * size))
        sets = [f"collect.samples_per_subject={own}", f"collect.mixed_test_samples={mixed}",
                f"evaluate.same_subject_train={train}", f"evaluate.same_subject_test={own - train}",
                f"rbfn.mixed_train_samples={min(config.rbfn.mixed_train_samples, own * subjects)}",
                f"evaluate.closed_loop_trials={trials}"]
        common = ["--config", args.config, "--run", name, *(item for s in sets for item in ("--set", s))]
        collect_s, collect_mb = run(["collect-headpose", *common])
        run(["train-rbfn", *common])
        evaluate_s, evaluate_mb = run(["evaluate", *common])
        episodes = own * subjects + mixed
        print(f"| {size:g}x | {episodes} | {collect_s:.0f} s | {1000 * collect_s / episodes:.0f} ms | "
              f"{trials * subjects} | {evaluate_s:.0f} s | {1000 * evaluate_s / (trials * subjects):.0f} ms | "
              f"{collect_mb:.0f} / {evaluate_mb:.0f} MB |", flush=True)


if __name__ == "__main__":
    main()
