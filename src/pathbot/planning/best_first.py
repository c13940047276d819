"""Best-first searches over a SearchSpace: A* (f = g + h), Dijkstra (h = 0) and greedy
best-first (f = h: fast, not optimal). A cell whose cost improves after it was closed is
opened again, so any admissible heuristic, consistent or not, gives an optimal A* cost.
Ties in f prefer the larger g (the deeper cell)."""

from __future__ import annotations

import math
from heapq import heappop, heappush

from .limits import Budget
from .space import SearchSpace

Outcome = tuple[list[int], float | None, list[int]]  # path, cost (None: no path), expanded


def chain(parent: dict[int, int], goal: int) -> list[int]:
    """The cells from the search's root to ``goal`` by their parents."""
    out = [goal]
    while parent[out[-1]] != -1:
        out.append(parent[out[-1]])
    out.reverse()
    return out


def best_first(space: SearchSpace, start: int, budget: Budget, mode: str = "astar") -> Outcome:
    """Search from ``start`` to the nearest goal cell of ``space``; mode astar|dijkstra|greedy."""
    h = (lambda i: 0.0) if mode == "dijkstra" else space.h
    greedy = mode == "greedy"
    g = {start: 0.0}
    parent = {start: -1}
    closed: set[int] = set()
    h0 = h(start)
    heap = [(h0, 0.0 if greedy else -0.0, start)]
    expanded: list[int] = []
    while heap:
        _, _, cur = heappop(heap)
        if cur in closed:
            continue
        closed.add(cur)
        expanded.append(cur)
        budget.spend()
        gc = g[cur]
        if space.is_goal(cur):
            return chain(parent, cur), gc, expanded
        for nb, step in space.neighbours(cur):
            ng = gc + step
            if ng < g.get(nb, math.inf) - 1e-12:
                if greedy and nb in g:
                    continue  # greedy keeps the first way it finds to a cell
                g[nb] = ng
                parent[nb] = cur
                closed.discard(nb)
                hv = h(nb)
                heappush(heap, (hv if greedy else ng + hv, -ng, nb))
    return [], None, expanded
