"""A* (and Dijkstra, A* with the zero heuristic) on a padded flat grid.

The inner loop is specialised once per (heuristic, moves, corner rule) from
the template below, with the heuristic and the eight neighbour checks written
out inline: no per-node objects, no per-neighbour function calls.

The open list is a heap of distinct f values, each with a bucket (a list)
of the cells that have it; a bucket pops last-in first-out, which prefers
the deeper node among equal f. Octile costs repeat a lot, so the heap stays
small and holds plain floats. Stale entries are skipped with a closed flag;
a node whose cost improves after it was closed is reopened.
"""

from __future__ import annotations

from functools import cache
from heapq import heappop, heappush

from .grid import Grid
from .heuristics import NAMES, SQRT2

_TEMPLATE = '''
def search(cells, start, goal, stride, a, b, k):
    inf = float("inf")
    size = len(cells)
    g = [inf] * size
    parent = [-1] * size
    closed = bytearray(size)
    gy, gx = divmod(goal, stride)
    push, pop = heappush, heappop
    g[start] = 0.0
    nb = start
{H}
    fheap = [hv]
    buckets = {hv: [start]}
    bget = buckets.get
    expanded = []
    record = expanded.append
    E, W, S, N = 1, -1, stride, -stride
    while fheap:
        f = fheap[0]
        bucket = buckets[f]
        cur = bucket.pop()
        if not bucket:
            del buckets[f]
            pop(fheap)
        if closed[cur]:
            continue
        closed[cur] = 1
        gc = g[cur]
        record(cur)
        if cur == goal:
            return parent, gc, expanded
{NEIGHBOURS}
    return None, None, expanded
'''

_STEP = '''
        nb = cur + {off}
        if {cond}:
            ng = gc + {cost}
            if ng < g[nb]:
                g[nb] = ng
                parent[nb] = cur
                closed[nb] = 0
{H}
                f = ng + hv
                bucket = bget(f)
                if bucket is None:
                    buckets[f] = [nb]
                    push(fheap, f)
                else:
                    bucket.append(nb)'''

# Each heuristic computes hv for cell nb; a = k * d1, b = k * (d2 - 2 * d1).
_HEURISTIC = {
    "zero": "hv = 0.0",
    "euclidean": "dx = nb % stride - gx; dy = nb // stride - gy; hv = k * (dx * dx + dy * dy) ** 0.5",
    "manhattan": "dx = nb % stride - gx; dy = nb // stride - gy; "
                 "hv = k * ((dx if dx > 0 else -dx) + (dy if dy > 0 else -dy))",
    "chebyshev": "dx = nb % stride - gx; dy = nb // stride - gy; dx = dx if dx > 0 else -dx; "
                 "dy = dy if dy > 0 else -dy; hv = k * (dx if dx > dy else dy)",
    "octile": "dx = nb % stride - gx; dy = nb // stride - gy; dx = dx if dx > 0 else -dx; "
              "dy = dy if dy > 0 else -dy; hv = a * (dx + dy) + b * (dx if dx < dy else dy)",
}


def _indent(code: str, spaces: int) -> str:
    return "\n".join(" " * spaces + line.strip() for line in code.split(";"))


@cache
def _compile(heuristic: str, diagonal: bool, corner_correction: bool):
    """Build the specialised search function for one combination of options."""
    h = _HEURISTIC[heuristic]
    lines = ["        e, w, s, n = cells[cur + E], cells[cur + W], cells[cur + S], cells[cur + N]"]
    straight = [("E", "e"), ("W", "w"), ("S", "s"), ("N", "n")]
    for off, flag in straight:
        lines.append(_STEP.format(off=off, cond=flag, cost="1.0", H=_indent(h, 16)))
    if diagonal:
        for ox, fx in (("E", "e"), ("W", "w")):
            for oy, fy in (("S", "s"), ("N", "n")):
                cond = f"{fx} and {fy} and cells[nb]" if corner_correction else "cells[nb]"
                lines.append(_STEP.format(off=f"{ox} + {oy}", cond=cond, cost=repr(SQRT2),
                                          H=_indent(h, 16)))
    src = _TEMPLATE.replace("{H}", _indent(h, 4)).replace("{NEIGHBOURS}", "\n".join(lines))
    scope = {"heappush": heappush, "heappop": heappop}
    exec(compile(src, f"<astar {heuristic} diag={diagonal} corr={corner_correction}>", "exec"), scope)
    return scope["search"]


def prepare(heuristic: str, weight: float, diagonal: bool, corner_correction: bool) -> None:
    """Build (once) the search function these options will use."""
    _compile("zero" if weight == 0.0 else heuristic, diagonal, corner_correction)


def astar_search(grid: Grid, start: int, goal: int, heuristic: str, weight: float,
                 diagonal: bool, corner_correction: bool, d1: float = 1.0,
                 d2: float = SQRT2) -> tuple[list[int], float | None, list[int]]:
    """Search from flat index ``start`` to ``goal``; returns (path, cost, expanded order).

    Nodes whose cost improves after expansion are reopened, so any admissible
    heuristic (consistent or not) yields an optimal cost.
    """
    if heuristic not in NAMES:
        raise ValueError(f"unknown heuristic {heuristic!r}")
    if weight == 0.0:
        heuristic = "zero"
    search = _compile(heuristic, diagonal, corner_correction)
    k = float(weight)
    parent, cost, expanded = search(grid.cells, start, goal, grid.stride,
                                    k * d1, k * (d2 - 2.0 * d1), k)
    if parent is None:
        return [], None, expanded
    path = [goal]
    node = goal
    while node != start:
        node = parent[node]
        path.append(node)
    path.reverse()
    return path, cost, expanded
