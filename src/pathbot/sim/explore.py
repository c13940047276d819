"""Driving into the unknown: the robot knows only its start and goal, treats unknown cells
as free, senses as it drives, and re-plans with D* Lite whenever what it learns blocks its
path. Cell by cell, on a true map it never reads directly."""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass, field

from ..planning import Cell, Grid, PlanOptions, inflate, plan
from ..planning.dstar_lite import DStarLite
from ..planning.inflate import disk_offsets
from .rangefinder import Ray, SensorSpec, cast, scan


@dataclass
class ExploreReport:
    """What ``pathbot explore`` prints."""

    reached: bool
    reason: str
    driven: float                   # cells
    optimal: float | None           # cells, on the true map
    replans: int
    replan_times: list[float] = field(default_factory=list)  # seconds
    collisions: int = 0
    steps: int = 0

    @property
    def median_replan_ms(self) -> float:
        return statistics.median(self.replan_times) * 1000.0 if self.replan_times else 0.0

    def lines(self, cell_size: float) -> list[str]:
        opt = (f"optimal {self.optimal:.2f} cells ({self.optimal * cell_size:.2f} m), "
               f"{self.driven / self.optimal:.3f}x" if self.optimal else "optimal: no path on the true map")
        out = [f"reached {'yes' if self.reached else 'no'}"]
        if not self.reached:
            out.append(f"reason {self.reason}")
        out += [f"distance {self.driven:.2f} cells ({self.driven * cell_size:.2f} m) driven, {opt}",
                f"replans {self.replans}",
                f"median_replan_ms {self.median_replan_ms:.3f}",
                f"collisions {self.collisions}"]
        return out


