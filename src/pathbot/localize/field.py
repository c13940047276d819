"""The likelihood field: for any point of the map, the distance to the nearest wall."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np


class LikelihoodField:
    """Distances (metres) to the nearest wall surface on a fine raster of the map, from
    either side (a point inside a wall is as far off as its depth), truncated at ``max_dist``
    and read with bilinear interpolation. Off the map counts as wall, as in robot-sim."""

    MAX_PIXELS = 4_000_000  # a large map gets a coarser raster (campus256: 6.25 cm), not 160 MB

    def __init__(self, walls: Sequence[Sequence[bool]], cell_size: float, max_dist: float = 0.5,
                 resolution: float = 0.02) -> None:
        grid = np.asarray(walls, dtype=bool)
        if grid.ndim != 2 or grid.size == 0:
            raise ValueError("walls must be a non-empty grid of rows")
        self.cell_size = float(cell_size)
        area = (grid.shape[0] + 2) * (grid.shape[1] + 2) * cell_size * cell_size
        resolution = max(resolution, math.sqrt(area / self.MAX_PIXELS))
        self.sub = max(1, math.ceil(cell_size / resolution))  # raster pixels per map cell
        self.res = cell_size / self.sub
        self.max_dist = float(max_dist)
        self.rows, self.cols = grid.shape
        padded = np.ones((self.rows + 2, self.cols + 2), dtype=bool)  # a wall ring: off the map
        padded[1:-1, 1:-1] = grid
        self.occupied = padded
        fine = np.kron(padded, np.ones((self.sub, self.sub), dtype=bool))
        reach = math.ceil(max_dist / self.res) + 1
        # pixel centre to the nearest pixel centre across the surface, less half a pixel: the
        # distance from the centre to the surface itself
        outside = _truncated_edt(fine, reach)
        inside = _truncated_edt(~fine, reach)
        px = np.where(fine, inside, outside) - 0.5
        self.dist = np.clip(px * self.res, 0.0, self.max_dist).astype(np.float32)
        self.origin = -self.cell_size  # the raster starts one cell before the map

    def distance(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Distance to the nearest wall surface at each point (max_dist far away or off the
        raster), interpolated between the four pixel centres around it."""
        h, w = self.dist.shape
        u = np.asarray((x - self.origin) / self.res - 0.5, dtype=np.float64)
        v = np.asarray((y - self.origin) / self.res - 0.5, dtype=np.float64)
        c0, r0 = np.floor(u), np.floor(v)
        fu, fv = (u - c0).astype(np.float32), (v - r0).astype(np.float32)
        c0, r0 = c0.astype(np.int64), r0.astype(np.int64)
        inside = (c0 >= 0) & (c0 < w - 1) & (r0 >= 0) & (r0 < h - 1)
        c, r = np.where(inside, c0, 0), np.where(inside, r0, 0)
        d = self.dist
        top = d[r, c] * (1 - fu) + d[r, c + 1] * fu
        bottom = d[r + 1, c] * (1 - fu) + d[r + 1, c + 1] * fu
        return np.where(inside, top * (1 - fv) + bottom * fv, np.float32(self.max_dist))

    def kernel(self, sigma: float) -> np.ndarray:
        """exp(-d² / 2σ²) on the raster: a blurred map that scores a point with one read."""
        return np.exp(-0.5 * (self.dist / np.float32(sigma)) ** 2).astype(np.float32)

    def nearest(self, raster: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """``raster`` (the field or a kernel of it) read at the nearest pixel; 0 off it."""
        h, w = raster.shape
        c = ((x - self.origin) / self.res).astype(np.int64)
        r = ((y - self.origin) / self.res).astype(np.int64)
        inside = (c >= 0) & (c < w) & (r >= 0) & (r < h)
        return np.where(inside, raster[np.where(inside, r, 0), np.where(inside, c, 0)], np.float32(0))

    def free_cells(self) -> np.ndarray:
        """The (col, row) of every free map cell."""
        rows, cols = np.nonzero(~self.occupied[1:-1, 1:-1])
        return np.stack([cols, rows], axis=1)

    def blocked(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Whether each point lies in a wall cell (or off the map)."""
        c = np.floor(x / self.cell_size).astype(np.int64) + 1
        r = np.floor(y / self.cell_size).astype(np.int64) + 1
        inside = (c >= 0) & (c < self.cols + 2) & (r >= 0) & (r < self.rows + 2)
        out = np.ones(np.shape(x), dtype=bool)
        out[inside] = self.occupied[r[inside], c[inside]]
        return out


def _truncated_edt(occupied: np.ndarray, reach: int) -> np.ndarray:
    """Euclidean distance (pixels) from each pixel to the nearest occupied one, exact up to
    ``reach`` and ``reach`` beyond: a column pass, then a row pass over shifts of at most reach."""
    h, w = occupied.shape
    big = float(reach)
    col = np.full((h, w), big, dtype=np.float32)  # vertical distance to a wall in the column
    run = np.full(w, big, dtype=np.float32)
    for r in range(h):
        run = np.where(occupied[r], 0.0, np.minimum(run + 1.0, big))
        col[r] = run
    run = np.full(w, big, dtype=np.float32)
    for r in range(h - 1, -1, -1):
        run = np.where(occupied[r], 0.0, np.minimum(run + 1.0, big))
        col[r] = np.minimum(col[r], run)
    sq = col * col
    best = sq.copy()
    for s in range(1, reach + 1):
        ss = float(s * s)
        if ss >= big * big:
            break
        np.minimum(best[:, s:], sq[:, :-s] + ss, out=best[:, s:])
        np.minimum(best[:, :-s], sq[:, s:] + ss, out=best[:, :-s])
    return np.minimum(np.sqrt(best), big)
