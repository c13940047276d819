"""Multi-agent path finding on a grid (standard library only), by the MovingAI MAPF rules:
prioritized planning, LaCAM over PIBT, and CBS (optimal), each one record in ``SOLVERS``."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from ..grid import Cell, Grid
from . import cbs, lacam, prioritized
from .instance import Instance, InstanceError, Path, conflicts, cost, from_grid


@dataclass(frozen=True)
class Solver:
    """One MAPF solver: its name, what it promises, and its function."""

    name: str
    optimal: bool    # the least sum of costs
    complete: bool   # finds a solution whenever one exists (given the time)
    run: Callable[[Instance, float], tuple[list[Path] | None, str]]
    about: str


SOLVERS = {s.name: s for s in (
    Solver("lacam", False, True, lacam.solve, "LaCAM over PIBT (Okumura 2023): fast, complete"),
    Solver("prioritized", False, False, prioritized.solve,
           "prioritized planning with space-time A*: each agent around the earlier ones"),
    Solver("cbs", True, True, cbs.solve, "Conflict-Based Search (Sharon 2015): optimal, for few agents"),
)}


@dataclass
class MapfResult:
    """A solver's answer: the paths (cells a step), or why there are none."""

    solver: str
    paths: list[list[Cell]] | None
    sum_of_costs: int
    makespan: int
    elapsed_s: float
    reason: str
    optimal: bool

    @property
    def solved(self) -> bool:
        return self.paths is not None


def solve(grid: Grid, starts: Sequence[Cell], goals: Sequence[Cell], solver: str = "lacam",
          time_limit: float = 10.0) -> MapfResult:
    """Plan every agent from its start to its goal; raises InstanceError for a bad instance."""
    if solver not in SOLVERS:
        raise ValueError(f"unknown solver {solver!r}: one of {', '.join(SOLVERS)}")
    inst = from_grid(grid, starts, goals)
    return solve_instance(inst, solver, time_limit)


def solve_instance(inst: Instance, solver: str = "lacam", time_limit: float = 10.0) -> MapfResult:
    s = SOLVERS[solver]
    t0 = time.perf_counter()
    paths, reason = s.run(inst, t0 + time_limit)
    elapsed = time.perf_counter() - t0
    if paths is None:
        return MapfResult(solver, None, 0, 0, elapsed, reason, False)
    bad = conflicts(inst, paths)
    if bad:  # a solver's bug, never a user's problem: say it, do not hand it on
        raise AssertionError(f"{solver} returned an invalid solution: {bad[0]}")
    soc = sum(cost(p, inst.goals[i]) for i, p in enumerate(paths))
    makespan = max(cost(p, inst.goals[i]) for i, p in enumerate(paths))
    cells = [[inst.cells[v] for v in p] for p in paths]
    return MapfResult(solver, cells, soc, makespan, elapsed, "", s.optimal)


__all__ = ["SOLVERS", "Instance", "InstanceError", "MapfResult", "Solver", "conflicts", "from_grid",
           "solve", "solve_instance"]
