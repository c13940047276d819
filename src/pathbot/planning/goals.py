"""Goal helpers: the reachable cell nearest a goal that cannot be reached."""

from __future__ import annotations

from collections import deque

from .astar import _offsets
from .grid import Cell, Grid
from .gridindex import legal_moves


def nearest_reachable(grid: Grid, start: Cell, goal: Cell, diagonal: bool = True,
                      corner_correction: bool = True) -> Cell | None:
    """The cell reachable from ``start`` that is nearest ``goal`` (Euclidean; ties: the first
    found breadth-first), or None if ``start`` is not free."""
    if not grid.is_free(*start):
        return None
    moves = legal_moves(grid, diagonal, corner_correction)
    straight, diag = _offsets(grid.stride)
    s = grid.index(*start)
    seen = {s}
    queue = deque([s])
    gi = grid.index(*goal) if grid.in_bounds(*goal) else None
    gy, gx = divmod(gi, grid.stride) if gi is not None else (goal[1] + 1, goal[0] + 1)
    best, best_d = s, None
    while queue:
        cur = queue.popleft()
        y, x = divmod(cur, grid.stride)
        d = (x - gx) ** 2 + (y - gy) ** 2
        if best_d is None or d < best_d:
            best, best_d = cur, d
        m = moves[cur]
        for off in straight[m] + diag[m]:
            nb = cur + off
            if nb not in seen:
                seen.add(nb)
                queue.append(nb)
    return grid.coords(best)
