"""Breadth-first search: the path with the fewest moves. That is the shortest path only when
every move costs the same (4-connected moves on a map without costs)."""

from __future__ import annotations

from collections import deque

from .best_first import Outcome, chain
from .limits import Budget
from .space import SearchSpace


def breadth_first(space: SearchSpace, start: int, budget: Budget) -> Outcome:
    """Fewest moves from ``start`` to the nearest goal cell; cost is that path's length."""
    parent = {start: -1}
    cost = {start: 0.0}
    queue = deque([start])
    expanded: list[int] = []
    while queue:
        cur = queue.popleft()
        expanded.append(cur)
        budget.spend()
        if space.is_goal(cur):
            return chain(parent, cur), cost[cur], expanded
        for nb, step in space.neighbours(cur):
            if nb not in parent:
                parent[nb] = cur
                cost[nb] = cost[cur] + step
                queue.append(nb)
    return [], None, expanded
