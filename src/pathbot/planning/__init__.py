"""The planning layer: occupancy grids, A*, Dijkstra, JPS, inflation, waypoints (stdlib only)."""

from .grid import Cell, Grid
from .heuristics import NAMES as HEURISTICS
from .inflate import inflate, inflated_cells
from .planner import plan
from .result import ALGORITHMS, NoPath, PlanOptions, PlanResult
from .waypoints import line_of_sight, plan_waypoints, shortcut, to_metres, turn_points

__all__ = ["ALGORITHMS", "HEURISTICS", "Cell", "Grid", "NoPath", "PlanOptions", "PlanResult",
           "inflate", "inflated_cells", "line_of_sight", "plan", "plan_waypoints", "shortcut",
           "to_metres",
           "turn_points"]
