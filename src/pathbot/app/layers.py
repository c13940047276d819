"""The map image's palette indices and compact cell lists; no pygame (the planning process
composes the image it sends back)."""

from __future__ import annotations

from array import array

from ..planning import Grid
from ..planning.cells import FlatCells
from . import colors as C


def compose_index(grid: Grid, wall: int, layers) -> bytearray:
    """The grid's cells as palette indices (walls as ``wall``), then each (cells, index)
    layer in order on top."""
    w, h = grid.width, grid.height
    index = bytearray(w * h)
    table = bytes.maketrans(b"\x00\x01", bytes([wall, C.I_FREE]))
    cells, stride = grid.cells, grid.stride
    for y in range(h):
        start = (y + 1) * stride + 1
        index[y * w:(y + 1) * w] = cells[start:start + w].translate(table)
    if grid.weighted:
        _cost_colours(grid, index)
    weighted = grid.weighted
    for layer, value in layers:
        if weighted and value == C.I_EXPLORED:  # explored cost cells keep their level, tinted
            over = C.EXPLORED_OVER
            flat = layer.flat if isinstance(layer, CellList) else (y * w + x for x, y in layer)
            for i in flat:
                index[i] = over[index[i]]
            continue
        if isinstance(layer, CellList):
            for i in layer.flat:
                index[i] = value
            continue
        for x, y in layer:
            index[y * w + x] = value
    return index


_COST_INDEX = bytes(C.I_COST[min(c, 9)] for c in range(256))
_FREE_MASK = bytes.maketrans(b"\x00\x01", b"\x00\xff")


def _cost_colours(grid: Grid, index: bytearray) -> None:
    """Free cells of cost 2 or more take their level's colour (whole rows as integers)."""
    w, stride, cells, costs = grid.width, grid.stride, grid.cells, grid.costs
    for y in range(grid.height):
        start = (y + 1) * stride + 1
        mask = int.from_bytes(cells[start:start + w].translate(_FREE_MASK), "little")
        tint = int.from_bytes(costs[start:start + w].translate(_COST_INDEX), "little")
        row = int.from_bytes(index[y * w:(y + 1) * w], "little")
        index[y * w:(y + 1) * w] = ((tint & mask) | (row & ~mask)).to_bytes(w, "little")


class CellList(FlatCells):
    """A list of (x, y) cells stored as flat indices ``y * width + x`` in an array: pickles in
    a millisecond where a list of 200,000 tuples takes tens (the planning process sends these)."""

    __slots__ = ()

    def __init__(self, cells, width: int) -> None:
        super().__init__(array("i", (y * width + x for x, y in cells)), width, 0)

    @property
    def width(self) -> int:
        return self.row
