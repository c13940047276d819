"""D* Lite (Koenig & Likhachev, 2002): incremental A* for a robot that learns its map as it
drives. It searches from the goal towards the robot, so when cells change near the robot,
or the robot moves, the next plan repairs the previous search instead of starting over.

Same moves, corner rule, heuristics and inflation as A* (gridindex's legal-move bytes, kept
per cell and updated around each change). Flat lists indexed by padded cell index; the
open list is a heap of (k1, k2, cell) with lazy deletion.
"""

from __future__ import annotations

import math
import time
from heapq import heappop, heappush

from .grid import Cell, Grid
from .gridindex import DIRECTIONS, _move_filter, neighbourhood
from .heuristics import SQRT2
from .inflate import disk_offsets, inflate
from .result import PlanOptions
from .searches import heuristic_for

INF = math.inf
# Keys are integers in units of 1e-9: sums of the same float terms in a different order
# differ in the last bits, and such keys must tie in the heap, not order by that noise.
Q = 1e9


class DStarLite:
    """The planner of one goal on a known map that changes; ``plan()`` after changes."""

    def __init__(self, known: Grid, start: Cell, goal: Cell, options: PlanOptions | None = None):
        self.opts = options or PlanOptions()
        self.raw = known.copy()  # the known walls, before inflation
        self.grid = inflate(self.raw, self.opts.inflation) if self.opts.inflation > 0 else self.raw.copy()
        g = self.grid
        self.stride, n = g.stride, len(g.cells)
        self.table = _move_filter(self.opts.diagonal, self.opts.corner_correction)
        self.moves = bytearray(neighbourhood(g.cells, g.stride).translate(self.table))
        self.offs = [dx + dy * g.stride for dx, dy in DIRECTIONS]
        self.cost = [1.0] * 4 + [SQRT2] * 4
        # per legal-move byte, its moves as (index offset, step cost): no bit tests in loops
        self.steps = [tuple((self.offs[b], self.cost[b]) for b in range(8) if m >> b & 1)
                      for m in range(256)]
        # a weighted map: a move costs its length times the mean of its two cells' costs
        self.half = None if g.costs is None else [c * 0.5 for c in g.costs]
        self.col = [i % g.stride - 1 for i in range(n)]
        self.row = [i // g.stride - 1 for i in range(n)]
        self.g = [INF] * n
        self.rhs = [INF] * n
        self.key: list[tuple[float, float] | None] = [None] * n
        self.heap: list[tuple[float, float, int]] = []
        self.km = 0.0
        self.start, self.goal = g.index(*start), g.index(*goal)
        self.last = self.start
        self._set_heuristic()
        self.rhs[self.goal] = 0.0
        self._push(self.goal)
        self.expanded = 0
        self.last_changed: list[int] = []  # planning cells the last set_cells flipped

    # -- heuristic --------------------------------------------------------------------------
    def _set_heuristic(self) -> None:
        """Tables of h(start, s) by column and row, rebuilt when the robot moves."""
        o, g = self.opts, self.grid
        name = heuristic_for(o.algorithm, o.heuristic)
        sx, sy = g.coords(self.start)
        dx = [abs(x - sx) for x in range(g.width)]
        dy = [abs(y - sy) for y in range(g.height)]
        k, d1, d2 = o.weight * g.min_cost(), o.d1, o.d2
        col, row = self.col, self.row
        if name == "zero":
            self.h = lambda i: 0.0
        elif name == "euclidean":
            x2, y2, sqrt = [v * v for v in dx], [v * v for v in dy], math.sqrt
            self.h = lambda i: k * sqrt(x2[col[i]] + y2[row[i]])
        elif name == "manhattan":
            kx, ky = [k * v for v in dx], [k * v for v in dy]
            self.h = lambda i: kx[col[i]] + ky[row[i]]
        elif name == "chebyshev":
            kx, ky = [k * v for v in dx], [k * v for v in dy]
            self.h = lambda i: max(kx[col[i]], ky[row[i]])
        else:  # octile: D1 * (a + b) + (D2 - 2 D1) * min(a, b), scaled by K
            a_, b_ = k * d1, k * (d2 - 2.0 * d1)

            def h(i):
                a, b = dx[col[i]], dy[row[i]]
                return a_ * (a + b) + b_ * (a if a < b else b)
            self.h = h

    # -- the open list ------------------------------------------------------------------------
    def _calc_key(self, s: int) -> tuple[float, float]:
        """[min(g, rhs) + h + km; min(g, rhs)] in units of 1e-9 (Q)."""
        m = min(self.g[s], self.rhs[s])
        if m == INF:
            return (INF, INF)
        return (int((m + self.h(s) + self.km) * Q + 0.5), int(m * Q + 0.5))

    def _push(self, s: int) -> None:
        k = self._calc_key(s)
        self.key[s] = k
        heappush(self.heap, (k[0], k[1], s))

    def _top(self) -> tuple[float, float, int] | None:
        heap, key = self.heap, self.key
        while heap:
            k1, k2, s = heap[0]
            if key[s] == (k1, k2):
                return heap[0]
            heappop(heap)  # stale
        return None

    def _update_vertex(self, s: int) -> None:
        if self.g[s] != self.rhs[s]:
            self._push(s)
        else:
            self.key[s] = None

    # -- graph ------------------------------------------------------------------------------
    def _best_rhs(self, s: int) -> float:
        """min over successors s' of c(s, s') + g(s'); a blocked cell has none."""
        if s == self.goal:
            return 0.0
        if not self.grid.cells[s]:
            return INF
        g, half = self.g, self.half
        best = INF
        for off, c in self.steps[self.moves[s]]:
            v = (c if half is None else c * (half[s] + half[s + off])) + g[s + off]
            if v < best:
                best = v
        return best

    def compute(self) -> None:
        """ComputeShortestPath: expand until the robot's cell is consistent. The key and
        UpdateVertex are written out inline: this loop is where re-planning spends its time."""
        g, rhs, steps, moves, half = self.g, self.rhs, self.steps, self.moves, self.half
        cells, key, heap, h, km = self.grid.cells, self.key, self.heap, self.h, self.km
        best_rhs = self._best_rhs
        start, goal = self.start, self.goal
        expanded = 0

        def touch(s):  # UpdateVertex
            gs, rs = g[s], rhs[s]
            if gs != rs:
                m = gs if gs < rs else rs
                k = (int((m + h(s) + km) * Q + 0.5), int(m * Q + 0.5)) if m != INF else (INF, INF)
                key[s] = k
                heappush(heap, (k[0], k[1], s))
            else:
                key[s] = None

        while heap:
            k1, k2, u = heap[0]
            if key[u] != (k1, k2):
                heappop(heap)  # stale
                continue
            gs, rs = g[start], rhs[start]
            ms = gs if gs < rs else rs
            s1 = int((ms + h(start) + km) * Q + 0.5) if ms != INF else INF
            s2 = int(ms * Q + 0.5) if ms != INF else INF
            before = k1 < s1 or (k1 == s1 and k2 < s2)
            if not before and rs <= gs:
                break
            gu, ru = g[u], rhs[u]
            mu = gu if gu < ru else ru
            new = (int((mu + h(u) + km) * Q + 0.5), int(mu * Q + 0.5)) if mu != INF else (INF, INF)
            if (k1, k2) < new:
                key[u] = new
                heappush(heap, (new[0], new[1], u))
                continue
            heappop(heap)
            key[u] = None
            expanded += 1
            if gu > ru:
                g[u] = ru
                for off, c in steps[moves[u]]:
                    s = u + off
                    if half is not None:
                        c *= half[u] + half[s]
                    v = c + ru
                    if v < rhs[s] and s != goal and cells[s]:
                        rhs[s] = v
                        touch(s)
            else:
                g[u] = INF
                for off, c in steps[moves[u]]:
                    s = u + off
                    if half is not None:
                        c *= half[u] + half[s]
                    if rhs[s] == c + gu and s != goal:
                        rhs[s] = best_rhs(s)
                        touch(s)
                if u != goal:
                    rhs[u] = best_rhs(u)
                touch(u)
        self.expanded += expanded

    # -- what changes -------------------------------------------------------------------------
    def move_to(self, cell: Cell) -> None:
        """The robot is now at ``cell``: keys stay valid through km (no search)."""
        s = self.grid.index(*cell)
        if s == self.start:
            return
        self.start = s
        self.km += self._h_between(self.last, s)
        self.last = s
        self._set_heuristic()

    def _h_between(self, a: int, b: int) -> float:
        saved = self.start
        self.start = a
        self._set_heuristic()
        v = self.h(b)
        self.start = saved
        return v

    def set_cells(self, changes: list[tuple[Cell, bool]]) -> int:
        """Known walls appeared (True) or went (False); returns how many planning cells
        changed (after inflation). Call plan() afterwards."""
        touched = set()
        raw, grid = self.raw, self.grid
        for (x, y), blocked in changes:
            if raw.is_free(x, y) == (not blocked):
                continue
            raw.set_blocked(x, y, blocked)
            touched.update(self._inflated_region(x, y))
        changed = [i for i in touched if self._should_block(i) != (grid.cells[i] == 0)]
        self.last_changed = changed
        if not changed:
            return 0
        for i in changed:
            grid.cells[i] ^= 1
        around = set()
        for i in changed:
            around.add(i)
            around.update(i + o for o in self.offs)
        cells = grid.cells
        for i in around:
            x, y = self.col[i], self.row[i]
            if 0 <= x < grid.width and 0 <= y < grid.height:
                code = 0
                for bit, o in enumerate(self.offs):
                    if cells[i + o]:
                        code |= 1 << bit
                self.moves[i] = self.table[code]
        for i in around:
            x, y = self.col[i], self.row[i]
            if 0 <= x < grid.width and 0 <= y < grid.height and i != self.goal:
                self.rhs[i] = self._best_rhs(i)
                self._update_vertex(i)
        return len(changed)

    def _inflated_region(self, x: int, y: int) -> list[int]:
        """Planning cells whose state may depend on raw cell (x, y)."""
        grid = self.grid
        out = [grid.index(x, y)]
        if self.opts.inflation > 0:
            for ox, oy in disk_offsets(self.opts.inflation):
                if grid.in_bounds(x + ox, y + oy):
                    out.append(grid.index(x + ox, y + oy))
        return out

    def _should_block(self, i: int) -> bool:
        """Blocked in the planning grid: a known wall, or within the inflation radius of one."""
        x, y = self.col[i], self.row[i]
        if not self.raw.is_free(x, y):
            return True
        if self.opts.inflation <= 0:
            return False
        return any(not self.raw.is_free(x + ox, y + oy) for ox, oy in disk_offsets(self.opts.inflation)
                   if self.raw.in_bounds(x + ox, y + oy))

    # -- answers ------------------------------------------------------------------------------
    def plan(self) -> tuple[list[Cell], float | None, float]:
        """(path from the robot to the goal, its cost or None, seconds it took)."""
        t0 = time.perf_counter()
        self.compute()
        elapsed = time.perf_counter() - t0
        cells = self.grid.cells
        if self.rhs[self.start] == INF or not cells[self.start] or not cells[self.goal]:
            return [], None, elapsed
        return self.path(), self.rhs[self.start], elapsed

    def path(self) -> list[Cell]:
        """Greedy descent of g + c from the robot to the goal."""
        g, steps, moves, half = self.g, self.steps, self.moves, self.half
        s, out, seen = self.start, [self.start], {self.start}
        while s != self.goal:
            best, nxt = INF, None
            for off, c in steps[moves[s]]:
                v = (c if half is None else c * (half[s] + half[s + off])) + g[s + off]
                if v < best:
                    best, nxt = v, s + off
            if nxt is None or nxt in seen or best == INF:
                return []
            s = nxt
            seen.add(s)
            out.append(s)
        coords = self.grid.coords
        return [coords(i) for i in out]

    def next_cell(self) -> Cell | None:
        path = self.path()
        return path[1] if len(path) > 1 else None
