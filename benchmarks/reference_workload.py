"""A fixed workload that times the machine, not jattn: the yardstick beside every measured target.

    .venv/bin/python benchmarks/reference_workload.py     # prints its seconds

Machines of one kind differ by up to 2x, so a make target's time means little alone;
``benchmarks/bench_fresh_clone.py`` runs this before and after the targets it times, in the
same session, and docs/measurements.md gives each target as a multiple of it. It uses none of
jattn's code, so that a change to jattn never changes the yardstick: the same mix of work as
the pipeline -- PyBullet's TinyRenderer drawing spheres, small numpy linear algebra and plain
Python loops -- at fixed sizes, on one core.
"""

from __future__ import annotations

import sys
import time

import numpy as np

RENDERS = 2_000  # 160x120 images of a scene of 25 spheres
SOLVES = 50_000  # 6x6 least-squares solves
LOOP_STEPS = 8_000_000  # plain-Python arithmetic


def _renders() -> None:
    import pybullet

    client = pybullet.connect(pybullet.DIRECT)
    try:
        rng = np.random.default_rng(0)
        for centre in rng.uniform([-0.3, -0.3, 0.5], [0.3, 0.3, 1.2], (25, 3)):
            shape = pybullet.createVisualShape(pybullet.GEOM_SPHERE, radius=0.04,
                                               rgbaColor=[*rng.uniform(0, 1, 3), 1.0], physicsClientId=client)
            pybullet.createMultiBody(0, -1, shape, centre.tolist(), physicsClientId=client)
        view = pybullet.computeViewMatrix([0, 0, 0], [0, 0, 1], [0, -1, 0], physicsClientId=client)
        projection = pybullet.computeProjectionMatrixFOV(75.0, 4 / 3, 0.02, 3.0, physicsClientId=client)
        for _ in range(RENDERS):
            pybullet.getCameraImage(160, 120, viewMatrix=view, projectionMatrix=projection,
                                    renderer=pybullet.ER_TINY_RENDERER, physicsClientId=client)
    finally:
        pybullet.disconnect(physicsClientId=client)


def _solves() -> None:
    rng = np.random.default_rng(1)
    a, b = rng.standard_normal((SOLVES, 12, 6)), rng.standard_normal((SOLVES, 12))
    for k in range(SOLVES):
        np.linalg.lstsq(a[k], b[k], rcond=None)


def _loop() -> None:
    total = 0.0
    for k in range(LOOP_STEPS):
        total += (k % 7) * 0.5 - (k % 3)
    if total == float("nan"):  # keeps the loop from being optimised away by any future interpreter
        print(total)


def seconds() -> float:
    """The workload's wall time (s), on one core."""
    began = time.perf_counter()
    for part in (_renders, _solves, _loop):
        part()
    return time.perf_counter() - began


if __name__ == "__main__":
    print(f"{seconds():.2f}")
    sys.exit(0)
