"""Goal helpers: the reachable cell nearest a goal that cannot be reached."""

from __future__ import annotations

from collections import deque

from .grid import Cell, Grid
from .space import SearchSpace


def nearest_reachable(grid: Grid, start: Cell, goal: Cell, diagonal: bool = True,
                      corner_correction: bool = True) -> Cell | None:
    """The cell reachable from ``start`` that is nearest ``goal`` (Euclidean; ties: the first
    found breadth-first), or None if ``start`` is not free."""
    if not grid.is_free(*start):
        return None
    space = SearchSpace(grid, [], "zero", 0.0, diagonal, corner_correction)
    s = grid.index(*start)
    seen = {s}
    queue = deque([s])
    gx, gy = goal[0] + 1, goal[1] + 1  # in padded coordinates, as divmod of an index gives
    best, best_d = s, None
    while queue:
        cur = queue.popleft()
        y, x = divmod(cur, grid.stride)
        d = (x - gx) ** 2 + (y - gy) ** 2
        if best_d is None or d < best_d:
            best, best_d = cur, d
        for nb, _ in space.neighbours(cur):
            if nb not in seen:
                seen.add(nb)
                queue.append(nb)
    return grid.coords(best)
