"""The terrain brush of the editor: walls, or a cost level 1..9 (keys 1-9; 0 back to walls).
A cost brush gives the free cells it paints that cost and leaves walls as they are (a stroke
across a wall never opens it); erasing leaves free cells of cost 1. Costs show in the map as
a colour ramp (colors.COST_RAMP, in the legend)."""

from __future__ import annotations

from ..planning import Grid


class TerrainBrush:
    """What a left-drag in edit mode paints: walls (level None) or cells of one cost."""

    def __init__(self) -> None:
        self.level: int | None = None

    def key(self, char: str) -> bool:
        """Keys 1-9 pick a cost, 0 the walls; True if the key was one of them (the status
        line then says which brush is on)."""
        if len(char) != 1 or char not in "0123456789":
            return False
        self.level = None if char == "0" else int(char)
        return True

    def paint(self, grid: Grid, x: int, y: int, erase: bool) -> bool:
        """Apply the brush (or erase) to one cell; True if it changed."""
        if erase:
            changed = not grid.is_free(x, y) or grid.cost(x, y) != 1
            grid.set_blocked(x, y, False)
            grid.set_cost(x, y, 1)
            return changed
        if self.level is not None:
            if not grid.is_free(x, y) or grid.cost(x, y) == self.level:
                return False  # a wall stays a wall under a cost brush
            grid.set_cost(x, y, self.level)
            return True
        if not grid.is_free(x, y):
            return False
        grid.set_blocked(x, y, True)
        return True
