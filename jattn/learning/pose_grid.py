"""Her perceived head pose as a cell of a yaw x pitch grid: the state the reinforcement learner
(``learning/reinforcement``) and the contextual bandit (``learning/bandit``) both read while Nico
looks at her, so that the two see the same thing.

The grid spans the directions her head can face as Nico perceives them (``range_directions``:
from where it found her face to each toy of its survey and to its own eyes) plus a margin; a
pose off it is one more cell (``off_grid``), a lost pose (NaN) another (``lost``). Cells
0..cells-1 are ``yaw_bin * pitch_bins + pitch_bin``.
"""

from __future__ import annotations

import math

import numpy as np

from jattn.learning import reinforcement_kernel


def yaw_pitch_deg(directions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Yaw and pitch (deg) of head-facing directions (N, 3) in the robot frame.

    Her head faces Nico (-Z) when neutral: yaw is the turn towards +X (Nico's right),
    pitch the tilt down (+Y) from the horizontal."""
    directions = np.atleast_2d(directions)
    x, y, z = directions[:, 0], directions[:, 1], directions[:, 2]
    return np.degrees(np.arctan2(x, -z)), np.degrees(np.arctan2(y, np.hypot(x, z)))


class PoseGrid:
    """``yaw_bins`` x ``pitch_bins`` cells over the yaw and pitch of ``range_directions`` (M, 3)
    plus ``margin_deg``; then the off-grid cell and the lost cell."""

    def __init__(self, yaw_bins: int, pitch_bins: int, margin_deg: float, range_directions: np.ndarray):
        yaw, pitch = yaw_pitch_deg(np.asarray(range_directions, dtype=float))
        self.yaw_bins, self.pitch_bins = yaw_bins, pitch_bins
        self.yaw_range_deg = (float(yaw.min()) - margin_deg, float(yaw.max()) + margin_deg)
        self.pitch_range_deg = (float(pitch.min()) - margin_deg, float(pitch.max()) + margin_deg)
        self.yaw_bin_deg = (self.yaw_range_deg[1] - self.yaw_range_deg[0]) / yaw_bins
        self.pitch_bin_deg = (self.pitch_range_deg[1] - self.pitch_range_deg[0]) / pitch_bins
        self.cells = yaw_bins * pitch_bins
        self.off_grid, self.lost = self.cells, self.cells + 1

    def cell_of(self, head_pose: np.ndarray | None) -> int:
        """The cell of one pose (None or NaN: ``lost``)."""
        if head_pose is None:
            return self.lost
        x, y, z = head_pose.tolist()
        if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(z)):
            return self.lost
        yaw_bin = math.floor((math.degrees(math.atan2(x, -z)) - self.yaw_range_deg[0]) / self.yaw_bin_deg)
        pitch_bin = math.floor((math.degrees(math.atan2(y, math.hypot(x, z))) - self.pitch_range_deg[0])
                               / self.pitch_bin_deg)
        if 0 <= yaw_bin < self.yaw_bins and 0 <= pitch_bin < self.pitch_bins:
            return yaw_bin * self.pitch_bins + pitch_bin
        return self.off_grid

    def cells_exact(self, head_poses: np.ndarray) -> np.ndarray:
        """``cell_of`` for each row of ``head_poses`` (N, 3), bit for bit (compiled; the few poses
        at a bin's edge through ``cell_of`` itself)."""
        cells, near_edge = reinforcement_kernel.states_at_her(
            np.ascontiguousarray(head_poses, dtype=float), self.yaw_range_deg[0], self.yaw_bin_deg,
            self.yaw_bins, self.pitch_range_deg[0], self.pitch_bin_deg, self.pitch_bins, self.off_grid,
            self.lost)
        for row in np.flatnonzero(near_edge):
            cells[row] = self.cell_of(head_poses[row])
        return cells

    def cells_of(self, head_poses: np.ndarray) -> np.ndarray:
        """The cell of each row of ``head_poses`` (N, 3), vectorised (the test's answers)."""
        yaw, pitch = yaw_pitch_deg(np.asarray(head_poses, dtype=float))
        lost = ~(np.isfinite(yaw) & np.isfinite(pitch))
        with np.errstate(invalid="ignore"):
            yaw_bin = np.floor((yaw - self.yaw_range_deg[0]) / self.yaw_bin_deg)
            pitch_bin = np.floor((pitch - self.pitch_range_deg[0]) / self.pitch_bin_deg)
            on_grid = ((yaw_bin >= 0) & (yaw_bin < self.yaw_bins)
                       & (pitch_bin >= 0) & (pitch_bin < self.pitch_bins))
        cells = np.where(on_grid, yaw_bin * self.pitch_bins + pitch_bin, self.off_grid)
        return np.where(lost, self.lost, cells).astype(int)
