"""Speed of the learned reaching controller against PyBullet's IK (not a test).

    .venv/bin/python benchmarks/bench_reach.py [--config configs/default.yaml] [--run default]

Needs runs/<run>/reach_model.npz (``jattn train-reach``). Times, over the same
reachable targets: a model-only reach (no rendering), a reach with visual
feedback (two renders and perception per 10 Hz tick), one Jacobian, and one
``calculateInverseKinematics`` solve on the true kinematics.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from jattn.artifacts.kinds import REACH_MODEL
from jattn.config import load_config
from jattn.core.seeding import generator
from jattn.evaluation.arm_poses import random_poses
from jattn.robot.robot import Arm, Robot
from jattn.world.scene import Scene


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", type=Path, default=Path("configs/default.yaml"))
    parser.add_argument("--run", default="default")
    parser.add_argument("--targets", type=int, default=20)
    args = parser.parse_args()
    config = load_config(args.config)
    artifact = REACH_MODEL.load(Path("runs") / args.run)
    arm = Arm.from_arrays(artifact.arrays)
    rng = generator(0, "bench-reach")
    times = {"model-only reach": [], "visual-feedback reach": [], "jacobian": [], "pybullet ik": []}
    ticks = {"model-only reach": [], "visual-feedback reach": []}
    with Scene(config.world, camera_seed=(0, "bench-reach")) as scene:
        robot = Robot(scene, config.point, arm)
        _, targets = random_poses(scene, args.targets, arm.lower_rad, arm.upper_rad, rng)
        for target in targets:
            robot.look_at(target)
            for name, seeing in (("model-only reach", False), ("visual-feedback reach", True)):
                began = time.perf_counter()
                result = robot.reach(target, seeing)
                times[name].append(time.perf_counter() - began)
                ticks[name].append(result.ticks)
            began = time.perf_counter()
            for _ in range(100):
                arm.model.jacobian(robot.rest_rad)
            times["jacobian"].append((time.perf_counter() - began) / 100)
            began = time.perf_counter()
            scene.ik_peer(target, config.point.ik_iterations)
            times["pybullet ik"].append(time.perf_counter() - began)
    print(f"{args.targets} reachable targets, model {artifact.metrics['model_family']}")
    for name, values in times.items():
        extra = f", {np.median(ticks[name]):.0f} ticks" if name in ticks else ""
        print(f"{name}: {np.median(values) * 1000:.2f} ms median{extra}")


if __name__ == "__main__":
    main()
