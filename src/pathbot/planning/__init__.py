"""The planning layer: occupancy grids, A*, Dijkstra, JPS, inflation, waypoints (stdlib only)."""

from .body import body_options, plan_body
from .grid import Cell, Grid
from .heuristics import NAMES as HEURISTICS
from .inflate import inflate, inflated_cells, nearest_wall_point
from .planner import plan
from .result import ALGORITHMS, NoPath, PlanOptions, PlanResult
from .waypoints import clear_line, line_of_sight, plan_waypoints, shortcut, to_metres, turn_points

__all__ = ["ALGORITHMS", "HEURISTICS", "Cell", "Grid", "NoPath", "PlanOptions", "PlanResult",
           "body_options", "clear_line", "inflate", "inflated_cells", "line_of_sight",
           "nearest_wall_point", "plan", "plan_body", "plan_waypoints", "shortcut", "to_metres",
           "turn_points"]
