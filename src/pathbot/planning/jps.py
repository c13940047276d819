"""Jump Point Search (Harabor and Grastien 2011), no-corner-cutting form, 8-connected.

A diagonal step needs both orthogonal cells it passes to be free, as in the
MovingAI convention. Successors are pruned by the parent's direction and found
by straight and diagonal jumps, so JPS returns the same cost as A*.

Straight jumps never loop over cells in Python: a row of the padded grid is
contiguous, so the next wall is ``bytes.find(0)`` and the next forced
neighbour is the next free-after-blocked pair (``find(b"\\0\\1")``) in the row
beside it. Columns are rows of a transposed copy made once per search.
"""

from __future__ import annotations

import math
from heapq import heappop, heappush

from .grid import Grid
from .heuristics import SQRT2

BLOCKED, OPENING, CLOSING = b"\x00", b"\x00\x01", b"\x01\x00"


def _scan_fwd(buf: bytearray, n: int, side: int, goal: int) -> int:
    """First jump point from ``n`` towards +1 along a row of ``buf``, or -1.

    ``side`` is the offset of the rows beside it. A cell is a jump point if it
    is the goal or has a forced neighbour: the cell beside it is free while
    the one beside its predecessor is blocked.
    """
    wall = buf.find(BLOCKED, n + 1)
    jp = wall
    q = buf.find(OPENING, n + side, jp + side)
    if q != -1:
        jp = q + 1 - side
    q = buf.find(OPENING, n - side, jp - side)
    if q != -1:
        jp = q + 1 + side
    if n < goal < jp:
        return goal
    return -1 if jp == wall else jp


def _scan_back(buf: bytearray, n: int, side: int, goal: int) -> int:
    """First jump point from ``n`` towards -1 along a row of ``buf``, or -1."""
    wall = buf.rfind(BLOCKED, 0, n)
    jp = wall
    q = buf.rfind(CLOSING, jp + 1 + side, n + side + 1)
    if q != -1:
        jp = q - side
    q = buf.rfind(CLOSING, jp + 1 - side, n - side + 1)
    if q != -1:
        jp = q + side
    if jp < goal < n:
        return goal
    return -1 if jp == wall else jp


def transpose(grid: Grid) -> bytearray:
    """The padded cells with rows and columns swapped: (x, y) at (x + 1) * (h + 2) + y + 1."""
    s, st = grid.stride, grid.height + 2
    out = bytearray(s * st)
    cells = grid.cells
    for c in range(s):
        out[c * st:(c + 1) * st] = cells[c::s]
    return out


def _prune_table() -> dict[tuple[int, int], list[tuple[tuple[int, int], ...]]]:
    """Pruned directions per heading, indexed by a mask of the neighbours that decide them.

    Diagonal (dx, dy): bit 0 = cell towards dy free, bit 1 = cell towards dx free.
    Straight: bit 0 = next cell free, bits 1 and 2 = the two side cells free.
    """
    table = {}
    for dx in (-1, 0, 1):
        for dy in (-1, 0, 1):
            if not (dx or dy):
                continue
            rows = []
            for mask in range(8):
                nxt, s1, s2 = mask & 1, mask >> 1 & 1, mask >> 2 & 1
                out = []
                if dx and dy:
                    ok_y, ok_x = nxt, s1
                    out += [(0, dy)] if ok_y else []
                    out += [(dx, 0)] if ok_x else []
                    out += [(dx, dy)] if ok_x and ok_y else []
                elif dx:  # sides: s1 = up (-y), s2 = down (+y)
                    out += [(dx, 0), *([(dx, -1)] if s1 else []), *([(dx, 1)] if s2 else [])] if nxt else []
                    out += ([(0, -1)] if s1 else []) + ([(0, 1)] if s2 else [])
                else:  # sides: s1 = left (-x), s2 = right (+x)
                    out += [(0, dy), *([(-1, dy)] if s1 else []), *([(1, dy)] if s2 else [])] if nxt else []
                    out += ([(-1, 0)] if s1 else []) + ([(1, 0)] if s2 else [])
                rows.append(tuple(out))
            table[(dx, dy)] = rows
    return table


PRUNE = _prune_table()
ALL_DIRECTIONS = ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1))
H_CODES = {"zero": 0, "euclidean": 1, "manhattan": 2, "octile": 3, "chebyshev": 4}


