"""A MAPF instance on a grid, by the MovingAI MAPF benchmark's rules (Stern et al., SoCS 2019):
4-connected moves and waits, one step a time unit; no two agents in one cell at one step
(vertex conflict) or swapping along one edge (edge conflict); an agent stays at its goal
once it has arrived. An agent's cost is the step it last arrives at its goal."""

from __future__ import annotations

from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field

from ..grid import Cell, Grid

Path = list[int]  # a vertex a time step, from the start


@dataclass
class Instance:
    """The free cells as vertices 0..V-1 with their 4-neighbours, and each agent's start
    and goal vertex. ``dist(i)`` is the BFS distance to agent i's goal, computed once."""

    width: int
    cells: list[Cell]                 # vertex -> cell
    neighbours: list[tuple[int, ...]]  # vertex -> its free 4-neighbours
    starts: list[int]
    goals: list[int]
    _dist: dict[int, list[int]] = field(default_factory=dict, repr=False)

    @property
    def agents(self) -> int:
        return len(self.starts)

    def dist(self, agent: int) -> list[int]:
        """The steps from every vertex to ``agent``'s goal (a large number where unreachable)."""
        goal = self.goals[agent]
        if goal not in self._dist:
            self._dist[goal] = bfs(self.neighbours, goal)
        return self._dist[goal]


UNREACHABLE = 1 << 30


def bfs(neighbours: Sequence[tuple[int, ...]], source: int) -> list[int]:
    d = [UNREACHABLE] * len(neighbours)
    d[source] = 0
    q = deque([source])
    while q:
        v = q.popleft()
        for u in neighbours[v]:
            if d[u] == UNREACHABLE:
                d[u] = d[v] + 1
                q.append(u)
    return d


class InstanceError(ValueError):
    """Starts or goals that make no instance: on a wall, off the map, shared, unreachable."""


def from_grid(grid: Grid, starts: Sequence[Cell], goals: Sequence[Cell]) -> Instance:
    """The instance of ``grid``'s free cells (costs ignored: every step costs 1)."""
    if len(starts) != len(goals) or not starts:
        raise InstanceError(f"{len(starts)} starts and {len(goals)} goals")
    index: dict[Cell, int] = {}
    cells: list[Cell] = []
    for y in range(grid.height):
        for x in range(grid.width):
            if grid.is_free(x, y):
                index[(x, y)] = len(cells)
                cells.append((x, y))
    nbrs = [tuple(index[c] for c in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)) if c in index)
            for x, y in cells]
    inst = Instance(grid.width, cells, nbrs, [], [])
    for what, given, into in (("start", starts, inst.starts), ("goal", goals, inst.goals)):
        for i, c in enumerate(given):
            if tuple(c) not in index:
                raise InstanceError(f"agent {i}'s {what} {tuple(c)} is not a free cell")
            into.append(index[tuple(c)])
        if len(set(into)) != len(into):
            raise InstanceError(f"two agents share a {what}")
    for i in range(inst.agents):
        if inst.dist(i)[inst.starts[i]] >= UNREACHABLE:
            raise InstanceError(f"agent {i} cannot reach its goal {inst.cells[inst.goals[i]]}")
    return inst


def at(path: Path, t: int) -> int:
    """Where an agent following ``path`` is at step t (at its end once it has ended)."""
    return path[t] if t < len(path) else path[-1]


def cost(path: Path, goal: int) -> int:
    """The step the agent last arrives at ``goal`` (trailing waits there do not count)."""
    t = len(path) - 1
    while t > 0 and path[t - 1] == goal:
        t -= 1
    return t


def conflicts(inst: Instance, paths: Sequence[Path]) -> list[str]:
    """Every broken rule of a solution, in words: a wrong start or end, a move that is not
    to a neighbour, a vertex conflict, an edge (swap) conflict. Empty: a valid solution."""
    out = []
    for i, p in enumerate(paths):
        if not p or p[0] != inst.starts[i] or p[-1] != inst.goals[i]:
            out.append(f"agent {i} does not go from its start to its goal")
        for t in range(1, len(p)):
            if p[t] != p[t - 1] and p[t] not in inst.neighbours[p[t - 1]]:
                out.append(f"agent {i} jumps at step {t}")
    horizon = max((len(p) for p in paths), default=0)
    for t in range(horizon):
        seen: dict[int, int] = {}
        for i, p in enumerate(paths):
            v = at(p, t)
            if v in seen:
                out.append(f"agents {seen[v]} and {i} meet at {inst.cells[v]} at step {t}")
            seen[v] = i
        if t == 0:
            continue
        moves = {(at(p, t - 1), at(p, t)): i for i, p in enumerate(paths) if at(p, t - 1) != at(p, t)}
        for (u, v), i in moves.items():
            j = moves.get((v, u))
            if j is not None and i < j:
                out.append(f"agents {i} and {j} swap between {inst.cells[u]} and {inst.cells[v]} at step {t}")
    return out
