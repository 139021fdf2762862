"""What both environments share: their config and Nico's forward model, the people option, the
observation of a head pose, and a live scene for rendered perception and pictures (their
arguments are ``envs/options``)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
from gymnasium import spaces

from jattn.artifacts.kinds import REACH_MODEL
from jattn.config import Config, load_config
from jattn.core.errors import InputError
from jattn.core.paths import default_config, run_folder


def load(config: str | Path | Config | None, overrides: tuple[str, ...] | list[str],
         reach_model: str | Path | None, toys: int | None) -> tuple[Config, dict[str, np.ndarray]]:
    """The config (a file, with ``overrides``, or a ``Config``; by default the project's
    ``configs/default.yaml``), cut to its first ``toys`` toys, and Nico's forward model
    (``reach_model``: its npz, or a run folder holding it; by default ``runs/<run.name>/``, as the
    command line finds it). ``ValueError`` in one sentence if not."""
    try:
        path = default_config() if config is None else config
        cfg = path if isinstance(path, Config) else load_config(Path(path), overrides=list(overrides))
        folder = Path(reach_model) if reach_model is not None else run_folder(cfg.run.name)
    except InputError as exc:
        raise ValueError(str(exc)) from None
    run_dir, name = (folder.parent, folder.stem) if folder.suffix == ".npz" else (folder, REACH_MODEL.name)
    if not (run_dir / f"{name}.npz").is_file():
        raise ValueError(f"reach_model: {run_dir / name}.npz not found; the environments need Nico's forward "
                         "model: run `make` (or `jattn train-reach`) first, or pass reach_model=PATH")
    try:  # made for another world (another body, camera, table) it is stale
        artifact = REACH_MODEL.load(run_dir, cfg, ("world",), name=name)
    except InputError as exc:
        raise ValueError(str(exc)) from None
    if toys is not None:
        if isinstance(toys, bool) or not isinstance(toys, int) or not 2 <= toys <= len(cfg.world.toys):
            raise ValueError(f"toys={toys!r}: the world has {len(cfg.world.toys)} toys (world.toys); "
                             f"pass a count from 2 to {len(cfg.world.toys)}, or None for all")
        kept = dict(list(cfg.world.toys.items())[:toys])
        cfg = dataclasses.replace(cfg, world=dataclasses.replace(cfg.world, toys=kept))
    return cfg, artifact.arrays


def with_people(config: Config, people: tuple[str, int | None]) -> Config:
    """The config with the people option (``Options.people_mode``) as its ``learners`` section says it."""
    mode, count = people
    if mode == "named" and not config.caregiver.subjects:
        raise ValueError("people='named': caregiver.subjects is empty; name some, or draw them "
                         "(people='population')")
    learners = dataclasses.replace(config.learners, people=mode,
                                   **({"caregivers": count} if count is not None else {}))
    return dataclasses.replace(config, learners=learners)


def head_space() -> dict[str, spaces.Space]:
    """Her head pose as Nico's tracker reports it: a unit direction (robot frame) and whether the
    tracker has her in this frame (``head_pose`` is zeros when it has not)."""
    return {"head_pose": spaces.Box(-1.0, 1.0, (3,), np.float64), "head_tracked": spaces.Discrete(2)}


def head_observation(pose: np.ndarray | None) -> dict[str, np.ndarray | int]:
    """A tracked pose (lost: a NaN row, as the trackers report it) as the observation has it."""
    if pose is None or pose[0] != pose[0]:
        return {"head_pose": np.zeros(3), "head_tracked": 0}
    return {"head_pose": np.minimum(np.maximum(pose, -1.0), 1.0), "head_tracked": 1}  # unit: rounding only


class LiveScene:
    """A scene with Nico and a caregiver, for rendered perception (her head rendered in Nico's
    images and tracked by its face tracker, a frame at a time) and for ``render()``'s pictures."""

    def __init__(self, config: Config, reach_model: dict[str, np.ndarray], camera_seed: tuple[int, str]):
        from jattn.robot.robot import Arm, Robot
        from jattn.world.scene import Scene

        self.config = config
        self.scene = Scene(config.world, camera_seed=camera_seed).__enter__()
        self.robot = Robot(self.scene, config.point, Arm.from_arrays(reach_model))
        self.robot.pose_arm(np.zeros(6))
        self.person = self.scene.add_caregiver(np.asarray(config.caregiver.head_centre_m))
        self.audience = None
        self.seated: int | None = None

    def seat(self, index: int, head_m: np.ndarray) -> None:
        """Seat caregiver ``index`` at ``head_m`` and engage her (once per caregiver in a row)."""
        from jattn.episodes.audience import engage

        if self.seated != index:
            try:
                self.audience = engage(self.robot, self.person, np.asarray(head_m), self.config.collect,
                                       index=index)
            except InputError as exc:
                raise ValueError(str(exc)) from None
            self.seated = index

    def track(self, directions: np.ndarray) -> np.ndarray:
        """Her head turned to each of ``directions`` (n, 3) in turn, a frame each, as Nico tracks it."""
        from jattn.episodes.tracking import follow

        return follow(self.robot, self.person, directions, look_at_m=self.audience.face_m)

    def picture(self, her_direction: np.ndarray, look_at_m: np.ndarray, caption: tuple[str, str]) -> np.ndarray:
        return picture(self.config, self.robot, self.person, her_direction, look_at_m, caption)

    def close(self) -> None:
        if self.scene is not None:
            self.scene.__exit__(None, None, None)
            self.scene = None


def picture(config: Config, robot, person, her_direction: np.ndarray, look_at_m: np.ndarray,
            caption: tuple[str, str]) -> np.ndarray:
    """The observer's view and Nico's eyes, as ``jattn video`` composes them (RGB uint8): her head
    turned to ``her_direction`` (NaN: as it is), Nico looking at ``look_at_m``."""
    from jattn.figures import video_frames as draw
    from jattn.figures.video import OBSERVER_VFOV_DEG

    if np.all(np.isfinite(her_direction)):
        person.face(her_direction)
    robot.look_at(look_at_m)
    render = config.render
    observer = draw.label_panel(robot.scene.observer_image(render.video_eye_m, render.video_target_m,
                                                           render.width_px, render.height_px,
                                                           OBSERVER_VFOV_DEG), "observer")
    left, right = robot.eye_images()
    strip = np.full((24, 8, 3), 255, np.uint8)
    return draw.compose(observer, draw.label_panel(left, "Nico's left eye"),
                        draw.label_panel(right, "right eye"), strip, caption)
