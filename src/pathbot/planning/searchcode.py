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

from .heuristics import SQRT2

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
'''

# general: always the smallest f
LOOP_GENERAL = '''
    while fheap:
        f = fheap[0]
        bucket = buckets[f]
        cur = bucket.pop()
        if not bucket:
            del buckets[f]
            pop(fheap)
'''

# Each heuristic computes hv for cell nb; a = k * d1, b = k * (d2 - 2 * d1).
HEURISTIC = {
    "zero": "hv = 0.0",
    "euclidean": "dx = nb % stride - gx; dy = nb // stride - gy; hv = k * (dx * dx + dy * dy) ** 0.5",
    "manhattan": "dx = nb % stride - gx; dy = nb // stride - gy; "
                 "hv = k * ((dx if dx > 0 else -dx) + (dy if dy > 0 else -dy))",
    "chebyshev": "dx = nb % stride - gx; dy = nb // stride - gy; dx = dx if dx > 0 else -dx; "
                 "dy = dy if dy > 0 else -dy; hv = k * (dx if dx > dy else dy)",
    "octile": "dx = nb % stride - gx; dy = nb // stride - gy; dx = dx if dx > 0 else -dx; "
              "dy = dy if dy > 0 else -dy; hv = a * (dx + dy) + b * (dx if dx < dy else dy)",
}


def indent(code: str, spaces: int) -> str:
    """One statement per ``;``-separated part of ``code``, indented by ``spaces``."""
    return "\n".join(" " * spaces + line.strip() for line in code.split(";"))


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
