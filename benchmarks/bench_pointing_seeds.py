"""Pointing over many babbling seeds: babble -> train-reach -> point per seed (not a test).

    .venv/bin/python benchmarks/bench_pointing_seeds.py [--seeds 0-19] [--jobs 2]
        [--config configs/default.yaml] [--set dotted.key=value]... [--json FILE]

Each seed is a fresh Nico: its own babbling, its own forward model, its own
pointing evaluation, with the config otherwise unchanged. Per seed it prints the
model family, the forward model's median error on fresh poses (interior, and
with the elbow near straight), its error at the poses pointing ends in, the
pointing error (median / max over the toys and far targets, with visual
feedback and model only) and the toys an observer reads right; then the median
and the worst seed of each. Nothing is written under runs/.
"""

from __future__ import annotations

import os

# One BLAS thread per worker: the workers already fill the cores.
for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402
from concurrent.futures import ProcessPoolExecutor  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from jattn.artifacts.store import Artifact  # noqa: E402
from jattn.config import load_config  # noqa: E402
from jattn.stages import babble, point, train_reach  # noqa: E402

# (column, source, metric key, format, worst is the max?)
COLUMNS = (
    ("family", "reach", "model_family", "{}", None),
    ("fresh mm", "reach", "fk_error_mm_median", "{:.1f}", True),
    ("extended mm", "reach", "fk_error_mm_median_extended", "{:.1f}", True),
    ("end-of-point mm", "point", "point_end_model_error_mm_median", "{:.1f}", True),
    ("edge CV mm", "reach", "edge_rmse_mm", "{:.1f}", True),
    ("point med deg", "point", "pointing_error_deg_median", "{:.2f}", True),
    ("point max deg", "point", "pointing_error_deg_max", "{:.2f}", True),
    ("blind med deg", "point", "pointing_error_deg_median_open_loop", "{:.2f}", True),
    ("blind max deg", "point", "pointing_error_deg_max_open_loop", "{:.2f}", True),
    ("toys read", "point", "pointing_toy_accuracy", "{:.3f}", False),
    ("toys read blind", "point", "pointing_toy_accuracy_open_loop", "{:.3f}", False),
    ("support", "reach", "pointing_support", "{}", None),
)


def one_seed(config_path: Path, overrides: list[str], seed: int) -> dict:
    """babble -> train-reach -> point for one seed; the metrics of each and the wall time."""
    began = time.perf_counter()
    config = load_config(config_path, overrides=overrides, seed=seed)
    babble_arrays, babble_metrics = babble.run(config)
    reach_arrays, reach_metrics = train_reach.run(config, Artifact(babble_arrays, {}))
    _, point_metrics = point.run(config, Artifact(reach_arrays, {"metrics": reach_metrics}))
    return {"seed": seed, "babble": babble_metrics, "reach": reach_metrics, "point": point_metrics,
            "wall_s": time.perf_counter() - began}


def parse_seeds(text: str) -> list[int]:
    """'0-19' or '1,5,9' or a mix: '0-3,7'."""
    seeds: list[int] = []
    for part in text.split(","):
        low, _, high = part.partition("-")
        seeds += list(range(int(low), int(high or low) + 1))
    return seeds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", type=Path, default=Path("configs/default.yaml"))
    parser.add_argument("--seeds", default="0-19")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    parser.add_argument("--json", type=Path, help="also write every seed's metrics here")
    args = parser.parse_args()
    seeds = parse_seeds(args.seeds)
    began = time.perf_counter()
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(one_seed, args.config, args.overrides, seed) for seed in seeds]
        results = []
        print("seed  " + "  ".join(name for name, *_ in COLUMNS), flush=True)
        for future in futures:
            result = future.result()
            results.append(result)
            cells = [fmt.format(result[source][key]) for _, source, key, fmt, _ in COLUMNS]
            print(f"{result['seed']:4d}  " + "  ".join(cells), flush=True)
    print(f"\n{len(seeds)} seeds in {time.perf_counter() - began:.0f} s "
          f"({np.median([r['wall_s'] for r in results]):.0f} s per seed, {args.jobs} jobs)")
    families = [r["reach"]["model_family"] for r in results]
    print("families: " + ", ".join(f"{f} {families.count(f)}" for f in sorted(set(families))))
    poor = [r["seed"] for r in results if r["reach"]["pointing_support"] != "ok"]
    print(f"pointing support poor: {len(poor)} seeds {poor}")
    for name, source, key, _, worst_is_max in COLUMNS:
        if worst_is_max is None:
            continue
        values = np.array([r[source][key] for r in results], dtype=float)
        worst = int(np.argmax(values) if worst_is_max else np.argmin(values))
        print(f"{name:>16}: median {np.median(values):.3g}, worst {values[worst]:.3g} "
              f"(seed {results[worst]['seed']})")
    every = [r for r in results if r["point"]["pointing_toy_accuracy"] == 1.0
             and r["point"]["pointing_toy_accuracy_open_loop"] == 1.0]
    print(f"seeds reading all toys right in both modes: {len(every)} of {len(results)}")
    if args.json:
        args.json.write_text(json.dumps(results, indent=1, default=str))


if __name__ == "__main__":
    main()
