"""Planner options, the result of one planning call, and the no-path reasons."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum

from .grid import Grid
from .heuristics import NAMES, SQRT2
from .searches import ALGORITHMS

Cell = tuple[int, int]
OBJECTIVES = ("length", "time")


class NoPath(StrEnum):
    """Why a planning call found no path."""

    START_OFF_GRID = "start is off the grid"
    GOAL_OFF_GRID = "goal is off the grid"
    START_BLOCKED = "start is on a wall"
    GOAL_BLOCKED = "goal is on a wall"
    START_INFLATED = "start is inside the robot-radius inflation"
    GOAL_INFLATED = "goal is inside the robot-radius inflation"
    UNREACHABLE = "goal is in another connected region"
    TOO_NARROW = "the way is too narrow for the robot's body"
    SEARCH_LIMIT = "search limit"


@dataclass(frozen=True)
class PlanOptions:
    """Every planner option; all of them combine."""

    algorithm: str = "astar"
    heuristic: str = "octile"
    weight: float = 1.0
    diagonal: bool = True
    corner_correction: bool = True
    d1: float = 1.0
    d2: float = SQRT2
    inflation: float = 0.0
    """Robot radius in cells; cells whose centre is closer than this to a wall are blocked."""
    body: bool = False
    """Plan for the robot's body (planning/body.py): the map's edge is a wall too, corners are
    never cut, and the shortcut keeps the inflation's clearance along its whole line."""
    tolerance: float = 0.0
    """Cells: any free cell within this Euclidean distance of a goal is reached."""
    nearest: bool = False
    """When no goal can be reached, plan to the reachable cell nearest the goal instead."""
    max_expansions: int = 0
    """End the search with SEARCH_LIMIT after this many expansions (0: no limit)."""
    time_limit: float = 0.0
    """End the search with SEARCH_LIMIT after this many seconds (0: none; IDA* 10 s)."""
    objective: str = "length"
    """length: the shortest path; time: the fastest to drive (planning/travel_time.py)."""
    cell_size: float = 0.0
    """Metres per cell, for the time objective's drive model (0: its default, 0.1 m)."""

    def __post_init__(self) -> None:
        if self.algorithm not in ALGORITHMS:
            raise ValueError(f"unknown algorithm {self.algorithm!r}; choose one of {', '.join(ALGORITHMS)}")
        if self.heuristic not in NAMES:
            raise ValueError(f"unknown heuristic {self.heuristic!r}; choose one of {', '.join(NAMES)}")
        if self.objective not in OBJECTIVES:
            raise ValueError(f"unknown objective {self.objective!r}; choose length or time")
        if not isinstance(self.max_expansions, int) or self.max_expansions < 0:
            raise ValueError(f"max_expansions must be a whole number >= 0, got {self.max_expansions!r}")
        for name in ("weight", "d1", "d2", "inflation", "tolerance", "time_limit", "cell_size"):
            v = getattr(self, name)
            if not (v == v and abs(v) != float("inf")) or v < 0:
                raise ValueError(f"{name} must be a finite number >= 0, got {v!r}")


@dataclass
class PlanResult:
    """What one planning call returns."""

    path: list[Cell]
    cost: float | None
    expanded: int
    explored: list[Cell]
    elapsed_s: float
    admissible: bool
    algorithm: str
    """The algorithm that actually ran (JPS falls back to A* where it does not apply)."""
    reason: NoPath | None = None
    note: str = ""
    options: PlanOptions = field(default_factory=PlanOptions)
    grid: Grid | None = None
    """The grid that was searched: the inflated copy when inflation > 0 (None on early exits).

    The inflated copy is kept with the source grid for the next plan: read it, do not edit it."""
    narrow: tuple[Cell, float] | None = None
    """With TOO_NARROW: the cell where the widest way is narrowest, and its width in cells."""
    drive_time: dict[str, float] | None = None
    """Predicted drive time in seconds of this path (travel_time.py), when a model was given:
    ``{"time": s}``, and with the time objective also the shortest path's ``{"length": s}``."""

    @property
    def reached(self) -> Cell | None:
        """The cell the path ends at: the goal, or one within the tolerance, or the nearest."""
        return self.path[-1] if self.path else None

    @property
    def found(self) -> bool:
        return self.cost is not None

    def cost_m(self, cell_size: float) -> float | None:
        """Path cost in metres for a given cell size."""
        return None if self.cost is None else self.cost * cell_size

    def reason_text(self, cell_size: float) -> str:
        """Why there is no path, with where and how wide the way is when the body does not fit."""
        text = self.reason.value if self.reason else "unknown"
        if self.narrow:
            (x, y), width = self.narrow
            text += (f": at cell {x},{y} the way is {width * cell_size:.3f} m wide; the robot needs "
                     f"{2 * self.options.inflation * cell_size:.3f} m (2 x (radius + clearance))")
        return text

    def summary(self, cell_size: float | None = None) -> str:
        """A one-line human readout."""
        if not self.found:
            text = f"no path: {self.reason.value if self.reason else 'unknown'}"
            if self.narrow:
                (x, y), width = self.narrow
                need = 2 * self.options.inflation
                text += f" (it narrows to {width:g} cells at {x},{y}; the body needs {need:.3g})"
            return text
        text = f"cost {self.cost:.4f} cells"
        if cell_size:
            text += f" ({self.cost * cell_size:.3f} m)"
        text += (f", {len(self.path)} cells, {self.expanded} expanded, "
                 f"{self.elapsed_s * 1000:.2f} ms, "
                 f"{'admissible' if self.admissible else 'not admissible'}")
        return text
