"""Conflict-Based Search (Sharon et al., AIJ 2015): optimal sum of costs. The high level
splits on the first conflict, one constraint for each of the two agents; the low level is
space-time A* under the agent's constraints. Exponential in the conflicts: for small
problems, and to check the others against."""

from __future__ import annotations

import heapq
import itertools
import time

from .instance import Instance, Path, at, cost
from .space_time import Reservations, search

Constraint = tuple  # ("v", v, t) or ("e", u, v, t): the agent may not be at v / move u->v at t


def _plan(inst: Instance, agent: int, cons: frozenset, deadline: float) -> Path | None:
    res = Reservations()
    for c in cons:
        if c[0] == "v":
            res.block(c[1], c[2])
        else:
            res.block_edge(c[1], c[2], c[3])
    return search(inst, agent, res, deadline)


def first_conflict(paths: list[Path]):
    """(i, j, constraint for i, constraint for j) of the earliest conflict, or None."""
    horizon = max(len(p) for p in paths)
    for t in range(horizon):
        seen: dict[int, int] = {}
        for i, p in enumerate(paths):
            v = at(p, t)
            if v in seen:
                return seen[v], i, ("v", v, t), ("v", v, t)
            seen[v] = i
        if t:
            moves = {(at(p, t - 1), at(p, t)): i for i, p in enumerate(paths) if at(p, t - 1) != at(p, t)}
            for (u, v), i in moves.items():
                j = moves.get((v, u))
                if j is not None:
                    return i, j, ("e", u, v, t), ("e", v, u, t)
    return None


def solve(inst: Instance, deadline: float) -> tuple[list[Path] | None, str]:
    n = inst.agents
    cons = [frozenset() for _ in range(n)]
    paths = []
    for i in range(n):
        p = _plan(inst, i, cons[i], deadline)
        if p is None:
            late = time.perf_counter() > deadline
            return None, "CBS: the time limit" if late else f"CBS: agent {i} has no path"
        paths.append(p)
    tie = itertools.count()
    soc = sum(cost(p, inst.goals[i]) for i, p in enumerate(paths))
    heap = [(soc, next(tie), cons, paths)]
    while heap:
        if time.perf_counter() > deadline:
            return None, "CBS: the time limit, the optimum not yet found"
        soc, _, cons, paths = heapq.heappop(heap)
        conflict = first_conflict(paths)
        if conflict is None:
            return paths, ""
        i, j, ci, cj = conflict
        for agent, c in ((i, ci), (j, cj)):
            new = list(cons)
            new[agent] = cons[agent] | {c}
            p = _plan(inst, agent, new[agent], deadline)
            if p is None:
                continue
            np_ = list(paths)
            np_[agent] = p
            soc = sum(cost(q, inst.goals[k]) for k, q in enumerate(np_))
            heapq.heappush(heap, (soc, next(tie), new, np_))
    return None, "CBS: no solution"
