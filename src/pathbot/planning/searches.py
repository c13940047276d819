"""Every search, one record each (as PathFinding.js's finders or Nav2's planner plugins):
its name and label, how it runs, whether it is optimal or any-angle, which heuristic it
takes, its fast loop and what it needs. ``plan()``, the window's panel and the CLI read this
table; a new search is one record here."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from . import astar, jps
from .best_first import Outcome, best_first
from .bfs import breadth_first
from .bidirectional import bidirectional
from .grid import Grid
from .heuristics import is_admissible
from .ida import ida_star
from .limits import Budget
from .space import SearchSpace
from .theta import theta_star

if TYPE_CHECKING:
    from .result import PlanOptions

Run = Callable[[SearchSpace, int, Budget, "PlanOptions"], Outcome]
# The generated loop for one goal, uniform costs and no limits: (grid, start, goal,
# heuristic, options) -> (path, cost, expanded), flat indices.
FastRun = Callable[[Grid, int, int, str, "PlanOptions"], tuple]
# Why this query cannot use the search ("" when it can; A* runs instead, and says so):
# (options, weighted map, several goals).
Needs = Callable[["PlanOptions", bool, bool], str]


def _anything(opts: PlanOptions, weighted: bool, several: bool) -> str:
    return ""


@dataclass(frozen=True)
class Search:
    """One search: what the planner, the panel and the CLI need to know of it."""

    name: str                 # the option's value (PlanOptions.algorithm, --algorithm)
    label: str                # the window's name for it
    run: Run
    optimal: bool             # optimal for the moves chosen, with an admissible heuristic
    any_angle: bool = False   # paths between cell centres in any direction (Theta*)
    heuristic: str = ""       # a fixed heuristic ("zero", "euclidean"), or "" for the user's
    fast: FastRun | None = None
    fast_prepare: Callable[[str, PlanOptions], None] | None = None  # its code, generated ahead
    needs: Needs = _anything
    uniform_only: bool = False  # optimal only where every move costs the same (BFS)
    guided: bool = True       # a heuristic guides it (BFS: none at all)

    @property
    def user_heuristic(self) -> bool:
        """The user's heuristic choice is the one it uses (its gain K too: ``weighted``)."""
        return self.guided and not self.heuristic

    @property
    def weighted(self) -> bool:
        """Gain K scales its heuristic."""
        return self.guided and self.heuristic != "zero"

    def heuristic_for(self, chosen: str) -> str:
        """The heuristic it searches with when the user chose ``chosen``."""
        return self.heuristic or chosen

    def is_optimal(self, opts: PlanOptions, weighted: bool) -> bool:
        """Whether its cost is optimal for the moves chosen, with these options."""
        if self.uniform_only:
            return not opts.diagonal and not weighted
        if not self.optimal:
            return False
        return is_admissible(self.heuristic_for(opts.heuristic), opts.weight, opts.diagonal,
                             opts.d1, opts.d2)

    def prepare(self, opts: PlanOptions) -> None:
        """Generate its fast loop's code for these options (before the clock starts)."""
        if self.fast_prepare is not None:
            self.fast_prepare(self.heuristic_for(opts.heuristic), opts)

    def space(self, grid: Grid, goals: list[int], opts: PlanOptions) -> SearchSpace:
        """The SearchSpace of a query with these options."""
        weight = 0.0 if self.heuristic == "zero" else opts.weight
        return SearchSpace(grid, goals, self.heuristic_for(opts.heuristic), weight, opts.diagonal,
                           opts.corner_correction, opts.d1, opts.d2, opts.tolerance)


def _astar_fast(g: Grid, s: int, gl: int, h: str, o: PlanOptions) -> tuple:
    return astar.astar_search(g, s, gl, h, o.weight, o.diagonal, o.corner_correction, o.d1, o.d2)


def _astar_prepare(h: str, o: PlanOptions) -> None:
    astar.prepare(h, o.weight, o.diagonal, o.d1, o.d2)


def _jps_prepare(h: str, o: PlanOptions) -> None:
    jps.prepare(h, o.weight, o.d1, o.d2)


def _jps_fast(g: Grid, s: int, gl: int, h: str, o: PlanOptions) -> tuple:
    return jps.jps_search(g, s, gl, h, o.weight, o.d1, o.d2)


def _jps_needs(opts: PlanOptions, weighted: bool, several: bool) -> str:
    if not opts.diagonal:
        return "JPS needs diagonal moves; A* was used on the 4-connected grid"
    if not opts.corner_correction:
        return "JPS here forbids corner cutting; A* was used without the correction"
    if weighted:
        return "JPS is for uniform costs; A* was used on this weighted map"
    if several or opts.tolerance > 0 or opts.max_expansions or opts.time_limit:
        return "JPS here plans to one exact goal without limits; A* was used"
    return ""


def _bfs_needs(opts: PlanOptions, weighted: bool, several: bool) -> str:
    return "BFS is for uniform costs; A* was used on this weighted map" if weighted else ""


_SEARCHES = (
    Search("astar", "A*", lambda sp, s, b, o: best_first(sp, s, b, "astar"), True, fast=_astar_fast,
           fast_prepare=_astar_prepare),
    Search("dijkstra", "Dijkstra", lambda sp, s, b, o: best_first(sp, s, b, "dijkstra"), True,
           heuristic="zero", fast=_astar_fast, fast_prepare=_astar_prepare),
    Search("jps", "JPS", lambda sp, s, b, o: best_first(sp, s, b, "astar"), True, fast=_jps_fast,
           fast_prepare=_jps_prepare, needs=_jps_needs),
    Search("bfs", "BFS", lambda sp, s, b, o: breadth_first(sp, s, b), False, needs=_bfs_needs,
           uniform_only=True, guided=False),
    Search("greedy", "Greedy best-first", lambda sp, s, b, o: best_first(sp, s, b, "greedy"), False),
    Search("bidir-astar", "Bidirectional A*", lambda sp, s, b, o: bidirectional(sp, s, b), True),
    Search("bidir-dijkstra", "Bidir. Dijkstra",
           lambda sp, s, b, o: bidirectional(sp, s, b, dijkstra=True), True, heuristic="zero"),
    Search("ida", "IDA*", lambda sp, s, b, o: ida_star(sp, s, b), True),
    Search("theta", "Theta*", lambda sp, s, b, o: theta_star(sp, s, b, o.corner_correction, o.body),
           False, any_angle=True, heuristic="euclidean"),
    Search("lazy-theta", "Lazy Theta*",
           lambda sp, s, b, o: theta_star(sp, s, b, o.corner_correction, o.body, lazy=True), False,
           any_angle=True, heuristic="euclidean"),
)
SEARCHES: dict[str, Search] = {s.name: s for s in _SEARCHES}
ALGORITHMS = tuple(SEARCHES)
OPTIMAL = frozenset(s.name for s in _SEARCHES if s.optimal)
ANY_ANGLE = frozenset(s.name for s in _SEARCHES if s.any_angle)


def heuristic_for(algorithm: str, chosen: str) -> str:
    """The heuristic ``algorithm`` searches with when the user chose ``chosen``."""
    return SEARCHES[algorithm].heuristic_for(chosen)
