"""Bidirectional A* and bidirectional Dijkstra: two searches, from the start and from every
goal cell, that meet in the middle. Optimal, with the stopping rule of Pohl's BHPA: stop once
the best meeting cost found is no more than the larger of the two open lists' smallest f
(each f is a lower bound of every path still to be found through that side). Moves and costs
are symmetric, so the backward search uses the same neighbours."""

from __future__ import annotations

import math
from heapq import heappop, heappush

from .best_first import Outcome, chain
from .limits import Budget
from .space import SearchSpace


class _Side:
    """One direction: its costs, parents, closed cells and open list."""

    def __init__(self, roots: list[int], h) -> None:
        self.h = h
        self.g = {r: 0.0 for r in roots}
        self.parent = {r: -1 for r in roots}
        self.closed: set[int] = set()
        self.heap = [(h(r), 0.0, r) for r in roots]
        self.heap.sort()

    def top(self) -> float:
        while self.heap and self.heap[0][2] in self.closed:
            heappop(self.heap)
        return self.heap[0][0] if self.heap else math.inf


def bidirectional(space: SearchSpace, start: int, budget: Budget, dijkstra: bool = False) -> Outcome:
    """Search from ``start`` and from the goal cells at once; the optimal path and its cost."""
    goals = sorted(space.goal_set)
    if dijkstra:
        hf = hb = lambda i: 0.0  # noqa: E731
    else:
        hf = space.h
        hb = space.heuristic_to(start)
    fw, bw = _Side([start], hf), _Side(goals, hb)
    best, meet = math.inf, -1
    if start in bw.g:
        return [start], 0.0, [start]
    expanded: list[int] = []
    while True:
        tf, tb = fw.top(), bw.top()
        if best <= max(tf, tb) + 1e-12 or (tf == math.inf and tb == math.inf):
            break
        side, other = (fw, bw) if tf <= tb else (bw, fw)
        if not side.heap:
            side, other = other, side
        _, _, cur = heappop(side.heap)
        side.closed.add(cur)
        expanded.append(cur)
        budget.spend()
        gc = side.g[cur]
        for nb, step in space.neighbours(cur):
            ng = gc + step
            if ng < side.g.get(nb, math.inf) - 1e-12:
                side.g[nb] = ng
                side.parent[nb] = cur
                side.closed.discard(nb)
                heappush(side.heap, (ng + side.h(nb), -ng, nb))
                if nb in other.g and ng + other.g[nb] < best:
                    best, meet = ng + other.g[nb], nb
    if meet < 0:
        return [], None, expanded
    path = chain(fw.parent, meet) + chain(bw.parent, meet)[-2::-1]
    return path, best, expanded
