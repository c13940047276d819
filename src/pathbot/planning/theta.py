"""Theta* (Nash, Daniel, Koenig & Felner, 2007) and Lazy Theta* (Nash, Koenig & Tovey, 2010):
A* whose parent pointers may skip cells along a straight line, so paths take any angle.

A line is allowed where a point robot could drive it on the searched grid: every cell it
passes is free (the inflation included) and, with the corner rule, it does not squeeze
between two blocked cells at a corner (waypoints.line_of_sight); for a body plan the whole
line keeps the inflation's clearance (waypoints.clear_line). A line costs its Euclidean
length, each cell's part of it times that cell's cost on a weighted map, and is taken only
where it costs no more than the way through the neighbour. The heuristic is
Euclidean (times the smallest cell cost). Any-angle paths are not optimal on the grid's
graph, but never longer than the 8-connected optimum: a cell's cost is always at most what
the grid moves give, a cell whose cost improves after it was closed is opened again, and
(Lazy Theta*) a cell whose assumed line proves blocked is queued again at its real cost
instead of being expanded out of order; a cell expanded before is improved only along a
line already checked.
"""

from __future__ import annotations

import math
from heapq import heappop, heappush

from .best_first import Outcome, chain
from .grid import Grid
from .limits import Budget
from .space import SearchSpace
from .waypoints import clear_line, line_of_sight


class Lines:
    """Line of sight and line costs on one grid, memoised per pair of cells."""

    def __init__(self, grid: Grid, corner_correction: bool, body: bool) -> None:
        self.grid, self.corner, self.body = grid, corner_correction, body
        self._seen: dict[tuple[int, int], bool] = {}

    def visible(self, a: int, b: int) -> bool:
        key = (a, b) if a < b else (b, a)
        v = self._seen.get(key)
        if v is None:
            pa, pb = self.grid.coords(a), self.grid.coords(b)
            v = clear_line(self.grid, pa, pb) if self.body else line_of_sight(self.grid, pa, pb, self.corner)
            self._seen[key] = v
        return v

    def cost(self, a: int, b: int) -> float:
        """The cost of the straight line between the centres of cells ``a`` and ``b``."""
        (x0, y0), (x1, y1) = self.grid.coords(a), self.grid.coords(b)
        length = math.hypot(x1 - x0, y1 - y0)
        if self.grid.costs is None:
            return length
        return length * _mean_cost(self.grid, x0, y0, x1, y1)


def _mean_cost(grid: Grid, x0: int, y0: int, x1: int, y1: int) -> float:
    """The length-weighted mean cost of the cells the segment between two centres crosses:
    the segment is cut where it crosses a cell edge, each piece weighed by its cell's cost."""
    dx, dy = x1 - x0, y1 - y0
    ts = {0.0, 1.0}
    for d, c0, c1 in ((dx, x0, x1), (dy, y0, y1)):
        for m in range(min(c0, c1) + 1, max(c0, c1) + 1):  # edges strictly between the centres
            ts.add((m - (c0 + 0.5)) / d)
    order = sorted(ts)
    total = 0.0
    for t0, t1 in zip(order, order[1:]):
        tm = (t0 + t1) / 2
        total += (t1 - t0) * grid.cost(math.floor(x0 + 0.5 + dx * tm), math.floor(y0 + 0.5 + dy * tm))
    return total


def theta_star(space: SearchSpace, start: int, budget: Budget, corner_correction: bool = True,
               body: bool = False, lazy: bool = False) -> Outcome:
    """Any-angle search from ``start`` to the nearest goal cell of ``space``."""
    lines = Lines(space.grid, corner_correction, body)
    g = {start: 0.0}
    parent = {start: -1}
    closed: set[int] = set()
    settled: set[int] = set()  # expanded at least once: has children, so its cost may not rise
    heap = [(space.h(start), 0.0, start)]
    expanded: list[int] = []
    while heap:
        _, neg_g, cur = heappop(heap)
        if cur in closed or -neg_g > g.get(cur, math.inf) + 1e-12:
            continue  # closed, or a stale entry: a cheaper one for this cell is queued
        if lazy:
            if not _set_vertex(space, lines, cur, g, parent, closed):
                continue
            if g[cur] > -neg_g + 1e-12:  # its line was blocked: queue it again at its real cost
                heappush(heap, (g[cur] + space.h(cur), -g[cur], cur))
                continue
        closed.add(cur)
        settled.add(cur)
        expanded.append(cur)
        budget.spend()
        if space.is_goal(cur):
            return chain(parent, cur), g[cur], expanded
        up = parent[cur]
        for nb, step in space.neighbours(cur):
            src, ng = cur, g[cur] + step  # path 1: through this cell
            # path 2: straight from its parent, on a weighted map only where it is cheaper. Lazy
            # Theta* assumes the line is clear and checks when nb is expanded, but not for a
            # cell expanded before: its children's costs rest on its own, which must not rise
            if up >= 0 and ((lazy and nb not in settled) or lines.visible(up, nb)):
                via = g[up] + lines.cost(up, nb)
                if via <= ng + 1e-12:
                    src, ng = up, via
            if ng < g.get(nb, math.inf) - 1e-12:
                g[nb] = ng
                parent[nb] = src
                closed.discard(nb)
                heappush(heap, (ng + space.h(nb), -ng, nb))
    return [], None, expanded


def _set_vertex(space: SearchSpace, lines: Lines, cell: int, g: dict[int, float],
                parent: dict[int, int], closed: set[int]) -> bool:
    """Lazy Theta*: a cell whose assumed parent cannot see it takes its best closed neighbour
    (False if it has none: the cell waits to be reached again)."""
    up = parent[cell]
    if up < 0 or lines.visible(up, cell):
        return True
    best, via = math.inf, -1
    for nb, step in space.neighbours(cell):
        if nb in closed and g[nb] + step < best:
            best, via = g[nb] + step, nb
    if via < 0:
        del g[cell]
        return False
    g[cell], parent[cell] = best, via
    return True
