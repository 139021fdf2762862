"""Exact k-nearest neighbours in 3-d on a grid of cells, compiled: the tracker model's lookup
(``tracker_model``), thousands of queries at a time among ~1500 calibration directions.

The points are binned on a square grid over the two axes they spread most along (a few points
a cell); a query measures the points of its cell and of the rings of cells around it, nearest
cells first, skipping a cell farther (in those two axes alone) than its (k+1)-th nearest so
far, and stops at the first ring that is. Its answer is the k nearest in order of distance,
at 0.3-0.5 us a query against cKDTree's 0.6-0.8 us (k = 5 among 1500, measured).

A query whose order a rounding could change -- two of its k+1 nearest within ``TIE_TOLERANCE``
of each other in squared distance, as for calibration frames held at the same direction -- is
marked *ambiguous*, for the caller to ask the reference method whose tie order this does not
copy (``scipy.spatial.cKDTree``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

# Relative gap in squared distance below which two neighbours count as tied. Rounding moves a
# squared distance by a few 1e-16 (relative), far below it; untied gaps are far above it (the
# closest among 10^5 rest-pose lookups of a default course: 4e-7, measured).
TIE_TOLERANCE = 1e-9
POINTS_PER_CELL = 2.0  # on average over the grid's bounding box: a query measures a few cells


@dataclass(frozen=True)
class GridIndex:
    """The points (N, 3) binned by cell, ready for ``query``."""

    points: np.ndarray  # (N, 3) sorted by cell, columns: the grid's two axes first
    rows: np.ndarray  # (N,) each sorted point's row in the points given
    cell_start: np.ndarray  # (cells + 1,) where each cell's points begin in ``points``
    axes: np.ndarray  # (3,) the given points' axes in ``points``' column order
    origin: np.ndarray  # (2,) the grid's lower corner on its two axes
    cell: float  # a cell's side
    shape: tuple[int, int]  # cells along the two axes

    @classmethod
    def build(cls, points: np.ndarray) -> GridIndex:
        points = np.asarray(points, dtype=float)
        if points.ndim != 2 or points.shape[1] != 3 or not len(points) or not np.all(np.isfinite(points)):
            raise ValueError(f"points must be finite (N, 3) with N >= 1, got shape {points.shape}")
        axes = np.argsort(-np.std(points, axis=0), kind="stable")
        ordered = points[:, axes]
        origin, extent = ordered[:, :2].min(axis=0), np.ptp(ordered[:, :2], axis=0)
        area = max(float(np.prod(extent)), float(np.max(extent)) ** 2 / len(points), 1e-12)
        cell = float(np.sqrt(area * POINTS_PER_CELL / len(points)))
        shape = tuple(int(n) for n in np.floor(extent / cell).astype(int) + 1)
        ix, iy = _cell_of(ordered[:, 0], origin[0], cell, shape[0]), _cell_of(ordered[:, 1], origin[1], cell,
                                                                           shape[1])
        cells = ix * shape[1] + iy
        rows = np.argsort(cells, kind="stable")
        start = np.searchsorted(cells[rows], np.arange(shape[0] * shape[1] + 1))
        return cls(np.ascontiguousarray(ordered[rows]), rows, start, axes, origin, cell, shape)

    def query(self, queries: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
        """(M, k) rows of the k nearest points to each of ``queries`` (M, 3), nearest first, and
        (M,) whether a query's order is ambiguous (near-tied, or a non-finite query): its row
        of the first array is then meaningless."""
        if not 1 <= k <= len(self.rows):
            raise ValueError(f"k must be in 1..{len(self.rows)}, got {k}")
        queries = np.ascontiguousarray(np.asarray(queries, dtype=float).reshape(-1, 3)[:, self.axes])
        return _query(self.points, self.rows, self.cell_start, self.origin[0], self.origin[1], self.cell,
                      self.shape[0], self.shape[1], queries, k, TIE_TOLERANCE)


def _cell_of(values: np.ndarray, origin: float, cell: float, cells: int) -> np.ndarray:
    return np.clip(np.floor((values - origin) / cell).astype(int), 0, cells - 1)


@numba.njit(cache=True)
def _query(points, rows, cell_start, origin_x, origin_y, cell, cells_x, cells_y, queries, k, tolerance):
    kept = min(k + 1, len(points))  # one past k: a tie at the k-th decides who is in
    found = np.zeros((len(queries), k), dtype=np.int64)
    ambiguous = np.zeros(len(queries), dtype=np.bool_)
    best_sq = np.empty(kept)
    best = np.empty(kept, dtype=np.int64)
    for q in range(len(queries)):
        x, y, z = queries[q, 0], queries[q, 1], queries[q, 2]
        if not (np.isfinite(x) and np.isfinite(y) and np.isfinite(z)):
            ambiguous[q] = True
            continue
        home_x = min(max(int(np.floor((x - origin_x) / cell)), 0), cells_x - 1)
        home_y = min(max(int(np.floor((y - origin_y) / cell)), 0), cells_y - 1)
        # The query's nearest edge of its home cell (0 when outside the grid, clamped to it).
        edge_x = min(max(x - origin_x - home_x * cell, 0.0), cell)
        edge_y = min(max(y - origin_y - home_y * cell, 0.0), cell)
        margin = min(edge_x, cell - edge_x, edge_y, cell - edge_y)
        filled = 0
        ring = 0
        while ring <= max(cells_x, cells_y):
            # Every cell of this ring is this far at least, along one of the grid's axes.
            reach = (ring - 1) * cell + margin
            if filled == kept and ring > 0 and reach * reach > best_sq[kept - 1] * (1.0 + tolerance):
                break
            for cx in range(max(home_x - ring, 0), min(home_x + ring, cells_x - 1) + 1):
                edge = cx == home_x - ring or cx == home_x + ring
                step = 1 if edge else 2 * ring
                for cy in range(home_y - ring, home_y + ring + 1, max(step, 1)):
                    if cy < 0 or cy >= cells_y:
                        continue
                    if filled == kept:
                        # The cell's rectangle, in the grid's two axes, against the k+1-th so far.
                        gap_x = max(origin_x + cx * cell - x, x - origin_x - (cx + 1) * cell, 0.0)
                        gap_y = max(origin_y + cy * cell - y, y - origin_y - (cy + 1) * cell, 0.0)
                        if gap_x * gap_x + gap_y * gap_y > best_sq[kept - 1] * (1.0 + tolerance):
                            continue
                    c = cx * cells_y + cy
                    for j in range(cell_start[c], cell_start[c + 1]):
                        dx, dy, dz = points[j, 0] - x, points[j, 1] - y, points[j, 2] - z
                        distance_sq = dx * dx + dy * dy + dz * dz
                        if filled < kept:
                            slot = filled
                            filled += 1
                        elif distance_sq < best_sq[kept - 1]:
                            slot = kept - 1
                        else:
                            continue
                        while slot > 0 and best_sq[slot - 1] > distance_sq:  # nearest first
                            best_sq[slot], best[slot] = best_sq[slot - 1], best[slot - 1]
                            slot -= 1
                        best_sq[slot], best[slot] = distance_sq, j
            ring += 1
        for r in range(1, kept):
            if best_sq[r] - best_sq[r - 1] <= tolerance * best_sq[r]:
                ambiguous[q] = True
        for r in range(k):
            found[q, r] = rows[best[r]]
    return found, ambiguous


@numba.njit(cache=True)
def neighbour_mean(values: np.ndarray, index: np.ndarray) -> np.ndarray:
    """``values[index].mean(axis=1)`` for rows ``index`` (M, k) of ``values`` (N, d), to the bit:
    numpy adds a middle axis up in order, first to last, then divides by k."""
    mean = np.empty((index.shape[0], values.shape[1]))
    for q in range(index.shape[0]):
        for d in range(values.shape[1]):
            total = values[index[q, 0], d]
            for r in range(1, index.shape[1]):
                total += values[index[q, r], d]
            mean[q, d] = total / index.shape[1]
    return mean
