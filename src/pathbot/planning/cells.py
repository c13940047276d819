"""A compact list of cells: padded flat indices in an ``array('i')`` (4 bytes a cell, where a
list of (x, y) tuples takes about a hundred), read as (x, y) tuples. The searches' explored
cells are kept this way, so a 2048² search does not spend its memory on recording itself."""

from __future__ import annotations

from array import array
from collections.abc import Iterator, Sequence

Cell = tuple[int, int]


class PaddedCells(Sequence):
    """Cells as flat indices of a padded grid (stride = width + 2), shown as (x, y)."""

    __slots__ = ("flat", "stride")

    def __init__(self, flat: array, stride: int) -> None:
        self.flat, self.stride = flat, stride

    def __len__(self) -> int:
        return len(self.flat)

    def __getitem__(self, i):
        s = self.stride
        if isinstance(i, slice):
            return [(j % s - 1, j // s - 1) for j in self.flat[i]]
        j = self.flat[i]
        return j % s - 1, j // s - 1

    def __iter__(self) -> Iterator[Cell]:
        s = self.stride
        return ((j % s - 1, j // s - 1) for j in self.flat)

    def __eq__(self, other: object) -> bool:
        return list(self) == list(other) if isinstance(other, Sequence) else NotImplemented

    def __repr__(self) -> str:
        return f"PaddedCells({len(self)} cells)"
