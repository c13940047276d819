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

from heapq import heappop, heappush

from .grid import Grid
from .heuristics import SQRT2, distance_function, make_index_heuristic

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


def jps_search(grid: Grid, start: int, goal: int, heuristic: str, weight: float,
               d1: float = 1.0, d2: float = SQRT2) -> tuple[list[int], float | None, list[int]]:
    """Search from flat index ``start`` to ``goal``; returns (path, cost, expanded order)."""
    cells = grid.cells
    stride = grid.stride
    tcells = transpose(grid)
    tstride = grid.height + 2
    gy, gx = divmod(goal, stride)
    tgoal = gx * tstride + gy
    h = make_index_heuristic(heuristic, weight, goal, stride, d1, d2)
    hdist = distance_function(heuristic, d1, d2)
    k = float(weight)
    inf = float("inf")
    g: dict[int, float] = {start: 0.0}
    parent: dict[int, int] = {start: -1}
    heading: dict[int, tuple[int, int]] = {start: (0, 0)}
    open_heap: list[tuple[float, float, int]] = [(h(start), 0.0, start)]
    expanded: list[int] = []
    fwd, back = _scan_fwd, _scan_back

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

    while open_heap:
        _, neg_g, cur = heappop(open_heap)
        gc = -neg_g
        if gc > g[cur]:
            continue
        expanded.append(cur)
        if cur == goal:
            return _expand_path(parent, goal, stride), gc, expanded
        cy, cx = divmod(cur, stride)
        tcur = cx * tstride + cy
        for dx, dy in _directions(cells, cur, heading[cur], stride):
            if dx and dy:
                jp, steps = diagonal(cur, tcur, dx, dy)
                if jp == -1:
                    continue
                cost = steps * SQRT2
                jx, jy = cx + dx * steps, cy + dy * steps
            elif dx:
                jp = (fwd if dx > 0 else back)(cells, cur, stride, goal)
                if jp == -1:
                    continue
                cost = float(abs(jp - cur))
                jx, jy = cx + jp - cur, cy
            else:
                t = (fwd if dy > 0 else back)(tcells, tcur, tstride, tgoal)
                if t == -1:
                    continue
                cost = float(abs(t - tcur))
                jx, jy = cx, cy + t - tcur
                jp = jy * stride + jx
            ng = gc + cost
            if ng < g.get(jp, inf):
                g[jp] = ng
                parent[jp] = cur
                heading[jp] = (dx, dy)
                heappush(open_heap, (ng + k * hdist(jx - gx, jy - gy), -ng, jp))
    return [], None, expanded


ALL_DIRECTIONS = [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)]


def _sign(v: int) -> int:
    return (v > 0) - (v < 0)


def _directions(cells: bytearray, cur: int, heading: tuple[int, int],
                stride: int) -> list[tuple[int, int]]:
    """Pruned neighbour directions (dx, dy) of ``cur`` reached while moving along ``heading``."""
    dx, dy = heading
    if not (dx or dy):
        return ALL_DIRECTIONS
    out = []
    if dx and dy:
        ok_y, ok_x = cells[cur + dy * stride], cells[cur + dx]
        if ok_y:
            out.append((0, dy))
        if ok_x:
            out.append((dx, 0))
        if ok_x and ok_y:
            out.append((dx, dy))
    elif dx:
        nxt, up, down = cells[cur + dx], cells[cur - stride], cells[cur + stride]
        if nxt:
            out.append((dx, 0))
            if up:
                out.append((dx, -1))
            if down:
                out.append((dx, 1))
        if up:
            out.append((0, -1))
        if down:
            out.append((0, 1))
    else:
        nxt, left, right = cells[cur + dy * stride], cells[cur - 1], cells[cur + 1]
        if nxt:
            out.append((0, dy))
            if left:
                out.append((-1, dy))
            if right:
                out.append((1, dy))
        if left:
            out.append((-1, 0))
        if right:
            out.append((1, 0))
    return out


def _expand_path(parent: dict[int, int], goal: int, stride: int) -> list[int]:
    """Cells of the path, filling in the straight or diagonal runs between jump points."""
    points = []
    node = goal
    while node != -1:
        points.append(node)
        node = parent[node]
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
