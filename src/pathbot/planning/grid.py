"""Occupancy grid with padded flat storage: (0, 0) is top-left, x right, y down."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import TypeVar

Cell = tuple[int, int]
T = TypeVar("T")


MAX_COST = 255


class Grid:
    """A width x height grid of free (1) and blocked (0) cells, with an optional cost layer.

    Storage is a flat ``bytearray`` with a one-cell blocked border, so the
    planners never need bounds checks: cell (x, y) lives at
    ``(y + 1) * stride + (x + 1)`` where ``stride = width + 2``.

    ``costs`` (None: every cell costs 1) is a bytearray of the same layout holding each
    cell's traversal cost, 1..MAX_COST; a move between neighbours costs its length times
    the mean of the two cells' costs. The border holds MAX_COST, so ``min(costs)`` is a
    lower bound of every cell's cost.
    """

    __slots__ = ("width", "height", "stride", "cells", "costs", "_derived")

    def __init__(self, width: int, height: int, cells: bytearray | None = None) -> None:
        if width < 1 or height < 1:
            raise ValueError(f"grid size must be positive, got {width}x{height}")
        self.width = width
        self.height = height
        self.stride = width + 2
        size = self.stride * (height + 2)
        if cells is None:
            cells = bytearray(size)
            for y in range(height):
                start = (y + 1) * self.stride + 1
                cells[start:start + width] = b"\x01" * width
        elif len(cells) != size:
            raise ValueError("padded cell buffer has the wrong size")
        self.cells = cells
        self.costs: bytearray | None = None
        self._derived: tuple[bytes, bytes | None, dict] | None = None

    @classmethod
    def from_rows(cls, rows: Sequence[str] | Sequence[Sequence[bool]],
                  blocked: str = "#@OTW") -> Grid:
        """Build from text rows (chars in ``blocked`` are walls) or rows of booleans (True = wall)."""
        if not rows:
            raise ValueError("grid needs at least one row")
        height, width = len(rows), len(rows[0])
        grid = cls(width, height)
        for y, row in enumerate(rows):
            if len(row) != width:
                raise ValueError(f"row {y} has {len(row)} cells, expected {width}")
            for x, v in enumerate(row):
                wall = (v in blocked) if isinstance(v, str) else bool(v)
                if wall:
                    grid.set_blocked(x, y, True)
        return grid

    @classmethod
    def from_blocked(cls, width: int, height: int, walls: Iterable[Cell]) -> Grid:
        """Build a free grid of the given size with the listed cells blocked."""
        grid = cls(width, height)
        for x, y in walls:
            grid.set_blocked(x, y, True)
        return grid

    def index(self, x: int, y: int) -> int:
        """Flat index of cell (x, y)."""
        return (y + 1) * self.stride + x + 1

    def coords(self, i: int) -> Cell:
        """Cell (x, y) of a flat index."""
        y, x = divmod(i, self.stride)
        return x - 1, y - 1

    def in_bounds(self, x: int, y: int) -> bool:
        return 0 <= x < self.width and 0 <= y < self.height

    def is_free(self, x: int, y: int) -> bool:
        """True if (x, y) is on the grid and not blocked."""
        return self.in_bounds(x, y) and self.cells[self.index(x, y)] == 1

    def set_blocked(self, x: int, y: int, blocked: bool = True) -> None:
        if not self.in_bounds(x, y):
            raise IndexError(f"cell ({x}, {y}) is off the {self.width}x{self.height} grid")
        self.cells[self.index(x, y)] = 0 if blocked else 1

    def cost(self, x: int, y: int) -> int:
        """The traversal cost of cell (x, y): 1 unless the cost layer says more."""
        return 1 if self.costs is None else self.costs[self.index(x, y)]

    def set_cost(self, x: int, y: int, cost: int) -> None:
        """Give cell (x, y) a traversal cost of 1..MAX_COST (the layer is made on first use)."""
        if not self.in_bounds(x, y):
            raise IndexError(f"cell ({x}, {y}) is off the {self.width}x{self.height} grid")
        if not (isinstance(cost, int) and 1 <= cost <= MAX_COST):
            raise ValueError(f"a cell's cost is a whole number 1..{MAX_COST}, got {cost!r}")
        if self.costs is None:
            if cost == 1:
                return
            self.costs = self.uniform_costs()
        self.costs[self.index(x, y)] = cost

    def uniform_costs(self) -> bytearray:
        """A cost layer of this grid's layout with every cell at 1 (the border at MAX_COST)."""
        layer = bytearray([MAX_COST]) * len(self.cells)
        for y in range(self.height):
            start = (y + 1) * self.stride + 1
            layer[start:start + self.width] = b"\x01" * self.width
        return layer

    @property
    def weighted(self) -> bool:
        """True if some cell costs more than 1."""
        return self.costs is not None and any(c > 1 for c in self.cost_rows_max())

    def cost_rows_max(self) -> list[int]:
        """The largest cost of each row (1 for a grid without a cost layer)."""
        if self.costs is None:
            return [1] * self.height
        s, w = self.stride, self.width
        return [max(self.costs[(y + 1) * s + 1:(y + 1) * s + 1 + w]) for y in range(self.height)]

    def min_cost(self) -> int:
        """A lower bound of every cell's cost (the heuristics are scaled by it)."""
        return 1 if self.costs is None else min(self.costs)

    def blocked_cells(self) -> list[Cell]:
        """Every blocked cell, row by row."""
        return [(x, y) for y in range(self.height) for x in range(self.width)
                if self.cells[self.index(x, y)] == 0]

    def has_walls(self) -> bool:
        """True if any cell is blocked (the padding border does not count)."""
        s, w = self.stride, self.width
        return any(0 in self.cells[(y + 1) * s + 1:(y + 1) * s + 1 + w] for y in range(self.height))

    def derived(self, key: str, build: Callable[[Grid], T]) -> T:
        """``build(self)``, computed once per cell content and reused while the cells stay the same."""
        cache = self._derived
        if cache is None or cache[0] != self.cells or cache[1] != self.costs:
            cache = self._derived = (bytes(self.cells),
                                     None if self.costs is None else bytes(self.costs), {})
        if key not in cache[2]:
            cache[2][key] = build(self)
        return cache[2][key]

    def content_token(self) -> object:
        """An object that stays the same while the cells do: cheap change detection, no copy."""
        return self.derived("content token", lambda g: object())

    def copy(self) -> Grid:
        g = Grid(self.width, self.height, bytearray(self.cells))
        g.costs = None if self.costs is None else bytearray(self.costs)
        return g

    def to_rows(self, wall: str = "#", free: str = ".") -> list[str]:
        """Text rows, one character a cell."""
        return ["".join(free if self.is_free(x, y) else wall for x in range(self.width))
                for y in range(self.height)]

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, Grid) and self.width == other.width
                and self.height == other.height and self.cells == other.cells
                and (self.costs or self.uniform_costs()) == (other.costs or other.uniform_costs()))

    def __repr__(self) -> str:
        return f"Grid({self.width}x{self.height})"


_NONZERO = bytes([0] + [1] * 255)


def changed_indices(old: bytes | bytearray, new: bytes | bytearray) -> list[int]:
    """Indices where two byte buffers of one length differ (whole-buffer integer arithmetic,
    then ``bytes.find``: fast when few differ)."""
    n = len(old)
    diff = (int.from_bytes(old, "little") ^ int.from_bytes(new, "little")).to_bytes(n, "little")
    marks = diff.translate(_NONZERO)
    out, i = [], marks.find(1)
    while i >= 0:
        out.append(i)
        i = marks.find(1, i + 1)
    return out
