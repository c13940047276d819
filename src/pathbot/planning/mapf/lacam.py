"""LaCAM (Okumura, AAAI 2023): a search over configurations (every agent's vertex at one
step) whose successors PIBT (Okumura et al., AIJ 2022) generates, each under a constraint
that fixes some agents' next vertices. Complete: it returns a solution when one exists
(given the time), and says so when the configurations are exhausted. Not optimal."""

from __future__ import annotations

import random
import sys
import time
from collections import deque

from .instance import Instance, Path

Config = tuple[int, ...]


class _Constraint:
    """A low-level node: the first ``depth`` agents of the order pinned to ``where``."""

    __slots__ = ("parent", "who", "where", "depth")

    def __init__(self, parent: _Constraint | None = None, who: int = -1, where: int = -1) -> None:
        self.parent, self.who, self.where = parent, who, where
        self.depth = 0 if parent is None else parent.depth + 1

    def pins(self) -> list[tuple[int, int]]:
        out, c = [], self
        while c is not None and c.parent is not None:
            out.append((c.who, c.where))
            c = c.parent
        return out


class _Node:
    """A high-level node: a configuration, the order its agents are pinned in, and the
    constraints not yet tried."""

    __slots__ = ("config", "parent", "priority", "order", "tree")

    def __init__(self, config: Config, parent: _Node | None, priority: list[float]) -> None:
        self.config, self.parent, self.priority = config, parent, priority
        self.order = sorted(range(len(config)), key=lambda i: -priority[i])
        self.tree: deque[_Constraint] = deque([_Constraint()])


class _Pibt:
    """PIBT's one step: each agent, by priority, takes its best free neighbour and pushes the
    agent there to move on (priority inheritance), backtracking when that agent cannot."""

    JITTER = 4096  # ties between equally near candidates are broken by a random table

    def __init__(self, inst: Instance, rng: random.Random) -> None:
        self.inst, self.rng = inst, rng
        self.dist = [inst.dist(i) for i in range(inst.agents)]
        self.jitter = [rng.random() * 0.5 for _ in range(self.JITTER)]  # under 1: a tie-break only
        self.now: dict[int, int] = {}
        self.nxt: dict[int, int] = {}
        self.frm: Config = ()
        self.to: list[int] = []

    def step(self, frm: Config, pins: list[tuple[int, int]], order: list[int]) -> Config | None:
        self.frm, self.to = frm, [-1] * len(frm)
        self.now = {v: i for i, v in enumerate(frm)}
        self.nxt = {}
        for i, v in pins:
            if v in self.nxt:
                return None  # two pinned to one vertex
            j = self.now.get(v)
            if j is not None and self.to[j] == frm[i]:
                return None  # a pinned swap
            self.to[i], self.nxt[v] = v, i
        for i in order:
            if self.to[i] == -1 and not self._move(i):
                return None
        return tuple(self.to)

    def _move(self, i: int) -> bool:
        here = self.frm[i]
        cand = [here, *self.inst.neighbours[here]]
        d, jit, salt = self.dist[i], self.jitter, self.rng.getrandbits(12)
        cand.sort(key=lambda u: d[u] + jit[(u + salt) & 4095])  # nearest first, ties at random
        swapper = self._swap_partner(i, cand[0])
        if swapper is not None:
            cand.reverse()  # back away first, pulling the other along (LaCAM's swap)
        for k, v in enumerate(cand):
            if v in self.nxt:
                continue
            j = self.now.get(v)
            if j is not None and self.to[j] == here:
                continue  # a swap with j
            self.to[i], self.nxt[v] = v, i
            if j is not None and v != here and self.to[j] == -1 and not self._move(j):
                continue
            if k == 0 and swapper is not None and self.to[swapper] == -1 and here not in self.nxt:
                self.to[swapper], self.nxt[here] = here, swapper  # pulled into i's vertex
            return True
        self.to[i], self.nxt[here] = here, i
        return False

    # -- the swap of Okumura's LaCAM3 (after push and swap): two agents in a corridor, each
    # in the other's way, go back to the nearest branch where they can pass
    def _swap_partner(self, i: int, best: int) -> int | None:
        """The agent i should pull along backwards, or None: the one on its best next
        vertex when they must pass each other, or (to clear the way) one beside it."""
        frm, now = self.frm, self.now
        here = frm[i]
        j = now.get(best)
        if (j is not None and j != i and self.to[j] == -1 and self._required(i, j, here, frm[j])
                and self._possible(frm[j], here)):
            return j
        if best != here:
            for u in self.inst.neighbours[here]:
                k = now.get(u)
                if (k is not None and best != frm[k] and self._required(k, i, here, best)
                        and self._possible(best, here)):
                    return k
        return None

    def _open_ways(self, v: int, came: int) -> tuple[int, int]:
        """How many ways lead on from ``v`` (not back to ``came``, not into a dead end where
        an agent sits at its goal), and one of them."""
        n, nxt, goals, nbrs = 0, -1, self.inst.goals, self.inst.neighbours
        for u in nbrs[v]:
            a = self.now.get(u)
            if u == came or (len(nbrs[u]) == 1 and a is not None and goals[a] == u):
                continue
            n, nxt = n + 1, u
        return n, nxt

    def _required(self, pusher: int, puller: int, v_pusher: int, v_puller: int) -> bool:
        """Whether pusher and puller must swap: along the corridor towards pusher's goal
        there is no branch to pass at, and each is in the other's way."""
        dp, dq = self.dist[pusher], self.dist[puller]
        while dp[v_puller] < dp[v_pusher]:
            n, ahead = self._open_ways(v_puller, v_pusher)
            if n >= 2:
                return False  # a branch: they can pass there without a swap
            if n <= 0:
                break
            v_pusher, v_puller = v_puller, ahead
        return dq[v_pusher] < dq[v_puller] and (dp[v_pusher] == 0 or dp[v_puller] < dp[v_pusher])

    def _possible(self, v_pusher: int, v_puller: int) -> bool:
        """Whether pulling back from ``v_puller`` reaches a branch to pass at."""
        origin = v_pusher
        while v_puller != origin:
            n, ahead = self._open_ways(v_puller, v_pusher)
            if n >= 2:
                return True
            if n <= 0:
                return False
            v_pusher, v_puller = v_puller, ahead
        return False


