"""One planning call: validate, inflate, search, report."""

from __future__ import annotations

import time

from . import astar, jps
from .grid import Cell, Grid
from .heuristics import is_admissible
from .inflate import inflate
from .result import NoPath, PlanOptions, PlanResult


def plan(grid: Grid, start: Cell, goal: Cell, options: PlanOptions | None = None,
         **overrides: object) -> PlanResult:
    """Plan from ``start`` to ``goal`` on ``grid``; keyword overrides patch ``options``."""
    opts = options or PlanOptions()
    if overrides:
        opts = PlanOptions(**{**opts.__dict__, **overrides})
    heuristic = "zero" if opts.algorithm == "dijkstra" else opts.heuristic
    admissible = is_admissible(heuristic, opts.weight, opts.diagonal, opts.d1, opts.d2)
    algorithm, note = _effective_algorithm(opts)
    if algorithm == "jps":  # generate the search code before the clock starts
        jps.prepare(heuristic, opts.weight, opts.d1, opts.d2)
    else:
        astar.prepare(heuristic, opts.weight, opts.diagonal, opts.d1, opts.d2)
    t0 = time.perf_counter()

    def fail(reason: NoPath) -> PlanResult:
        return PlanResult([], None, 0, [], time.perf_counter() - t0, admissible,
                          algorithm, reason, note, opts)

    for cell, off, wall in ((start, NoPath.START_OFF_GRID, NoPath.START_BLOCKED),
                            (goal, NoPath.GOAL_OFF_GRID, NoPath.GOAL_BLOCKED)):
        if not grid.in_bounds(*cell):
            return fail(off)
        if not grid.is_free(*cell):
            return fail(wall)
    work = grid
    if opts.inflation > 0:
        work = inflated_grid(grid, opts.inflation, opts.body)
        if not work.is_free(*start):
            return fail(NoPath.START_INFLATED)
        if not work.is_free(*goal):
            return fail(NoPath.GOAL_INFLATED)
    s, gl = work.index(*start), work.index(*goal)
    if algorithm == "jps":
        path, cost, expanded = jps.jps_search(work, s, gl, heuristic, opts.weight, opts.d1, opts.d2)
    else:
        path, cost, expanded = astar.astar_search(work, s, gl, heuristic, opts.weight, opts.diagonal,
                                            opts.corner_correction, opts.d1, opts.d2)
    elapsed = time.perf_counter() - t0
    coords = work.coords
    return PlanResult([coords(i) for i in path], cost, len(expanded),
                      [coords(i) for i in expanded], elapsed, admissible, algorithm,
                      None if cost is not None else NoPath.UNREACHABLE, note, opts, work)


def inflated_grid(grid: Grid, radius: float, edge: bool = False) -> Grid:
    """``inflate(grid, radius, edge)``, kept with the grid per radius and edge until its cells
    change: read it, do not edit it."""
    return grid.derived(f"inflate {radius!r} {edge}", lambda g: inflate(g, radius, edge))


def _effective_algorithm(opts: PlanOptions) -> tuple[str, str]:
    """JPS needs 8-connected moves without corner cutting; elsewhere A* runs, and says so."""
    if opts.algorithm != "jps":
        return opts.algorithm, ""
    if not opts.diagonal:
        return "astar", "JPS needs diagonal moves; A* was used on the 4-connected grid"
    if not opts.corner_correction:
        return "astar", "JPS here forbids corner cutting; A* was used without the correction"
    return "jps", ""
