"""Dijkstra from one cell to every cell it reaches: the least cost of each."""

from __future__ import annotations

from heapq import heappop, heappush

from .grid import Cell, Grid
from .space import SearchSpace


def distance_map(grid: Grid, start: Cell, diagonal: bool = True,
                 corner_correction: bool = True) -> dict[Cell, float]:
    """Every cell reachable from ``start`` with its least cost (the grid's costs included)."""
    space = SearchSpace(grid, [], "zero", 0.0, diagonal, corner_correction)
    s = grid.index(*start)
    dist = {s: 0.0}
    heap = [(0.0, s)]
    done: set[int] = set()
    while heap:
        d, cur = heappop(heap)
        if cur in done:
            continue
        done.add(cur)
        for nb, step in space.neighbours(cur):
            nd = d + step
            if nd < dist.get(nb, float("inf")) - 1e-12:
                dist[nb] = nd
                heappush(heap, (nd, nb))
    return {grid.coords(i): d for i, d in dist.items()}
