"""The world robot-sim is given: a grid's walls as rows of flags (link.protocol.world_commands)."""

from __future__ import annotations

from ..planning import Grid


def walls_of(grid: Grid) -> list[list[bool]]:
    """Rows top to bottom, True where a cell is a wall."""
    return [[c == "#" for c in row] for row in grid.to_rows("#", ".")]
