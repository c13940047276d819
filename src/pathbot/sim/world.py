"""The world robot-sim is given: a grid's walls as rows of flags (link.protocol.world_commands)."""

from __future__ import annotations

import math

from ..planning import Grid


def walls_of(grid: Grid) -> list[list[bool]]:
    """Rows top to bottom, True where a cell is a wall."""
    return [[c == "#" for c in row] for row in grid.to_rows("#", ".")]


def nearest_wall_point(grid: Grid, x: float, y: float, reach: int = 3) -> tuple[float, float]:
    """The point of a wall cell (or of the map's edge) nearest to (x, y), in cells."""
    best, out = math.inf, (x, y)
    edges = ((0.0, y), (float(grid.width), y), (x, 0.0), (x, float(grid.height)))
    for p in edges:
        d = math.dist(p, (x, y))
        if d < best:
            best, out = d, p
    cx, cy = int(math.floor(x)), int(math.floor(y))
    for wy in range(cy - reach, cy + reach + 1):
        for wx in range(cx - reach, cx + reach + 1):
            if grid.in_bounds(wx, wy) and not grid.is_free(wx, wy):
                p = (min(max(x, wx), wx + 1.0), min(max(y, wy), wy + 1.0))
                d = math.dist(p, (x, y))
                if d < best:
                    best, out = d, p
    return out
