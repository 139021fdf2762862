"""Fig. 2: Nico pointing at each toy, seen from its right (poses from ``pointing.npz``)."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from jattn.artifacts.pointing import TOY, final_poses
from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.figures.images import label, write_png
from jattn.world.nico.model import Gaze
from jattn.world.scene import Scene


def render(config: Config, pointing: Artifact, figures_dir: Path) -> list[Path]:
    """``fig2_<toy>.png`` per toy and ``fig2.png``, all toys in a 2 x 3 grid (Fig. 2's labels)."""
    arrays, settings = pointing.arrays, config.render
    names = list(config.world.toys)
    paths, tiles = [], []
    records = np.flatnonzero((arrays["kind"] == TOY) & (arrays["feedback"] == 1))
    with Scene(config.world) as scene:  # the renderer, to draw the recorded poses
        for record, final_pose in zip(records, final_poses(arrays, records), strict=True):
            name = names[int(arrays["toy"][record])]
            scene.set_gaze(Gaze(tuple(float(v) for v in arrays["gaze_deg"][record])))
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


def draw(config: Config, artifacts: dict[str, Artifact], run_dir: Path) -> list[Path]:
    """The ``point`` stage's figures."""
    return render(config, artifacts["pointing"], run_dir / "figures")
