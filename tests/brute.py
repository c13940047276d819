"""An independent brute-force shortest path and legality rules, written from the definitions.

It shares no code with pathbot.planning: it relaxes every edge until nothing changes
(Bellman-Ford) on a plain 2D list of booleans.
"""

from __future__ import annotations

import math


def inflate_walls(walls: list[list[bool]], radius: float) -> list[list[bool]]:
    """True where a cell is a wall or its centre is closer than radius to a wall square."""
    h, w = len(walls), len(walls[0])
    out = [row[:] for row in walls]
    if radius <= 0:
        return out
    for y in range(h):
        for x in range(w):
            if walls[y][x]:
                continue
            cx, cy = x + 0.5, y + 0.5
            for by in range(h):
                for bx in range(w):
                    if walls[by][bx]:
                        # nearest point of square [bx, bx+1] x [by, by+1]
                        px = min(max(cx, bx), bx + 1)
                        py = min(max(cy, by), by + 1)
                        if math.hypot(px - cx, py - cy) < radius:
                            out[y][x] = True
    return out


def legal_step(walls, a, b, diagonal: bool, correction: bool) -> bool:
    h, w = len(walls), len(walls[0])
    (ax, ay), (bx, by) = a, b
    dx, dy = bx - ax, by - ay
    if not (0 <= bx < w and 0 <= by < h) or walls[by][bx]:
        return False
    if max(abs(dx), abs(dy)) != 1:
        return False
    if dx and dy:
        if not diagonal:
            return False
        if correction and (walls[ay][bx] or walls[by][ax]):
            return False
    return True


def brute_cost(walls, start, goal, diagonal: bool, correction: bool) -> float | None:
    """The least cost from start to goal with every cell costing 1, or None."""
    d = brute_weighted(walls, None, [start], diagonal, correction).get(goal, math.inf)
    return None if d == math.inf else d


def segment_hits_wall(walls, a, b, correction: bool) -> bool:
    """Does the segment between the centres of a and b enter a wall square's interior,
    or (with correction) pass exactly through a corner of a wall square?"""
    h, w = len(walls), len(walls[0])
    x0, y0 = a[0] + 0.5, a[1] + 0.5
    x1, y1 = b[0] + 0.5, b[1] + 0.5
    for cy in range(h):
        for cx in range(w):
            if walls[cy][cx] and _clips_open_box(x0, y0, x1, y1, cx, cy):
                return True
    if correction:
        for gy in range(h + 1):
            for gx in range(w + 1):
                if _on_segment(x0, y0, x1, y1, gx, gy):
                    for qx, qy in ((gx - 1, gy - 1), (gx, gy - 1), (gx - 1, gy), (gx, gy)):
                        if not (0 <= qx < w and 0 <= qy < h) or walls[qy][qx]:
                            return True
    return False


def _on_segment(x0, y0, x1, y1, px, py) -> bool:
    cross = (x1 - x0) * (py - y0) - (y1 - y0) * (px - x0)
    if abs(cross) > 1e-9:
        return False
    return min(x0, x1) < px < max(x0, x1) and min(y0, y1) < py < max(y0, y1)


def _clips_open_box(x0, y0, x1, y1, bx, by) -> bool:
    """Liang-Barsky: does the segment meet the open square (bx, bx+1) x (by, by+1)?"""
    t0, t1 = 0.0, 1.0
    dx, dy = x1 - x0, y1 - y0
    for p, q in ((-dx, x0 - bx), (dx, bx + 1 - x0), (-dy, y0 - by), (dy, by + 1 - y0)):
        if p == 0:
            if q <= 0:
                return False
        else:
            r = q / p
            if p < 0:
                t0 = max(t0, r)
            else:
                t1 = min(t1, r)
    if t0 >= t1:
        return False
    # a positive-length piece inside the closed box; make sure it is in the open interior
    tm = (t0 + t1) / 2
    mx, my = x0 + tm * dx, y0 + tm * dy
    return bx < mx < bx + 1 and by < my < by + 1


def brute_weighted(walls, costs, sources, diagonal: bool, correction: bool) -> dict:
    """Every free cell's least cost from the nearest of ``sources``: a move costs its length
    times the mean of its two cells' costs (``costs`` None: all 1). Bellman-Ford."""
    h, w = len(walls), len(walls[0])
    c = costs or [[1] * w for _ in range(h)]
    dist = {(x, y): math.inf for y in range(h) for x in range(w) if not walls[y][x]}
    for s in sources:
        if s in dist:
            dist[s] = 0.0
    changed = True
    while changed:
        changed = False
        for (x, y), d in list(dist.items()):
            if d == math.inf:
                continue
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    nb = (x + dx, y + dy)
                    if (dx, dy) == (0, 0) or nb not in dist:
                        continue
                    if legal_step(walls, (x, y), nb, diagonal, correction):
                        length = math.sqrt(2) if dx and dy else 1.0
                        nd = d + length * (c[y][x] + c[nb[1]][nb[0]]) / 2
                        if nd < dist[nb] - 1e-12:
                            dist[nb] = nd
                            changed = True
    return dist
