"""Text rendering of a grid with a planned path, for the terminal."""

from __future__ import annotations

from .planning import Cell, Grid, PlanResult, inflated_cells


def render(grid: Grid, result: PlanResult, start: Cell, goal: Cell,
           waypoints: list[Cell] | None = None) -> str:
    """Map as text: ``#`` wall, ``o`` inflated, ``+`` explored, ``*`` path, ``W`` waypoint, ``S``/``G``."""
    rows = [list(r) for r in grid.to_rows(wall="#", free=".")]
    if result.options.inflation > 0 and result.grid is not None:
        for x, y in inflated_cells(grid, result.grid):
            rows[y][x] = "o"
    for x, y in result.explored:
        rows[y][x] = "+"
    for x, y in result.path:
        rows[y][x] = "*"
    for x, y in waypoints or []:
        rows[y][x] = "W"
    for (x, y), ch in ((start, "S"), (goal, "G")):
        if grid.in_bounds(x, y):
            rows[y][x] = ch
    return "\n".join("".join(r) for r in rows)
