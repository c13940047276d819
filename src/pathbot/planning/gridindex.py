"""Data the searches derive from a grid's cells, built once per cell content (Grid.derived).

Built with whole-grid integer arithmetic (the padded cells read as one little-endian
integer, one byte a cell) and ``bytes`` methods, so it costs milliseconds, not a Python
loop over the cells: the neighbourhood byte of every cell, the legal moves under a
corner rule, the transposed cells, and where straight jumps stop.
"""

from __future__ import annotations

from functools import cache, lru_cache

from .grid import Grid

# Move i is bit i of a neighbourhood byte: 0 E, 1 W, 2 S, 3 N, 4 SE, 5 NE, 6 SW, 7 NW.
DIRECTIONS = ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1))


@cache
def _ones(n: int) -> tuple[int, int]:
    """The integer whose n little-endian bytes are all 1, and the mask of n bytes."""
    return int.from_bytes(b"\x01" * n, "little"), (1 << 8 * n) - 1


def neighbourhood(buf: bytes | bytearray, stride: int) -> bytes:
    """One byte per cell: bit i is set when the neighbour towards DIRECTIONS[i] is free."""
    n = len(buf)
    full = _ones(n)[1]
    c = int.from_bytes(buf, "little")
    r = 8 * stride
    code = (c >> 8 | (c << 8 & full) << 1 | (c >> r) << 2 | (c << r & full) << 3
            | (c >> r + 8) << 4 | (c << r - 8 & full) << 5 | (c >> r - 8) << 6
            | (c << r + 8 & full) << 7)
    return code.to_bytes(n, "little")


@cache
def _move_filter(diagonal: bool, corner_correction: bool) -> bytes:
    """A ``bytes.translate`` table from neighbourhood bytes to legal-move bytes."""
    out = bytearray(256)
    for code in range(256):
        if not diagonal:
            out[code] = code & 0x0F
            continue
        if not corner_correction:
            out[code] = code
            continue
        e, w, s, n = code & 1, code >> 1 & 1, code >> 2 & 1, code >> 3 & 1
        out[code] = code & (0x0F | (e & s) << 4 | (e & n) << 5 | (w & s) << 6 | (w & n) << 7)
    return bytes(out)


@lru_cache(maxsize=16)
def move_offsets(stride: int) -> tuple[list[tuple[int, ...]], list[tuple[int, ...]]]:
    """For each legal-move byte, the index offsets of its straight and of its diagonal moves."""
    offs = [dx + dy * stride for dx, dy in DIRECTIONS]
    by_nibble = [[tuple(offs[i + j] for i in range(4) if m >> i & 1) for m in range(16)]
                 for j in (0, 4)]
    return ([by_nibble[0][m & 15] for m in range(256)],
            [by_nibble[1][m >> 4] for m in range(256)])


def legal_moves(grid: Grid, diagonal: bool, corner_correction: bool) -> bytes:
    """Per cell, the moves allowed from it: bit i for DIRECTIONS[i] (kept with the grid)."""
    def build(g: Grid) -> bytes:
        return neighbourhood(g.cells, g.stride).translate(_move_filter(diagonal, corner_correction))
    return grid.derived(f"moves diagonal={diagonal} corner={corner_correction}", build)


def transpose(grid: Grid) -> bytes:
    """The padded cells with rows and columns swapped: (x, y) at (x + 1) * (h + 2) + y + 1."""
    s, st = grid.stride, grid.height + 2
    out = bytearray(s * st)
    cells = grid.cells
    for c in range(s):
        out[c * st:(c + 1) * st] = cells[c::s]
    return bytes(out)


def stop_rows(buf: bytes | bytearray, stride: int) -> tuple[bytes, bytes]:
    """Where a straight jump along the rows of ``buf`` stops, towards +1 and towards -1.

    A byte is 1 at a wall, or at a free cell with a forced neighbour: a free cell
    beside it (one row up or down) whose neighbour behind it is blocked.
    """
    n = len(buf)
    ones, full = _ones(n)
    c = int.from_bytes(buf, "little")
    wall = c ^ ones
    r = 8 * stride
    up, down = (c << r) & full, c >> r
    fwd = (up & ((c << r + 8) & full ^ ones) | down & (c >> r - 8 ^ ones)) & c | wall
    back = (up & ((c << r - 8) & full ^ ones) | down & (c >> r + 8 ^ ones)) & c | wall
    return fwd.to_bytes(n, "little"), back.to_bytes(n, "little")


def jump_index(grid: Grid) -> tuple[bytes, ...]:
    """JPS's data for ``grid``: neighbourhoods, transposed cells, stop rows (kept with the grid).

    Like the peers' graphs, this is per-map preparation: rebuilt whenever the cells
    change (a few milliseconds on 512x512) and reused while they do not.
    """
    def build(g: Grid) -> tuple[bytes, ...]:
        tcells = transpose(g)
        return (neighbourhood(g.cells, g.stride), tcells, *stop_rows(g.cells, g.stride),
                *stop_rows(tcells, g.height + 2))
    return grid.derived("jps", build)