def solve(inst: Instance, deadline: float, seed: int = 0) -> tuple[list[Path] | None, str]:
    """(paths, "") or (None, why): the time limit, or no solution exists."""
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 4 * inst.agents + 100))
    rng = random.Random(seed)
    pibt = _Pibt(inst, rng)
    goal = tuple(inst.goals)
    n = inst.agents

    def priorities(node: _Node | None, config: Config) -> list[float]:
        """PIBT's priorities: each step an agent is not at its goal it gains 1, at its goal it
        drops back to its fraction (the start's distance, far first), so none waits forever."""
        if node is None:
            span = float(len(inst.cells) + 1)
            return [pibt.dist[i][config[i]] / span for i in range(n)]
        return [p - int(p) if config[i] == goal[i] else p + 1 for i, p in enumerate(node.priority)]
    start = tuple(inst.starts)
    root = _Node(start, None, priorities(None, start))
    open_: list[_Node] = [root]
    explored: dict[Config, _Node] = {start: root}
    steps = 0
    while open_:
        steps += 1
        if steps & 255 == 0 and time.perf_counter() > deadline:
            return None, f"LaCAM: the time limit ({len(explored)} configurations searched)"
        node = open_[-1]
        if node.config == goal:
            return _paths(node, n), ""
        if not node.tree:
            open_.pop()
            continue
        c = node.tree.popleft()
        if c.depth < n:  # the next agent in the order, pinned to each vertex it could take
            i = node.order[c.depth]
            here = node.config[i]
            where = [here, *inst.neighbours[here]]
            rng.shuffle(where)
            node.tree.extend(_Constraint(c, i, v) for v in where)
        nxt = pibt.step(node.config, c.pins(), node.order)
        if nxt is None:
            continue
        seen = explored.get(nxt)
        if seen is not None:
            open_.append(seen)  # LaCAM: search on from it again
            continue
        new = _Node(nxt, node, priorities(node, nxt))
        explored[nxt] = new
        open_.append(new)
    return None, "LaCAM: no solution (every reachable configuration was searched)"


def _paths(node: _Node, n: int) -> list[Path]:
    configs = []
    while node is not None:
        configs.append(node.config)
        node = node.parent
    configs.reverse()
    paths = [[c[i] for c in configs] for i in range(n)]
    for p in paths:  # trailing waits at the goal are not steps
        while len(p) > 1 and p[-2] == p[-1]:
            p.pop()
    return paths
