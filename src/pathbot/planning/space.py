"""The search space the general searches share: a grid's legal moves with their costs, the
goal set (one or several goals, each with a tolerance) and an admissible heuristic for it.

A move between neighbours costs its length (1 or sqrt 2) times the mean of the two cells'
costs; the heuristic is the chosen distance times K times the grid's smallest cell cost, so
it stays admissible on weighted maps. With a tolerance the heuristic is the Euclidean
distance to the goal less the tolerance (a cell that close is a goal), which is admissible
for every move set.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable

from .grid import Grid
from .gridindex import legal_moves, move_offsets
from .heuristics import SQRT2, distance_function


class SearchSpace:
    """Moves, costs, goals and heuristic of one query on ``grid`` (the grid that is searched)."""

    def __init__(self, grid: Grid, goals: Iterable[int], heuristic: str = "octile",
                 weight: float = 1.0, diagonal: bool = True, corner_correction: bool = True,
                 d1: float = 1.0, d2: float = SQRT2, tolerance: float = 0.0) -> None:
        self.grid, self.stride = grid, grid.stride
        self.moves = legal_moves(grid, diagonal, corner_correction)
        self.straight, self.diagonal = move_offsets(grid.stride)
        self.costs = grid.costs
        self.goals = list(dict.fromkeys(goals))
        self.tolerance = tolerance
        self._dist = distance_function(heuristic, d1, d2)
        self.scale = weight * grid.min_cost()
        self.goal_set = self._goal_cells()

    def _goal_cells(self) -> frozenset[int]:
        """Every free cell that counts as reached: the goals, and those within the tolerance."""
        if self.tolerance <= 0:
            return frozenset(self.goals)
        r, out = self.tolerance, set()
        reach = int(math.floor(r))
        cells, s = self.grid.cells, self.stride
        for goal in self.goals:
            for dy in range(-reach, reach + 1):
                for dx in range(-reach, reach + 1):
                    i = goal + dx + dy * s
                    if dx * dx + dy * dy <= r * r + 1e-9 and 0 <= i < len(cells) and cells[i]:
                        out.add(i)
        return frozenset(out)

    def is_goal(self, i: int) -> bool:
        return i in self.goal_set

    def h(self, i: int) -> float:
        """The admissible estimate of the cost from cell ``i`` to the nearest goal cell."""
        return self._estimate(i, self.goals, self.tolerance)

    def heuristic_to(self, target: int) -> Callable[[int], float]:
        """The same estimate towards one cell instead of the goals (a backward search's)."""
        return lambda i: self._estimate(i, (target,), 0.0)

    def _estimate(self, i: int, goals, tolerance: float) -> float:
        if self.scale == 0.0:
            return 0.0
        y, x = divmod(i, self.stride)
        best = math.inf
        for goal in goals:
            gy, gx = divmod(goal, self.stride)
            if tolerance > 0:
                d = max(0.0, math.hypot(x - gx, y - gy) - tolerance)
            else:
                d = self._dist(x - gx, y - gy)
            best = min(best, d)
        return best * self.scale

    def step_cost(self, a: int, b: int, length: float) -> float:
        """The cost of the move from ``a`` to its neighbour ``b`` of this length."""
        if self.costs is None:
            return length
        return length * (self.costs[a] + self.costs[b]) * 0.5

    def neighbours(self, i: int) -> list[tuple[int, float]]:
        """The legal moves from cell ``i``: (neighbour, cost)."""
        m = self.moves[i]
        c = self.costs
        if c is None:
            return ([(i + o, 1.0) for o in self.straight[m]]
                    + [(i + o, SQRT2) for o in self.diagonal[m]])
        ci = c[i]
        return ([(i + o, (ci + c[i + o]) * 0.5) for o in self.straight[m]]
                + [(i + o, (ci + c[i + o]) * (SQRT2 * 0.5)) for o in self.diagonal[m]])
