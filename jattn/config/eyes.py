"""The ``eyes`` section: her eyes drawn and read (docs/eyes.md) -- Nico's foveal cameras, reading
them, the moved-seat test set and what the networks read."""

from __future__ import annotations

from dataclasses import dataclass, field

from jattn.config.fields import bounded


@dataclass(frozen=True)
class FoveaConfig:
    """Nico's foveal cameras, one beside each peripheral camera (world/scene.fovea_view)."""

    width_px: int = bounded(ge=32, le=1280, default=320)
    height_px: int = bounded(ge=24, le=960, default=240)
    vfov_deg: float = bounded(gt=1, lt=90, default=20.0)


@dataclass(frozen=True)
class EyesConfig:
    """``read``: her eyes are drawn, Nico reads her gaze with its foveal cameras while it tracks her
    head, and ``evaluate`` runs every protocol for each network input (head, head+eyes, ray).
    Off (the paper's pipeline): none of it, and nothing else changes."""

    read: bool = False
    fovea: FoveaConfig = field(default_factory=FoveaConfig)
    # The statistical mode's model of the gaze reading: rendered at this many calibration frames
    # per caregiver (her head and eyes turned together), like the head tracker's.
    calibration_frames: int = bounded(ge=10, le=100_000, default=600)
    # "Allow the users to move freely": after her own and mixed sets she sits elsewhere (a shift of
    # this many m, sideways or back) and Nico points this many times more: the moved-seat set.
    moved_seat_samples: int = bounded(ge=0, le=100_000, default=0)
    moved_seat_m: tuple[float, ...] = bounded(ge=0, le=1, length=2, default=(0.1, 0.3))
