"""One planning call: validate, inflate, search, report."""

from __future__ import annotations

import math
import time
from array import array
from collections.abc import Sequence
from dataclasses import replace

from .cells import PaddedCells
from .grid import Cell, Grid
from .ida import IDA_TIME_LIMIT
from .inflate import inflate
from .limits import Budget, SearchLimit
from .result import NoPath, PlanOptions, PlanResult
from .searches import SEARCHES
from .travel_time import plan_time


def plan(grid: Grid, start: Cell, goal: Cell, options: PlanOptions | None = None,
         goals: Sequence[Cell] = (), **overrides: object) -> PlanResult:
    """Plan from ``start`` to ``goal`` (or the nearest of ``goal`` and ``goals``) on ``grid``;
    keyword overrides patch ``options``. The objective chooses: the shortest path, or the
    fastest to drive (travel_time, from the shortest)."""
    opts = options or PlanOptions()
    if overrides:
        opts = PlanOptions(**{**opts.__dict__, **overrides})
    if opts.objective == "time":
        return plan_time(grid, start, goal, opts, goals,
                         plan_length(grid, start, goal, replace(opts, objective="length"), goals))
    return plan_length(grid, start, goal, opts, goals)


def plan_length(grid: Grid, start: Cell, goal: Cell, opts: PlanOptions,
                goals: Sequence[Cell] = ()) -> PlanResult:
    """The shortest path by the chosen search (SEARCHES), on the grid inflated as asked."""
    targets = list(dict.fromkeys([goal, *goals]))
    weighted = grid.weighted  # a pass over the cost layer: once a plan
    search, note = _effective_search(opts, weighted, len(targets) > 1)
    algorithm = search.name
    admissible = search.is_optimal(opts, weighted)
    fast = _fast(search.fast is not None, opts, weighted, targets)
    heuristic = search.heuristic_for(opts.heuristic)
    if fast:
        search.prepare(opts)  # generate the search code before the clock starts
    t0 = time.perf_counter()

    def fail(reason: NoPath, work: Grid | None = None) -> PlanResult:
        return PlanResult([], None, 0, [], time.perf_counter() - t0, admissible, algorithm, reason,
                          note, opts, work)

    reason, targets, dropped = _check_cells(grid, start, targets)
    if reason is not None:
        return _nearest(grid, start, goal, opts, fail(reason)) if opts.nearest else fail(reason)
    work = inflated_grid(grid, opts.inflation, opts.body) if opts.inflation > 0 else grid
    if work is not grid:
        if not work.is_free(*start):
            return fail(NoPath.START_INFLATED)
        usable = [t for t in targets if work.is_free(*t)]
        if not usable:
            failed = fail(NoPath.GOAL_INFLATED)
            return _nearest(grid, start, goal, opts, failed) if opts.nearest else failed
        dropped += [f"{t[0]},{t[1]} is inside the inflation" for t in targets if t not in usable]
        targets = usable
    if dropped:  # of several goals, the ones that cannot be used are left out, and said so
        note = "; ".join(filter(None, [note, "left out: goal " + ", goal ".join(dropped)]))
    s = work.index(*start)
    if fast:
        path, cost, expanded = search.fast(work, s, work.index(*targets[0]), heuristic, opts)
    else:
        space = search.space(work, [work.index(*t) for t in targets], opts)
        limit = opts.time_limit or (IDA_TIME_LIMIT if algorithm == "ida" else 0.0)
        budget = Budget(opts.max_expansions, limit)
        try:
            path, cost, expanded = search.run(space, s, budget, opts)
        except SearchLimit as e:
            result = fail(NoPath.SEARCH_LIMIT, work=work)
            result.expanded = min(budget.count, opts.max_expansions or budget.count)  # what it did
            result.note = "; ".join(filter(None, [note, f"the search stopped after {e}"]))
            return result
    coords = work.coords
    explored = PaddedCells(expanded if isinstance(expanded, array) else array("i", expanded),
                           work.stride)
    result = PlanResult([coords(i) for i in path], cost, len(expanded), explored,
                        time.perf_counter() - t0, admissible, algorithm,
                        None if cost is not None else NoPath.UNREACHABLE, note, opts, work)
    if not result.found and opts.nearest:
        return _nearest(grid, start, goal, opts, result)
    return result


def _check_cells(grid: Grid, start: Cell, targets: list[Cell]):
    """(why the start or every goal cannot be used, or None; the usable goals; what was left
    out of several goals and why)."""
    if not grid.in_bounds(*start):
        return NoPath.START_OFF_GRID, targets, []
    if not grid.is_free(*start):
        return NoPath.START_BLOCKED, targets, []
    why = {t: (NoPath.GOAL_OFF_GRID if not grid.in_bounds(*t) else NoPath.GOAL_BLOCKED)
           for t in targets if not grid.is_free(*t)}
    usable = [t for t in targets if t not in why]
    if not usable:
        return why[targets[0]], targets, []
    words = {NoPath.GOAL_OFF_GRID: "is off the grid", NoPath.GOAL_BLOCKED: "is on a wall"}
    return None, usable, [f"{t[0]},{t[1]} {words[r]}" for t, r in why.items()]


def _fast(has_loop: bool, opts: PlanOptions, weighted: bool, targets: list[Cell]) -> bool:
    """The generated A*/Dijkstra/JPS loops serve one goal, uniform costs and no limits."""
    return (has_loop and len(targets) == 1 and not weighted
            and opts.tolerance <= 0 and not opts.max_expansions and not opts.time_limit)


def _nearest(grid: Grid, start: Cell, goal: Cell, opts: PlanOptions, failed: PlanResult) -> PlanResult:
    """``--nearest``: plan to the reachable cell nearest the goal (Euclidean), and say so."""
    from .goals import nearest_reachable
    work = inflated_grid(grid, opts.inflation, opts.body) if opts.inflation > 0 else grid
    if not work.is_free(*start):
        return failed
    cell = nearest_reachable(work, start, goal, opts.diagonal, opts.corner_correction)
    if cell is None or cell == goal:
        return failed
    result = plan(grid, start, cell, replace(opts, nearest=False, tolerance=0.0))
    if result.found:
        d = math.hypot(cell[0] - goal[0], cell[1] - goal[1])
        why = failed.reason.value if failed.reason else "no path"
        result.note = "; ".join(filter(None, [result.note, f"the goal cannot be reached ({why}): "
                                              f"planned to the nearest reachable cell {cell[0]},{cell[1]}, "
                                              f"{d:.2f} cells from it"]))
    return result


def inflated_grid(grid: Grid, radius: float, edge: bool = False) -> Grid:
    """``inflate(grid, radius, edge)``, kept with the grid per radius and edge until its cells
    change: read it, do not edit it."""
    return grid.derived(f"inflate {radius!r} {edge}", lambda g: inflate(g, radius, edge))


def _effective_search(opts: PlanOptions, weighted: bool, several_goals: bool):
    """The search asked for, or A* where this query lacks what it needs (and why)."""
    search = SEARCHES[opts.algorithm]
    note = search.needs(opts, weighted, several_goals)
    return (SEARCHES["astar"], note) if note else (search, "")
