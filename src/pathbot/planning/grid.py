"""Occupancy grid with padded flat storage: (0, 0) is top-left, x right, y down."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import TypeVar

Cell = tuple[int, int]
T = TypeVar("T")


class Grid:
    """A width x height grid of free (1) and blocked (0) cells.

    Storage is a flat ``bytearray`` with a one-cell blocked border, so the
    planners never need bounds checks: cell (x, y) lives at
    ``(y + 1) * stride + (x + 1)`` where ``stride = width + 2``.
    """

    __slots__ = ("width", "height", "stride", "cells", "_derived")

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
        self._derived: tuple[bytes, dict] | None = None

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
        if cache is None or cache[0] != self.cells:
            cache = self._derived = (bytes(self.cells), {})
        if key not in cache[1]:
            cache[1][key] = build(self)
        return cache[1][key]

    def content_token(self) -> object:
        """An object that stays the same while the cells do: cheap change detection, no copy."""
        return self.derived("content token", lambda g: object())

    def copy(self) -> Grid:
        return Grid(self.width, self.height, bytearray(self.cells))

    def to_rows(self, wall: str = "#", free: str = ".") -> list[str]:
        """Text rows, one character a cell."""
        return ["".join(free if self.is_free(x, y) else wall for x in range(self.width))
                for y in range(self.height)]

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, Grid) and self.width == other.width
                and self.height == other.height and self.cells == other.cells)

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
