"""Steps per second of the Gymnasium environments (not a test; docs/envs.md).

    .venv/bin/python benchmarks/bench_envs.py [--config configs/default.yaml] [--steps 100000]

Needs ``runs/<run.name>/reach_model.npz`` (``make``). Random actions. Times the steps only:
the world a seed needs (the survey and the calibrations, rendered) is built by a reset before
the clock starts, and a session's end resets without building. Prints steps/s for:

- ``GazeFollowing-v0``, statistical, one env made by ``gymnasium.make`` (with its checking
  wrappers) and unwrapped;
- the same as a 2-env vector env, async (``make_vec(..., vectorization_mode="async")``, one
  process per env) and sync: steps/s counts the steps of both;
- ``GazeFollowing-v0`` rendered (her head rendered in Nico's images and tracked), one env and
  a 2-env async vector env;
- ``PointAndRead-v0`` statistical and rendered (a step is one point, its whole episode).

and writes them to ``benchmarks/results/envs.yaml`` (docs/measurements.md reads it).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import gymnasium
import numpy as np
import yaml

import jattn.envs  # noqa: F401  (registers the environments)
from jattn.artifacts.provenance import library_versions

RESULT = Path(__file__).resolve().parent / "results" / "envs.yaml"


def steps_per_s(env, steps: int, seed: int = 0) -> float:
    rng = np.random.default_rng(0)
    env.reset(seed=seed)
    actions = rng.integers(env.action_space.n, size=steps)
    began = time.perf_counter()
    for action in actions:
        _, _, terminated, truncated, _ = env.step(int(action))
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - began)


def vector_steps_per_s(kwargs: dict, steps: int, mode: str = "async") -> float:
    vector = gymnasium.make_vec("jattn/GazeFollowing-v0", num_envs=2, vectorization_mode=mode, **kwargs)
    vector.reset(seed=[0, 1])  # builds both worlds, one per process, before the clock
    rng = np.random.default_rng(0)
    actions = rng.integers(vector.single_action_space.n, size=(steps // 2, 2))
    began = time.perf_counter()
    for row in actions:
        vector.step(row)  # a session's end resets by itself (autoreset)
    elapsed = time.perf_counter() - began
    vector.close()
    return 2 * len(actions) / elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="configs/default.yaml")
    parser.add_argument("--steps", type=int, default=100_000)
    parser.add_argument("--rendered-steps", type=int, default=300)
    parser.add_argument("--points", type=int, default=50)
    args = parser.parse_args()
    kwargs = {"config": args.config}
    rows = []
    made = gymnasium.make("jattn/GazeFollowing-v0", **kwargs)
    rows.append(("GazeFollowing-v0 statistical, gymnasium.make", steps_per_s(made, args.steps)))
    rows.append(("GazeFollowing-v0 statistical, unwrapped", steps_per_s(made.unwrapped, args.steps)))
    made.close()
    rows.append(("GazeFollowing-v0 statistical, 2 envs async", vector_steps_per_s(kwargs, args.steps)))
    rows.append(("GazeFollowing-v0 statistical, 2 envs sync", vector_steps_per_s(kwargs, args.steps, "sync")))
    rendered = gymnasium.make("jattn/GazeFollowing-v0", perception="rendered", **kwargs)
    rows.append(("GazeFollowing-v0 rendered, gymnasium.make", steps_per_s(rendered, args.rendered_steps)))
    rendered.close()
    rows.append(("GazeFollowing-v0 rendered, 2 envs async",
                 vector_steps_per_s({**kwargs, "perception": "rendered"}, 2 * args.rendered_steps)))
    for perception in ("statistical", "rendered"):
        points = gymnasium.make("jattn/PointAndRead-v0", perception=perception, **kwargs)
        rows.append((f"PointAndRead-v0 {perception} (a step is a point)", steps_per_s(points, args.points)))
        points.close()
    for name, rate in rows:
        print(f"{name:<50} {rate:>10.1f} steps/s", flush=True)
    RESULT.write_text(yaml.safe_dump({
        "config": args.config, "steps": args.steps, "rendered_steps": args.rendered_steps,
        "points": args.points,
        "created_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "versions": library_versions(),
        "steps_per_s": {name: round(rate, 1) for name, rate in rows}}, sort_keys=False))
    print(f"wrote {RESULT}")


if __name__ == "__main__":
    main()
