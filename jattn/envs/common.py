"""What both environments share: their config and Nico's forward model, the people option, the
observation of a head pose, and a live scene for rendered perception and pictures."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import numpy as np
from gymnasium import spaces

from jattn.artifacts import load_artifact
from jattn.config import Config, load_config
from jattn.core.errors import InputError

PERCEPTIONS = ("statistical", "rendered")
_PEOPLE = re.compile(r"(named|population)(?::([1-9][0-9]*))?")


def load(config: str | Path | Config, overrides: tuple[str, ...] | list[str], reach_model: str | Path | None,
         toys: int | None) -> tuple[Config, dict[str, np.ndarray]]:
    """The config (a file, with ``overrides``, or a ``Config``), cut to its first ``toys`` toys,
    and Nico's forward model (``reach_model``: its npz, or a run folder holding it; by default
    ``runs/<run.name>/``, as the command line finds it). ``ValueError`` in one sentence if not."""
    try:
        cfg = config if isinstance(config, Config) else load_config(Path(config), overrides=list(overrides))
    except InputError as exc:
        raise ValueError(str(exc)) from None
    path = Path(reach_model) if reach_model is not None else Path("runs") / cfg.run.name
    run_dir, name = (path.parent, path.stem) if path.suffix == ".npz" else (path, "reach_model")
    if not (run_dir / f"{name}.npz").is_file():
        raise ValueError(f"reach_model: {run_dir / name}.npz not found; the environments need Nico's forward "
                         "model: run `make` (or `jattn train-reach`) first, or pass reach_model=PATH")
    from jattn.registry import stage

    try:  # made for another world (another body, camera, table) it is stale
        artifact = load_artifact(run_dir, name, stage("train-reach").load().SCHEMA, cfg.section("world"),
                                 rerun="jattn train-reach")
    except InputError as exc:
        raise ValueError(str(exc)) from None
    if toys is not None:
        if isinstance(toys, bool) or not isinstance(toys, int) or not 2 <= toys <= len(cfg.world.toys):
            raise ValueError(f"toys={toys!r}: the world has {len(cfg.world.toys)} toys (world.toys); "
                             f"pass a count from 2 to {len(cfg.world.toys)}, or None for all")
        kept = dict(list(cfg.world.toys.items())[:toys])
        cfg = dataclasses.replace(cfg, world=dataclasses.replace(cfg.world, toys=kept))
    return cfg, artifact.arrays


def people_option(people: str) -> tuple[str, int | None]:
    """``"named"`` (the config's subjects), ``"population"`` (``learners.caregivers`` drawn per
    seed) or ``"population:N"`` (N drawn per seed)."""
    match = _PEOPLE.fullmatch(people) if isinstance(people, str) else None
    if match is None:
        raise ValueError(f"people={people!r}: expected 'named', 'population' or 'population:N' (N >= 1 "
                         "caregivers drawn per seed)")
    return match.group(1), int(match.group(2)) if match.group(2) else None


def with_people(config: Config, people: str) -> Config:
    mode, count = people_option(people)
    if mode == "named" and not config.caregiver.subjects:
        raise ValueError("people='named': caregiver.subjects is empty; name some, or draw them "
                         "(people='population')")
    learners = dataclasses.replace(config.learners, people=mode,
                                   **({"caregivers": count} if count is not None else {}))
    return dataclasses.replace(config, learners=learners)


def check_choice(name: str, value: str, choices: tuple[str, ...]) -> None:
    if value not in choices:
        raise ValueError(f"{name}={value!r}: expected one of {', '.join(map(repr, choices))}")


def check_count(name: str, value: int | None, minimum: int) -> None:
    if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < minimum):
        raise ValueError(f"{name}={value!r}: expected a whole number >= {minimum}")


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
        self.robot = Robot(self.scene, config, Arm.from_arrays(reach_model))
        self.robot.pose_arm(np.zeros(6))
        self.person = self.scene.add_caregiver(np.asarray(config.caregiver.head_centre_m))
        self.audience = None
        self.seated: int | None = None

    def seat(self, index: int, head_m: np.ndarray) -> None:
        """Seat caregiver ``index`` at ``head_m`` and engage her (once per caregiver in a row)."""
        from jattn.episodes.audience import engage

        if self.seated != index:
            try:
                self.audience = engage(self.robot, self.person, np.asarray(head_m))
            except InputError as exc:
                raise ValueError(str(exc)) from None
            self.seated = index

    def track(self, directions: np.ndarray) -> np.ndarray:
        """Her head turned to each of ``directions`` (n, 3) in turn, a frame each, as Nico tracks it."""
        self.robot.look_at(self.audience.face_m)
        poses = np.empty_like(directions)
        for k, direction in enumerate(directions):
            self.person.face(direction)
            poses[k] = self.robot.track_head()
            self.scene.frame()
        return poses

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
