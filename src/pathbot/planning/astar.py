"""A* (and Dijkstra, A* with the zero heuristic) on a padded flat grid.

The inner loop is generated once per (heuristic, consistency) from the templates below,
with the heuristic written out inline: no per-node objects, no per-neighbour function
calls. The moves from a cell come from its legal-move byte (gridindex), so walls and the
corner rule cost nothing in the loop.

The open list is searchcode's f-value buckets. With a consistent heuristic a closed
node never improves; otherwise (weighted, or an admissible but inconsistent octile) a
node whose cost improves after it was closed is reopened, so any admissible heuristic
still yields an optimal cost.
"""

from __future__ import annotations

from array import array
from functools import cache
from heapq import heappop, heappush

from .grid import Grid
from .gridindex import legal_moves, move_offsets
from .heuristics import SQRT2
from .searchcode import LOOP_CONSISTENT, LOOP_GENERAL, parent_chain, relax, search_kind, setup

_HEAD = '''
def search(moves, straight, diagonal, start, goal, stride, a, b, k):
    size = len(moves)
'''

_BODY = '''
        m = moves[cur]
        g1 = gc + 1.0
        for off in straight[m]:
            nb = cur + off
{STEP1}
        g2 = gc + SQRT2
        for off in diagonal[m]:
            nb = cur + off
{STEP2}
    return None, None, expanded
'''


@cache
def _compile(heuristic: str, consistent: bool):
    """Build the search function for one heuristic, with or without reopening."""
    src = (_HEAD + setup(heuristic) + (LOOP_CONSISTENT if consistent else LOOP_GENERAL)
           + _BODY.replace("{STEP1}", relax(heuristic, "g1", consistent))
           .replace("{STEP2}", relax(heuristic, "g2", consistent)))
    scope = {"heappush": heappush, "heappop": heappop, "SQRT2": SQRT2, "array": array}
    name = f"<astar {heuristic} consistent={consistent}>"
    exec(compile(src, name, "exec"), scope)
    return scope["search"]


def _variant(heuristic: str, weight: float, diagonal: bool, d1: float, d2: float):
    return _compile(*search_kind(heuristic, weight, diagonal, d1, d2))


def prepare(heuristic: str, weight: float, diagonal: bool, d1: float = 1.0,
            d2: float = SQRT2) -> None:
    """Build (once) the search function these options will use."""
    _variant(heuristic, weight, diagonal, d1, d2)


def astar_search(grid: Grid, start: int, goal: int, heuristic: str, weight: float,
                 diagonal: bool, corner_correction: bool, d1: float = 1.0,
                 d2: float = SQRT2) -> tuple[list[int], float | None, list[int]]:
    """Search from flat index ``start`` to ``goal``; returns (path, cost, expanded order)."""
    search = _variant(heuristic, weight, diagonal, d1, d2)
    k = float(weight)
    moves = legal_moves(grid, diagonal, corner_correction)
    parent, cost, expanded = search(moves, *move_offsets(grid.stride), start, goal, grid.stride,
                                    k * d1, k * (d2 - 2.0 * d1), k)
    if parent is None:
        return [], None, expanded
    return parent_chain(parent, start, goal), cost, expanded
