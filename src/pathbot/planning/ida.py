"""IDA* (Korf, 1985): depth-first searches bounded by f = g + h, the bound raised each round
to the smallest f that went over it. Optimal with an admissible heuristic; memory is the
current path plus, per round, the lowest g each cell was reached with (a visit at no lower g
is pruned, as it can find nothing the first one could not). Rounds repeat work, so give it
a time limit (IDA_TIME_LIMIT s by default)."""

from __future__ import annotations

import math

from .best_first import Outcome
from .limits import Budget
from .space import SearchSpace

IDA_TIME_LIMIT = 10.0


def ida_star(space: SearchSpace, start: int, budget: Budget) -> Outcome:
    """The optimal path from ``start`` to the nearest goal cell, by iterative deepening."""
    bound = space.h(start)
    expanded: list[int] = []
    while True:
        found, over = _round(space, start, bound, budget, expanded)
        if found is not None:
            return found[0], found[1], expanded
        if over == math.inf:
            return [], None, expanded
        bound = over


def _round(space: SearchSpace, start: int, bound: float, budget: Budget,
           expanded: list[int]) -> tuple[tuple[list[int], float] | None, float]:
    """One depth-first round under ``bound``: (path, cost) if found, else the next bound."""
    path, on_path = [start], {start}
    best_g = {start: 0.0}
    stack = [(0.0, iter(_children(space, start)))]
    over = math.inf
    expanded.append(start)
    budget.spend()
    if space.is_goal(start):
        return ([start], 0.0), over
    while stack:
        g, children = stack[-1]
        for nb, step in children:
            ng = g + step
            if nb in on_path or ng >= best_g.get(nb, math.inf) - 1e-12:
                continue
            f = ng + space.h(nb)
            if f > bound + 1e-9:
                over = min(over, f)
                continue
            best_g[nb] = ng
            expanded.append(nb)
            budget.spend()
            if space.is_goal(nb):
                return (path + [nb], ng), over
            path.append(nb)
            on_path.add(nb)
            stack.append((ng, iter(_children(space, nb))))
            break
        else:
            stack.pop()
            on_path.discard(path.pop())
    return None, over


def _children(space: SearchSpace, cell: int) -> list[tuple[int, float]]:
    """Neighbours, the most promising first (lowest step + h)."""
    return sorted(space.neighbours(cell), key=lambda c: c[1] + space.h(c[0]))
