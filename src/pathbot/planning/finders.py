"""The general searches by name: each takes a SearchSpace, the start's flat index, a Budget and
the options, and returns (path, cost, expanded) in flat indices."""

from __future__ import annotations

from collections.abc import Callable

from .best_first import Outcome, best_first
from .bfs import breadth_first
from .bidirectional import bidirectional
from .ida import ida_star
from .limits import Budget
from .result import PlanOptions
from .space import SearchSpace
from .theta import theta_star

Finder = Callable[[SearchSpace, int, Budget, PlanOptions], Outcome]

FINDERS: dict[str, Finder] = {
    "astar": lambda sp, s, b, o: best_first(sp, s, b, "astar"),
    "jps": lambda sp, s, b, o: best_first(sp, s, b, "astar"),
    "dijkstra": lambda sp, s, b, o: best_first(sp, s, b, "dijkstra"),
    "greedy": lambda sp, s, b, o: best_first(sp, s, b, "greedy"),
    "bfs": lambda sp, s, b, o: breadth_first(sp, s, b),
    "bidir-astar": lambda sp, s, b, o: bidirectional(sp, s, b),
    "bidir-dijkstra": lambda sp, s, b, o: bidirectional(sp, s, b, dijkstra=True),
    "ida": lambda sp, s, b, o: ida_star(sp, s, b),
    "theta": lambda sp, s, b, o: theta_star(sp, s, b, o.corner_correction, o.body),
    "lazy-theta": lambda sp, s, b, o: theta_star(sp, s, b, o.corner_correction, o.body, lazy=True),
}

# The heuristic each search uses: any-angle paths need the Euclidean one to stay admissible.
EUCLIDEAN_ONLY = frozenset({"theta", "lazy-theta"})


def space_for(grid, goals: list[int], opts: PlanOptions, algorithm: str) -> SearchSpace:
    """The SearchSpace of a query with these options, for ``algorithm``."""
    heuristic = "euclidean" if algorithm in EUCLIDEAN_ONLY else opts.heuristic
    weight = 0.0 if algorithm in ("dijkstra", "bidir-dijkstra") else opts.weight
    return SearchSpace(grid, goals, heuristic, weight, opts.diagonal, opts.corner_correction,
                       opts.d1, opts.d2, opts.tolerance)
