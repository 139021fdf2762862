"""Speed of Nico's vision and of babbling at the configured resolution (not a test).

    .venv/bin/python benchmarks/bench_perception.py [--config configs/default.yaml]

Prints the median over repeats of: rendering one stereo frame (both eyes),
perceiving it (HSV, segmentation, triangulation of the hand and six toys), and
babbling samples per second (full loop incl. rejected poses).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from jattn.config import load_config
from jattn.perception.blobs import hue_of, to_hsv
from jattn.perception.locate import locate_ball
from jattn.robot.robot import EYES, Robot
from jattn.stages import babble
from jattn.world.nico.model import Gaze
from jattn.world.scene import Scene


def _median_ms(function, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return float(np.median(times) * 1000)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", type=Path, default=Path("configs/default.yaml"))
    parser.add_argument("--repeats", type=int, default=50)
    args = parser.parse_args()
    config = load_config(args.config)
    world = config.world
    with Scene(world, camera_seed=(0, "bench-perception")) as scene:
        robot = Robot(scene, config.point)
        robot.look(Gaze().turned(neck_pitch=30.0))
        robot.pose_arm(np.radians(config.render.arm_deg))

        def render_eyes():
            return [scene.render_view(scene.eye_view(side)) for side in EYES]

        render_ms = _median_ms(render_eyes, args.repeats)
        images, cameras = render_eyes(), robot.cameras()
        targets = [(hue_of(t.rgb), t.radius_m) for t in world.toys.values()]
        targets.append((hue_of(world.hand_marker.right_rgb), world.hand_marker.radius_m))

        def perceive():
            hsv = (to_hsv(images[0]), to_hsv(images[1]))
            return [locate_ball(hsv, cameras, hue, radius) for hue, radius in targets]

        perceive_ms = _median_ms(perceive, args.repeats)
    start = time.perf_counter()
    _, metrics = babble.run(config)
    babble_s = time.perf_counter() - start
    camera = world.camera
    print(f"resolution: {camera.width_px}x{camera.height_px} per eye")
    print(f"render stereo frame: {render_ms:.1f} ms (median of {args.repeats})")
    print(f"perceive stereo frame (hand + {len(world.toys)} toys): {perceive_ms:.1f} ms")
    print(f"babble {metrics['samples']} samples: {babble_s:.1f} s, "
          f"{metrics['samples_per_s']:.1f} samples/s, {metrics['stereo_frames']} stereo frames, "
          f"unseen_rate {metrics['unseen_rate']:.2f}, collision_rate {metrics['collision_rate']:.2f}")


if __name__ == "__main__":
    main()