def jps_search(grid: Grid, start: int, goal: int, heuristic: str, weight: float,
               d1: float = 1.0, d2: float = SQRT2) -> tuple[list[int], float | None, list[int]]:
    """Search from flat index ``start`` to ``goal``; returns (path, cost, expanded order).

    The open list is the bucketed one of A* (distinct f values in a heap, a LIFO bucket
    each), with a closed flag per cell and reopening when a closed node improves.
    """
    cells = grid.cells
    stride = grid.stride
    size = len(cells)
    tcells = transpose(grid)
    tstride = grid.height + 2
    gy, gx = divmod(goal, stride)
    tgoal = gx * tstride + gy
    hcode = 0 if weight == 0 else H_CODES[heuristic]
    k = float(weight)
    ka, kb = k * d1, k * (d2 - 2.0 * d1)
    inf = float("inf")
    g = [inf] * size
    parent = [-1] * size
    heading: list = [None] * size
    closed = bytearray(size)
    g[start] = 0.0
    sy, sx = divmod(start, stride)
    h0 = _h(hcode, abs(sx - gx), abs(sy - gy), k, ka, kb)
    fheap = [h0]
    buckets = {h0: [start]}
    bget = buckets.get
    expanded: list[int] = []
    record = expanded.append
    fwd, back = _scan_fwd, _scan_back
    sqrt = math.sqrt

    def diagonal(n: int, t: int, dx: int, dy: int) -> tuple[int, int]:
        """Diagonal jump from cell ``n`` (transposed index ``t``): (jump point or -1, steps)."""
        step = dx + dy * stride
        side_y = dy * stride
        tstep = dx * tstride + dy
        hscan = fwd if dx > 0 else back
        vscan = fwd if dy > 0 else back
        steps = 0
        while True:
            if not (cells[n + dx] and cells[n + side_y] and cells[n + step]):
                return -1, 0
            n += step
            t += tstep
            steps += 1
            if n == goal:
                return n, steps
            # A scan whose first cell is a wall finds nothing; skip the call then.
            if cells[n + dx] and hscan(cells, n, stride, goal) != -1:
                return n, steps
            if cells[n + side_y] and vscan(tcells, t, tstride, tgoal) != -1:
                return n, steps

    while fheap:
        f = fheap[0]
        bucket = buckets[f]
        cur = bucket.pop()
        if not bucket:
            del buckets[f]
            heappop(fheap)
        if closed[cur]:
            continue
        closed[cur] = 1
        gc = g[cur]
        record(cur)
        if cur == goal:
            return _expand_path(parent, start, goal, stride), gc, expanded
        hd = heading[cur]
        if hd is None:
            dirs = ALL_DIRECTIONS
        else:
            dx, dy = hd
            if dx and dy:
                dirs = PRUNE[hd][cells[cur + dy * stride] | cells[cur + dx] << 1]
            elif dx:
                dirs = PRUNE[hd][cells[cur + dx] | cells[cur - stride] << 1 | cells[cur + stride] << 2]
            else:
                dirs = PRUNE[hd][cells[cur + dy * stride] | cells[cur - 1] << 1 | cells[cur + 1] << 2]
        cy, cx = divmod(cur, stride)
        tcur = cx * tstride + cy
        for d in dirs:
            dx, dy = d
            if dx and dy:
                jp, steps = diagonal(cur, tcur, dx, dy)
                if jp == -1:
                    continue
                ng = gc + steps * SQRT2
                jx, jy = cx + dx * steps, cy + dy * steps
            elif dx:
                jp = (fwd if dx > 0 else back)(cells, cur, stride, goal)
                if jp == -1:
                    continue
                ng = gc + abs(jp - cur)
                jx, jy = cx + jp - cur, cy
            else:
                t = (fwd if dy > 0 else back)(tcells, tcur, tstride, tgoal)
                if t == -1:
                    continue
                ng = gc + abs(t - tcur)
                jx, jy = cx, cy + t - tcur
                jp = jy * stride + jx
            if ng < g[jp]:
                g[jp] = ng
                parent[jp] = cur
                heading[jp] = d
                closed[jp] = 0
                ax = jx - gx if jx > gx else gx - jx
                ay = jy - gy if jy > gy else gy - jy
                if hcode == 3:
                    f = ng + ka * (ax + ay) + kb * (ax if ax < ay else ay)
                elif hcode == 1:
                    f = ng + k * sqrt(ax * ax + ay * ay)
                else:
                    f = ng + _h(hcode, ax, ay, k, ka, kb)
                bucket = bget(f)
                if bucket is None:
                    buckets[f] = [jp]
                    heappush(fheap, f)
                else:
                    bucket.append(jp)
    return [], None, expanded


def _h(code: int, ax: int, ay: int, k: float, ka: float, kb: float) -> float:
    """The scaled heuristic for absolute offsets (ax, ay), by code (see H_CODES)."""
    if code == 0:
        return 0.0
    if code == 1:
        return k * math.sqrt(ax * ax + ay * ay)
    if code == 2:
        return k * (ax + ay)
    if code == 3:
        return ka * (ax + ay) + kb * min(ax, ay)
    return k * max(ax, ay)


def _sign(v: int) -> int:
    return (v > 0) - (v < 0)


def _expand_path(parent: list[int], start: int, goal: int, stride: int) -> list[int]:
    """Cells of the path, filling in the straight or diagonal runs between jump points."""
    points = [goal]
    node = goal
    while node != start:
        node = parent[node]
        points.append(node)
    points.reverse()
    path = [points[0]]
    for a, b in zip(points, points[1:]):
        ay, ax = divmod(a, stride)
        by, bx = divmod(b, stride)
        step = _sign(bx - ax) + _sign(by - ay) * stride
        n = a
        while n != b:
            n += step
            path.append(n)
    return path
