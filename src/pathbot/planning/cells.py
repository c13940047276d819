"""A compact list of cells: padded flat indices in an ``array('i')`` (4 bytes a cell, where a
list of (x, y) tuples takes about a hundred), read as (x, y) tuples. The searches' explored
cells are kept this way, so a 2048² search does not spend its memory on recording itself."""

from __future__ import annotations

from array import array
from collections.abc import Iterator, Sequence

Cell = tuple[int, int]


class FlatCells(Sequence):
    """Cells as flat indices ``(y + pad) * row + x + pad`` in an array, shown as (x, y)."""

    __slots__ = ("flat", "row", "pad")

    def __init__(self, flat: array, row: int, pad: int) -> None:
        self.flat, self.row, self.pad = flat, row, pad

    def __len__(self) -> int:
        return len(self.flat)

    def __getitem__(self, i):
        r, p = self.row, self.pad
        if isinstance(i, slice):
            return [(j % r - p, j // r - p) for j in self.flat[i]]
        j = self.flat[i]
        return j % r - p, j // r - p

    def __iter__(self) -> Iterator[Cell]:
        r, p = self.row, self.pad
        return ((j % r - p, j // r - p) for j in self.flat)

    def __eq__(self, other: object) -> bool:
        return list(self) == list(other) if isinstance(other, Sequence) else NotImplemented

    def __repr__(self) -> str:
        return f"{type(self).__name__}({len(self)} cells)"


class PaddedCells(FlatCells):
    """Cells as flat indices of a padded grid (stride = width + 2): what the searches record."""

    __slots__ = ()

    def __init__(self, flat: array, stride: int) -> None:
        super().__init__(flat, stride, 1)
