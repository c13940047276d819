"""Plans for the robot's body: its disc plus a clearance margin kept off every wall.

A body plan inflates the grid by ``radius`` cells (the robot's radius plus its clearance),
counts the map's edge as a wall, never cuts a corner, and keeps the waypoint line, not only
the cells, that far from the walls (waypoints.clear_line). When the margin closes the only
way, the result says where the widest way is narrowest and how wide it is there.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import replace

from .grid import Cell, Grid
from .inflate import inflate, nearest_wall_point
from .planner import inflated_grid, plan
from .result import NoPath, PlanOptions, PlanResult


def body_options(options: PlanOptions, radius: float) -> PlanOptions:
    """``options`` for a body of ``radius`` cells (radius + clearance)."""
    return replace(options, inflation=radius, corner_correction=True, body=True)


def plan_body(grid: Grid, start: Cell, goal: Cell, options: PlanOptions, radius: float,
              diagnose: bool = True, goals: tuple[Cell, ...] | list[Cell] = ()) -> PlanResult:
    """Plan for the body; a way closed only by the margin is reported as TOO_NARROW (with
    ``diagnose``, also where: a few more searches). A start or goal inside the margin (a robot
    put down near a wall) is left, or reached, by the shortest way, and the note says so."""
    opts = body_options(options, radius)
    result = plan(grid, start, goal, opts, goals)
    closed = (NoPath.START_INFLATED, NoPath.GOAL_INFLATED, NoPath.UNREACHABLE)
    if result.reason in closed[:2]:
        result = _escaping(grid, start, goal, opts, result)
    if result.reason not in closed:
        return result
    bare = plan(grid, start, goal, replace(options, inflation=0.0, body=False))
    if not bare.found:  # no way even for a point: that is the reason
        result.reason = bare.reason
        return result
    result.reason = NoPath.TOO_NARROW
    result.narrow = narrowest(grid, start, goal, opts) if diagnose else None
    return result


def _escaping(grid: Grid, start: Cell, goal: Cell, opts: PlanOptions, failed: PlanResult) -> PlanResult:
    """The plan between the free cells nearest to start and goal, with the ways out of and
    into the margin added at its ends; ``failed`` if there is no such way."""
    body = inflated_grid(grid, opts.inflation, edge=True)
    out = _escape(grid, body, start, opts.diagonal)
    into = _escape(grid, body, goal, opts.diagonal)
    if out is None or into is None:
        return failed
    middle = plan(grid, out[-1], into[-1], opts)
    if not middle.found:
        return middle
    path = out[:-1] + middle.path + list(reversed(into[:-1]))
    ends = [name for name, way in (("start", out), ("goal", into)) if len(way) > 1]
    middle.path = path
    middle.cost = sum(math.dist(a, b) for a, b in zip(path, path[1:]))
    middle.note = (f"the {' and the '.join(ends)} {'is' if len(ends) == 1 else 'are'} inside the "
                   "clearance margin: the path leaves it by the shortest way")
    return middle


def _escape(grid: Grid, body: Grid, cell: Cell, diagonal: bool) -> list[Cell] | None:
    """The shortest way (free cells, corners not cut) from ``cell`` to a cell the body fits."""
    if not grid.is_free(*cell):
        return None
    steps = [(1, 0), (-1, 0), (0, 1), (0, -1)] + ([(1, 1), (1, -1), (-1, 1), (-1, -1)] if diagonal else [])
    best, came, heap = {cell: 0.0}, {cell: None}, [(0.0, cell)]
    while heap:
        d, c = heapq.heappop(heap)
        if d > best[c]:
            continue
        if body.is_free(*c):
            way = [c]
            while came[way[-1]] is not None:
                way.append(came[way[-1]])
            return way[::-1]
        for dx, dy in steps:
            n = (c[0] + dx, c[1] + dy)
            if not grid.is_free(*n) or (dx and dy and not (grid.is_free(c[0] + dx, c[1]) and
                                                          grid.is_free(c[0], c[1] + dy))):
                continue
            nd = d + (math.sqrt(2) if dx and dy else 1.0)
            if nd < best.get(n, math.inf):
                best[n], came[n] = nd, c
                heapq.heappush(heap, (nd, n))
    return None


def _radii(limit: float) -> list[float]:
    """Every distance from a cell centre to a wall square (or the edge) below ``limit``."""
    n = math.ceil(limit) + 1
    steps = [0.0] + [k - 0.5 for k in range(1, n + 1)]
    return sorted({math.hypot(a, b) for a in steps for b in steps if 0 < math.hypot(a, b) < limit})


def narrowest(grid: Grid, start: Cell, goal: Cell, opts: PlanOptions) -> tuple[Cell, float] | None:
    """The cell where the widest way from start to goal is narrowest, and the free width there
    (cells: twice its centre's distance to the nearest wall, always under the body's); None if
    the start or goal itself is closed."""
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
    # the width of the way there: the widest disc centred on it, so a diagonal squeeze between
    # two wall corners is as narrow as it is (a row's free run there can be much wider)
    return cell, 2 * _clearance(grid, cell, tighter + 1)


def _clearance(grid: Grid, cell: Cell, limit: float) -> float:
    """Distance from the centre of ``cell`` to the nearest wall square or the edge (at most limit)."""
    x, y = cell[0] + 0.5, cell[1] + 0.5
    return min(limit, math.dist((x, y), nearest_wall_point(grid, x, y, math.ceil(limit))))
