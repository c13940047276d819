"""Robot-radius inflation: block every cell whose centre is closer than a radius to a wall."""

from __future__ import annotations

import math

from .grid import Grid


def disk_offsets(radius: float) -> list[tuple[int, int]]:
    """Cell offsets whose centre lies closer than ``radius`` (cells) to the square of cell (0, 0).

    The distance is from the cell centre to the nearest point of the wall
    cell, so radius 0.5 closes the four side neighbours' gaps exactly when the
    robot's disc would touch the wall.
    """
    reach = math.ceil(radius + 0.5)
    out = []
    for oy in range(-reach, reach + 1):
        for ox in range(-reach, reach + 1):
            if (ox, oy) == (0, 0):
                continue
            ex = max(0.0, abs(ox) - 0.5)
            ey = max(0.0, abs(oy) - 0.5)
            if ex * ex + ey * ey < radius * radius:
                out.append((ox, oy))
    return out


def inflate(grid: Grid, radius: float) -> Grid:
    """A copy of ``grid`` with every free cell within ``radius`` cells of a wall blocked."""
    out = grid.copy()
    if radius <= 0:
        return out
    w, h = grid.width, grid.height
    offsets = disk_offsets(radius)
    src = grid.cells
    stride = grid.stride
    dst = out.cells
    for y in range(h):
        row = (y + 1) * stride + 1
        for x in range(w):
            i = row + x
            if src[i]:
                continue
            # Only walls that touch free space can inflate anything new.
            if not (src[i - 1] or src[i + 1] or src[i - stride] or src[i + stride]
                    or src[i - stride - 1] or src[i - stride + 1]
                    or src[i + stride - 1] or src[i + stride + 1]):
                continue
            for ox, oy in offsets:
                nx, ny = x + ox, y + oy
                if 0 <= nx < w and 0 <= ny < h:
                    dst[(ny + 1) * stride + nx + 1] = 0
    return out


def inflated_cells(grid: Grid, radius: float | Grid) -> list[tuple[int, int]]:
    """Cells that are free in ``grid`` but blocked by the inflation (the GUI draws them).

    ``radius`` may also be the already inflated grid (a PlanResult's ``grid``).
    """
    inflated = radius if isinstance(radius, Grid) else inflate(grid, radius)
    return [(x, y) for y in range(grid.height) for x in range(grid.width)
            if grid.is_free(x, y) and not inflated.is_free(x, y)]
