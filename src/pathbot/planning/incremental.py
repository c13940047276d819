"""Edits without rebuilds: new cells for a grid, with what the searches derived from the old
cells carried over the change. JPS's index is recomputed only in the rows and columns next
to a changed cell, an inflated copy only around the changed cells (and its own index with
it); everything else derived is dropped and rebuilt on demand."""

from __future__ import annotations

import math

from .grid import Grid, changed_indices
from .gridindex import neighbourhood, stop_rows
from .inflate import inflate

# Past this share of changed cells a rebuild is as fast as the splices: drop instead.
MAX_SHARE = 0.02


def apply_cells(grid: Grid, cells: bytes | bytearray) -> list[int]:
    """Give ``grid`` these cells (same size, padded), updating its JPS index and inflated
    copies around the change instead of rebuilding them; the changed indices."""
    if len(cells) != len(grid.cells):
        raise ValueError("the new cells are for a grid of another size")
    changed = changed_indices(grid.cells, cells)
    if not changed:
        return changed
    cache = grid._derived
    fresh = cache is not None and cache[0] == grid.cells and cache[1] == grid.costs
    grid.cells[:] = cells
    if not fresh or len(changed) > max(64, MAX_SHARE * grid.width * grid.height):
        grid._derived = None
        return changed
    carried = {}
    for key, value in cache[2].items():
        if key == "jps":
            carried[key] = update_jump_index(grid, value, changed)
        elif key.startswith("inflate "):
            _, radius, edge = key.split(" ")
            update_inflated(grid, value, float(radius), edge == "True", changed)
            carried[key] = value
    grid._derived = (bytes(grid.cells), cache[1], carried)
    return changed


def _bands(rows: set[int], last: int) -> list[tuple[int, int]]:
    """Runs of consecutive row numbers, each widened by one row each way (clipped)."""
    out: list[list[int]] = []
    for r in sorted({min(last, max(0, x + d)) for x in rows for d in (-1, 0, 1)}):
        if out and r <= out[-1][1] + 1:
            out[-1][1] = r
        else:
            out.append([r, r])
    return [(a, b) for a, b in out]


def _splice(fn, buf: bytes, stride: int, bands, outs: list[bytearray]) -> None:
    """Recompute row-local data ``fn(buf, stride)`` (one or more buffers) only in ``bands``:
    each band with a row of context each way, spliced into ``outs``."""
    last = len(buf) // stride - 1
    for a, b in bands:
        lo, hi = max(0, a - 1), min(last, b + 1)
        res = fn(buf[lo * stride:(hi + 1) * stride], stride)
        res = res if isinstance(res, tuple) else (res,)
        for out, part in zip(outs, res):
            out[a * stride:(b + 1) * stride] = part[(a - lo) * stride:(b - lo + 1) * stride]


def update_jump_index(grid: Grid, index: tuple[bytes, ...], changed: list[int]) -> tuple[bytes, ...]:
    """``jump_index`` of the grid's new cells from the old one's, recomputing only the rows
    and columns beside the changed (padded) indices."""
    s, st = grid.stride, grid.height + 2
    nb, tcells, fwd, back, tfwd, tback = (bytearray(b) for b in index)
    rows = {i // s for i in changed}
    cols = {i % s for i in changed}
    for i in changed:
        tcells[(i % s) * st + i // s] = grid.cells[i]
    cells = bytes(grid.cells)
    row_bands = _bands(rows, len(cells) // s - 1)
    _splice(neighbourhood, cells, s, row_bands, [nb])
    _splice(stop_rows, cells, s, row_bands, [fwd, back])
    _splice(stop_rows, bytes(tcells), st, _bands(cols, s - 1), [tfwd, tback])
    return tuple(bytes(b) for b in (nb, tcells, fwd, back, tfwd, tback))


def update_inflated(grid: Grid, work: Grid, radius: float, edge: bool, changed: list[int]) -> None:
    """Bring ``work`` (``inflate(grid, radius, edge)`` of the old cells) up to the new cells:
    inflate a crop around the changed cells and splice its middle in (``apply_cells`` on
    ``work``, so its own index follows)."""
    s, w, h = grid.stride, grid.width, grid.height
    xs = [i % s - 1 for i in changed]
    ys = [i // s - 1 for i in changed]
    reach = math.ceil(radius + 0.5) + 1
    # the cells that can change: within reach of a changed cell
    ix0, ix1 = max(0, min(xs) - reach), min(w - 1, max(xs) + reach)
    iy0, iy1 = max(0, min(ys) - reach), min(h - 1, max(ys) + reach)
    # what they depend on: the walls within reach of them (a crop side that is not the map's
    # edge, a wall under ``edge``, is then more than reach from them)
    cx0, cx1 = max(0, ix0 - reach - 1), min(w - 1, ix1 + reach + 1)
    cy0, cy1 = max(0, iy0 - reach - 1), min(h - 1, iy1 + reach + 1)
    cw, ch = cx1 - cx0 + 1, cy1 - cy0 + 1
    crop = Grid(cw, ch)
    for y in range(ch):
        src = (cy0 + y + 1) * s + cx0 + 1
        crop.cells[(y + 1) * crop.stride + 1:(y + 1) * crop.stride + 1 + cw] = grid.cells[src:src + cw]
    done = inflate(crop, radius, edge)
    new = bytearray(work.cells)
    for y in range(iy0, iy1 + 1):
        dst = (y + 1) * s + ix0 + 1
        src = (y - cy0 + 1) * crop.stride + ix0 - cx0 + 1
        new[dst:dst + ix1 - ix0 + 1] = done.cells[src:src + ix1 - ix0 + 1]
    apply_cells(work, new)
