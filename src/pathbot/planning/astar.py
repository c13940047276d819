"""A* (and Dijkstra, A* with the zero heuristic) on a padded flat grid."""

from __future__ import annotations

from heapq import heappop, heappush

from .grid import Grid
from .heuristics import SQRT2, make_index_heuristic


def neighbour_moves(stride: int, diagonal: bool) -> list[tuple[int, float, int, int]]:
    """(offset, cost, ortho_a, ortho_b) per move; ortho offsets are 0 for straight moves."""
    moves = [(1, 1.0, 0, 0), (-1, 1.0, 0, 0), (stride, 1.0, 0, 0), (-stride, 1.0, 0, 0)]
    if diagonal:
        for dx in (1, -1):
            for dy in (stride, -stride):
                moves.append((dx + dy, SQRT2, dx, dy))
    return moves


def astar_search(grid: Grid, start: int, goal: int, heuristic: str, weight: float,
                 diagonal: bool, corner_correction: bool, d1: float = 1.0,
                 d2: float = SQRT2) -> tuple[list[int], float | None, list[int]]:
    """Search from flat index ``start`` to ``goal``; returns (path, cost, expanded order).

    Nodes whose cost improves after expansion are reopened, so any admissible
    heuristic (consistent or not) yields an optimal cost.
    """
    cells = grid.cells
    h = make_index_heuristic(heuristic, weight, goal, grid.stride, d1, d2)
    straight = neighbour_moves(grid.stride, False)
    diag = neighbour_moves(grid.stride, diagonal)[4:]
    inf = float("inf")
    g = [inf] * len(cells)
    parent = {start: -1}
    g[start] = 0.0
    open_heap: list[tuple[float, float, int]] = [(h(start), 0.0, start)]
    expanded: list[int] = []
    push, pop, record = heappush, heappop, expanded.append
    while open_heap:
        _, neg_g, cur = pop(open_heap)
        gc = -neg_g
        if gc > g[cur]:
            continue  # stale entry
        record(cur)
        if cur == goal:
            return _walk_back(parent, goal), gc, expanded
        for off, cost, _, _ in straight:
            nb = cur + off
            if cells[nb]:
                ng = gc + cost
                if ng < g[nb]:
                    g[nb] = ng
                    parent[nb] = cur
                    push(open_heap, (ng + h(nb), -ng, nb))
        for off, cost, oa, ob in diag:
            nb = cur + off
            if cells[nb] and (not corner_correction or (cells[cur + oa] and cells[cur + ob])):
                ng = gc + cost
                if ng < g[nb]:
                    g[nb] = ng
                    parent[nb] = cur
                    push(open_heap, (ng + h(nb), -ng, nb))
    return [], None, expanded


def _walk_back(parent: dict[int, int], goal: int) -> list[int]:
    path = []
    node = goal
    while node != -1:
        path.append(node)
        node = parent[node]
    path.reverse()
    return path
