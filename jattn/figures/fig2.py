"""Fig. 2: Nico pointing at each toy, seen from its right (poses from ``pointing.npz``)."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from jattn.artifacts import Artifact
from jattn.config import Config, GazeConfig
from jattn.figures.images import label, write_png
from jattn.stages.point import TOY
from jattn.world.nico.model import HEAD_JOINTS
from jattn.world.scene import Scene


def render(config: Config, pointing: Artifact, figures_dir: Path) -> list[Path]:
    """``fig2_<toy>.png`` per toy and ``fig2.png``, all toys in a 2 x 3 grid (Fig. 2's labels)."""
    arrays, settings = pointing.arrays, config.render
    names = list(config.world.toys)
    starts = arrays["trajectory_start"]
    paths, tiles = [], []
    with Scene(config.world) as scene:
        for record in np.flatnonzero((arrays["kind"] == TOY) & (arrays["feedback"] == 1)):
            name = names[int(arrays["toy"][record])]
            final_pose = arrays["trajectory_joint_angles"][starts[record + 1] - 1]
            gaze = dict(zip((f"{spec.name}_deg" for spec in HEAD_JOINTS), arrays["gaze_deg"][record],
                            strict=True))
            scene.set_gaze(GazeConfig(**{k: float(v) for k, v in gaze.items()}))
            scene.set_arm(final_pose)
            image = scene.observer_image(settings.fig2_eye_m, settings.fig2_target_m,
                                         settings.width_px, settings.height_px)
            error = arrays["pointing_error_deg"][record]
            tile = label(image, f"{name} ({config.world.toys[name].animal}): {error:.1f} deg off")
            paths.append(write_png(figures_dir / f"fig2_{name}.png", tile))
            tiles.append(cv2.resize(tile, (tile.shape[1] // 2, tile.shape[0] // 2),
                                    interpolation=cv2.INTER_AREA))
    while len(tiles) % 3:
        tiles.append(np.full_like(tiles[0], 255))
    rows = [np.hstack(tiles[i:i + 3]) for i in range(0, len(tiles), 3)]
    paths.append(write_png(figures_dir / "fig2.png", np.vstack(rows)))
    return paths
