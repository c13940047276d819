"""Travel time: how long the robot takes to drive a path, and the path it drives fastest.

The model follows the firmware's waypoint follower (firmware/components/robot_core/src/
follower.cpp) with its default settings (DriveModel, checked against the C++ headers by
tests/test_travel_time.py):

- A corner sharper than ``corner_angle`` is taken stopped: the robot slows to it
  (speed = k_slow * distance + min_speed), stands still, turns on the spot (yaw rate
  k_heading * error, at most spot_yaw_rate, until within align_tolerance), stands still
  again, and drives on. Every turn of the 8-connected grid (45 degrees or more) is one.
- Between stops the robot accelerates at ``accel`` (the wheels' setpoint ramp) to ``cruise``.
- ``settle`` is what a corner costs beyond that (the wheel PIDs coming to rest, the pauses
  at a standstill), and ``arrive`` the same for the last stop, measured on robot-sim
  (docs/TRAVEL_TIME.md, benchmarks/travel_time.py).

``predict`` gives the time of a list of waypoints. The time objective's search is A* over
(cell, heading) states of the 8-grid: a move costs its length over ``cruise`` (times the
cell's cost on a weighted map), a change of heading the time of a stop and a turn by that
angle. The heuristic is the space's octile distance (times the smallest cell cost) over ``cruise``,
which is admissible.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from heapq import heappop, heappush

from .gridindex import DIRECTIONS
from .heuristics import SQRT2
from .limits import Budget, SearchLimit
from .result import NoPath, PlanOptions, PlanResult
from .space import SearchSpace


@dataclass(frozen=True)
class DriveModel:
    """The follower's settings (the firmware's defaults) and the cell size, in SI units."""

    cell_size: float = 0.1       # m per cell (the map's)
    cruise: float = 0.25         # m/s, FollowerParams::cruise
    accel: float = 0.96          # m/s^2: max_wheel_accel 30 rad/s^2 * wheel_radius 0.032 m
    spot_yaw_rate: float = 1.5   # rad/s
    k_heading: float = 4.0       # 1/s
    k_slow: float = 1.5          # 1/s
    min_speed: float = 0.02      # m/s
    corner_angle: float = 0.3    # rad
    align_tolerance: float = 0.05  # rad
    stop_tolerance: float = 0.01   # m
    settle: float = 0.5          # s per corner taken stopped, measured on robot-sim
    arrive: float = 0.07         # s from the last slow-down to `arrived`, measured likewise

    def run_time(self, length: float) -> float:
        """Seconds to drive ``length`` metres from a standstill to a stop."""
        c, a, k, m = self.cruise, self.accel, self.k_slow, self.min_speed
        end = min(self.stop_tolerance, length)
        if length <= end:
            return 0.0
        s_a = c * c / (2 * a)            # where the ramp reaches cruise
        s_b = length - (c - m) / k       # where slowing for the stop starts
        if s_a <= s_b:
            return (math.sqrt(2 * s_a / a) + (s_b - s_a) / c
                    + math.log(c / (k * end + m)) / k)
        lo, hi = 0.0, length             # where the ramp meets the slow-down
        for _ in range(60):
            mid = (lo + hi) / 2
            if math.sqrt(2 * a * mid) < k * (length - mid) + m:
                lo = mid
            else:
                hi = mid
        s = lo
        if length - s <= end:
            return math.sqrt(2 * (length - end) / a)
        return math.sqrt(2 * s / a) + math.log((k * (length - s) + m) / (k * end + m)) / k

    def turn_time(self, angle: float) -> float:
        """Seconds to turn on the spot by ``angle`` radians (0 below the align tolerance)."""
        angle = abs(angle)
        if angle <= self.align_tolerance:
            return 0.0
        knee = self.spot_yaw_rate / self.k_heading  # below this error the turn slows down
        t = max(0.0, angle - knee) / self.spot_yaw_rate
        return t + math.log(min(angle, knee) / self.align_tolerance) / self.k_heading

    def stop_cost(self, angle: float) -> float:
        """What a corner taken stopped adds to the drive, against driving straight on."""
        long = 10.0
        loss = self.run_time(long) - long / self.cruise  # speeding up and slowing down
        return loss + self.settle + self.turn_time(angle)


def corner_angle(a: tuple[float, float], b: tuple[float, float], c: tuple[float, float]) -> float:
    """The turn at ``b`` of the path a, b, c, in radians (0 straight on)."""
    h1 = math.atan2(b[1] - a[1], b[0] - a[0])
    h2 = math.atan2(c[1] - b[1], c[0] - b[0])
    return abs((h2 - h1 + math.pi) % (2 * math.pi) - math.pi)


def predict(points: list[tuple[float, float]], model: DriveModel) -> float:
    """Seconds the robot takes to drive these waypoints (metres), starting at the first one
    facing the second, as `pathbot send` puts it."""
    if len(points) < 2:
        return 0.0
    total, run = 0.0, 0.0
    for i in range(1, len(points)):
        run += math.dist(points[i - 1], points[i])
        if i + 1 < len(points):
            angle = corner_angle(points[i - 1], points[i], points[i + 1])
            if angle > model.corner_angle:
                total += model.run_time(run) + model.settle + model.turn_time(angle)
                run = 0.0
    return total + model.run_time(run) + model.arrive


def path_time(cells: list[tuple[int, int]], model: DriveModel) -> float:
    """``predict`` for a path of cells (their turn points, at the cell centres)."""
    from .waypoints import to_metres, turn_points
    return predict(to_metres(turn_points(cells), model.cell_size), model)


def path_length(cells: list[tuple[int, int]]) -> float:
    """The length of a cell path in cells."""
    return sum(math.dist(p, q) for p, q in zip(cells, cells[1:]))


def _turn_table(model: DriveModel) -> list[list[float]]:
    """The cost of going on in direction b after direction a (a = 8: no heading yet)."""
    table = []
    for a in range(9):
        row = []
        for b in range(8):
            if a == 8:
                row.append(0.0)
                continue
            (ax, ay), (bx, by) = DIRECTIONS[a], DIRECTIONS[b]
            ang = abs(math.atan2(ax * by - ay * bx, ax * bx + ay * by))
            row.append(model.stop_cost(ang) if ang > model.corner_angle else 0.0)
        table.append(row)
    return table


def time_search(space: SearchSpace, start: int, model: DriveModel, budget: Budget,
                ) -> tuple[list[int], float | None, list[int]]:
    """A* over (cell, heading): the path of least predicted drive time to a goal cell."""
    stride, moves, costs = space.stride, space.moves, space.costs
    offs = [dx + dy * stride for dx, dy in DIRECTIONS]
    secs = [model.cell_size / model.cruise * (1.0 if b < 4 else SQRT2) for b in range(8)]
    turns = _turn_table(model)
    per_cell = model.cell_size / model.cruise  # the space's octile estimate, in cells, to seconds

    def h(cell: int) -> float:
        return space.h(cell) * per_cell

    root = start * 9 + 8
    g = {root: 0.0}
    parent = {root: -1}
    closed: set[int] = set()
    heap = [(h(start), 0.0, root)]
    expanded: list[int] = []
    while heap:
        _, _, state = heappop(heap)
        if state in closed:
            continue
        closed.add(state)
        cell, d = divmod(state, 9)
        expanded.append(cell)
        budget.spend()
        gc = g[state]
        if space.is_goal(cell):
            return _cells(parent, state), gc, expanded
        m = moves[cell]
        for b in range(8):
            if not m >> b & 1:
                continue
            nb = cell + offs[b]
            step = secs[b] if costs is None else secs[b] * (costs[cell] + costs[nb]) * 0.5
            ng = gc + step + turns[d][b]
            ns = nb * 9 + b
            if ng < g.get(ns, math.inf) - 1e-12:
                g[ns] = ng
                parent[ns] = state
                heappush(heap, (ng + h(nb), -ng, ns))
    return [], None, expanded


def _cells(parent: dict[int, int], state: int) -> list[int]:
    out = []
    while state != -1:
        out.append(state // 9)
        state = parent[state]
    out.reverse()
    return out


def model_for(opts: PlanOptions) -> DriveModel:
    """The drive model of a plan: the firmware's defaults at the options' cell size."""
    return DriveModel(cell_size=opts.cell_size or DriveModel.cell_size)


def plan_time(grid, start, goal, opts: PlanOptions, goals, base: PlanResult) -> PlanResult:
    """plan() with the time objective: the fastest path to drive, and both predictions;
    ``base`` is the shortest path's plan (its inflated grid and its reason are used)."""
    model = model_for(opts)
    if not base.found and base.reason != NoPath.SEARCH_LIMIT:
        return base  # the same reason holds for any objective (the nearest cell included)
    work = base.grid if base.grid is not None else grid
    targets = [base.reached] if base.found and opts.nearest and base.reached not in (goal, *goals) \
        else [goal, *goals]
    space = SearchSpace(work, [work.index(*t) for t in targets], diagonal=opts.diagonal,
                        corner_correction=opts.corner_correction, tolerance=opts.tolerance)
    t0 = time.perf_counter()
    try:
        path, secs, expanded = time_search(space, work.index(*start), model,
                                           Budget(opts.max_expansions, opts.time_limit))
    except SearchLimit as e:
        base.path, base.cost, base.reason = [], None, NoPath.SEARCH_LIMIT
        base.note = f"the search stopped after {e}"
        return base
    cells = [work.coords(i) for i in path]
    cost = sum(space.step_cost(a, b, math.dist(work.coords(a), work.coords(b)))
               for a, b in zip(path, path[1:]))
    note = "; ".join(filter(None, [base.note, "time objective: A* over (cell, heading)"]))
    result = PlanResult(cells, cost, len(expanded), [work.coords(i) for i in expanded],
                        time.perf_counter() - t0, True, "astar", None, note, opts, work)
    result.drive_time = {"time": path_time(cells, model),
                         "length": path_time(base.path, model) if base.found else math.nan}
    if result.drive_time["length"] < result.drive_time["time"]:
        # the search's cost is the follower's model simplified (a stop at every turn); where
        # the full prediction finds the shortest path faster, that one is driven
        result.path, result.cost = list(base.path), base.cost
        result.drive_time["time"] = result.drive_time["length"]
        result.note += "; the shortest path is predicted faster here: kept it"
    return result
