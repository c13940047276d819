"""The cost layer of a map (docs/MAP_FORMAT.md, *Cost layer*): a text file beside the grid,
one line a row, each cell's traversal cost as a whole number 1..255 separated by spaces."""

from __future__ import annotations

from pathlib import Path

from ..files import quote
from ..planning.grid import MAX_COST, Grid
from .errors import MapError

# MovingAI terrain read as costs (swamp and water are slow, not walls)
SWAMP_COST = 3
WATER_COST = 6


def parse_costs(text: str, grid: Grid, path: str | Path) -> None:
    """Read a cost layer into ``grid``; every problem is a MapError with its line."""
    rows = text.splitlines()
    while rows and not rows[-1].strip():
        rows.pop()
    if len(rows) != grid.height:
        raise MapError(path, f"{len(rows)} rows of costs for a grid of {grid.height}", len(rows) or 1)
    layer = grid.uniform_costs()
    for y, row in enumerate(rows):
        values = row.split()
        if len(values) != grid.width:
            raise MapError(path, f"{len(values)} costs in the row, expected {grid.width}", y + 1)
        base = (y + 1) * grid.stride + 1
        for x, v in enumerate(values):
            if not (v.isascii() and v.isdigit() and len(v) <= 3) or not 1 <= int(v) <= MAX_COST:
                raise MapError(path, f"cost {quote(v)} at column {x + 1}: whole numbers 1..{MAX_COST}",
                               y + 1)
            layer[base + x] = int(v)
    grid.costs = layer
    if not grid.weighted:  # all ones: the same as no layer
        grid.costs = None


def format_costs(grid: Grid) -> str:
    """The cost layer's text (every cell 1 when the grid has none)."""
    lines = []
    for y in range(grid.height):
        lines.append(" ".join(str(grid.cost(x, y)) for x in range(grid.width)))
    return "\n".join(lines) + "\n"