class Explorer:
    """One exploration run; ``step()`` moves one cell (the GUI calls it per frame)."""

    def __init__(self, truth: Grid, start: Cell, goal: Cell, options: PlanOptions,
                 sensor: SensorSpec, cell_size: float) -> None:
        self.truth, self.opts, self.sensor, self.cell_size = truth, options, sensor, cell_size
        self.start, self.goal, self.pos = start, goal, start
        self.known = Grid(truth.width, truth.height)  # unknown reads as free
        self.observed = bytearray(truth.width * truth.height)
        self.planner = DStarLite(self.known, start, goal, options)
        self.footprint = [(0, 0)] + (disk_offsets(options.inflation) if options.inflation > 0 else [])
        self.truth_inflated = inflate(truth, options.inflation) if options.inflation > 0 else truth
        self.heading = 0.0
        self.rays: list[Ray] = []
        self.path: list[Cell] = []
        self.trail: list[Cell] = [start]
        self.report = ExploreReport(False, "", 0.0, None, 0)
        self.done = False
        self.on_replan = None  # called as on_replan(explorer, seconds) after each re-plan
        self.on_step = None    # called as on_step(explorer) after each step (a session log)
        best = plan(truth, start, goal, options)
        self.report.optimal = best.cost
        self.path, cost, _ = self.planner.plan()
        if cost is None:
            self._finish(False, "no route to the goal even through unknown cells")

    # -- sensing ------------------------------------------------------------------------------
    def _learn(self, cells) -> list[tuple[Cell, bool]]:
        """Mark cells observed; the walls among them (on the true map) become known."""
        cells = list(cells)
        return self.observe(cells, [c for c in cells if not self.truth.is_free(*c)])

    def observe(self, cells, walls) -> list[tuple[Cell, bool]]:
        """Cells seen, and which of them are walls; returns the walls new to the map."""
        w = self.truth.width
        for x, y in cells:
            self.observed[y * w + x] = 1
        out = []
        for x, y in walls:
            self.observed[y * w + x] = 1
            if self.known.is_free(x, y) and self.planner.raw.is_free(x, y):
                out.append(((x, y), True))
        return out

    def sense(self) -> list[tuple[Cell, bool]]:
        cx, cy = self.pos[0] + 0.5, self.pos[1] + 0.5
        self.rays = scan(self.truth, cx, cy, self.heading, self.sensor, self.cell_size)
        return self._learn(c for r in self.rays for c in r.seen)

    def _look_at(self, cell: Cell) -> list[tuple[Cell, bool]]:
        """Turn the sensor to one cell the next move needs and cast a ray at its centre."""
        cx, cy = self.pos[0] + 0.5, self.pos[1] + 0.5
        ang = math.atan2(cell[1] + 0.5 - cy, cell[0] + 0.5 - cx)
        reach = math.hypot(cell[0] + 0.5 - cx, cell[1] + 0.5 - cy) + 0.5
        return self._learn(cast(self.truth, cx, cy, ang, reach).seen)

    def _needed(self, nxt: Cell) -> list[Cell]:
        """Cells that must be known free before moving to ``nxt``: its footprint under the
        inflation, and the two side cells of a diagonal move under the corner rule."""
        cells = [(nxt[0] + ox, nxt[1] + oy) for ox, oy in self.footprint]
        dx, dy = nxt[0] - self.pos[0], nxt[1] - self.pos[1]
        if dx and dy and self.opts.corner_correction:
            cells += [(self.pos[0] + dx, self.pos[1]), (self.pos[0], self.pos[1] + dy)]
        return [c for c in cells if self.truth.in_bounds(*c)]

    def _unobserved(self, cells: list[Cell]) -> list[Cell]:
        w = self.truth.width
        return [c for c in cells if not self.observed[c[1] * w + c[0]]]

    # -- one move -----------------------------------------------------------------------------
    def step(self) -> bool:
        """Sense, re-plan if needed, move one cell; False once the run is over."""
        if self.done:
            return False
        going = self._step()
        if self.on_step is not None:
            self.on_step(self)
        return going

    def _step(self) -> bool:
        if self.path and len(self.path) > 1:
            n = self.path[1]
            self.heading = math.atan2(n[1] - self.pos[1], n[0] - self.pos[0])
        learned = self.sense()
        self._apply(learned)
        for _ in range(8):  # look at every cell the next move needs, each time (walls appear)
            if self.done or len(self.path) < 2:
                break
            nxt = self.path[1]
            needed = self._needed(nxt)
            w = self.truth.width
            for c in needed:
                self.observed[c[1] * w + c[0]] = 0
            learned = []
            for c in needed:
                learned += self._look_at(c)
            for c in self._unobserved(needed):  # hidden behind something: a wall, to be safe
                self.observed[c[1] * w + c[0]] = 1
                learned.append((c, True))
            self._apply(learned)
            if len(self.path) > 1 and self.path[1] == nxt:
                break
        if self.done or len(self.path) < 2:
            return not self.done
        self._move(self.path[1])
        return not self.done

    def _apply(self, learned: list[tuple[Cell, bool]]) -> None:
        if not learned:
            return
        if not self.planner.set_cells(learned):
            return
        index = self.planner.grid.index
        on_path = {index(*c) for c in self.path}
        if not any(i in on_path for i in self.planner.last_changed):
            return  # the path is still free, so still shortest: walls only add cost
        self.path, cost, seconds = self.planner.plan()
        self.report.replans += 1
        self.report.replan_times.append(seconds)
        if self.on_replan is not None:
            self.on_replan(self, seconds)
        if cost is None:
            self._finish(False, "unreachable: the known free space is used up, every route "
                                "to the goal is blocked by walls seen on the way")

    def _move(self, nxt: Cell) -> None:
        diag = nxt[0] != self.pos[0] and nxt[1] != self.pos[1]
        self.report.driven += math.sqrt(2.0) if diag else 1.0
        self.pos = nxt
        self.trail.append(nxt)
        self.report.steps += 1
        if not self.truth_inflated.is_free(*nxt):
            self.report.collisions += 1
        self.planner.move_to(nxt)
        self.path = self.path[1:]
        if nxt == self.goal:
            self._finish(True, "")

    def _finish(self, reached: bool, reason: str) -> None:
        self.done = True
        self.report.reached, self.report.reason = reached, reason

    def known_walls(self) -> list[Cell]:
        """The walls the robot has seen (before inflation)."""
        return self.planner.raw.blocked_cells()

    def truth_changed(self) -> None:
        """The true map was edited (a wall painted in front of the robot)."""
        r = self.opts.inflation
        self.truth_inflated = inflate(self.truth, r) if r > 0 else self.truth

    def run(self, max_steps: int | None = None) -> ExploreReport:
        limit = max_steps or 20 * (self.truth.width + self.truth.height) ** 2
        while not self.done and self.report.steps < limit:
            self.step()
        if not self.done:
            self._finish(False, f"stopped after {limit} steps")
        return self.report
