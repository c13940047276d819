"""A* (and Dijkstra, A* with the zero heuristic) on a padded flat grid.

The inner loop is specialised once per (heuristic, moves, corner rule, consistency) from
the templates below, with the heuristic and the eight neighbour checks written out
inline: no per-node objects, no per-neighbour function calls.

The open list is a heap of distinct f values, each with a bucket (a list) of the cells
that have it; a bucket pops last-in first-out, which prefers the deeper node among equal
f. Octile costs repeat a lot, so the heap stays small and holds plain floats. Stale
entries are skipped with a closed flag.

With a consistent heuristic, f never decreases along the search, so the loop keeps
popping the current bucket without looking at the heap, and a closed node never
improves. Otherwise (weighted, or an admissible but inconsistent octile) every pop takes
the smallest f and a node whose cost improves after it was closed is reopened, so any
admissible heuristic still yields an optimal cost.
"""

from __future__ import annotations

from functools import cache
from heapq import heappop, heappush

from .grid import Grid
from .heuristics import NAMES, SQRT2
from .searchcode import HEURISTIC, HEURISTIC_SETUP, LOOP_CONSISTENT, LOOP_GENERAL, indent, is_consistent

_HEAD = '''
def search(cells, start, goal, stride, a, b, k):
    inf = float("inf")
    size = len(cells)
    g = [inf] * size
    parent = [-1] * size
    closed = bytearray(size)
    gy, gx = divmod(goal, stride)
{HS}
    push, pop = heappush, heappop
    g[start] = 0.0
    nb = start
{H}
    f = hv
    bucket = [start]
    fheap = [f]
    buckets = {f: bucket}
    bget = buckets.get
    expanded = []
    record = expanded.append
    E, W, S, N = 1, -1, stride, -stride
    SE, NE, SW, NW = stride + 1, 1 - stride, stride - 1, -stride - 1
'''

_BODY = '''
        if closed[cur]:
            continue
        closed[cur] = 1
        gc = g[cur]
        record(cur)
        if cur == goal:
            return parent, gc, expanded
        e, w, s, n = cells[cur + E], cells[cur + W], cells[cur + S], cells[cur + N]
        g1 = gc + 1.0
        g2 = gc + SQRT2
{NEIGHBOURS}
    return None, None, expanded
'''

_STEP = '''
        nb = cur + {off}
        if {cond}:
            if {cost} < g[nb]:
                g[nb] = {cost}
                parent[nb] = cur
{REOPEN}
{H}
                nf = {cost} + hv
                nbucket = bget(nf)
                if nbucket is None:
                    buckets[nf] = [nb]
                    push(fheap, nf)
                else:
                    nbucket.append(nb)'''

@cache
def _compile(heuristic: str, diagonal: bool, corner_correction: bool, consistent: bool):
    """Build the specialised search function for one combination of options."""
    h = HEURISTIC[heuristic]
    reopen = "" if consistent else "                closed[nb] = 0"
    steps = [_STEP.format(off=off, cond=flag, cost="g1", REOPEN=reopen, H=indent(h, 16))
             for off, flag in (("E", "e"), ("W", "w"), ("S", "s"), ("N", "n"))]
    if diagonal:
        for ox, fx in (("E", "e"), ("W", "w")):
            for oy, fy in (("S", "s"), ("N", "n")):
                cond = f"{fx} and {fy} and cells[nb]" if corner_correction else "cells[nb]"
                steps.append(_STEP.format(off=oy + ox, cond=cond, cost="g2",
                                          REOPEN=reopen, H=indent(h, 16)))
    src = (_HEAD.replace("{H}", indent(h, 4)).replace("{HS}", indent(HEURISTIC_SETUP[heuristic], 4))
           + (LOOP_CONSISTENT if consistent else LOOP_GENERAL)
           + _BODY.replace("{NEIGHBOURS}", "\n".join(steps)))
    scope = {"heappush": heappush, "heappop": heappop, "SQRT2": SQRT2}
    name = f"<astar {heuristic} diag={diagonal} corr={corner_correction} cons={consistent}>"
    exec(compile(src, name, "exec"), scope)
    return scope["search"]


def _variant(heuristic: str, weight: float, diagonal: bool, corner_correction: bool,
             d1: float, d2: float):
    if heuristic not in NAMES:
        raise ValueError(f"unknown heuristic {heuristic!r}")
    if weight == 0.0:
        heuristic = "zero"
    return _compile(heuristic, diagonal, corner_correction,
                    is_consistent(heuristic, weight, diagonal, d1, d2))


def prepare(heuristic: str, weight: float, diagonal: bool, corner_correction: bool,
            d1: float = 1.0, d2: float = SQRT2) -> None:
    """Build (once) the search function these options will use."""
    _variant(heuristic, weight, diagonal, corner_correction, d1, d2)


def astar_search(grid: Grid, start: int, goal: int, heuristic: str, weight: float,
                 diagonal: bool, corner_correction: bool, d1: float = 1.0,
                 d2: float = SQRT2) -> tuple[list[int], float | None, list[int]]:
    """Search from flat index ``start`` to ``goal``; returns (path, cost, expanded order)."""
    search = _variant(heuristic, weight, diagonal, corner_correction, d1, d2)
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
