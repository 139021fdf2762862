"""The sections of the run and of Nico's world: ``run``, ``world`` (camera, table, toys, hand
markers), the head/eye pose ``GazeConfig`` the stage sections share, and ``render``."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from jattn.config.fields import bounded
from jattn.core.names import DEFAULT_RUN


@dataclass(frozen=True)
class RunConfig:
    name: str = DEFAULT_RUN
    seed: int = bounded(ge=0, default=7)


@dataclass(frozen=True)
class CameraConfig:
    """Nico's peripheral eye cameras (both eyes identical)."""

    width_px: int = bounded(ge=32, le=1280, default=320)
    height_px: int = bounded(ge=24, le=960, default=240)
    vfov_deg: float = bounded(gt=10, lt=150, default=75.0)
    near_m: float = bounded(gt=0, default=0.02)
    far_m: float = bounded(gt=0, default=3.0)
    # The sensor (world/sensor.py): ``noise`` scales its read and shot noise; 0 switches the
    # whole sensor model off (the renderer's pixels as they are, blur included).
    noise: float = bounded(ge=0, le=100, default=0.0)
    read_noise_dn: float = bounded(ge=0, le=100, default=1.0)
    shot_noise_dn2_per_dn: float = bounded(ge=0, le=10, default=0.03)
    blur_px: float = bounded(ge=0, le=5, default=0.7)


@dataclass(frozen=True)
class ToyConfig:
    """One toy on the table: a coloured sphere resting on the table top."""

    animal: str
    x_m: float
    z_m: float
    rgb: tuple[float, ...] = bounded(ge=0, le=1, length=3)
    radius_m: float = bounded(gt=0.005, lt=0.2, default=0.04)


@dataclass(frozen=True)
class TableConfig:
    """Table top parallel to the robot X-Z plane (Y = top_y_m, Y points down)."""

    top_y_m: float = bounded(gt=0, default=0.25)
    near_edge_z_m: float = bounded(ge=0, default=0.12)
    depth_m: float = bounded(gt=0, default=0.85)
    width_m: float = bounded(gt=0, default=1.0)
    rgb: tuple[float, ...] = bounded(ge=0, le=1, length=3, default=(0.55, 0.5, 0.45))


@dataclass(frozen=True)
class HandMarkerConfig:
    """Each hand is a fist in a coloured mitten (a ball) that Nico's vision tracks."""

    radius_m: float = bounded(gt=0.005, lt=0.05, default=0.025)
    right_rgb: tuple[float, ...] = bounded(ge=0, le=1, length=3, default=(1.0, 1.0, 0.0))
    left_rgb: tuple[float, ...] = bounded(ge=0, le=1, length=3, default=(0.55, 0.0, 1.0))


@dataclass(frozen=True)
class WorldConfig:
    arm: Literal["left", "right"] = "right"
    camera: CameraConfig = field(default_factory=CameraConfig)
    table: TableConfig = field(default_factory=TableConfig)
    toys: dict[str, ToyConfig] = field(default_factory=dict)
    hand_marker: HandMarkerConfig = field(default_factory=HandMarkerConfig)


@dataclass(frozen=True)
class GazeConfig:
    """A head/eye pose in degrees (Nico's 7 head joints; unnamed joints stay at 0)."""

    neck_yaw_deg: float = 0.0
    neck_pitch_deg: float = 0.0
    neck_roll_deg: float = 0.0
    head_pitch_deg: float = 0.0
    eye_pitch_deg: float = 0.0
    left_eye_yaw_deg: float = 0.0
    right_eye_yaw_deg: float = 0.0


@dataclass(frozen=True)
class RenderConfig:
    """Scene renders: Nico's pose and an observer camera (robot-frame points, m)."""

    gaze: GazeConfig = field(default_factory=GazeConfig)
    arm_deg: tuple[float, ...] = bounded(length=6, default=(60.0, 10.0, 0.0, 30.0, 0.0, 0.0))
    observer_eye_m: tuple[float, ...] = bounded(length=3, default=(0.35, -0.45, 1.1))
    observer_target_m: tuple[float, ...] = bounded(length=3, default=(0.0, 0.15, 0.3))
    fig2_eye_m: tuple[float, ...] = bounded(length=3, default=(0.9, -0.3, 0.2))
    fig2_target_m: tuple[float, ...] = bounded(length=3, default=(0.0, 0.15, 0.35))
    preview_eye_m: tuple[float, ...] = bounded(length=3, default=(0.3, 0.0, 0.6))
    preview_target_m: tuple[float, ...] = bounded(length=3, default=(0.0, 0.1, 0.05))
    video_eye_m: tuple[float, ...] = bounded(length=3, default=(1.1, -0.45, 0.6))
    video_target_m: tuple[float, ...] = bounded(length=3, default=(0.0, 0.0, 0.55))
    width_px: int = bounded(ge=32, le=2048, default=640)
    height_px: int = bounded(ge=24, le=2048, default=480)

