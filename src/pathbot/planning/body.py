"""Plans for the robot's body: its disc plus a clearance margin kept off every wall.

A body plan inflates the grid by ``radius`` cells (the robot's radius plus its clearance),
counts the map's edge as a wall, never cuts a corner, and keeps the waypoint line, not only
the cells, that far from the walls (waypoints.clear_line). When the margin closes the only
way, the result says where the widest way is narrowest and how wide it is there.
"""

from __future__ import annotations

import math
from dataclasses import replace

from .grid import Cell, Grid
from .inflate import inflate
from .planner import plan
from .result import NoPath, PlanOptions, PlanResult


def body_options(options: PlanOptions, radius: float) -> PlanOptions:
    """``options`` for a body of ``radius`` cells (radius + clearance)."""
    return replace(options, inflation=radius, corner_correction=True, body=True)


def plan_body(grid: Grid, start: Cell, goal: Cell, options: PlanOptions, radius: float) -> PlanResult:
    """Plan for the body; a way closed only by the margin is reported as TOO_NARROW."""
    opts = body_options(options, radius)
    result = plan(grid, start, goal, opts)
    if result.reason != NoPath.UNREACHABLE:
        return result
    bare = plan(grid, start, goal, replace(options, inflation=0.0, body=False))
    if not bare.found:
        return result
    result.reason = NoPath.TOO_NARROW
    result.narrow = narrowest(grid, start, goal, opts)
    return result


def _radii(limit: float) -> list[float]:
    """Every distance from a cell centre to a wall square (or the edge) below ``limit``."""
    n = math.ceil(limit) + 1
    steps = [0.0] + [k - 0.5 for k in range(1, n + 1)]
    return sorted({math.hypot(a, b) for a in steps for b in steps if 0 < math.hypot(a, b) < limit})


def narrowest(grid: Grid, start: Cell, goal: Cell, opts: PlanOptions) -> tuple[Cell, float] | None:
    """The cell where the widest way from start to goal is narrowest, and the free width there
    (cells, along its row or column, the shorter); None if the start or goal itself is closed."""
    radii = _radii(opts.inflation)
    lo, hi, best = 0, len(radii) - 1, None  # the largest radius that still lets a path through
    while lo <= hi:
        mid = (lo + hi) // 2
        r = plan(grid, start, goal, replace(opts, inflation=radii[mid]))
        if r.found:
            best, lo = (mid, r), mid + 1
        else:
            hi = mid - 1
    if best is None:
        r = plan(grid, start, goal, replace(opts, inflation=0.0))
        if not r.found:
            return None
        best = (-1, r)
    index, result = best
    tighter = radii[index + 1] if index + 1 < len(radii) else opts.inflation
    probe = inflate(grid, tighter, edge=True)
    closed = [c for c in result.path if not probe.is_free(*c)] or result.path[:1]
    cell = min(closed, key=lambda c: _clearance(grid, c, tighter + 1))
    return cell, _free_width(grid, cell)


def _clearance(grid: Grid, cell: Cell, limit: float) -> float:
    """Distance from the centre of ``cell`` to the nearest wall square or the edge (at most limit)."""
    x, y = cell
    best = min(limit, x + 0.5, y + 0.5, grid.width - x - 0.5, grid.height - y - 0.5)
    reach = math.ceil(limit)
    for wy in range(y - reach, y + reach + 1):
        for wx in range(x - reach, x + reach + 1):
            if grid.in_bounds(wx, wy) and not grid.is_free(wx, wy):
                ex, ey = max(0.0, abs(wx - x) - 0.5), max(0.0, abs(wy - y) - 0.5)
                best = min(best, math.hypot(ex, ey))
    return best


def _free_width(grid: Grid, cell: Cell) -> float:
    """The shorter of the free runs through ``cell`` along its row and its column."""
    x, y = cell

    def run(dx: int, dy: int) -> int:
        n, cx, cy = 0, x + dx, y + dy
        while grid.is_free(cx, cy):
            n, cx, cy = n + 1, cx + dx, cy + dy
        return n
    return float(min(1 + run(1, 0) + run(-1, 0), 1 + run(0, 1) + run(0, -1)))
