"""Space-time A* for one agent among others: states are (vertex, step), a wait is a move, and
a reservation table (or CBS's constraints) says which vertices and edges are taken when."""

from __future__ import annotations

import heapq
import time

from .instance import Instance, Path


class Reservations:
    """What one agent may not do: be at ``v`` at step ``t`` (vertex), move ``u -> v``
    arriving at ``t`` (edge), or be at ``v`` from step ``t`` on (a finished agent's goal)."""

    def __init__(self) -> None:
        self.vertex: set[tuple[int, int]] = set()
        self.edge: set[tuple[int, int, int]] = set()
        self.forever: dict[int, int] = {}
        self.last: dict[int, int] = {}  # the latest step each vertex is taken at
        self.horizon = 0                # the latest step anything is taken at

    def block(self, v: int, t: int) -> None:
        self.vertex.add((v, t))
        self.last[v] = max(self.last.get(v, -1), t)
        self.horizon = max(self.horizon, t)

    def block_edge(self, u: int, v: int, t: int) -> None:
        self.edge.add((u, v, t))
        self.horizon = max(self.horizon, t)

    def reserve(self, path: Path) -> None:
        """Another agent's whole path: its cells, its moves reversed (no swaps), its goal
        from its arrival on."""
        for t, v in enumerate(path):
            self.block(v, t)
            if t:
                self.block_edge(v, path[t - 1], t)
        self.forever[path[-1]] = len(path) - 1

    def taken(self, v: int, t: int) -> bool:
        return (v, t) in self.vertex or t >= self.forever.get(v, 1 << 30)


def search(inst: Instance, agent: int, res: Reservations, deadline: float = float("inf"),
           max_steps: int | None = None) -> Path | None:
    """The agent's shortest path that keeps clear of ``res`` and ends at its goal with no
    vertex taken there later; None if there is none within ``max_steps`` (default: the
    reservations' horizon plus the number of vertices) or before ``deadline``."""
    start, goal = inst.starts[agent], inst.goals[agent]
    h = inst.dist(agent)
    nbrs = inst.neighbours
    limit = max_steps if max_steps is not None else res.horizon + len(nbrs) + 1
    settle = res.last.get(goal, -1)  # the goal must stay free from the arrival on
    if res.taken(start, 0):
        return None
    parent: dict[tuple[int, int], tuple[int, int] | None] = {(start, 0): None}
    heap = [(h[start], 0, start)]  # (f, -step, vertex): ties go to the deeper state
    pops = 0
    while heap:
        _, neg, v = heapq.heappop(heap)
        t = -neg
        pops += 1
        if pops & 1023 == 0 and time.perf_counter() > deadline:
            return None
        if v == goal and t > settle:
            path = [v]
            state = parent[(v, t)]
            while state is not None:
                path.append(state[0])
                state = parent[state]
            return path[::-1]
        if t >= limit:
            continue
        nt = t + 1
        for u in (v, *nbrs[v]):
            if (u, nt) in parent or res.taken(u, nt) or (v, u, nt) in res.edge:
                continue
            parent[(u, nt)] = (v, t)
            heapq.heappush(heap, (nt + h[u], -nt, u))
    return None
