"""Shared pieces of the generated search loops: the open list and the inline heuristics.

The open list is a heap of distinct f values, each with a bucket (a list) of the cells
that have it; a bucket pops last-in first-out, which prefers the deeper node among equal
f. Octile costs repeat a lot, so the heap stays small and holds plain floats. Stale
entries are skipped with a closed flag.

With a consistent heuristic, f never decreases along the search, so the loop keeps
popping the current bucket without looking at the heap. Otherwise every pop takes the
smallest f, and a node whose cost improves after it was closed is reopened.
"""

from __future__ import annotations

from .heuristics import NAMES, SQRT2

# After a pop, every loop skips a stale entry, closes the cell, records it and stops at
# the goal.
_CLOSE = '''        if closed[cur]:
            continue
        closed[cur] = 1
        gc = g[cur]
        record(cur)
        if cur == goal:
            return parent, gc, expanded
'''

# consistent: f is monotone (up to rounding), so the current bucket is off the heap and
# is emptied before the heap is looked at again
LOOP_CONSISTENT = '''
    fheap.clear()
    while True:
        if not bucket:
            del buckets[f]
            while fheap:
                f = pop(fheap)
                bucket = bget(f)
                if bucket:
                    break
            if not bucket:
                break
        cur = bucket.pop()
''' + _CLOSE

# general: always the smallest f
LOOP_GENERAL = '''
    while fheap:
        f = fheap[0]
        bucket = buckets[f]
        cur = bucket.pop()
        if not bucket:
            del buckets[f]
            pop(fheap)
''' + _CLOSE

# Each heuristic computes hv for cell nb from per-search tables that HEURISTIC_SETUP
# builds: xs[x] = |x - gx| by column, ys[y] = |y - gy| by row, and the scaled values, so
# the inner loop does no abs() and no int-by-float products; a = k * d1, b = k * (d2 - 2 * d1).
_AXES = ("xs = [x - gx if x > gx else gx - x for x in range(stride)]; "
         "ys = [y - gy if y > gy else gy - y for y in range(size // stride)]; ")
HEURISTIC_SETUP = {
    "zero": "pass",
    "euclidean": _AXES + "x2 = [v * v for v in xs]; y2 = [v * v for v in ys]",
    "manhattan": _AXES + "kx = [k * v for v in xs]; ky = [k * v for v in ys]",
    "chebyshev": _AXES + "kt = [k * i for i in range(stride + size // stride)]",
    "octile": _AXES + "sa = [a * i for i in range(stride + size // stride)]; "
                      "sb = [b * i for i in range(stride + size // stride)]",
}
HEURISTIC = {
    "zero": "hv = 0.0",
    "euclidean": "hv = k * (x2[nb % stride] + y2[nb // stride]) ** 0.5",
    "manhattan": "hv = kx[nb % stride] + ky[nb // stride]",
    "chebyshev": "dx = xs[nb % stride]; dy = ys[nb // stride]; hv = kt[dx if dx > dy else dy]",
    "octile": "dx = xs[nb % stride]; dy = ys[nb // stride]; hv = sa[dx + dy] + sb[dx if dx < dy else dy]",
}


# The start of a generated search, once ``size`` is set: the cost, parent and closed
# arrays, the heuristic's tables, and the open list holding the start.
_SETUP = '''
    g = [float("inf")] * size
    parent = array("i", [-1]) * size  # 4 bytes a cell, no int objects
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
    expanded = array("i")  # the explored cells, 4 bytes each (planning/cells.py)
    record = expanded.append
'''

# Improve cell nb to cost {G} from {P} and file it in the open list (12 spaces deep).
_RELAX = '''
            if {G} < g[nb]:
                g[nb] = {G}
                parent[nb] = {P}
{EXTRA}
{H}
                nf = {G} + hv
                nbucket = bget(nf)
                if nbucket is None:
                    buckets[nf] = [nb]
                    push(fheap, nf)
                else:
                    nbucket.append(nb)'''


def setup(heuristic: str) -> str:
    """The generated code that starts a search with ``heuristic``."""
    return (_SETUP.replace("{HS}", indent(HEURISTIC_SETUP[heuristic], 4))
            .replace("{H}", indent(HEURISTIC[heuristic], 4)))


def relax(heuristic: str, cost: str, consistent: bool, *extra: str, parent: str = "cur") -> str:
    """The generated code that lowers g[nb] to ``cost`` from ``parent`` and pushes nb;
    reopens if inconsistent."""
    lines = [*extra, *([] if consistent else ["closed[nb] = 0"])]
    return (_RELAX.replace("{G}", cost).replace("{P}", parent)
            .replace("{H}", indent(HEURISTIC[heuristic], 16))
            .replace("{EXTRA}", indent("; ".join(lines), 16) if lines else ""))


def indent(code: str, spaces: int) -> str:
    """One statement per ``;``-separated part of ``code``, indented by ``spaces``."""
    return "\n".join(" " * spaces + line.strip() for line in code.split(";"))


def search_kind(heuristic: str, weight: float, diagonal: bool, d1: float,
                d2: float) -> tuple[str, bool]:
    """The heuristic a loop is generated for (K = 0 is Dijkstra) and whether it is consistent."""
    if heuristic not in NAMES:
        raise ValueError(f"unknown heuristic {heuristic!r}")
    if weight == 0.0:
        heuristic = "zero"
    return heuristic, is_consistent(heuristic, weight, diagonal, d1, d2)


def parent_chain(parent: list[int], start: int, goal: int) -> list[int]:
    """The cells from ``start`` to ``goal`` by following ``parent`` back from the goal."""
    chain = [goal]
    node = goal
    while node != start:
        node = parent[node]
        chain.append(node)
    chain.reverse()
    return chain


def is_consistent(heuristic: str, weight: float, diagonal: bool, d1: float, d2: float) -> bool:
    """True if weight * heuristic is consistent (monotone) for these moves."""
    if heuristic == "zero" or weight == 0.0:
        return True
    if weight > 1.0:
        return False
    if heuristic in ("euclidean", "chebyshev"):
        return True
    if heuristic == "manhattan":
        return not diagonal
    return d1 == 1.0 and d2 == SQRT2  # octile with its true costs
