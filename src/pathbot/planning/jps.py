"""Jump Point Search (Harabor and Grastien 2011), no-corner-cutting form, 8-connected.

A diagonal step needs both orthogonal cells it passes to be free, as in the
MovingAI convention. Successors are pruned by the parent's direction and
found by straight and diagonal jumps, so JPS returns the same cost as A*.
"""

from __future__ import annotations

from heapq import heappop, heappush

from .grid import Grid
from .heuristics import SQRT2, make_index_heuristic


def jps_search(grid: Grid, start: int, goal: int, heuristic: str, weight: float,
               d1: float = 1.0, d2: float = SQRT2) -> tuple[list[int], float | None, list[int]]:
    """Search from flat index ``start`` to ``goal``; returns (path, cost, expanded order)."""
    cells = grid.cells
    stride = grid.stride
    h = make_index_heuristic(heuristic, weight, goal, stride, d1, d2)
    inf = float("inf")
    g: dict[int, float] = {start: 0.0}
    parent: dict[int, int] = {start: -1}
    open_heap: list[tuple[float, float, int]] = [(h(start), 0.0, start)]
    expanded: list[int] = []

    def jump_straight(n: int, d: int, side: int) -> int:
        """Scan from ``n`` in direction ``d``; ``side`` is the perpendicular offset."""
        while True:
            n += d
            if not cells[n]:
                return -1
            if n == goal:
                return n
            back = n - d
            if (cells[n + side] and not cells[back + side]) or (
                    cells[n - side] and not cells[back - side]):
                return n

    def jump_diag(n: int, dx: int, dy: int) -> int:
        while True:
            if not (cells[n + dx] and cells[n + dy] and cells[n + dx + dy]):
                return -1
            n += dx + dy
            if n == goal:
                return n
            if jump_straight(n, dx, stride) != -1 or jump_straight(n, dy, 1) != -1:
                return n

    while open_heap:
        _, neg_g, cur = heappop(open_heap)
        gc = -neg_g
        if gc > g[cur]:
            continue
        expanded.append(cur)
        if cur == goal:
            return _expand_path(parent, goal, stride), gc, expanded
        for jp in _successors(cells, cur, parent[cur], stride, jump_straight, jump_diag):
            cy, cx = divmod(cur, stride)
            jy, jx = divmod(jp, stride)
            ax, ay = abs(jx - cx), abs(jy - cy)
            ng = gc + (ax if ax > ay else ay) + (SQRT2 - 1.0) * (ax if ax < ay else ay)
            if ng < g.get(jp, inf):
                g[jp] = ng
                parent[jp] = cur
                heappush(open_heap, (ng + h(jp), -ng, jp))
    return [], None, expanded


def _direction(cur: int, par: int, stride: int) -> tuple[int, int]:
    cy, cx = divmod(cur, stride)
    py, px = divmod(par, stride)
    dx = (cx > px) - (cx < px)
    dy = (cy > py) - (cy < py)
    return dx, dy * stride


def _successors(cells: bytearray, cur: int, par: int, stride: int, jump_straight, jump_diag):
    """Jump points reachable from ``cur`` along its pruned neighbour directions."""
    if par == -1:
        dirs = [(1, 0), (-1, 0), (0, stride), (0, -stride),
                (1, stride), (1, -stride), (-1, stride), (-1, -stride)]
    else:
        dx, dy = _direction(cur, par, stride)
        dirs = []
        if dx and dy:
            ok_y, ok_x = cells[cur + dy], cells[cur + dx]
            if ok_y:
                dirs.append((0, dy))
            if ok_x:
                dirs.append((dx, 0))
            if ok_x and ok_y:
                dirs.append((dx, dy))
        elif dx:
            nxt, up, down = cells[cur + dx], cells[cur - stride], cells[cur + stride]
            if nxt:
                dirs.append((dx, 0))
                if up:
                    dirs.append((dx, -stride))
                if down:
                    dirs.append((dx, stride))
            if up:
                dirs.append((0, -stride))
            if down:
                dirs.append((0, stride))
        else:
            nxt, left, right = cells[cur + dy], cells[cur - 1], cells[cur + 1]
            if nxt:
                dirs.append((0, dy))
                if left:
                    dirs.append((-1, dy))
                if right:
                    dirs.append((1, dy))
            if left:
                dirs.append((-1, 0))
            if right:
                dirs.append((1, 0))
    for dx, dy in dirs:
        if dx and dy:
            jp = jump_diag(cur, dx, dy)
        elif dx:
            jp = jump_straight(cur, dx, stride)
        else:
            jp = jump_straight(cur, dy, 1)
        if jp != -1:
            yield jp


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
        dx, dy = _direction(b, a, stride)
        step = dx + dy
        n = a
        while n != b:
            n += step
            path.append(n)
    return path
